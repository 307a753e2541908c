// _shipfit: the compiled half of the Python package shipfit (python/shipfit/__init__.py,
// docs/python.md). It wraps the library, never reimplements it: the simulation with its run file
// and RUN.json, the fit with FIT.json and the write-back, the analyses' and verification documents
// are the workflows the command line calls (shipfit/workflows/*.h). What stays here is argument
// conversion, the command line's range checks of the options, and the GIL: released around every
// library call that runs long, acquired again for each call of a Python callback.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/threads.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/coefficients/schema.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/core/options.h"
#include "shipfit/core/text.h"
#include "shipfit/identification/identify.h"
#include "shipfit/integrators/tableau.h"
#include "shipfit/manoeuvres/inputs.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "shipfit/prediction/predict.h"
#include "shipfit/trials/trajectory.h"
#include "shipfit/version.h"
#include "shipfit/workflows/analysis.h"
#include "shipfit/workflows/fit.h"
#include "shipfit/workflows/prediction.h"
#include "shipfit/workflows/simulation.h"
#include "shipfit/workflows/trial_analysis.h"
#include "shipfit/workflows/validation.h"
#include "shipfit/workflows/fill.h"
#include "shipfit/workflows/verification.h"

namespace py = pybind11;

namespace shipfit::python {
namespace {

// The library's range check of `options` (its IsValid(), shipfit/core/options.h), its message
// prefixed with the keyword of the field it names: "tolerance: tolerance must be in [1e-14, 0.1], got 1".
template <typename Options>
void CheckKeywords(const Options& options, const std::vector<OptionName>& keywords) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(WithOptionName(why, keywords));
}

// ---- Json <-> Python -------------------------------------------------------------------------
py::object ToPython(const Json& j) {
  switch (j.type()) {
    case Json::Type::kNull: return py::none();
    case Json::Type::kBool: return py::bool_(j.AsBool());
    case Json::Type::kNumber: {
      // As the JSON file holds it (core/json.cc writes 12 significant digits, non-finite as null),
      // so that a returned dict equals json.load() of the command's file; integers as int.
      const double v = j.AsNumber();
      if (!std::isfinite(v)) return py::none();
      char buf[40];
      std::snprintf(buf, sizeof(buf), "%.12g", v);
      if (std::strpbrk(buf, ".eE") == nullptr) return py::int_(std::strtoll(buf, nullptr, 10));
      return py::float_(std::strtod(buf, nullptr));
    }
    case Json::Type::kString: return py::str(j.AsString());
    case Json::Type::kArray: {
      py::list out;
      for (std::size_t i = 0; i < j.size(); ++i) out.append(ToPython(j[i]));
      return std::move(out);
    }
    case Json::Type::kObject: {
      py::dict out;
      for (const auto& [key, value] : j.members()) out[py::str(key)] = ToPython(value);
      return std::move(out);
    }
  }
  return py::none();
}

// ---- trajectories ------------------------------------------------------------------------------
py::array_t<double> ToArray(const std::vector<double>& values, double divide_by = 1.0) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) p[i] = divide_by == 1.0 ? values[i] : values[i] / divide_by;
  return out;
}

std::vector<double> FromArray(const py::handle& h, const std::string& name) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 1) throw InputError("column '" + name + "': expected a one-dimensional array of numbers");
  return std::vector<double>(a.data(), a.data() + a.size());
}

// The columns of a trajectory in the CSV's units (value / to_si, exactly as TrajectoryToCsv).
py::dict Columns(const Trajectory& traj) {
  py::dict out;
  out["t_s"] = ToArray(traj.t);
  for (const auto& info : ChannelTable()) {
    if (traj.Has(info.channel)) out[info.column] = ToArray(traj[info.channel], info.to_si);
  }
  if (!traj.weight.empty()) out["weight"] = ToArray(traj.weight);
  for (const auto& e : traj.extra) out[py::str(e.name)] = ToArray(e.values);
  return out;
}

// A trajectory from columns in file units; any name that is not t_s, a channel or weight is an
// extra column. Time must be finite and strictly increasing (as ReadTrajectoryCsv requires); NaN
// in a channel is a missing value, as an empty cell in a file.
Trajectory FromColumns(const py::dict& columns, const std::vector<std::string>& comments,
                       std::optional<double> execute_time) {
  Trajectory traj;
  traj.comments = comments;
  std::size_t n = 0;
  bool have_t = false;
  for (const auto& item : columns) {
    const std::string name = py::str(item.first);
    if (item.second.is_none()) continue;
    std::vector<double> values = FromArray(item.second, name);
    if (name == "t_s" || name == "t") {
      traj.t = std::move(values);
      have_t = true;
    }
  }
  if (!have_t) throw InputError("a trial needs the time column t (t_s) [s]");
  n = traj.t.size();
  if (n < 2) throw InputError("a trial needs at least two samples (t has " + std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(traj.t[i]) || (i > 0 && !(traj.t[i] > traj.t[i - 1]))) {
      throw InputError("t[" + std::to_string(i) + "] = " + FormatDouble(traj.t[i]) +
                       ": time must be finite and strictly increasing");
    }
  }
  for (const auto& item : columns) {
    const std::string name = py::str(item.first);
    if (item.second.is_none() || name == "t_s" || name == "t") continue;
    std::vector<double> values = FromArray(item.second, name);
    if (values.size() != n) {
      throw InputError("column '" + name + "' has " + std::to_string(values.size()) + " values, t has " +
                       std::to_string(n));
    }
    bool channel = false;
    for (const auto& info : ChannelTable()) {
      const std::string column = info.column;
      if (name == column || name == column.substr(0, column.find('_'))) {
        for (double& v : values) v *= info.to_si;
        traj[info.channel] = std::move(values);
        channel = true;
        break;
      }
    }
    if (channel) continue;
    if (name == "weight") {
      traj.weight = std::move(values);
    } else {
      traj.extra.push_back({name, std::move(values)});
    }
  }
  traj.execute_time = execute_time;
  return traj;
}

