#include "shipfit/workflows/study.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <tinyxml2.h>

#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/prediction/trial_manoeuvre.h"

namespace shipfit {

namespace fs = std::filesystem;

namespace {

class Reader {
 public:
  explicit Reader(Study* study) : s_(study) {}

  [[noreturn]] void Fail(const tinyxml2::XMLElement* e, const std::string& message) const {
    throw InputError(s_->Where(e != nullptr ? e->GetLineNum() : 0,
                               (e != nullptr ? "<" + std::string(e->Name()) + ">: " : std::string()) + message));
  }

  void CheckAttributes(const tinyxml2::XMLElement* e, const std::vector<std::string>& allowed) const {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      if (std::find(allowed.begin(), allowed.end(), a->Name()) == allowed.end()) {
        Fail(e, "unknown attribute '" + std::string(a->Name()) + "' (allowed: " + JoinNames(allowed) + ")");
      }
    }
  }

  std::string Get(const tinyxml2::XMLElement* e, const char* name, bool required = false) const {
    const char* v = e->Attribute(name);
    if (v == nullptr) {
      if (required) Fail(e, "attribute '" + std::string(name) + "' is required");
      return "";
    }
    const std::string t = Trim(v);
    if (required && t.empty()) Fail(e, "attribute '" + std::string(name) + "' is empty");
    return t;
  }

  double GetDouble(const tinyxml2::XMLElement* e, const char* name, double fallback) const {
    const std::string t = Get(e, name);
    if (t.empty()) return fallback;
    double v = 0;
    if (!ParseDouble(t, &v)) Fail(e, std::string(name) + "=\"" + t + "\" is not a number");
    return v;
  }

