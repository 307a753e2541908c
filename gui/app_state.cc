#include "app_state.h"

#include "shipfit/core/angles.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <optional>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/workflows/trial_analysis.h"

namespace shipfit::gui {

namespace {

constexpr const char* kEditMarker = "; edited in shipfit-gui ";
constexpr const char* kEditMarkerAlone = "edited in shipfit-gui ";
// The outline of a ship without a beam particular: L/B = 7, a typical cargo-ship proportion.
constexpr double kAssumedLengthBeamRatio = 7.0;

bool SameQuantity(const std::optional<Quantity>& a, const std::optional<Quantity>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->text == b->text && a->value == b->value);
}

bool SameCoefficient(const Coefficient& a, const Coefficient& b) {
  return a.quantity.text == b.quantity.text && a.quantity.value == b.quantity.value &&
         SameQuantity(a.std_error, b.std_error) && a.provenance == b.provenance && a.source == b.source &&
         a.date == b.date;
}

const Ship* FindShipIn(const Database& db, const std::string& id) {
  for (const Ship& s : db.ships) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

const CoefficientSet* FindSetIn(const Ship& ship, const std::string& name) {
  for (const CoefficientSet& s : ship.sets) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string EditKey(const std::string& ship, const std::string& set, const std::string& name) {
  return ship + '\n' + set + '\n' + name;
}

// The source with any earlier shipfit-gui edit marker removed.
std::string StripEditMarker(const std::string& source) {
  const auto pos = source.find(kEditMarker);
  if (pos != std::string::npos) return source.substr(0, pos);
  if (source.rfind(kEditMarkerAlone, 0) == 0) return "";
  return source;
}

}  // namespace

// ---- MessageLog ---------------------------------------------------------------------------------

void MessageLog::Add(MessageLevel level, const std::string& text) {
  if (level == MessageLevel::kError) ++errors_;
  messages_.push_back({level, text});
  if (messages_.size() > kMaxMessages) messages_.erase(messages_.begin());
  if (sink_) sink_(messages_.back());
}

// ---- AppState: database -------------------------------------------------------------------------

AppState::AppState() { spec_ = ManoeuvreSpec::Parse(manoeuvre_.Spec()); }

bool AppState::OpenDatabase(const std::string& path, bool discard_edits) {
  if (HasDatabase() && NumEdits() > 0 && !discard_edits) {
    log_.Error("open " + path + ": " + std::to_string(NumEdits()) + " unsaved edit(s) in " + database_->path +
               "; save them or discard them first");
    return false;
  }
  try {
    auto db = std::make_unique<Database>(ReadDatabase(path));
    if (db->ships.empty()) throw InputError(path + ": the database holds no ship");
    database_ = std::move(db);
    reference_ = std::make_unique<Database>(*database_);
    ++database_generation_;
    hand_edited_.clear();
    const Ship& first = database_->ships.front();
    ship_id_ = first.id;
    set_name_ = first.sets.empty() ? "" : first.sets.front().name;
    StructureChanged();
    UpdateTrialCharacteristics();
    log_.Info("opened " + path + " (" + std::to_string(database_->ships.size()) + " ship(s))");
    return true;
  } catch (const std::exception& e) {
    log_.Error(std::string("open: ") + e.what() +
               (HasDatabase() ? " (still showing " + database_->path + ")" : ""));
    return false;
  }
}

const Ship* AppState::ship() const {
  if (!HasDatabase()) return nullptr;
  return FindShipIn(*database_, ship_id_);
}

const CoefficientSet* AppState::set() const {
  const Ship* s = ship();
  return s == nullptr ? nullptr : FindSetIn(*s, set_name_);
}

Ship* AppState::MutableShip() { return const_cast<Ship*>(ship()); }
CoefficientSet* AppState::MutableSet() { return const_cast<CoefficientSet*>(set()); }

const CoefficientSet* AppState::ReferenceSet() const {
  if (!HasDatabase()) return nullptr;
  const Ship* s = FindShipIn(*reference_, ship_id_);
  return s == nullptr ? nullptr : FindSetIn(*s, set_name_);
}

bool AppState::SelectShip(const std::string& id) {
  if (!HasDatabase()) {
    log_.Error("ship " + id + ": no database is open");
    return false;
  }
  try {
    const Ship& s = database_->FindShip(id);
    ship_id_ = s.id;
    set_name_ = s.sets.empty() ? "" : s.sets.front().name;
    StructureChanged();
    UpdateTrialCharacteristics();
    return true;
  } catch (const std::exception& e) {
    log_.Error(std::string("ship: ") + e.what());
    return false;
  }
}

bool AppState::SelectSet(const std::string& name) {
  const Ship* s = ship();
  if (s == nullptr) {
    log_.Error("set " + name + ": no ship is selected (open a database first)");
    return false;
  }
  try {
    set_name_ = s->FindSet(name).name;
    StructureChanged();
    return true;
  } catch (const std::exception& e) {
    log_.Error(std::string("set: ") + e.what());
    return false;
  }
}

// ---- AppState: edits ----------------------------------------------------------------------------

bool AppState::SetCoefficient(const std::string& name, double value) {
  CoefficientSet* cs = MutableSet();
  if (cs == nullptr) {
    log_.Error("set-coefficient " + name + ": no coefficient set is selected");
    return false;
  }
  Coefficient* c = cs->Find(name);
  if (c == nullptr) {
    log_.Error("set-coefficient: coefficient '" + name + "' is not in set '" + cs->name + "' of ship '" + ship_id_ +
               "'");
    return false;
  }
  if (!std::isfinite(value)) {
    log_.Error("set-coefficient " + name + ": the value must be a finite number");
    return false;
  }
  if (c->quantity.value == value) return true;
  const Coefficient* ref = ReferenceCoefficient(name);
  const std::string key = EditKey(ship_id_, set_name_, name);
  if (ref != nullptr && ref->quantity.value == value && c->provenance == ref->provenance && c->source == ref->source &&
      SameQuantity(c->std_error, ref->std_error)) {
    c->quantity = ref->quantity;  // back at the file value: keep its text exactly
    hand_edited_.erase(key);
  } else {
    c->quantity = Quantity::FromValue(value);
    hand_edited_.insert(key);
  }
  model_dirty_ = true;
  Changed();
  return true;
}

bool AppState::ScaleCoefficient(const std::string& name, double factor) {
  const Coefficient* ref = ReferenceCoefficient(name);
  if (ref == nullptr) {
    log_.Error("scale-coefficient: coefficient '" + name + "' is not in the selected set");
    return false;
  }
  return SetCoefficient(name, factor * ref->quantity.value);
}

bool AppState::RevertCoefficient(const std::string& name) {
  CoefficientSet* cs = MutableSet();
  const Coefficient* ref = ReferenceCoefficient(name);
  Coefficient* c = cs == nullptr ? nullptr : cs->Find(name);
  if (c == nullptr || ref == nullptr) {
    log_.Error("revert: coefficient '" + name + "' is not in the selected set");
    return false;
  }
  *c = *ref;
  hand_edited_.erase(EditKey(ship_id_, set_name_, name));
  model_dirty_ = true;
  Changed();
  return true;
}

void AppState::RevertAll() {
  if (!HasDatabase()) return;
  *database_ = *reference_;
  hand_edited_.clear();
  StructureChanged();
}

const Coefficient* AppState::ReferenceCoefficient(const std::string& name) const {
  const CoefficientSet* rs = ReferenceSet();
  return rs == nullptr ? nullptr : rs->Find(name);
}

bool AppState::IsEdited(const std::string& name) const {
  const CoefficientSet* cs = set();
  const Coefficient* c = cs == nullptr ? nullptr : cs->Find(name);
  const Coefficient* ref = ReferenceCoefficient(name);
  return c != nullptr && (ref == nullptr || !SameCoefficient(*c, *ref));
}

int AppState::NumEdits() const {
  if (!HasDatabase()) return 0;
  int n = 0;
  for (const Ship& s : database_->ships) {
    const Ship* rs = FindShipIn(*reference_, s.id);
    for (const CoefficientSet& cs : s.sets) {
      const CoefficientSet* rset = rs == nullptr ? nullptr : FindSetIn(*rs, cs.name);
      for (const Coefficient& c : cs.coefficients) {
        const Coefficient* ref = rset == nullptr ? nullptr : rset->Find(c.name);
        if (ref == nullptr || !SameCoefficient(c, *ref)) ++n;
      }
    }
  }
  return n;
}

std::vector<std::string> AppState::EditedNames() const {
  std::vector<std::string> names;
  const CoefficientSet* cs = set();
  if (cs == nullptr) return names;
  for (const Coefficient& c : cs->coefficients) {
    if (IsEdited(c.name)) names.push_back(c.name);
  }
  return names;
}

bool AppState::Save(const std::string& path) {
  if (!HasDatabase()) {
    log_.Error("save: no database is open");
    return false;
  }
  const std::string target = path.empty() ? database_->path : path;
  Database out = *database_;
  const std::string today = TodayIso();
  int marked = 0;
  for (Ship& s : out.ships) {
    const Ship* rs = FindShipIn(*reference_, s.id);
    for (CoefficientSet& cs : s.sets) {
      const CoefficientSet* rset = rs == nullptr ? nullptr : FindSetIn(*rs, cs.name);
      for (Coefficient& c : cs.coefficients) {
        if (hand_edited_.count(EditKey(s.id, cs.name, c.name)) == 0) continue;
        const Coefficient* ref = rset == nullptr ? nullptr : rset->Find(c.name);
        if (ref != nullptr && ref->quantity.value == c.quantity.value) continue;
        const std::string base = StripEditMarker(c.source);
        const std::string marker = std::string(base.empty() ? kEditMarkerAlone : kEditMarker) + today +
                                   " (file value " + (ref != nullptr ? ref->quantity.text : std::string("none")) + ")";
        c.source = base + marker;
        ++marked;
      }
    }
  }
  const int edits = NumEdits();
  try {
    // The same lock as `shipfit fit --in-place` (core/file.h): a fit writing the file at this
    // moment finishes first, and the two writes never interleave.
    std::optional<FileLock> lock;
    if (std::filesystem::exists(target)) lock.emplace(target);
    WriteDatabase(out, target, /*keep_backup=*/true);
  } catch (const std::exception& e) {
    log_.Error(std::string("save: ") + e.what() + " (the edits are kept)");
    return false;
  }
  out.path = target;
  *database_ = out;
  *reference_ = out;
  hand_edited_.clear();
  StructureChanged();
  log_.Info("saved " + target + ": " + std::to_string(edits) + " changed coefficient(s), " + std::to_string(marked) +
            " marked as edited (previous file kept as " + target + ".bak)");
  return true;
}

bool AppState::ApplyFittedValues(std::uint64_t database_generation, const std::string& ship_id,
                                 const std::string& set_name, const std::vector<FittedValue>& values,
                                 const std::vector<std::string>& trials) {
  if (!HasDatabase() || database_generation != database_generation_) {
    log_.Error("accept fit: the fit was made for a database that is no longer open; nothing was changed");
    return false;
  }
  Ship* s = nullptr;
  for (Ship& candidate : database_->ships) {
    if (candidate.id == ship_id) s = &candidate;
  }
  CoefficientSet* cs = nullptr;
  if (s != nullptr) {
    for (CoefficientSet& candidate : s->sets) {
      if (candidate.name == set_name) cs = &candidate;
    }
  }
  if (cs == nullptr) {
    log_.Error("accept fit: set '" + set_name + "' of ship '" + ship_id + "' is not in the database any more");
    return false;
  }
  for (const FittedValue& v : values) {
    if (cs->Find(v.name) == nullptr) {
      log_.Error("accept fit: coefficient '" + v.name + "' is not in set '" + set_name + "'; nothing was changed");
      return false;
    }
  }
  // As `shipfit fit` writes them (7 significant digits, standard error to 3): the library's write-back.
  WriteBackOptions options;
  options.source = FitSource("shipfit-gui", trials);
  WriteBack(values, options, cs);
  for (const FittedValue& v : values) hand_edited_.erase(EditKey(ship_id, set_name, v.name));
  if (ship_id == ship_id_ && set_name == set_name_) {
    model_dirty_ = true;
    Changed();
  }
  log_.Info("accepted " + std::to_string(values.size()) + " fitted value(s) into set '" + set_name +
            "' (not yet saved)");
  return true;
}

// ---- AppState: model and manoeuvre --------------------------------------------------------------

void AppState::StructureChanged() {
  model_dirty_ = true;
  Changed();
}

void AppState::SetEquations(EquationSet equations) {
  if (settings_.equations == equations) return;
  settings_.equations = equations;
  StructureChanged();
}

void AppState::SetDriftCorrection(bool on) {
  if (settings_.drift_correction == on) return;
  settings_.drift_correction = on;
  StructureChanged();
}

void AppState::SetIntegrator(IntegratorType type) {
  if (settings_.integrator.type == type) return;
  settings_.integrator.type = type;
  Changed();
}

bool AppState::SetTolerance(double tolerance) {
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    log_.Error("tolerance " + FormatValue(tolerance) + ": the tolerance must lie in (0, 1)");
    return false;
  }
  if (settings_.integrator.tolerance != tolerance) {
    settings_.integrator.tolerance = tolerance;
    Changed();
  }
  return true;
}

bool AppState::SetStep(double step) {
  if (!(step > 0.0 && step <= 10.0)) {
    log_.Error("step " + FormatValue(step) + ": the RK4 step must lie in (0, 10] s");
    return false;
  }
  if (settings_.integrator.step != step) {
    settings_.integrator.step = step;
    Changed();
  }
  return true;
}

bool AppState::SetApproachSpeed(double speed) {
  if (!(speed >= 0.0) || !std::isfinite(speed)) {
    log_.Error("speed " + FormatValue(speed) + ": the approach speed must be positive (0 = the ship's U0)");
    return false;
  }
  if (settings_.approach_speed != speed) {
    settings_.approach_speed = speed;
    Changed();
  }
  return true;
}

bool AppState::SetRevolutions(double rpm) {
  if (!(rpm >= 0.0) || !std::isfinite(rpm) || rpm > 1000.0) {
    log_.Error("revolutions " + FormatValue(rpm) + ": must be in [0, 1000] rps (0 = self-propelled)");
    return false;
  }
  if (settings_.rpm != rpm) {
    settings_.rpm = rpm;
    Changed();
  }
  return true;
}

bool AppState::SetWind(double speed, double from_deg) {
  if (!(speed >= 0.0) || !std::isfinite(speed) || speed > 200.0 || !std::isfinite(from_deg)) {
    log_.Error("wind " + FormatValue(speed) + " m/s: the speed must be in [0, 200] m/s");
    return false;
  }
  if (settings_.wind_speed != speed || settings_.wind_from_deg != from_deg) {
    settings_.wind_speed = speed;
    settings_.wind_from_deg = from_deg;
    Changed();
  }
  return true;
}

bool AppState::SetDuration(double duration) {
  if (!(duration >= 0.0) || !std::isfinite(duration)) {
    log_.Error("duration " + FormatValue(duration) + ": the duration must be positive (0 = until complete)");
    return false;
  }
  if (settings_.duration != duration) {
    settings_.duration = duration;
    Changed();
  }
  return true;
}

bool AppState::SetManoeuvre(const ManoeuvreInput& input) {
  const std::string text = input.Spec();
  try {
    spec_ = ManoeuvreSpec::Parse(text);
    manoeuvre_ = input;
    Changed();
    return true;
  } catch (const std::exception& e) {
    log_.Error(std::string("manoeuvre: ") + e.what());
    return false;
  }
}

bool AppState::SetManoeuvreSpec(const std::string& text) {
  try {
    spec_ = ManoeuvreSpec::Parse(Trim(text));
    manoeuvre_ = ManoeuvreInput::FromSpec(spec_);
    Changed();
    return true;
  } catch (const std::exception& e) {
    log_.Error(std::string("manoeuvre: ") + e.what());
    return false;
  }
}

void AppState::BuildModel() {
  model_dirty_ = false;
  model_.reset();
  model_subject_.reset();
  model_error_.clear();
  const Ship* s = ship();
  const CoefficientSet* cs = set();
  if (s == nullptr || cs == nullptr) {
    model_error_ = HasDatabase() ? "the selected ship has no coefficient set" : "no database is open";
    return;
  }
  try {
    FitSubject subject{*s, *cs, ModelOptions()};
    subject.model.drift_correction = settings_.drift_correction;
    const char* linear_model = cs->family().LinearModel();  // the family's linear-terms-only variant
    if (settings_.equations == EquationSet::kLinearTerms && linear_model != nullptr) {
      subject.set.coefficients.clear();
      for (const Coefficient& c : cs->coefficients) {
        if (c.term.IsLinear()) subject.set.coefficients.push_back(c);
      }
      subject.set.model = linear_model;
    }
    model_ = shipfit::BuildModel(subject.ship, subject.set, subject.model);
    model_subject_ = std::make_unique<FitSubject>(std::move(subject));
  } catch (const std::exception& e) {
    model_error_ = e.what();
    model_.reset();
  }
}

const Model* AppState::model() {
  if (model_dirty_) BuildModel();
  return model_.get();
}

const FitSubject* AppState::model_subject() {
  if (model_dirty_) BuildModel();
  return model_subject_.get();
}

const std::string& AppState::model_error() {
  if (model_dirty_) BuildModel();
  return model_error_;
}

std::vector<double> AppState::Parameters() {
  const Model* m = model();
  return m == nullptr ? std::vector<double>() : m->parameters();
}

SimulationConfig AppState::Config() const {
  SimulationConfig config;
  config.integrator = settings_.integrator;
  config.approach_speed = settings_.approach_speed;
  config.duration = settings_.duration;
  config.sample = settings_.sample;
  config.extra_channels = true;
  // Revolutions: a propelled model runs self-propelled at the approach speed unless told a value.
  if (settings_.rpm > 0) {
    config.inputs.n = InputChannel::Constant(settings_.rpm, "revolutions control");
  } else if (model_ && model_->NeedsRevolutions()) {
    config.inputs.SetSelfPropelled();
  }
  if (settings_.wind_speed > 0) {
    config.inputs.wind_speed = InputChannel::Constant(settings_.wind_speed, "wind control");
    config.inputs.wind_from = InputChannel::Constant(DegToRad(settings_.wind_from_deg), "wind control");
  }
  return config;
}

const SimulationRun& AppState::Current() {
  if (run_.generation == generation_) return run_;
  const Model* m = model();
  if (m == nullptr) {
    run_ = SimulationRun();
    run_.error = model_error_;
  } else {
    run_ = SimulateRun(*m, m->parameters(), spec_, Config(), *ship());
  }
  run_.generation = generation_;
  // Report a new problem once, not on every frame of a slider drag.
  const std::string problem = !run_.error.empty() ? run_.error : run_.characteristics_error;
  if (!problem.empty() && problem != last_run_problem_) log_.Warning("simulation: " + problem);
  last_run_problem_ = problem;
  return run_;
}

SimulationRun AppState::SimulateRun(const Model& model, const std::vector<double>& parameters,
                                    const ManoeuvreSpec& spec, const SimulationConfig& config, const Ship& ship) {
  SimulationRun r;
  r.spec = spec;
  r.length = model.length();
  r.approach_speed = config.approach_speed > 0 ? config.approach_speed : model.design_speed();
  const std::optional<double> beam = ship.Get("B");
  r.beam_assumed = !(beam && *beam > 0);
  r.beam = r.beam_assumed ? r.length / kAssumedLengthBeamRatio : *beam;
  const auto start = std::chrono::steady_clock::now();
  try {
    r.status = Simulate(model, spec, config, &r.trajectory, &parameters);
    r.approach_speed = r.status.approach_speed;
    r.valid = true;
    std::string executes;
    for (double t : r.status.execute_times) executes += (executes.empty() ? "" : " ") + FormatDouble(t);
    r.trajectory.comments = {"ship: " + ship.id, "model: " + model.description(), "manoeuvre: " + spec.text,
                             "U0_mps: " + FormatDouble(r.approach_speed), "L_m: " + FormatDouble(r.length),
                             "execute_times_s: " + executes};
    if (!r.status.ok()) {
      r.error = r.status.message.empty() ? std::string("the simulation failed") : r.status.message;
    } else if (r.trajectory.size() >= 2) {
      try {
        r.characteristics =
            ComputeCharacteristics(r.trajectory, spec, r.length, r.approach_speed, &r.characteristics_text);
      } catch (const std::exception& e) {
        r.characteristics = ManoeuvreCharacteristics();
        r.characteristics_error = e.what();
      }
    }
  } catch (const std::exception& e) {
    r.valid = false;
    r.error = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

// ---- trial overlay ------------------------------------------------------------------------------

bool AppState::LoadTrial(const std::string& path) {
  try {
    auto t = std::make_unique<TrialOverlay>();
    t->path = path;
    t->data = ReadTrajectoryCsv(path);
    t->manoeuvre = ManoeuvreOfTrial(t->data, ManoeuvreLookup::kCommentText).text;
    trial_ = std::move(t);
    UpdateTrialCharacteristics();
    log_.Info("overlaid trial " + path + " (" + std::to_string(trial_->data.size()) + " samples" +
              (trial_->manoeuvre.empty() ? "" : ", " + trial_->manoeuvre) + ")");
    return true;
  } catch (const std::exception& e) {
    log_.Error(std::string("trial: ") + e.what());
    return false;
  }
}

void AppState::UpdateTrialCharacteristics() {
  if (!trial_) return;
  trial_->characteristics = ManoeuvreCharacteristics();
  trial_->characteristics_error.clear();
  if (trial_->manoeuvre.empty()) {
    trial_->characteristics_error = "the trial names no manoeuvre (no '# manoeuvre:' line)";
    return;
  }
  // As `shipfit characteristics` analyses a record (workflows/trial_analysis.h); the GUI wants the
  // full set, so L and U0 must be known.
  const TrialScale scale = TrialCharacteristicsScale(trial_->data, ship(), 0.0, 0.0);
  if (scale.length <= 0 || scale.speed <= 0) {
    trial_->characteristics_error = "open a database for L and U0";
    return;
  }
  try {
    TrialAnalysisOptions options;
    options.file = trial_->path;
    options.ship = ship();
    TrialAnalysis analysis;
    AnalyseTrial(trial_->data, ManoeuvreSpec::Parse(trial_->manoeuvre), options, &analysis);
    trial_->characteristics = std::move(analysis.characteristics);
  } catch (const std::exception& e) {
    trial_->characteristics_error = e.what();
  }
}

std::string FormatValue(double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", value);
  return buf;
}

std::string TodayIso() { return TodayUtc(); }

}  // namespace shipfit::gui