// ---- the ship reference ------------------------------------------------------------------------
struct Loaded {
  const Ship* ship = nullptr;
  const CoefficientSet* set = nullptr;
  std::shared_ptr<const Model> model;
  std::string file;
};

Loaded Load(const Database& db, const std::string& ship_id, const std::string& set_name, bool drift_correction) {
  Loaded l;
  l.file = db.path;
  l.ship = &db.FindShip(ship_id);
  l.set = &l.ship->FindSet(set_name);
  ModelOptions options;
  options.drift_correction = drift_correction;
  l.model = BuildModel(*l.ship, *l.set, options);
  return l;
}

// ---- input options: the library's InputSchedule setters, as the command-line options use them ----
std::pair<double, double> SpeedAt(const std::string& option, const py::object& value) {
  try {
    return value.cast<std::pair<double, double>>();
  } catch (const py::cast_error&) {
    throw InputError(option + ": expected a (speed_mps, direction_deg) pair, e.g. (5, 90)");
  }
}

InputSchedule Inputs(const py::object& rpm, const py::object& wind, const py::object& current) {
  InputSchedule inputs;
  if (!rpm.is_none()) {
    if (py::isinstance<py::str>(rpm)) inputs.SetRevolutions(rpm.cast<std::string>(), "rpm");
    else inputs.SetRevolutions(rpm.cast<double>(), "rpm");
  }
  if (!wind.is_none()) {
    const auto [speed, deg] = SpeedAt("wind", wind);
    inputs.SetWind(speed, deg, "wind");
  }
  if (!current.is_none()) {
    const auto [speed, deg] = SpeedAt("current", current);
    inputs.SetCurrent(speed, deg, "current");
  }
  return inputs;
}

// ---- simulate: the library's simulation workflow (shipfit/workflows/simulation.h) ---------------
// The state handed to a Python rudder callable: u, v [m/s], r [deg/s], x, y [m], psi, delta [deg],
// the run file's units.
py::dict StateDict(const ModelState<double>& x) {
  py::dict state;
  state["u"] = x[kU];
  state["v"] = x[kV];
  state["r"] = RadToDeg(x[kR]);
  state["x"] = x[kX0];
  state["y"] = x[kY0];
  state["psi"] = RadToDeg(x[kPsi]);
  state["delta"] = RadToDeg(x[kDelta]);
  return state;
}

// A Python callable delta_c(t, state) -> deg as the library's commanded-rudder source. It runs on
// the simulating thread with the GIL acquired for each call (the slow path, docs/python.md); a
// Python exception propagates out of Simulate() as py::error_already_set.
std::function<double(double, const ModelState<double>&)> RudderSource(const py::object& rudder) {
  if (rudder.is_none()) return nullptr;
  if (!PyCallable_Check(rudder.ptr())) throw InputError("rudder: expected a callable delta_c(t, state) -> deg");
  return [rudder](double t, const ModelState<double>& x) {
    py::gil_scoped_acquire gil;
    const py::object value = rudder(t, StateDict(x));
    double deg = 0.0;
    try {
      deg = value.cast<double>();
    } catch (const py::cast_error&) {
      throw InputError("rudder: delta_c(t, state) returned " + std::string(py::str(py::repr(value))) +
                       ", not a number of degrees");
    }
    if (!std::isfinite(deg)) throw InputError("rudder: delta_c(" + FormatDouble(t) + ", state) is not finite");
    return DegToRad(deg);
  };
}

py::tuple SimulateShip(const Database& db, const std::string& ship_id, const std::string& set_name,
                       const std::string& manoeuvre_text, double speed, const py::object& rpm, const py::object& wind,
                       const py::object& current, const std::string& integrator, double tolerance, double step,
                       double sample, double duration, bool drift_correction, bool neutral_rudder,
                       const std::string& command, const py::object& rudder, const std::string& noise, unsigned seed) {
  // The numbers first, checked by the library (SimulationConfig::IsValid), named by their keywords.
  SimulationConfig config;
  if (!EnumFromString(kIntegratorTypeTable, integrator, &config.integrator.type)) {
    throw InputError("integrator '" + integrator + "': expected rk4, cashkarp or dopri");
  }
  config.integrator.tolerance = tolerance;
  config.integrator.step = step;
  config.approach_speed = speed;
  config.duration = duration;
  config.sample = sample;
  CheckKeywords(config, {{"tolerance", "tolerance"}, {"step", "step"}, {"approach_speed", "speed"},
                         {"duration", "duration"}, {"sample", "sample"}});
  const Loaded loaded = Load(db, ship_id, set_name, drift_correction);
  // No manoeuvre text with a rudder callable: the callable is the whole programme and `duration`
  // ends the run. A turn carries it (no heading event without to-completion), named after the
  // callable in the run file and RUN.json ("python:autopilot").
  if (manoeuvre_text.empty() && (rudder.is_none() || !(duration > 0))) {
    throw InputError("manoeuvre: give a manoeuvre, or a rudder callable with a duration");
  }
  ManoeuvreSpec manoeuvre = ManoeuvreSpec::Parse(manoeuvre_text.empty() ? "turn:35" : manoeuvre_text);
  if (manoeuvre_text.empty()) {
    manoeuvre.text = "python:" + py::getattr(rudder, "__name__", py::str("callable")).cast<std::string>();
  }

  ManoeuvreRunOptions options;
  config.neutral_rudder = neutral_rudder;
  config.inputs = Inputs(rpm, wind, current);
  config.rudder_command = RudderSource(rudder);
  options.simulation = std::move(config);
  options.source = loaded.file;
  options.command = command;
  options.noise = noise;
  options.seed = seed;
  ManoeuvreRunResult result;
  {
    py::gil_scoped_release release;
    RunManoeuvre(*loaded.ship, *loaded.set, *loaded.model, manoeuvre, options, &result);
  }
  py::list notes;
  for (const std::string& n : result.status.notes) notes.append(n);
  return py::make_tuple(std::move(result.run), ToPython(result.summary), result.characteristics_text, notes);
}

