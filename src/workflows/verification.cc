#include "shipfit/workflows/verification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/simulate.h"

namespace shipfit {

namespace {

// The RK4 steps a convergence study may use [s]: below 1e-4 s a run of a manoeuvre takes millions
// of steps; above 10 s RK4 is not a sensible integrator of a ship.
constexpr double kMinStep = 1e-4;
constexpr double kMaxStep = 10.0;

struct StepRun {
  double step = 0.0;
  long rk4_steps = 0;
  ManoeuvreCharacteristics characteristics;
  std::map<std::string, double> metrics;
};

StepRun SimulateAt(const Model& model, const ManoeuvreSpec& spec, const StepConvergenceOptions& options,
                   double step) {
  SimulationConfig config;
  config.inputs = options.inputs;
  config.integrator.type = IntegratorType::kRk4;
  config.integrator.step = step;
  config.approach_speed = options.approach_speed;
  config.sample = options.sample;
  config.duration = 0.0;  // event-based completion: the same manoeuvre end for every step
  std::string why;
  if (!config.IsValid(&why)) throw InputError(why);
  Trajectory trajectory;
  const SimulationStatus status = Simulate(model, spec, config, &trajectory);
  if (!status.ok()) {
    throw InputError("the run with RK4 step " + FormatDouble(step) + " s failed: " + status.message +
                     " (try smaller steps)");
  }
  if (status.reason != SimulationStatus::kManoeuvreComplete && !status.message.empty()) {
    throw InputError("the run with RK4 step " + FormatDouble(step) + " s: " + status.message);
  }
  StepRun run;
  run.step = step;
  run.rk4_steps = status.statistics.steps;
  const double u0 = options.approach_speed > 0 ? options.approach_speed : model.design_speed();
  std::string text;
  run.characteristics = ComputeCharacteristics(trajectory, spec, model.length(), u0, &text);
  run.metrics = NumericMetrics(run.characteristics);
  return run;
}

// The value of `name` in `run`, or nullptr when absent or not reached.
const double* Find(const StepRun& run, const std::string& name) {
  const auto it = run.metrics.find(name);
  return it != run.metrics.end() ? &it->second : nullptr;
}

// The time after the first rudder order (t = 0) at which the rudder servo leaves its rate limit:
// the servo moves at rate_max until |delta_c - delta| = T_R rate_max. The right-hand side has a
// kink there; inside an RK4 step it costs the step its order, with an error that depends on where
// in the step the kink falls rather than smoothly on h (docs/verification.md §10). Empty when the
// first order never saturates the rate or the manoeuvre has no single first order.
std::optional<double> RateLimitEnd(const Model& model, const ManoeuvreSpec& spec) {
  if (!TraitsOf(spec.type).sided) return std::nullopt;
  const double order = std::min(DegToRad(spec.rudder_deg), model.rudder_max());
  const double rate = model.rudder_rate_max();
  const double t = (order - model.rudder_time_constant() * rate) / rate;
  if (!(t > 0)) return std::nullopt;
  return t;
}

// True when t is a whole number of steps h (to rounding).
bool OnStepGrid(double t, double h) {
  const double n = t / h;
  return std::abs(n - std::round(n)) <= 1e-9 * std::max(1.0, n);
}

std::string Cell(double value, const char* format) {
  if (!std::isfinite(value)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

// The metrics: as requested, or every one present at all three steps that changes with the step
// (inputs such as length_m or rudder_deg do not, and would only read "not assessable").
std::vector<std::string> MetricsToAssess(const std::array<StepRun, 3>& runs, const std::vector<std::string>& requested,
                                         const std::vector<std::string>& defined, int* unchanged) {
  *unchanged = 0;
  if (!requested.empty()) return requested;
  std::vector<std::string> names;
  for (const std::string& name : defined) {
    const double* s[3] = {Find(runs[0], name), Find(runs[1], name), Find(runs[2], name)};
    if (s[0] == nullptr || s[1] == nullptr || s[2] == nullptr) continue;
    if (*s[0] == *s[1] && *s[1] == *s[2]) {
      ++*unchanged;
      continue;
    }
    names.push_back(name);
  }
  return names;
}

// One metric's entry of VERIFY.json's "metrics" and its line of the table.
Json AssessMetric(const std::array<StepRun, 3>& runs, const std::array<double, 3>& h, const std::string& name,
                  std::string* table) {
  const double* s[3] = {Find(runs[0], name), Find(runs[1], name), Find(runs[2], name)};
  Json values = Json::Array();
  std::vector<std::string> absent;
  for (int i = 0; i < 3; ++i) {
    values.Push(s[i] != nullptr ? Json(*s[i]) : Json());
    if (s[i] == nullptr) absent.push_back(FormatDouble(h[static_cast<std::size_t>(i)]) + " s");
  }
  char line[400];
  if (!absent.empty()) {
    Json entry = Json::Object();
    entry.Set("convergence", "not_assessable");
    entry.Set("has_estimate", false);
    entry.Set("message", "not reached in the run with step " + JoinNames(absent));
    entry.Set("values", values);
    std::snprintf(line, sizeof(line), "  %-30s not reached at step %s\n", name.c_str(), JoinNames(absent).c_str());
    *table += line;
    return entry;
  }
  ConvergenceOptions options;
  options.formal_order = kRk4FormalOrder;
  ConvergenceStudy study;
  AssessSteps(h[0], h[1], h[2], *s[0], *s[1], *s[2], options, &study);
  Json entry = ToJson(study);
  entry.Set("values", values);
  std::snprintf(line, sizeof(line), "  %-30s %14.8g %14.8g %14.8g %9s %-15s %7s %14s %10s %10s\n", name.c_str(), *s[0],
                *s[1], *s[2], Cell(study.convergence_ratio, "%.4g").c_str(),
                ConvergenceTypeToString(study.type).c_str(), Cell(study.p, "%.3f").c_str(),
                Cell(study.extrapolated, "%.8g").c_str(), Cell(100.0 * study.gci_fine21, "%.3g").c_str(),
                Cell(100.0 * study.gci_medium32, "%.3g").c_str());
  *table += line;
  return entry;
}

// The note on the rudder's rate-limit kink falling inside a step, if it does for any step.
std::vector<std::string> StepNotes(const Model& model, const ManoeuvreSpec& spec, const std::array<double, 3>& h) {
  std::vector<std::string> notes;
  if (const std::optional<double> t_kink = RateLimitEnd(model, spec)) {
    std::vector<std::string> off_grid;
    for (double step : h) {
      if (!OnStepGrid(*t_kink, step)) off_grid.push_back(FormatDouble(step) + " s");
    }
    if (!off_grid.empty()) {
      notes.push_back("the rudder leaves its rate limit at t = " + FormatDouble(*t_kink) +
                      " s, inside a step for h = " + JoinNames(off_grid) +
                      "; that kink can spoil the observed order (choose steps that divide " +
                      FormatDouble(*t_kink) + " s)");
    }
  }
  return notes;
}

}  // namespace

void CheckMetricsDefined(const std::vector<std::string>& names, const std::vector<std::string>& available,
                         const ManoeuvreSpec& spec) {
  for (const std::string& name : names) {
    if (std::find(available.begin(), available.end(), name) == available.end()) {
      throw InputError("metric '" + name + "' is not defined for manoeuvre '" + spec.text + "' (available: " +
                       JoinNames(available) + ")");
    }
  }
}

std::array<double, 3> ParseConvergenceSteps(const std::string& text) {
  const std::vector<std::string> parts = Split(text, ',');
  if (parts.size() != 3) {
    throw InputError("--steps '" + text + "': give three steps H1,H2,H3 in s (fine to coarse, e.g. 0.4,0.8,1.6)");
  }
  std::array<double, 3> h{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!ParseDecimal(parts[i], &h[i]) || !(h[i] > 0)) {
      throw InputError("--steps '" + text + "': '" + Trim(parts[i]) + "' is not a positive number of seconds");
    }
    if (h[i] < kMinStep || h[i] > kMaxStep) {
      throw InputError("--steps '" + text + "': '" + Trim(parts[i]) + "' is out of range: each step must be in [" +
                       FormatDouble(kMinStep) + ", " + FormatDouble(kMaxStep) + "] s");
    }
  }
  if (!(h[0] < h[1] && h[1] < h[2])) {
    throw InputError("--steps '" + text + "': the steps do not refine; give H1 < H2 < H3 (fine, medium, coarse)");
  }
  return h;
}

void RunStepConvergence(const Ship& ship, const CoefficientSet& set, const Model& model, const ManoeuvreSpec& spec,
                        const StepConvergenceOptions& options, StepConvergenceResult* result) {
  const std::array<double, 3>& h = options.steps;
  *result = StepConvergenceResult();
  // The coarse run is the cheapest: run it first and check the metric names against it.
  std::array<StepRun, 3> runs;
  runs[2] = SimulateAt(model, spec, options, h[2]);
  const std::vector<std::string> defined = DefinedMetricNames(runs[2].characteristics);
  CheckMetricsDefined(options.metrics, defined, spec);
  runs[1] = SimulateAt(model, spec, options, h[1]);
  runs[0] = SimulateAt(model, spec, options, h[0]);
  result->metrics = MetricsToAssess(runs, options.metrics, defined, &result->unchanged);

  Json metrics = Json::Object();
  std::string table;
  char line[400];
  std::snprintf(line, sizeof(line), "  %-30s %14s %14s %14s %9s %-15s %7s %14s %10s %10s\n", "metric", "S1", "S2",
                "S3", "R", "convergence", "p", "extrapolated", "GCI_fine%", "GCI_med%");
  table += line;
  for (const std::string& name : result->metrics) metrics.Set(name, AssessMetric(runs, h, name, &table));
  result->notes = StepNotes(model, spec, h);

  const double u0 = options.approach_speed > 0 ? options.approach_speed : model.design_speed();
  Json& document = result->document;
  document = Json::Object();
  document.Set("ship", ship.id).Set("set", set.name).Set("manoeuvre", spec.text).Set("U0_mps", u0);
  document.Set("integrator", "rk4").Set("formal_order", kRk4FormalOrder);
  document.Set("steps", Json(std::vector<double>{h[0], h[1], h[2]}));
  document.Set("rk4_steps", Json(std::vector<double>{static_cast<double>(runs[0].rk4_steps),
                                                     static_cast<double>(runs[1].rk4_steps),
                                                     static_cast<double>(runs[2].rk4_steps)}));
  document.Set("metrics", metrics);
  Json notes_json = Json::Array();
  for (const std::string& n : result->notes) notes_json.Push(n);
  document.Set("notes", notes_json);

  std::string& report = result->report;
  report = (ship.name.empty() ? ship.id : ship.name) + ": " + set.name + ", " + spec.Describe() + "\n";
  std::snprintf(line, sizeof(line),
                "RK4 steps h = %s, %s, %s s (r21 = %.4g, r32 = %.4g; formal order %.0f), U0 = %.4f m/s\n",
                FormatDouble(h[0]).c_str(), FormatDouble(h[1]).c_str(), FormatDouble(h[2]).c_str(), h[1] / h[0],
                h[2] / h[1], kRk4FormalOrder, u0);
  report += line;
  report += table;
  for (const std::string& n : result->notes) report += "  note: " + n + "\n";
  if (result->unchanged > 0) {
    report += "  (" + std::to_string(result->unchanged) +
              " characteristics identical at the three steps are not listed)\n";
  }
}

void RunThreeSolutionStudy(const ThreeSolutions& solutions, const ConvergenceOptions& options,
                           ThreeSolutionResult* result) {
  *result = ThreeSolutionResult();
  AssessConvergence(solutions.fine, solutions.medium, solutions.coarse, solutions.r21, solutions.r32, options,
                    &result->study);
  result->document = ToJson(result->study);
  result->report = result->study.FullReport();
}

}  // namespace shipfit
