#include "shipfit/analysis/sensitivity.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "parallel_for.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"
#include "shipfit/core/options.h"
#include "shipfit/core/text.h"

namespace shipfit {

namespace {

// NumericMetrics() keys that are inputs, bookkeeping or quality indicators (see sensitivity.h).
constexpr const char* kNotCharacteristics[] = {
    "length_m",          "approach_speed_mps", "rudder_deg",         "check_heading_deg",
    "execute_time_s",    "psi0_deg",           "approach_window_s",  "initial_speed_mps",
    "hold_s",            "duration_s",         "execute_times_s_1",  "fit_points",
    "steady_yaw_rate_variation",               "fit_r_squared",      "residual_yaw_rate_std_degps"};
// The central-difference and the +-f secant elasticities of a smooth metric differ by the curvature
// over +-f only; beyond this relative disagreement (plus an absolute allowance below which an
// elasticity is negligible anyway) the metric is flagged as possibly not smooth.
constexpr double kSecantDisagreement = 0.5;
constexpr double kNegligibleElasticity = 0.01;
// Prefixes of flattened arrays that are bookkeeping.
constexpr const char* kNotCharacteristicPrefixes[] = {"steady_window_s_", "steady_window_deg_", "fit_window_s_"};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The kinds of manoeuvre whose metric table has `name` ("" when none does).
std::string ManoeuvresReporting(const std::string& name) {
  std::vector<std::string> kinds;
  for (CharacteristicsKind kind : {CharacteristicsKind::kTurning, CharacteristicsKind::kZigzag,
                                   CharacteristicsKind::kPullOut, CharacteristicsKind::kStopping,
                                   CharacteristicsKind::kSpiral, CharacteristicsKind::kRudderTable}) {
    if (KindDefinesMetric(kind, name)) kinds.push_back(KindPluralName(kind));
  }
  return kinds.empty() ? "" : JoinNames(kinds);
}

std::string JoinComma(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string Format(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

std::string OptionalText(const std::optional<double>& value, const char* format) {
  return value ? Format(format, *value) : std::string("n/a");
}

}  // namespace

// ---- characteristic metrics --------------------------------------------------------------------

bool IsCharacteristicMetric(const std::string& name) {
  for (const char* excluded : kNotCharacteristics) {
    if (name == excluded) return false;
  }
  for (const char* prefix : kNotCharacteristicPrefixes) {
    if (name.rfind(prefix, 0) == 0) return false;
  }
  return !EndsWith(name, "_L");
}

std::vector<std::string> CharacteristicMetricNames(const ManoeuvreCharacteristics& characteristics) {
  std::vector<std::string> out;
  for (const std::string& key : ReportedMetricNames(characteristics)) {
    if (IsCharacteristicMetric(key)) out.push_back(key);
  }
  return out;
}

std::vector<std::string> SelectMetrics(const ManoeuvreCharacteristics& base, const ManoeuvreSpec& spec,
                                       const std::vector<std::string>& requested) {
  const std::vector<std::string> available = CharacteristicMetricNames(base);
  if (requested.empty()) {
    if (available.empty()) {
      throw InputError("manoeuvre '" + spec.text + "' (" + spec.Describe() +
                       ") has no numeric characteristic to analyse");
    }
    return available;
  }
  const std::vector<std::string> reported = ReportedMetricNames(base);
  const std::string listing = available.empty() ? "none" : JoinComma(available);
  std::vector<std::string> out;
  for (const std::string& name : requested) {
    if (std::find(out.begin(), out.end(), name) != out.end()) {
      throw InputError("metric '" + name + "' is given twice");
    }
    if (std::find(reported.begin(), reported.end(), name) != reported.end()) {
      out.push_back(name);
      continue;
    }
    const std::string kinds = ManoeuvresReporting(name);
    const bool this_kind = !base.empty() && KindDefinesMetric(base.kind(), name);
    if (kinds.empty()) {
      throw InputError("unknown metric '" + name + "' (characteristics of " + spec.text + ": " + listing + ")");
    }
    if (!this_kind) {
      throw InputError("metric '" + name + "' is not defined for " + spec.text + " (it is reported for " + kinds +
                       "); characteristics of " + spec.text + ": " + listing);
    }
    throw InputError("metric '" + name + "' is not reached in the base run of " + spec.text +
                     "; characteristics reached: " + listing);
  }
  return out;
}

bool SimulateCharacteristics(const Model& model, const ManoeuvreSpec& spec, const SimulationConfig& config,
                             const std::vector<double>& parameters, Trajectory* run,
                             ManoeuvreCharacteristics* characteristics,
                             std::string* why) {
  SHIPFIT_CHECK(run != nullptr && why != nullptr);
  SHIPFIT_CHECK(static_cast<int>(parameters.size()) == model.NumParameters());
  const SimulationStatus status = Simulate(model, spec, config, run, &parameters);
  if (!status.ok()) {
    *why = status.message;
    return false;
  }
  if (config.duration <= 0 && status.reason != SimulationStatus::kManoeuvreComplete) {
    *why = status.message.empty() ? "the manoeuvre did not complete" : status.message;
    return false;
  }
  // The rudder orders as `shipfit simulate` records them: a pull-out's release is then the exact
  // event time rather than the first sample with the rudder back at midship.
  std::string executes;
  for (double t : status.execute_times) executes += (executes.empty() ? "" : " ") + FormatDouble(t);
  run->comments.assign(1, "execute_times_s: " + executes);
  const double u0 = config.approach_speed > 0 ? config.approach_speed : model.design_speed();
  try {
    std::string text;
    ManoeuvreCharacteristics c = ComputeCharacteristics(*run, spec, model.length(), u0, &text);
    if (characteristics != nullptr) *characteristics = std::move(c);
  } catch (const InputError& e) {
    *why = std::string("characteristics: ") + e.what();
    return false;
  }
  return true;
}

bool SimulateMetrics(const Model& model, const ManoeuvreSpec& spec, const SimulationConfig& config,
                     const std::vector<double>& parameters, const std::vector<std::string>& metrics, Trajectory* run,
                     std::vector<double>* values, std::string* why) {
  SHIPFIT_CHECK(values != nullptr);
  ManoeuvreCharacteristics characteristics;
  if (!SimulateCharacteristics(model, spec, config, parameters, run, &characteristics, why)) return false;
  const std::map<std::string, double> all = NumericMetrics(characteristics);
  values->assign(metrics.size(), 0.0);
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    const auto it = all.find(metrics[k]);
    if (it == all.end()) {
      *why = metrics[k] + " not reached";
      return false;
    }
    if (!std::isfinite(it->second)) {
      *why = metrics[k] + " is not finite";
      return false;
    }
    (*values)[k] = it->second;
  }
  return true;
}

// ---- sensitivity -------------------------------------------------------------------------------

SimulationConfig SensitivitySimulationConfig() {
  SimulationConfig config;
  config.integrator.type = IntegratorType::kDormandPrince;
  config.integrator.tolerance = kSensitivityTolerance;
  config.duration = 0.0;
  config.sample = 1.0;
  config.extra_channels = false;
  config.store = true;
  return config;
}

bool SensitivityOptions::IsValid(std::string* why) const {
  if (!(relative_step > 0 && relative_step <= 0.05)) {
    *why = "relative_step must be in (0, 0.05] (the relative step of the central differences), got " +
           FormatDouble(relative_step);
    return false;
  }
  if (!CheckRange("zero_coefficient_step", zero_coefficient_step, 0.0, 1.0, why, "", /*open_low=*/true)) return false;
  if (!(tornado_fraction > 0 && tornado_fraction < 1)) {
    *why = "tornado_fraction must be in (0, 1), got " + FormatDouble(tornado_fraction);
    return false;
  }
  if (!CheckRange("threads", threads, 0, 256, why, "(0 = all cores)")) return false;
  return IsValidForCharacteristics(simulation, why);
}

namespace {

// The coefficients to perturb as model indices, in set order, each once.
std::vector<int> SensitivityIndices(const Model& model, const std::vector<std::string>& requested) {
  std::vector<int> indices;
  if (requested.empty()) {
    for (int i = 0; i < model.NumParameters(); ++i) indices.push_back(i);
    return indices;
  }
  for (const std::string& name : requested) {
    const int idx = model.IndexOf(name);
    if (idx < 0) {
      throw InputError("coefficient '" + name + "' is not in the coefficient set (" + JoinComma(model.names()) + ")");
    }
    if (std::find(indices.begin(), indices.end(), idx) != indices.end()) {
      throw InputError("coefficient '" + name + "' is given twice");
    }
    indices.push_back(idx);
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

// The base values of the selected metrics; they must be finite since every entry is relative to them.
std::vector<double> BaseMetricValues(const ManoeuvreCharacteristics& base, const std::vector<std::string>& metrics,
                                     const ManoeuvreSpec& spec) {
  const std::map<std::string, double> base_all = NumericMetrics(base);
  std::vector<double> base_values;
  for (const std::string& name : metrics) {
    const double value = base_all.at(name);  // present: SelectMetrics checked it
    if (!std::isfinite(value)) throw InputError("metric '" + name + "' is not finite in the base run of " + spec.text);
    base_values.push_back(value);
  }
  return base_values;
}

// One perturbed simulation. Not every slot is run (the +-f runs are pointless for a zero coefficient);
// a failed run keeps its reason for the entries' notes.
struct PerturbedRun {
  bool needed = false;
  bool ok = false;
  std::vector<double> values;
  std::string why;
};

// Four runs per coefficient k in slots 4 k .. 4 k + 3: p + h, p - h, (1 - f) p, (1 + f) p (the last two not for
// p = 0), run in parallel; each worker reuses its own trajectory.
std::vector<PerturbedRun> RunPerturbations(const Model& model, const ManoeuvreSpec& spec,
                                           const SensitivityOptions& options, const std::vector<std::string>& metrics,
                                           const std::vector<int>& indices, const std::vector<double>& steps) {
  const std::vector<double>& base = model.parameters();
  const int n = static_cast<int>(indices.size());
  const double f = options.tornado_fraction;
  std::vector<PerturbedRun> results(static_cast<std::size_t>(4 * n));
  for (int k = 0; k < n; ++k) {
    const bool zero = base[static_cast<std::size_t>(indices[static_cast<std::size_t>(k)])] == 0.0;
    for (int j = 0; j < 4; ++j) results[static_cast<std::size_t>(4 * k + j)].needed = j < 2 || !zero;
  }
  const int threads = internal::WorkerCount(options.threads, 4 * n);
  std::vector<Trajectory> workspaces(static_cast<std::size_t>(threads));
  internal::ParallelFor(4 * n, threads, [&](int job, int worker) {
    PerturbedRun& r = results[static_cast<std::size_t>(job)];
    if (!r.needed) return;
    const int k = job / 4;
    const std::size_t idx = static_cast<std::size_t>(indices[static_cast<std::size_t>(k)]);
    const double h = steps[static_cast<std::size_t>(k)];
    std::vector<double> p = base;
    switch (job % 4) {
      case 0: p[idx] = base[idx] + h; break;
      case 1: p[idx] = base[idx] - h; break;
      case 2: p[idx] = (1.0 - f) * base[idx]; break;
      default: p[idx] = (1.0 + f) * base[idx]; break;
    }
    r.ok = SimulateMetrics(model, spec, options.simulation, p, metrics, &workspaces[static_cast<std::size_t>(worker)],
                           &r.values, &r.why);
  });
  return results;
}

// The entry of coefficient `idx` (perturbed by `step`, runs[0..3] as in RunPerturbations) for metric number m:
// central-difference derivative and elasticity, the +-f tornado values and their secant elasticity, and notes on
// whatever could not be computed or looks unreliable.
SensitivityEntry MakeEntry(const Model& model, int idx, double step, const PerturbedRun* runs, std::size_t m,
                           const std::string& metric, double base_value, double f) {
  const double pct = 100.0 * f;
  const double p = model.parameters()[static_cast<std::size_t>(idx)];
  const double sign = model.ConventionSign(idx);
  const PerturbedRun& up = runs[0];
  const PerturbedRun& down = runs[1];
  const PerturbedRun& lo = runs[2];
  const PerturbedRun& hi = runs[3];
  SensitivityEntry e;
  e.coefficient = model.names()[static_cast<std::size_t>(idx)];
  e.metric = metric;
  e.coefficient_value = sign * p;
  e.step = step;
  e.value = base_value;
  std::vector<std::string> notes;
  if (up.ok && down.ok) {
    const double d = (up.values[m] - down.values[m]) / (2.0 * e.step);  // internal convention
    e.derivative = sign * d;
    if (p == 0.0) {
      notes.push_back("coefficient is zero: elasticity undefined (derivative with absolute step " +
                      FormatDouble(e.step) + ")");
    } else if (e.value == 0.0) {
      notes.push_back("metric is zero at the base: elasticity undefined");
    } else {
      e.elasticity = d * p / e.value;
    }
  } else {
    notes.push_back("central difference failed: " + (up.ok ? down.why : up.why));
  }
  if (p != 0.0) {
    if (lo.ok) e.minus = lo.values[m];
    else notes.push_back("-" + Format("%g", pct) + " % run failed: " + lo.why);
    if (hi.ok) e.plus = hi.values[m];
    else notes.push_back("+" + Format("%g", pct) + " % run failed: " + hi.why);
  }
  if (e.minus && e.plus && p != 0.0 && e.value != 0.0) {
    e.secant_elasticity = (*e.plus - *e.minus) / (2.0 * f * e.value);
    if (e.elasticity) {
      const double scale = std::max(std::abs(*e.elasticity), std::abs(*e.secant_elasticity));
      if (std::abs(*e.elasticity - *e.secant_elasticity) > kSecantDisagreement * scale + kNegligibleElasticity) {
        notes.push_back("the central difference (" + Format("%.3g", *e.elasticity) + ") and the +-" +
                        Format("%g", pct) + " % secant (" + Format("%.3g", *e.secant_elasticity) +
                        ") disagree: the metric may not be smooth in this coefficient");
      }
    }
  }
  std::string note;
  for (const std::string& s : notes) note += (note.empty() ? "" : "; ") + s;
  e.note = note;
  return e;
}

// Ranks one metric's entries by |elasticity|, entries without one last in set order.
void RankByElasticity(std::vector<SensitivityEntry>* block) {
  std::stable_sort(block->begin(), block->end(), [](const SensitivityEntry& a, const SensitivityEntry& b) {
    if (a.elasticity.has_value() != b.elasticity.has_value()) return a.elasticity.has_value();
    if (!a.elasticity) return false;
    return std::abs(*a.elasticity) > std::abs(*b.elasticity);
  });
  for (std::size_t r = 0; r < block->size(); ++r) {
    if ((*block)[r].elasticity) (*block)[r].rank = static_cast<int>(r) + 1;
  }
}

}  // namespace

void ComputeSensitivity(const Model& model, const ManoeuvreSpec& spec, const SensitivityOptions& options,
                        SensitivitySummary* summary) {
  SHIPFIT_CHECK(summary != nullptr);
  const auto start_time = std::chrono::steady_clock::now();
  std::string why;
  if (!options.IsValid(&why)) throw InputError("sensitivity options: " + why);
  const std::vector<int> indices = SensitivityIndices(model, options.coefficients);

  // Base run: defines the metrics and their base values.
  const std::vector<double>& base = model.parameters();
  Trajectory run;
  ManoeuvreCharacteristics base_c;
  if (!SimulateCharacteristics(model, spec, options.simulation, base, &run, &base_c, &why)) {
    throw InputError("the base run of " + spec.text + " failed: " + why);
  }
  const std::vector<std::string> metrics = SelectMetrics(base_c, spec, options.metrics);
  const std::vector<double> base_values = BaseMetricValues(base_c, metrics, spec);

  const int n = static_cast<int>(indices.size());
  const double f = options.tornado_fraction;
  std::vector<double> steps(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double p = base[static_cast<std::size_t>(indices[static_cast<std::size_t>(k)])];
    steps[static_cast<std::size_t>(k)] = p != 0.0 ? options.relative_step * std::abs(p) : options.zero_coefficient_step;
  }
  const std::vector<PerturbedRun> results = RunPerturbations(model, spec, options, metrics, indices, steps);

  SensitivitySummary out;
  out.metrics = metrics;
  out.base_values = base_values;
  out.base_characteristics = base_c;
  out.relative_step = options.relative_step;
  out.tornado_fraction = f;
  out.simulations = 1;
  out.failed_simulations = 0;
  for (const PerturbedRun& r : results) {
    if (!r.needed) continue;
    ++out.simulations;
    if (!r.ok) ++out.failed_simulations;
  }
  for (int idx : indices) out.coefficients.push_back(model.names()[static_cast<std::size_t>(idx)]);

  for (std::size_t m = 0; m < metrics.size(); ++m) {
    std::vector<SensitivityEntry> block;
    for (int k = 0; k < n; ++k) {
      block.push_back(MakeEntry(model, indices[static_cast<std::size_t>(k)], steps[static_cast<std::size_t>(k)],
                                &results[static_cast<std::size_t>(4 * k)], m, metrics[m], base_values[m], f));
    }
    RankByElasticity(&block);
    out.entries.insert(out.entries.end(), block.begin(), block.end());
  }
  if (out.failed_simulations > 0) {
    out.notes.push_back(std::to_string(out.failed_simulations) + " of " + std::to_string(out.simulations - 1) +
                        " perturbed runs failed; the affected values are null (see each entry's note)");
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  *summary = std::move(out);
}

std::string SensitivitySummary::BriefReport() const {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "sensitivity: %zu coefficients x %zu metrics, %d runs (%d failed), relative step %g, tornado +-%g %%, "
                "%.2f s\n",
                coefficients.size(), metrics.size(), simulations, failed_simulations, relative_step,
                100.0 * tornado_fraction, seconds);
  std::string out = buf;
  for (const std::string& n : notes) out += "note: " + n + "\n";
  return out;
}

std::string SensitivitySummary::Table(int top) const {
  const double pct = 100.0 * tornado_fraction;
  std::string out;
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), "%s = %.6g\n  %4s  %-8s %12s %14s %14s %14s\n", metrics[m].c_str(),
                  base_values[m], "rank", "coeff", "elasticity", ("at -" + Format("%g", pct) + " %").c_str(),
                  ("at +" + Format("%g", pct) + " %").c_str(), "dm/dp");
    out += buf;
    int shown = 0;
    for (const SensitivityEntry& e : entries) {
      if (e.metric != metrics[m]) continue;
      if (top > 0 && shown >= top) break;
      ++shown;
      std::snprintf(buf, sizeof(buf), "  %4s  %-8s %12s %14s %14s %14s%s\n",
                    e.rank > 0 ? std::to_string(e.rank).c_str() : "-", e.coefficient.c_str(),
                    OptionalText(e.elasticity, "%+.4f").c_str(), OptionalText(e.minus, "%.6g").c_str(),
                    OptionalText(e.plus, "%.6g").c_str(), OptionalText(e.derivative, "%.4g").c_str(),
                    e.note.empty() ? "" : "  *");
      out += buf;
    }
  }
  bool any_note = false;
  for (const SensitivityEntry& e : entries) any_note = any_note || !e.note.empty();
  if (any_note) out += "  * see the entry's note in the JSON summary\n";
  return out;
}

}  // namespace shipfit