// ---- fit: the library's fit workflow (shipfit/workflows/fit.h) ---------------------------------
std::vector<Trial> Trials(const std::vector<std::pair<std::string, Trajectory>>& trials) {
  std::vector<Trial> out;
  for (const auto& [file, data] : trials) out.push_back(PrepareTrial(file, data));
  if (out.empty()) throw InputError("fit: give at least one trial");
  return out;
}

// A Python callback called from a library loop: the first Python exception is kept (the loop is
// asked to stop through `cancel`) and raised again once the library has returned.
struct PythonCallback {
  py::object function;
  std::shared_ptr<std::optional<py::error_already_set>> error = std::make_shared<std::optional<py::error_already_set>>();
  void Call(int iteration, double cost) const {
    py::gil_scoped_acquire gil;
    if (error->has_value()) return;
    try {
      function(iteration, cost);
    } catch (py::error_already_set& e) {
      *error = std::move(e);
    }
  }
  void RaiseIfFailed() const {
    if (error->has_value()) {
      py::error_already_set e = std::move(**error);
      error->reset();
      throw e;
    }
  }
};

py::dict CoefficientDict(const FittedCoefficient& f) {
  py::dict c;
  c["name"] = f.name;
  c["start"] = f.start;
  c["value"] = f.value;
  c["std_error"] = f.std_error >= 0 ? py::object(py::float_(f.std_error)) : py::object(py::none());
  c["at_bound"] = f.at_bound;
  return c;
}

py::dict Fit(const Database& db, const std::string& ship_id, const std::string& set_name,
             const std::vector<std::pair<std::string, Trajectory>>& trial_data, const FitSetupOptions& setup_in,
             const py::object& rpm, const py::object& wind, const py::object& current, const std::string& initial_state,
             double initial_window, int max_iterations, double step, double reference_speed, int threads,
             bool verbose, int digits, const std::string& command, const py::object& progress) {
  const Ship& ship = db.FindShip(ship_id);
  const CoefficientSet& set = ship.FindSet(set_name);
  FitWorkflowOptions options;
  options.setup = setup_in;
  options.setup.where = " of ship '" + ship.id + "' (" + db.path + ")";
  IdentificationOptions& identification = options.identification;
  identification.max_iterations = max_iterations;
  identification.threads = threads == 0 ? ThreadCount(0) : threads;
  identification.initial_window = initial_window;
  identification.max_step = step;
  SetReferenceSpeed(reference_speed, &identification);
  CheckKeywords(identification, {{"max_iterations", "max_iterations"}, {"threads", "threads"},
                                 {"initial_window", "initial_window"}, {"max_step", "step"},
                                 {"reference_speed", "reference_speed"}});
  MakeFitConfig(*BuildModel(ship, set, ModelOptions()), set, options.setup);  // the free set's errors
  identification.verbose = verbose;
  identification.inputs = Inputs(rpm, wind, current);
  if (!EnumFromString(kInitialStateModeTable, initial_state, &identification.initial_state)) {
    throw InputError("initial_state: '" + initial_state + "' is not estimated, measured or prior");
  }
  ApplyFitSetup(options.setup, &identification);
  options.command = command;
  options.write_back.value_digits = digits;
  PythonCallback callback{progress};
  if (!progress.is_none()) {
    identification.progress = [&callback](int iteration, double cost) { callback.Call(iteration, cost); };
    identification.cancel = [&callback] { return callback.error->has_value(); };
  }
  const std::vector<Trial> trials = Trials(trial_data);
  FitWorkflowResult result;
  {
    py::gil_scoped_release release;
    RunFitWorkflow(db, ship.id, set.name, trials, options, &result);
  }
  callback.RaiseIfFailed();

  const IdentificationSummary& summary = result.summary;
  py::dict out;
  py::list coefficients;
  for (const FittedCoefficient& f : result.fitted) coefficients.append(CoefficientDict(f));
  out["coefficients"] = coefficients;
  out["converged"] = summary.converged;
  out["usable"] = summary.usable;
  out["summary"] = summary.BriefReport();
  out["start"] = result.start_note;
  py::list resimulated;
  for (const TrialReport& t : summary.trials) resimulated.append(py::make_tuple(t.file, t.resimulated));
  out["resimulated"] = resimulated;
  out["report"] = ToPython(result.report);
  out["database"] = std::move(result.database);
  return out;
}