  long GetInt(const tinyxml2::XMLElement* e, const char* name, long fallback, long lo, long hi) const {
    const std::string t = Get(e, name);
    if (t.empty()) return fallback;
    double v = 0;
    if (!ParseDouble(t, &v) || v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
      Fail(e, std::string(name) + "=\"" + t + "\" is not an integer in [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
    }
    return static_cast<long>(v);
  }

  std::vector<std::string> GetList(const tinyxml2::XMLElement* e, const char* name) const {
    std::vector<std::string> out;
    const std::string t = Get(e, name);
    if (t.empty()) return out;
    for (const std::string& part : Split(t, ',')) {
      const std::string n = Trim(part);
      if (n.empty()) Fail(e, std::string(name) + "=\"" + t + "\": empty name in the list");
      if (std::find(out.begin(), out.end(), n) != out.end()) Fail(e, std::string(name) + ": '" + n + "' twice");
      out.push_back(n);
    }
    return out;
  }

  // The study folder first, then the working directory.
  std::string Resolve(const tinyxml2::XMLElement* e, const std::string& file, const char* what) const {
    if (file.empty()) Fail(e, std::string(what) + ": empty file name");
    const fs::path p(file);
    if (p.is_absolute()) {
      if (!fs::is_regular_file(p)) Fail(e, std::string(what) + " '" + file + "': no such file");
      return file;
    }
    const fs::path in_folder = fs::path(s_->folder) / p;
    if (fs::is_regular_file(in_folder)) return in_folder.lexically_normal().string();
    if (fs::is_regular_file(p)) return p.lexically_normal().string();
    Fail(e, std::string(what) + " '" + file + "': no such file (looked in " + in_folder.lexically_normal().string() +
                " and ./" + file + ")");
  }

  ManoeuvreSpec Spec(const tinyxml2::XMLElement* e, const std::string& text) const {
    std::string t = text;
    if (t.rfind("rudder:", 0) == 0) {
      t = "rudder:" + Resolve(e, t.substr(7), "rudder table");
      Note(t.substr(7));
    }
    try {
      return ManoeuvreSpec::Parse(t);
    } catch (const InputError& err) {
      Fail(e, err.what());  // the message names the spec
    }
  }

  void CheckCoefficients(const tinyxml2::XMLElement* e, const std::vector<std::string>& names, const char* attr) const {
    const CoefficientSet& set = s_->set();
    for (const std::string& n : names) {
      if (set.Find(n) == nullptr) {
        Fail(e, std::string(attr) + ": coefficient '" + n + "' is not in set '" + set.name + "' of ship '" +
                    s_->ship().id + "' (" + s_->ship_path + ")");
      }
    }
  }

  void Note(const std::string& file) const {
    if (std::find(s_->input_files.begin(), s_->input_files.end(), file) == s_->input_files.end()) {
      s_->input_files.push_back(file);
    }
  }

  Json ReadJson(const tinyxml2::XMLElement* e, const std::string& path) const {
    try {
      return Json::Parse(ReadFile(path), path);
    } catch (const InputError& err) {
      Fail(e, err.what());
    }
  }

 private:
  Study* s_;
};

// "coefficients/mariner.xml#mariner" -> file and id ("" when no '#'), as --ship takes it.
struct ShipReference {
  std::string file;
  std::string id;
};

ShipReference ParseShipReference(const std::string& text) {
  ShipReference ref;
  const auto hash = text.rfind('#');
  ref.file = hash == std::string::npos ? text : text.substr(0, hash);
  if (hash != std::string::npos) ref.id = text.substr(hash + 1);
  return ref;
}

bool FittedModel(const Reader& r, const tinyxml2::XMLElement* e, const std::string& text) {
  if (text.empty() || text == "database") return false;
  if (text == "fitted") return true;
  r.Fail(e, "model=\"" + text + "\": expected database or fitted");
}

// The root's attributes and the ship: every coefficient name is checked against its set.
void ReadShip(const Reader& r, const tinyxml2::XMLElement* root, Study* study) {
  Study& s = *study;
  r.CheckAttributes(root, {"version", "title", "ship", "set", "threads"});
  const std::string version = r.Get(root, "version");
  if (!version.empty() && version != "1") r.Fail(root, "version=\"" + version + "\": only version 1 is known");
  s.title = r.Get(root, "title");
  s.threads = static_cast<int>(r.GetInt(root, "threads", 1, 0, 256));
  s.ship_text = r.Get(root, "ship", true);
  const ShipReference ref = ParseShipReference(s.ship_text);
  s.ship_path = r.Resolve(root, ref.file, "ship database");
  s.ship_id = ref.id;
  s.set_name = r.Get(root, "set");
  try {
    s.db = ReadDatabase(s.ship_path);
    const Ship& ship = s.db.FindShip(s.ship_id);
    s.ship_id = ship.id;
    s.set_name = ship.FindSet(s.set_name).name;
  } catch (const InputError& err) {
    r.Fail(root, err.what());
  }
  r.Note(s.ship_path);
  if (s.title.empty()) s.title = (s.ship().name.empty() ? s.ship().id : s.ship().name) + ": shipfit study";
}

StudyManoeuvre ReadManoeuvre(const Reader& r, const tinyxml2::XMLElement* e, const Study& s) {
  r.CheckAttributes(e, {"spec", "speed", "run"});
  StudyManoeuvre m;
  m.line = e->GetLineNum();
  m.spec = r.Spec(e, r.Get(e, "spec", true));
  m.speed = r.GetDouble(e, "speed", 0.0);
  if (m.speed < 0) r.Fail(e, "speed must be positive (m/s)");
  const std::string run = r.Get(e, "run");
  if (!run.empty()) {
    m.run_file = r.Resolve(e, run, "run");
    try {
      ReadTrajectoryCsv(m.run_file);
    } catch (const InputError& err) {
      r.Fail(e, err.what());
    }
    r.Note(m.run_file);
  }
  for (const StudyManoeuvre& other : s.manoeuvres) {
    if (other.spec.text == m.spec.text) r.Fail(e, "manoeuvre \"" + m.spec.text + "\" twice");
  }
  return m;
}

StudyTrial ReadTrial(const Reader& r, const tinyxml2::XMLElement* e, const Study& s) {
  r.CheckAttributes(e, {"file", "manoeuvre", "label", "data_uncertainty_percent"});
  StudyTrial t;
  t.line = e->GetLineNum();
  t.file = r.Get(e, "file", true);
  t.path = r.Resolve(e, t.file, "trial");
  try {
    t.data = ReadTrajectoryCsv(t.path);
  } catch (const InputError& err) {
    r.Fail(e, err.what());
  }
  r.Note(t.path);
  t.label = r.Get(e, "label");
  if (t.label.empty()) t.label = fs::path(t.file).stem().string();
  std::string spec = r.Get(e, "manoeuvre");
  if (spec.empty()) spec = ManoeuvreOfTrial(t.data, ManoeuvreLookup::kCommentText).text;
  if (spec.empty()) {
    r.Fail(e, "trial '" + t.file + "' names no manoeuvre: give manoeuvre=\"turn:35\" (or a '# manoeuvre:' comment)");
  }
  t.spec = r.Spec(e, spec);
  t.data_uncertainty_percent = r.GetDouble(e, "data_uncertainty_percent", 0.0);
  if (t.data_uncertainty_percent < 0) r.Fail(e, "data_uncertainty_percent must not be negative");
  for (const StudyTrial& other : s.trials) {
    if (other.label == t.label) r.Fail(e, "trial label '" + t.label + "' twice (give label=\"...\")");
  }
  return t;
}

// A reused SENS.json / UQ.json (file=): read, checked for its `key` of `type`, and the manoeuvre it
// names when the element gives none. Returns the manoeuvre spec text.
std::string ReadReused(const Reader& r, const tinyxml2::XMLElement* e, const char* what, const char* key,
                       Json::Type type, const std::string& expected, std::string* file, Json* reused) {
  std::string spec = r.Get(e, "manoeuvre", file->empty());
  if (file->empty()) return spec;
  *file = r.Resolve(e, *file, what);
  *reused = r.ReadJson(e, *file);
  r.Note(*file);
  if ((*reused)[key].type() != type) r.Fail(e, *file + ": no \"" + key + "\" " + expected);
  if (spec.empty() && (*reused)["manoeuvre"].type() == Json::Type::kString) spec = (*reused)["manoeuvre"].AsString();
  if (spec.empty()) r.Fail(e, *file + " names no manoeuvre: give manoeuvre=\"...\"");
  return spec;
}

StudySensitivity ReadSensitivity(const Reader& r, const tinyxml2::XMLElement* e) {
  r.CheckAttributes(e, {"manoeuvre", "coefficients", "metrics", "model", "file"});
  StudySensitivity a;
  a.line = e->GetLineNum();
  a.file = r.Get(e, "file");
  const std::string spec = ReadReused(r, e, "sensitivity summary", "elasticities", Json::Type::kArray,
                                      "array (expected SENS.json of shipfit sensitivity)", &a.file, &a.reused);
  a.spec = r.Spec(e, spec);
  a.coefficients = r.GetList(e, "coefficients");
  r.CheckCoefficients(e, a.coefficients, "coefficients");
  a.metrics = r.GetList(e, "metrics");
  a.fitted = FittedModel(r, e, r.Get(e, "model"));
  return a;
}

StudyUncertainty ReadUncertainty(const Reader& r, const tinyxml2::XMLElement* e) {
  r.CheckAttributes(e, {"manoeuvre", "sigma", "from", "coefficients", "metrics", "plot_metrics", "samples", "seed",
                        "band_samples", "model", "file"});
  StudyUncertainty a;
  a.line = e->GetLineNum();
  a.file = r.Get(e, "file");
  const bool reused = !a.file.empty();
  const std::string spec = ReadReused(r, e, "uncertainty summary", "metrics", Json::Type::kObject,
                                      "object (expected UQ.json of shipfit uncertainty)", &a.file, &a.reused);
  a.spec = r.Spec(e, spec);
  const std::string from = r.Get(e, "from");
  const std::string sigma = r.Get(e, "sigma");
  if (!reused) {
    if (from == "fit") {
      if (!sigma.empty()) r.Fail(e, "give either from=\"fit\" or sigma=\"REL\", not both");
      a.from_fit = true;
    } else if (!from.empty()) {
      r.Fail(e, "from=\"" + from + "\": expected fit (or give sigma=\"REL\")");
    } else {
      if (sigma.empty()) r.Fail(e, "give sigma=\"REL\" (e.g. 0.05 for 5 %) or from=\"fit\"");
      a.sigma = r.GetDouble(e, "sigma", 0.0);
      if (!(a.sigma > 0 && a.sigma <= 1)) r.Fail(e, "sigma=\"" + sigma + "\" must be in (0, 1] (relative)");
    }
  }
  a.coefficients = r.GetList(e, "coefficients");
  r.CheckCoefficients(e, a.coefficients, "coefficients");
  if (a.from_fit && !a.coefficients.empty()) r.Fail(e, "coefficients= goes with sigma=, not with from=\"fit\"");
  a.metrics = r.GetList(e, "metrics");
  a.plot_metrics = r.GetList(e, "plot_metrics");
  a.samples = static_cast<int>(r.GetInt(e, "samples", 300, 2, 1000000));
  a.seed = static_cast<std::uint64_t>(r.GetInt(e, "seed", 1, 0, 2147483647L));
  a.band_samples = static_cast<int>(r.GetInt(e, "band_samples", 60, 0, 1000));
  a.fitted = FittedModel(r, e, r.Get(e, "model")) || a.from_fit;
  return a;
}

// The <fit>'s trials= (labels or file names; default: every trial) as indices into the study's trials.
std::vector<std::size_t> FitTrials(const Reader& r, const tinyxml2::XMLElement* e, const Study& s) {
  const std::vector<std::string> names = r.GetList(e, "trials");
  if (s.trials.empty()) r.Fail(e, "the study has no <trial> to fit");
  std::vector<std::size_t> indices;
  if (names.empty()) {
    for (std::size_t i = 0; i < s.trials.size(); ++i) indices.push_back(i);
  }
  for (const std::string& n : names) {
    std::size_t k = s.trials.size();
    for (std::size_t i = 0; i < s.trials.size(); ++i) {
      if (s.trials[i].label == n || s.trials[i].file == n) k = i;
    }
    if (k == s.trials.size()) {
      std::vector<std::string> labels;
      for (const StudyTrial& t : s.trials) labels.push_back(t.label);
      r.Fail(e, "trials: '" + n + "' is not a trial of the study (trials: " + JoinNames(labels) + ")");
    }
    indices.push_back(k);
  }
  return indices;
}

StudyFit ReadFit(const Reader& r, const tinyxml2::XMLElement* e, const Study& s) {
  r.CheckAttributes(e, {"free", "trials", "shooting", "sigma", "prior_sigma", "max_iterations"});
  StudyFit f;
  f.line = e->GetLineNum();
  f.free = r.GetList(e, "free");
  if (f.free.empty()) r.Fail(e, "attribute 'free' is required (coefficient names, e.g. Yv,Yr,Nv,Nr)");
  r.CheckCoefficients(e, f.free, "free");
  f.trials = FitTrials(r, e, s);
  f.shooting_text = r.Get(e, "shooting");
  if (f.shooting_text.empty()) f.shooting_text = "auto";
  try {
    IdentificationOptions shooting;
    ParseShooting(f.shooting_text, "shooting", &shooting);
    f.shooting = shooting.shooting;
    if (shooting.shooting == ShootingType::kMultiple) f.segment_length = shooting.segment_length;
  } catch (const InputError&) {
    r.Fail(e, "shooting=\"" + f.shooting_text + "\": expected auto, single or multiple:SEGMENT_S");
  }
  f.sigma_text = r.Get(e, "sigma");
  std::string why;
  if (!f.sigmas.Parse(f.sigma_text, &why)) r.Fail(e, "sigma: " + why);
  f.prior_sigma = r.GetDouble(e, "prior_sigma", 0.0);
  if (f.prior_sigma < 0) r.Fail(e, "prior_sigma must be positive");
  if (f.prior_sigma > 0) {
    for (const std::string& n : f.free) {
      if (s.set().Find(n)->value() == 0) r.Fail(e, "prior_sigma: '" + n + "' starts at zero, so REL |start| is no sigma");
    }
  }
  f.max_iterations = static_cast<int>(r.GetInt(e, "max_iterations", 100, 1, 10000));
  return f;
}

// <crossval>: the fit's settings as `shipfit crossval` takes them, or file= a CV.json to reuse.
StudyCrossval ReadCrossval(const Reader& r, const tinyxml2::XMLElement* e, const Study& s) {
  r.CheckAttributes(e, {"free", "trials", "folds", "horizon", "shooting", "sigma", "prior_sigma", "collinearity",
                        "default_bounds", "initial_state", "max_iterations", "file"});
  StudyCrossval a;
  a.line = e->GetLineNum();
  a.file = r.Get(e, "file");
  if (!a.file.empty()) {
    for (const char* attr : {"free", "trials", "folds", "horizon", "shooting", "sigma", "prior_sigma", "collinearity",
                             "default_bounds", "initial_state", "max_iterations"}) {
      if (e->Attribute(attr) != nullptr) r.Fail(e, std::string(attr) + "= goes with a computed crossval, not with file=");
    }
    a.file = r.Resolve(e, a.file, "cross-validation summary");
    a.reused = r.ReadJson(e, a.file);
    r.Note(a.file);
    if (a.reused["folds"].type() != Json::Type::kArray || a.reused["verdict"].type() != Json::Type::kString) {
      r.Fail(e, a.file + ": no \"folds\" array and \"verdict\" (expected CV.json of shipfit crossval)");
    }
    return a;
  }
  a.setup.free = r.Get(e, "free", true);
  // Names are checked here; a preset (linear, nonlinear, missing) or auto[:NAMES] is the fit's to expand.
  const std::string& free = a.setup.free;
  if (free.rfind("auto:", 0) == 0) {
    std::vector<std::string> names;
    for (const std::string& n : Split(free.substr(5), ',')) names.push_back(Trim(n));
    r.CheckCoefficients(e, names, "free");
  } else if (free != "auto" && free != "linear" && free != "nonlinear" && free != "missing") {
    r.CheckCoefficients(e, r.GetList(e, "free"), "free");
  }
  a.trials = FitTrials(r, e, s);
  if (a.trials.size() < 2) r.Fail(e, "cross-validation needs at least two trials");
  a.folds = r.Get(e, "folds");
  if (a.folds.empty()) a.folds = "loto";
  try {
    if (e->Attribute("horizon") != nullptr) a.horizons = ParseHorizons(r.Get(e, "horizon"), "horizon");
  } catch (const InputError& err) {
    r.Fail(e, err.what());
  }
  if (a.horizons.empty()) r.Fail(e, "horizon=\"\": give the held-out windows in s, e.g. 10,30,60");
  a.setup.shooting = r.Get(e, "shooting");
  if (a.setup.shooting.empty()) a.setup.shooting = "auto";
  a.setup.sigma = r.Get(e, "sigma");
  a.setup.prior_sigma = r.GetDouble(e, "prior_sigma", 0.0);
  if (a.setup.prior_sigma < 0) r.Fail(e, "prior_sigma must be positive");
  a.setup.collinearity = r.GetDouble(e, "collinearity", a.setup.collinearity);
  const std::string bounds = r.Get(e, "default_bounds");
  if (!bounds.empty() && bounds != "true" && bounds != "false") {
    r.Fail(e, "default_bounds=\"" + bounds + "\": expected true or false");
  }
  a.setup.default_bounds = bounds != "false";
  const std::string initial = r.Get(e, "initial_state");
  if (!initial.empty() && !EnumFromString(kInitialStateModeTable, initial, &a.initial_state)) {
    r.Fail(e, "initial_state=\"" + initial + "\": expected " + JoinNames(EnumNames(kInitialStateModeTable)));
  }
  a.max_iterations = static_cast<int>(r.GetInt(e, "max_iterations", 100, 1, 10000));
  // The settings that need no trial run are checked here, with the fit's own messages.
  try {
    IdentificationOptions identification;
    ApplyFitSetup(a.setup, &identification);
  } catch (const InputError& err) {
    r.Fail(e, err.what());
  }
  return a;
}

StudyReference ReadReference(const Reader& r, const tinyxml2::XMLElement* e) {
  r.CheckAttributes(e, {"ship", "set", "label"});
  StudyReference ref_ship;
  ref_ship.line = e->GetLineNum();
  const ShipReference sr = ParseShipReference(r.Get(e, "ship", true));
  ref_ship.file = sr.file;
  ref_ship.path = r.Resolve(e, sr.file, "reference database");
  ref_ship.label = r.Get(e, "label");
  if (ref_ship.label.empty()) ref_ship.label = "reference";
  try {
    ref_ship.db = ReadDatabase(ref_ship.path);
    const Ship& ship = ref_ship.db.FindShip(sr.id);
    ref_ship.id = ship.id;
    ref_ship.set = ship.FindSet(r.Get(e, "set")).name;
  } catch (const InputError& err) {
    r.Fail(e, err.what());
  }
  r.Note(ref_ship.path);
  return ref_ship;
}

// The elements in order; <fit> and <reference> are read after the loop (the fit names trials that
// may follow it).
void ReadElements(const Reader& r, const tinyxml2::XMLElement* root, Study* s,
                  std::vector<const tinyxml2::XMLElement*>* fits,
                  std::vector<const tinyxml2::XMLElement*>* references,
                  std::vector<const tinyxml2::XMLElement*>* crossvals) {
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "description") {
      r.CheckAttributes(e, {});
      s->description = e->GetText() != nullptr ? Trim(e->GetText()) : "";
    } else if (name == "manoeuvre") {
      s->manoeuvres.push_back(ReadManoeuvre(r, e, *s));
    } else if (name == "trial") {
      s->trials.push_back(ReadTrial(r, e, *s));
    } else if (name == "fit") {
      fits->push_back(e);
    } else if (name == "reference") {
      references->push_back(e);
    } else if (name == "crossval") {
      crossvals->push_back(e);
    } else if (name == "sensitivity") {
      s->sensitivities.push_back(ReadSensitivity(r, e));
    } else if (name == "uncertainty") {
      s->uncertainties.push_back(ReadUncertainty(r, e));
    } else {
      r.Fail(e, "unknown element (expected description, manoeuvre, trial, fit, crossval, sensitivity, uncertainty or "
                 "reference)");
    }
  }
}

}  // namespace

