// Sensitivity of manoeuvre characteristics to the hydrodynamic coefficients (docs/sensitivity_uncertainty.md).
//
// For each chosen coefficient p_i and each characteristic m of a simulated manoeuvre (advance,
// transfer, tactical diameter, T90, T180, steady diameter, zigzag overshoots and times, ...):
//
//   derivative  dm/dp_i ~ (m(p_i + h_i) - m(p_i - h_i)) / (2 h_i),   h_i = relative_step * |p_i|
//   elasticity  E = (dm/dp_i) * p_i / m(p)          (dimensionless: % change of m per % of p_i)
//   tornado     m((1 - f) p_i) and m((1 + f) p_i),  f = tornado_fraction (10 %)
//
// one coefficient at a time, every other coefficient at its set value. The elasticity and the
// tornado values do not depend on the rudder sign convention of the set (a sign flip of p_i flips
// dm/dp_i as well); `derivative` and `coefficient_value` are reported in the set's STORED
// convention, like the database and FIT.json.
//
// Every run goes to completion (SimulationConfig::duration = 0: 540 deg of heading for a turning
// circle, the peak after the 4th execute for a zigzag, ...), so each metric is taken at the same
// event-defined point of every perturbed run, not at a fixed clock time that the perturbation
// would move. Finite differences of an adaptive integration are only meaningful when the
// integration error is far below the change caused by the step: the default configuration is
// Dormand-Prince 5(4) with a relative tolerance of 1e-9 (the metric noise is then ~1e-8 of the
// metric, against a change of ~1e-3 x elasticity caused by the step).
//
//   std::shared_ptr<const Model> model = BuildModel(ship, ship.FindSet(""), ModelOptions());
//   SensitivityOptions options;
//   options.coefficients = {"Nd", "Nr", "Yv"};       // empty: every coefficient of the set
//   SensitivitySummary summary;
//   ComputeSensitivity(model, ManoeuvreSpec::Parse("turn:35"), options, &summary);   // throws InputError
//   std::cout << summary.Table(10);
//   for (const SensitivityEntry& e : summary.entries) if (e.elasticity) ... *e.elasticity ...
//
// Common mistakes: comparing elasticities of a metric that is near zero (E blows up; shipfit
// reports null and a note when the base value is exactly zero); using a loose tolerance for the
// differences; expecting an elasticity for a coefficient that is zero in the set (it is null, with
// the derivative reported instead); trusting the elasticity of a metric that is not smooth in the
// coefficients (a fit over threshold-selected samples): look for the secant note.
#ifndef SHIPFIT_ANALYSIS_SENSITIVITY_H_
#define SHIPFIT_ANALYSIS_SENSITIVITY_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// ---- characteristic metrics of a simulated manoeuvre (shared with uncertainty.h) -------------

// Whether a metric name (the metric table's, shipfit/characteristics/characteristics.h) is a characteristic of the ship's behaviour, as opposed to an
// input, bookkeeping or a quality indicator. Not characteristics (docs/sensitivity_uncertainty.md §1):
//   inputs            length_m, approach_speed_mps, rudder_deg, check_heading_deg, execute_time_s,
//                     psi0_deg, approach_window_s, initial_speed_mps (= U0 in a simulation),
//                     hold_s, duration_s, execute_times_s_1 (the first execute is the time origin)
//   bookkeeping       steady_window_s_*, steady_window_deg_*, fit_window_s_*, fit_points
//   quality           steady_yaw_rate_variation, fit_r_squared, residual_yaw_rate_std_degps
//   L-scaled copies   *_L (the *_m metric divided by the constant L: the same elasticity)
// Any of them can still be asked for by name (SensitivityOptions::metrics).
bool IsCharacteristicMetric(const std::string& name);

// The metrics reached (ReportedMetricNames()) in the metric table's order (advance, transfer,
// tactical diameter, ... rather than alphabetical), characteristics only.
std::vector<std::string> CharacteristicMetricNames(const ManoeuvreCharacteristics& characteristics);

// The metrics to analyse: `requested` when not empty, else CharacteristicMetricNames(base).
// @throws InputError naming the metric and the manoeuvre for a name that is unknown, not defined
// for this kind of manoeuvre (e.g. advance_m for a zigzag), or not reached in the base run (e.g.
// overshoots_deg_9); for a repeated name; and when the manoeuvre has no characteristic at all.
std::vector<std::string> SelectMetrics(const ManoeuvreCharacteristics& base, const ManoeuvreSpec& spec,
                                       const std::vector<std::string>& requested);