// ---- predict ---------------------------------------------------------------------------------
py::object PredictShip(const Database& db, const std::string& ship_id, const std::string& set_name,
                       const std::vector<std::pair<std::string, Trajectory>>& trial_data, const py::object& rpm,
                       const py::object& wind, const py::object& current, const std::string& closed_loop,
                       double initial_window, const std::string& integrator, double tolerance, double reference_speed,
                       const std::string& command) {
  const Loaded loaded = Load(db, ship_id, set_name, false);
  PredictionOptions options;
  options.inputs = Inputs(rpm, wind, current);
  if (!EnumFromString(kClosedLoopTable, closed_loop, &options.closed_loop)) {
    throw InputError("closed_loop: '" + closed_loop + "' is not auto or off");
  }
  if (!EnumFromString(kIntegratorTypeTable, integrator, &options.integrator.type)) {
    throw InputError("integrator '" + integrator + "': expected rk4, cashkarp or dopri");
  }
  options.initial_window = initial_window;
  options.integrator.tolerance = tolerance;
  options.reference_speed = reference_speed;
  CheckKeywords(options, {{"initial_window", "initial_window"}, {"tolerance", "tolerance"},
                          {"reference_speed", "reference_speed"}});
  std::vector<PredictionTrial> trials;
  for (const auto& [file, data] : trial_data) trials.push_back({file, data});
  PredictionWorkflowOptions workflow;
  workflow.prediction = options;
  workflow.source = loaded.file;
  workflow.command = command;
  PredictionWorkflowResult result;
  {
    py::gil_scoped_release release;
    RunPredictionWorkflow(*loaded.ship, *loaded.set, *loaded.model, trials, workflow, &result);
  }
  const Json& json = result.report;
  return ToPython(json);
}

// ---- validate: the library's ITTC comparison (shipfit/workflows/validation.h) -------------------
py::object ValidateShip(const Database& db, const std::string& ship_id, const std::string& set_name,
                        const Trajectory& trial, const std::string& trial_name, const std::string& manoeuvre,
                        const std::string& uncertainty_file, const py::object& uncertainty_std,
                        double data_uncertainty_percent, const std::vector<std::string>& metrics, double tolerance,
                        const py::object& rpm, const py::object& wind, const py::object& current,
                        bool drift_correction) {
  if (!(data_uncertainty_percent >= 0) || !std::isfinite(data_uncertainty_percent)) {
    throw InputError("data_uncertainty_percent must be a non-negative number");
  }
  const Loaded loaded = Load(db, ship_id, set_name, drift_correction);
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse(manoeuvre);
  CheckRudderOrders(spec, *loaded.model, "(" + loaded.file + ", ship '" + loaded.ship->id + "')");
  TrialValidationOptions options;
  options.simulation.inputs = Inputs(rpm, wind, current);
  options.simulation.integrator.type = IntegratorType::kDormandPrince;
  options.simulation.integrator.tolerance = tolerance;
  options.metrics = metrics;
  if (!uncertainty_file.empty()) {
    options.uncertainty_std = ReadUncertaintyStd(uncertainty_file, loaded.ship->id, loaded.set->name, spec.text);
  } else if (!uncertainty_std.is_none()) {
    options.uncertainty_std = uncertainty_std.cast<std::map<std::string, double>>();
  }
  options.data_uncertainty_percent = data_uncertainty_percent;
  options.trial = trial_name;
  options.uncertainty_file = uncertainty_file;
  options.source = loaded.file;
  ValidationSummary summary;
  {
    py::gil_scoped_release release;
    RunValidation(*loaded.ship, *loaded.set, *loaded.model, trial, spec, options, &summary);
  }
  return ToPython(summary.document);
}

// ---- sensitivity and uncertainty: the library's analyses and their documents ---------------------
void CheckCoefficientNames(const Loaded& loaded, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (loaded.set->Find(name) == nullptr) {
      throw InputError("coefficients: '" + name + "' is not in set '" + loaded.set->name + "' of ship '" +
                       loaded.ship->id + "' (" + loaded.file + ")");
    }
  }
}

py::object Sensitivity(const Database& db, const std::string& ship_id, const std::string& set_name,
                       const std::string& manoeuvre_text, const std::vector<std::string>& coefficients,
                       const std::vector<std::string>& metrics, double relative_step, double tolerance,
                       const py::object& rpm, const py::object& wind, const py::object& current, int threads,
                       bool drift_correction, const std::string& command) {
  const Loaded loaded = Load(db, ship_id, set_name, drift_correction);
  const ManoeuvreSpec manoeuvre = ManoeuvreSpec::Parse(manoeuvre_text);
  CheckRudderOrders(manoeuvre, *loaded.model, "(" + loaded.file + ", ship '" + loaded.ship->id + "')");
  SensitivityOptions options;
  options.coefficients = coefficients;
  CheckCoefficientNames(loaded, coefficients);
  options.metrics = metrics;
  options.relative_step = relative_step;
  options.simulation.integrator.tolerance = tolerance;
  options.simulation.inputs = Inputs(rpm, wind, current);
  options.threads = threads;
  CheckKeywords(options, {{"relative_step", "relative_step"}, {"tolerance", "tolerance"}, {"threads", "threads"}});
  SensitivitySummary summary;
  Json document;
  {
    py::gil_scoped_release release;
    ComputeSensitivity(*loaded.model, manoeuvre, options, &summary);
    document = SensitivityDocument(*loaded.ship, *loaded.set, manoeuvre, options, summary, command);
  }
  return ToPython(document);
}