std::string Study::Where(int line, const std::string& message) const { return shipfit::Where(path, line, message); }

Study ReadStudy(const std::string& path) {
  Study s;
  s.path = path;
  if (!fs::is_regular_file(path)) throw InputError(path + ": no such study file");
  s.folder = fs::path(path).parent_path().string();
  if (s.folder.empty()) s.folder = ".";
  s.text = ReadFile(path);
  s.input_files.push_back(path);
  Reader r(&s);

  tinyxml2::XMLDocument doc;
  if (doc.Parse(s.text.c_str(), s.text.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(s.Where(doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr()));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "study") {
    throw InputError(s.Where(root != nullptr ? root->GetLineNum() : 0, "the root element must be <study>"));
  }
  ReadShip(r, root, &s);
  std::vector<const tinyxml2::XMLElement*> fits, references, crossvals;
  ReadElements(r, root, &s, &fits, &references, &crossvals);
  if (fits.size() > 1) r.Fail(fits[1], "only one <fit> per study");
  if (!fits.empty()) s.fit = ReadFit(r, fits[0], s);
  for (const StudySensitivity& a : s.sensitivities) {
    if (a.fitted && !s.fit) throw InputError(s.Where(a.line, "<sensitivity>: model=\"fitted\" needs a <fit>"));
  }
  for (const StudyUncertainty& a : s.uncertainties) {
    if (a.from_fit && !s.fit) throw InputError(s.Where(a.line, "<uncertainty>: from=\"fit\" needs a <fit>"));
    if (a.fitted && !s.fit) throw InputError(s.Where(a.line, "<uncertainty>: model=\"fitted\" needs a <fit>"));
  }
  if (references.size() > 1) r.Fail(references[1], "only one <reference> per study");
  if (!references.empty()) s.reference = ReadReference(r, references[0]);
  if (crossvals.size() > 1) r.Fail(crossvals[1], "only one <crossval> per study");
  if (!crossvals.empty()) s.crossval = ReadCrossval(r, crossvals[0], s);
  if (s.manoeuvres.empty() && s.trials.empty() && s.sensitivities.empty() && s.uncertainties.empty() && !s.crossval) {
    r.Fail(root, "the study names no manoeuvre, trial, sensitivity or uncertainty analysis");
  }
  return s;
}

}  // namespace shipfit