// Simulates `spec` with `parameters` (shipfit's internal convention, model.NumParameters()
// entries) and computes its characteristics. Returns false, with the reason in *why, when the
// simulation diverges or fails, does not complete (config.duration == 0), or the characteristics
// cannot be computed. *run is the workspace (reused between calls to save allocations);
// *characteristics may be null.
// @pre config.IsValid().
bool SimulateCharacteristics(const Model& model, const ManoeuvreSpec& spec, const SimulationConfig& config,
                             const std::vector<double>& parameters, Trajectory* run,
                             ManoeuvreCharacteristics* characteristics,
                             std::string* why);

// As SimulateCharacteristics, then picks `metrics` out of NumericMetrics(). False (with *why) when
// one of them is absent (not reached) or not finite. *values gets one entry per metric.
bool SimulateMetrics(const Model& model, const ManoeuvreSpec& spec, const SimulationConfig& config,
                     const std::vector<double>& parameters, const std::vector<std::string>& metrics, Trajectory* run,
                     std::vector<double>* values, std::string* why);

// ---- sensitivity ---------------------------------------------------------------------------

// Dormand-Prince 5(4), relative tolerance 1e-9, until the manoeuvre is complete, 1 s samples, no
// extra channels: the configuration finite differences of characteristics need.
SimulationConfig SensitivitySimulationConfig();

struct SensitivityOptions {
  // Coefficient names of the model's set; empty = every coefficient of the set.
  std::vector<std::string> coefficients;
  // NumericMetrics() keys; empty = every characteristic metric of the base run (see
  // IsCharacteristicMetric).
  std::vector<std::string> metrics;
  // Central-difference step h = relative_step * |p|. 1e-3 balances truncation error (~h^2) against
  // integration noise (~tolerance / h); raise it with a looser tolerance.
  double relative_step = 1e-3;
  // Absolute step for a coefficient that is zero in the set (prime units; a typical prime
  // coefficient is 1e-4 .. 1e-2). Its elasticity is undefined (null); the derivative is reported.
  double zero_coefficient_step = 1e-6;
  // Tornado points: each coefficient times (1 - f) and (1 + f).
  double tornado_fraction = 0.10;
  // How every run is simulated. duration must stay 0 (until complete) unless every perturbed run
  // is meant to be cut at the same clock time.
  SimulationConfig simulation = SensitivitySimulationConfig();
  // Worker threads for the 4 runs per coefficient (results do not depend on it); 0 = all cores.
  int threads = 1;

  bool IsValid(std::string* why) const;
};

// One (coefficient, metric) pair.
struct SensitivityEntry {
  std::string coefficient;
  std::string metric;
  double coefficient_value = 0.0;     // as stored in the set (its own rudder convention)
  double step = 0.0;                  // central-difference step h (absolute, > 0)
  double value = 0.0;                 // metric at the base (every coefficient at its set value)
  std::optional<double> derivative;   // dm/dp in the stored convention; null when a run failed
  std::optional<double> elasticity;   // null: zero coefficient, zero base value or a failed run
  std::optional<double> minus;        // metric at (1 - tornado_fraction) p; null: failed or p = 0
  std::optional<double> plus;         // metric at (1 + tornado_fraction) p; null: failed or p = 0
  // (plus - minus) / (2 tornado_fraction value): the elasticity over +-10 %. When it disagrees with
  // `elasticity` by more than half, a note says the metric may not be smooth (e.g. a fit over
  // samples chosen by thresholds, such as the pull-out time constant).
  std::optional<double> secant_elasticity;
  int rank = -1;                      // 1 = largest |elasticity| for this metric; -1 = no elasticity
  std::string note;                   // why a value is null
};

struct SensitivitySummary {
  std::vector<std::string> coefficients;  // in set order
  std::vector<std::string> metrics;
  std::vector<double> base_values;        // one per metric
  ManoeuvreCharacteristics base_characteristics;  // of the base run (SENS.json: ToJson())
  // Grouped by metric (in `metrics` order), ranked within each metric by |elasticity|, entries
  // without an elasticity last (in set order).
  std::vector<SensitivityEntry> entries;
  double relative_step = 0.0;
  double tornado_fraction = 0.0;
  int simulations = -1;         // runs made, the base included
  int failed_simulations = -1;  // perturbed runs that diverged, did not complete or missed a metric
  double seconds = -1.0;        // wall-clock time
  std::vector<std::string> notes;

  std::string BriefReport() const;
  // The ranked table: per metric, its `top` most influential coefficients (0 = all).
  std::string Table(int top) const;
};

// Computes the elasticities and tornado values of `spec` for the model's coefficient set.
// @param[in] model     the ship; its parameters() are the base point
// @param[out] summary  overwritten
// @throws InputError when the options are invalid, a coefficient or metric name is not known
//   (see SelectMetrics), or the base run fails (its message names the reason).
void ComputeSensitivity(const Model& model, const ManoeuvreSpec& spec, const SensitivityOptions& options,
                        SensitivitySummary* summary);

}  // namespace shipfit

#endif  // SHIPFIT_ANALYSIS_SENSITIVITY_H_