py::object Uncertainty(const Database& db, const std::string& ship_id, const std::string& set_name,
                       const std::string& manoeuvre_text, int samples, const py::object& sigma,
                       const py::object& from_fit, const std::string& from_fit_name,
                       const std::vector<std::string>& coefficients, const std::vector<std::string>& metrics,
                       std::uint64_t seed, int threads, double tolerance, const py::object& rpm,
                       const py::object& wind, const py::object& current, bool drift_correction,
                       const std::string& command) {
  // The command's checks, in its order (tools/commands/uncertainty.cc).
  const bool have_fit = !from_fit.is_none();
  const bool have_sigma = !sigma.is_none();
  if (have_fit && have_sigma) throw InputError("give either from_fit (a FIT.json) or sigma (REL), not both");
  if (!have_fit && !have_sigma) throw InputError("give from_fit (a FIT.json) or sigma (REL)");
  double relative_sigma = 0.0;
  if (have_sigma) {
    relative_sigma = sigma.cast<double>();
    if (!(relative_sigma > 0 && relative_sigma <= 1)) {
      throw InputError("sigma: '" + FormatDouble(relative_sigma) + "' is not a relative sigma in (0, 1]");
    }
  }
  if (have_fit && !coefficients.empty()) {
    throw InputError("coefficients applies to sigma only: with from_fit the fitted coefficients vary");
  }
  UncertaintyOptions options;
  options.samples = samples;
  options.seed = seed;
  options.threads = threads;
  options.metrics = metrics;
  options.simulation.integrator.tolerance = tolerance;
  options.simulation.inputs = Inputs(rpm, wind, current);
  CheckKeywords(options, {{"samples", "samples"}, {"tolerance", "tolerance"}, {"threads", "threads"}});
  const Loaded loaded = Load(db, ship_id, set_name, drift_correction);
  const ManoeuvreSpec manoeuvre = ManoeuvreSpec::Parse(manoeuvre_text);
  CheckRudderOrders(manoeuvre, *loaded.model, "(" + loaded.file + ", ship '" + loaded.ship->id + "')");
  CoefficientDistribution distribution;
  if (have_fit) {
    // FIT.json as a file path (str) or as the dict (FitResult.report, json.load()).
    const Json fit = py::isinstance<py::str>(from_fit)
                         ? Json::Parse(ReadFile(from_fit.cast<std::string>()), from_fit.cast<std::string>())
                         : Json::Parse(py::module_::import("json").attr("dumps")(from_fit).cast<std::string>(),
                                       from_fit_name);
    distribution = DistributionFromFit(*loaded.model, *loaded.ship, *loaded.set, fit, from_fit_name);
  } else {
    CheckCoefficientNames(loaded, coefficients);
    distribution = RelativeSigmaDistribution(*loaded.model, relative_sigma, coefficients);
  }
  UncertaintySummary summary;
  UncertaintyDocumentOptions document_options;
  document_options.command = command;
  if (have_fit) document_options.from_fit = from_fit_name;
  else document_options.sigma = relative_sigma;
  Json document;
  {
    py::gil_scoped_release release;
    PropagateUncertainty(*loaded.model, manoeuvre, distribution, options, &summary);
    document = UncertaintyDocument(*loaded.model, *loaded.ship, *loaded.set, manoeuvre, distribution, options,
                                   summary, document_options);
  }
  return ToPython(document);
}

// ---- verification: verify, gci, fill ----------------------------------------------------------
py::object Verify(const Database& db, const std::string& ship_id, const std::string& set_name,
                  const std::string& manoeuvre_text, const std::string& steps, const std::vector<std::string>& metrics,
                  double speed, double sample, const py::object& rpm, const py::object& wind,
                  const py::object& current, bool drift_correction) {
  StepConvergenceOptions options;
  options.steps = ParseConvergenceSteps(steps);
  options.metrics = metrics;
  options.approach_speed = speed;
  options.sample = sample;
  const Loaded loaded = Load(db, ship_id, set_name, drift_correction);
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse(manoeuvre_text);
  CheckRudderOrders(spec, *loaded.model, "(" + loaded.file + ", ship '" + loaded.ship->id + "')");
  options.inputs = Inputs(rpm, wind, current);
  StepConvergenceResult result;
  {
    py::gil_scoped_release release;
    RunStepConvergence(*loaded.ship, *loaded.set, *loaded.model, spec, options, &result);
  }
  return py::make_tuple(ToPython(result.document), result.report);
}

py::tuple Gci(double fine, double medium, double coarse, double r21, double r32, double fs, double formal_order) {
  ConvergenceOptions options;
  options.safety_factor = fs;
  options.formal_order = formal_order;
  ThreeSolutionResult result;
  RunThreeSolutionStudy({fine, medium, coarse, r21, r32}, options, &result);
  return py::make_tuple(ToPython(result.document), result.report);
}

py::tuple Fill(const Database& db, const std::string& ship_id, const FillTextOptions& text) {
  const FillOptions options = ParseFillOptions(text);
  FillWorkflowResult result;
  RunFillWorkflow(db, ship_id, options, &result);
  return py::make_tuple(ToPython(result.document), result.report, std::move(result.database));
}

template <typename E, std::size_t N>
std::string Name(const EnumEntry<E> (&table)[N], E value) {
  return EnumToString(table, value);
}

template <typename E, std::size_t N>
E Parse(const EnumEntry<E> (&table)[N], const std::string& text, const std::string& what) {
  E value{};
  if (!EnumFromString(table, text, &value)) throw InputError(what + ": '" + text + "' is not a known value");
  return value;
}

// One Bind<Area>() per area of the module, in the order the types depend on each other.
void BindErrors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });
}

// The database: coefficients and sets.
void BindCoefficients(py::module_& m) {
  py::class_<Coefficient>(m, "Coefficient", "One coefficient of a set, as written in the database.")
      .def_readonly("name", &Coefficient::name, "The name as written, e.g. 'Yvvr'.")
      .def_property(
          "value", [](const Coefficient& c) { return c.quantity.value; },
          [](Coefficient& c, double v) {
            if (!std::isfinite(v)) throw InputError("coefficient '" + c.name + "': the value must be finite");
            // The fewest digits that read back as the value (Python's repr), not a fixed 15 or 17.
            c.quantity = Quantity{ShortestDecimal(v), v};
          },
          "The value in the set's own convention; setting it writes the shortest round-trip text.")
      .def_property(
          "text", [](const Coefficient& c) { return c.quantity.text; },
          [](Coefficient& c, const std::string& text) {
            double v = 0.0;
            if (!IsDecimalNumber(text) || !ParseDouble(text, &v) || !std::isfinite(v)) {
              throw InputError("coefficient '" + c.name + "': '" + text + "' is not a decimal number");
            }
            c.quantity = Quantity{text, v};
          },
          "The value as written in the file (kept exactly when untouched).")
      .def_property(
          "provenance", [](const Coefficient& c) { return Name(kProvenanceTable, c.provenance); },
          [](Coefficient& c, const std::string& s) { c.provenance = Parse(kProvenanceTable, s, "provenance"); },
          "'published', 'estimated' or 'fitted'.")
      .def_property(
          "std_error",
          [](const Coefficient& c) -> py::object {
            return c.std_error ? py::object(py::float_(c.std_error->value)) : py::object(py::none());
          },
          [](Coefficient& c, const py::object& v) {
            if (v.is_none()) c.std_error.reset();
            else c.std_error = Quantity::FromValue(v.cast<double>());
          },
          "Standard error, or None.")
      .def_readwrite("source", &Coefficient::source, "Citation, estimation method or fitted trial files.")
      .def_readwrite("date", &Coefficient::date, "ISO date of a fit ('' otherwise).")
      .def_readonly("line", &Coefficient::line, "Line in the file it was read from (0: not read).")
      .def("__repr__", [](const Coefficient& c) {
        return "<Coefficient " + c.name + " = " + c.quantity.text + " (" + Name(kProvenanceTable, c.provenance) + ")>";
      });

  py::class_<CoefficientSet>(m, "CoefficientSet", "A named coefficient set of a ship.")
      .def_readonly("name", &CoefficientSet::name)
      .def_property_readonly("model", [](const CoefficientSet& s) { return s.model; },
                             "The model=\"...\" attribute: 'linear', 'nonlinear' (Abkowitz), 'mmg', 'mmg-harbour' or a registered family's.")
      .def_property_readonly("normalisation",
                             [](const CoefficientSet& s) { return Name(kSpeedNormalisationTable, s.normalisation); })
      .def_property_readonly("rudder_sign", [](const CoefficientSet& s) { return Name(kRudderSignTable, s.rudder_sign); })
      .def_readonly("citation", &CoefficientSet::citation)
      .def_property_readonly(
          "coefficients",
          [](py::object self) {
            CoefficientSet& s = self.cast<CoefficientSet&>();
            py::list out;
            for (Coefficient& c : s.coefficients) out.append(py::cast(&c, py::return_value_policy::reference_internal, self));
            return out;
          },
          "The coefficients in set order (live views: changing one changes the database).")
      .def("names", &CoefficientSet::Names)
      .def(
          "__getitem__",
          [](CoefficientSet& s, const std::string& name) -> Coefficient& {
            Coefficient* c = s.Find(name);
            if (c == nullptr) throw py::key_error("coefficient '" + name + "' is not in set '" + s.name + "'");
            return *c;
          },
          py::return_value_policy::reference_internal)
      .def("__contains__", [](const CoefficientSet& s, const std::string& name) { return s.Find(name) != nullptr; })
      .def("__len__", [](const CoefficientSet& s) { return s.coefficients.size(); })
      .def("__repr__", [](const CoefficientSet& s) {
        return "<CoefficientSet '" + s.name + "' " + s.model + ", " +
               std::to_string(s.coefficients.size()) + " coefficients>";
      });
}

// The database: ships and the file.
void BindDatabase(py::module_& m) {
  py::class_<Ship>(m, "Ship", "A ship: particulars and coefficient sets.")
      .def_readonly("id", &Ship::id)
      .def_readonly("name", &Ship::name)
      .def_readonly("source", &Ship::source)
      .def_property_readonly(
          "sets",
          [](py::object self) {
            Ship& ship = self.cast<Ship&>();
            py::list out;
            for (CoefficientSet& s : ship.sets) out.append(py::cast(&s, py::return_value_policy::reference_internal, self));
            return out;
          },
          "The coefficient sets (live views).")
      .def_property_readonly(
          "particulars",
          [](const Ship& ship) {
            py::dict out;
            for (const Particular& p : ship.particulars) out[py::str(p.name)] = p.quantity.value;
            return out;
          },
          "Particulars by name (L, U0, ...), a copy: change one with set_particular().")
      .def("set_particular", &Ship::SetParticular, py::arg("name"), py::arg("value"))
      .def("find_set", py::overload_cast<const std::string&>(&Ship::FindSet), py::arg("name") = "",
           py::return_value_policy::reference_internal, "The set named `name`, or the first set for ''.")
      .def("__repr__", [](const Ship& s) { return "<Ship '" + s.id + "' " + std::to_string(s.sets.size()) + " sets>"; });

  py::class_<Database>(m, "Database", "The XML coefficient database (docs/database.md).")
      .def(py::init<>())
      .def_static("load", &ReadDatabase, py::arg("path"),
                  "Reads and validates a database file. Raises InputError naming file and line.")
      .def_static("parse", &ParseDatabase, py::arg("xml"), py::arg("path") = "<string>",
                  "Reads a database from XML text.")
      .def(
          "save", [](const Database& db, const std::string& path, bool keep_backup) { WriteDatabase(db, path, keep_backup); },
          py::arg("path"), py::arg("keep_backup") = false,
          "Writes the database atomically (validated first; the file is unchanged on error).")
      .def("to_xml", &DatabaseToXml, "The XML text that save() would write.")
      .def_readonly("path", &Database::path, "The file it was read from.")
      .def_property_readonly(
          "ships",
          [](py::object self) {
            Database& db = self.cast<Database&>();
            py::list out;
            for (Ship& s : db.ships) out.append(py::cast(&s, py::return_value_policy::reference_internal, self));
            return out;
          },
          "The ships (live views).")
      .def("find_ship", py::overload_cast<const std::string&>(&Database::FindShip), py::arg("id") = "",
           py::return_value_policy::reference_internal, "The ship with this id, or the first ship for ''.")
      .def("copy", [](const Database& db) { return Database(db); }, "An independent copy.")
      .def("__copy__", [](const Database& db) { return Database(db); })
      .def("__deepcopy__", [](const Database& db, py::dict) { return Database(db); })
      .def("__repr__", [](const Database& db) {
        return "<Database '" + db.path + "' " + std::to_string(db.ships.size()) + " ships>";
      });
}

// Trajectories, the characteristics of a record, atomic writes.
void BindTrajectories(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory", "Samples of a run or trial (SI inside; columns() in file units).")
      .def_readwrite("comments", &Trajectory::comments)
      .def_property(
          "execute_time",
          [](const Trajectory& t) -> py::object {
            return t.execute_time ? py::object(py::float_(*t.execute_time)) : py::object(py::none());
          },
          [](Trajectory& t, const py::object& v) {
            if (v.is_none()) t.execute_time.reset();
            else t.execute_time = v.cast<double>();
          })
      .def("copy", [](const Trajectory& t) { return Trajectory(t); }, "An independent copy.")
      .def("columns", &Columns, "The columns in the CSV's units, by CSV name.")
      .def("comment", &Trajectory::Comment, py::arg("key"))
      .def("to_csv", &TrajectoryToCsv, "The CSV text (docs/file_formats.md).")
      .def("__len__", &Trajectory::size);
  m.def("read_trajectory_csv", &ReadTrajectoryCsv, py::arg("path"));
  m.def("trajectory_from_columns", &FromColumns, py::arg("columns"), py::arg("comments"), py::arg("execute_time"));
  m.def(
      "characteristics",
      [](const Trajectory& traj, const std::string& manoeuvre, double length, double speed, const std::string& file) {
        const ManoeuvreSpec spec = ManoeuvreSpec::Parse(manoeuvre);
        TrialAnalysisOptions options;
        options.file = file;
        options.length = length;
        options.speed = speed;
        TrialAnalysis analysis;
        {
          py::gil_scoped_release release;
          AnalyseTrial(traj, spec, options, &analysis);
        }
        return py::make_tuple(ToPython(analysis.summary), analysis.text, ExecuteTimeWarning(file, traj));
      },
      py::arg("trajectory"), py::arg("manoeuvre"), py::arg("length"), py::arg("speed"), py::arg("file"),
      "`shipfit characteristics` of a record (workflows/trial_analysis.h): (summary, text, execute warning).");
  m.def(
      "trial_scale",
      [](const Trajectory& traj, double length, double speed) {
        const TrialScale scale = TrialCharacteristicsScale(traj, nullptr, length, speed);
        return py::make_tuple(scale.length, scale.speed);
      },
      py::arg("trajectory"), py::arg("length"), py::arg("speed"),
      "L and U0 as `shipfit characteristics` takes them (0 = unknown).");
  m.def("write_file_atomically", [](const std::string& path, const std::string& text) { WriteFileAtomically(path, text); },
        py::arg("path"), py::arg("text"));
}

// The workflows of simulate, validate and the timing aid.
void BindSimulation(py::module_& m) {
  // Timing aid for docs/python.md: n library calls of the benchmark's configuration (Dormand-Prince
  // 1e-6, `duration`, store on/off, characteristics on/off) inside C++, seconds per call.
  m.def(
      "_time_simulate",
      [](const Database& db, const std::string& manoeuvre_text, double duration, int n, bool store,
         bool characteristics) {
        const Loaded loaded = Load(db, "", "", false);
        const ManoeuvreSpec spec = ManoeuvreSpec::Parse(manoeuvre_text);
        SimulationConfig config;
        config.duration = duration;
        config.store = store;
        py::gil_scoped_release release;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < n; ++i) {
          Trajectory run;
          const SimulationStatus status = Simulate(*loaded.model, spec, config, store ? &run : nullptr);
          if (characteristics) {
            std::string text;
            ComputeCharacteristics(run, spec, loaded.model->length(), status.approach_speed, &text);
          }
        }
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
      },
      py::arg("database"), py::arg("manoeuvre"), py::arg("duration"), py::arg("n"), py::arg("store"),
      py::arg("characteristics"));
  m.def("validate", &ValidateShip, py::arg("database"), py::arg("ship"), py::arg("set"), py::arg("trial"),
        py::arg("trial_name"), py::arg("manoeuvre"), py::arg("uncertainty_file"), py::arg("uncertainty_std"),
        py::arg("data_uncertainty_percent"), py::arg("metrics"), py::arg("tolerance"), py::arg("rpm"), py::arg("wind"),
        py::arg("current"), py::arg("drift_correction"));
  m.def("simulate", &SimulateShip, py::arg("database"), py::arg("ship"), py::arg("set"), py::arg("manoeuvre"),
        py::arg("speed"), py::arg("rpm"), py::arg("wind"), py::arg("current"), py::arg("integrator"),
        py::arg("tolerance"), py::arg("step"), py::arg("sample"), py::arg("duration"), py::arg("drift_correction"),
        py::arg("neutral_rudder"), py::arg("command"), py::arg("rudder"), py::arg("noise"), py::arg("seed"));
}

// The workflows of fit, predict, sensitivity, uncertainty, verify, gci and fill.
void BindWorkflows(py::module_& m) {
  py::class_<FitSetupOptions>(m, "FitSetupOptions", "The fit's settings as text, as `shipfit fit` takes them.")
      .def(py::init<>())
      .def_readwrite("free", &FitSetupOptions::free)
      .def_readwrite("fixed", &FitSetupOptions::fixed)
      .def_readwrite("bounds", &FitSetupOptions::bounds)
      .def_readwrite("default_bounds", &FitSetupOptions::default_bounds)
      .def_readwrite("prior_sigma", &FitSetupOptions::prior_sigma)
      .def_readwrite("priors", &FitSetupOptions::priors)
      .def_readwrite("loss", &FitSetupOptions::loss)
      .def_readwrite("shooting", &FitSetupOptions::shooting)
      .def_readwrite("sigma", &FitSetupOptions::sigma)
      .def_readwrite("start", &FitSetupOptions::start);
  m.def("fit", &Fit, py::arg("database"), py::arg("ship"), py::arg("set"), py::arg("trials"), py::arg("setup"),
        py::arg("rpm"), py::arg("wind"), py::arg("current"), py::arg("initial_state"), py::arg("initial_window"),
        py::arg("max_iterations"), py::arg("step"), py::arg("reference_speed"), py::arg("threads"),
        py::arg("verbose"), py::arg("digits"), py::arg("command"), py::arg("progress"));
  m.def("predict", &PredictShip, py::arg("database"), py::arg("ship"), py::arg("set"), py::arg("trials"),
        py::arg("rpm"), py::arg("wind"), py::arg("current"), py::arg("closed_loop"), py::arg("initial_window"),
        py::arg("integrator"), py::arg("tolerance"), py::arg("reference_speed"), py::arg("command"));
  m.def("sensitivity", &Sensitivity, py::arg("database"), py::arg("ship"), py::arg("set"), py::arg("manoeuvre"),
        py::arg("coefficients"), py::arg("metrics"), py::arg("relative_step"), py::arg("tolerance"), py::arg("rpm"),
        py::arg("wind"), py::arg("current"), py::arg("threads"), py::arg("drift_correction"), py::arg("command"));
  m.def("uncertainty", &Uncertainty, py::arg("database"), py::arg("ship"), py::arg("set"), py::arg("manoeuvre"),
        py::arg("samples"), py::arg("sigma"), py::arg("from_fit"), py::arg("from_fit_name"), py::arg("coefficients"),
        py::arg("metrics"), py::arg("seed"), py::arg("threads"), py::arg("tolerance"), py::arg("rpm"),
        py::arg("wind"), py::arg("current"), py::arg("drift_correction"), py::arg("command"));
  m.def("verify", &Verify, py::arg("database"), py::arg("ship"), py::arg("set"), py::arg("manoeuvre"),
        py::arg("steps"), py::arg("metrics"), py::arg("speed"), py::arg("sample"), py::arg("rpm"), py::arg("wind"),
        py::arg("current"), py::arg("drift_correction"));
  m.def("gci", &Gci, py::arg("fine"), py::arg("medium"), py::arg("coarse"), py::arg("r21"), py::arg("r32"),
        py::arg("fs"), py::arg("formal_order"));
  py::class_<FillTextOptions>(m, "FillTextOptions", "The settings of `shipfit fill` as text.")
      .def(py::init<>())
      .def_readwrite("method", &FillTextOptions::method)
      .def_readwrite("only", &FillTextOptions::only)
      .def_readwrite("set", &FillTextOptions::set)
      .def_readwrite("lift_slope", &FillTextOptions::lift_slope)
      .def_readwrite("mmg_nonlinear", &FillTextOptions::mmg_nonlinear);
  m.def("fill", &Fill, py::arg("database"), py::arg("ship"), py::arg("options"));
}

}  // namespace
}  // namespace shipfit::python

PYBIND11_MODULE(_shipfit, m) {
  using namespace shipfit::python;  // NOLINT
  m.doc() = "shipfit's compiled core (use the package `shipfit`, docs/python.md)";
  m.attr("__version__") = SHIPFIT_VERSION_STRING;
  BindErrors(m);
  BindCoefficients(m);
  BindDatabase(m);
  BindTrajectories(m);
  BindSimulation(m);
  BindWorkflows(m);
}
