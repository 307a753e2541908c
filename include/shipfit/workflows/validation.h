// The validation workflow of ITTC 7.5-03-01-01 / 7.5-02-06-03 (docs/verification.md §11): predicted
// (S) against measured (D) characteristics, E = D - S, U_SN = k std of the simulated spread (k = 2),
// U_D = p % of |D|, U_V = sqrt(U_D^2 + U_SN^2), validated at the level U_V when |E| <= U_V.
// `shipfit validate`, the study report and Python share it.
//
//   std::string u0_source;
//   const double u0 = TrialApproachSpeed(trial, model.design_speed(), &u0_source);
//   ValidationOptions options;
//   options.metrics = {"advance_m", "tactical_diameter_m"};
//   options.uncertainty_std = ReadUncertaintyStd("uq.json", ship.id, set.name, spec.text);
//   ValidationSummary summary;
//   Validate(predicted, measured, options, &summary);   // ManoeuvreCharacteristics (ComputeCharacteristics)
//   summary.rows[0].validated; summary.document.Dump();  // VALIDATE.json
#ifndef SHIPFIT_WORKFLOWS_VALIDATION_H_
#define SHIPFIT_WORKFLOWS_VALIDATION_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// The approach speed of a measured trial: its "# U0_mps:" comment, else its first u sample (when
// > 0), else `model_u0`. *source says which: "trial comment U0_mps" | "trial's first u sample" |
// "ship's U0".
double TrialApproachSpeed(const Trajectory& trial, double model_u0, std::string* source);


// The standard deviation per metric of a `shipfit uncertainty` UQ.json: "metrics" is an object
// keyed by metric name, {"advance_m": {"mean", "std", "q025", "q975"}, ...}, or an array of such
// objects each with a "name". A null std (no successful sample) leaves the metric out. When the
// file names its ship, set or manoeuvre, they must be these. @throws InputError naming the file.
std::map<std::string, double> ReadUncertaintyStd(const std::string& path, const std::string& ship,
                                                 const std::string& set, const std::string& manoeuvre);
// The same from a UQ.json document already read (`where` names it in messages).
std::map<std::string, double> UncertaintyStd(const Json& document, const std::string& where);

// The characteristics compared by default: for a turning circle those of Table 4 of the second
// source paper (advance, transfer, T90, T180, tactical diameter); for a zigzag the first two
// overshoots, the initial turning time and the period; for a pull-out the residual yaw rate and the
// decay time constant. Empty for other manoeuvres (meaning: every metric both records define).
std::vector<std::string> DefaultValidationMetrics(const ManoeuvreSpec& spec);

// The characteristics `shipfit validate` and the study report compare: `requested`, else
// DefaultValidationMetrics(spec), else every metric both characteristics define with a value.
// @throws InputError naming a requested metric the characteristics do not define.
std::vector<std::string> ValidationMetrics(const std::vector<std::string>& requested, const ManoeuvreSpec& spec,
                                           const ManoeuvreCharacteristics& predicted,
                                           const ManoeuvreCharacteristics& measured);

struct ValidationOptions {
  // The characteristics compared, in this order (NumericMetrics names: advance_m, overshoots_deg_1).
  std::vector<std::string> metrics;
  std::map<std::string, double> uncertainty_std;  // metric -> std of the simulated spread; absent: no U_V
  double coverage_factor = 2.0;                   // U_SN = k std (about 95 % for a normal spread)
  double data_uncertainty_percent = 0.0;          // U_D = p % of |D|; 0 = not known
  // The document's context (VALIDATE.json keys ship, set, trial, manoeuvre, U0_mps, U0_source, L_m,
  // uncertainty: "" writes null).
  std::string ship, set, trial, manoeuvre, u0_source, uncertainty_file;
  double u0 = 0.0;
  double length = 0.0;
};

// One compared characteristic; absent values (not reached, no uncertainty) are nullopt.
struct ValidationRow {
  std::string metric;
  std::optional<double> predicted, measured;  // S, D
  std::optional<double> error_percent;        // (S - D) / D * 100 (absent when D = 0)
  std::optional<double> e, u_sn, u_d, u_v;     // E = D - S; U_SN, U_D, U_V when the metric has an uncertainty
  std::optional<bool> validated;              // |E| <= U_V
};

struct ValidationSummary {
  double u0 = 0.0;            // [m/s] the approach speed simulated (RunValidation)
  std::string u0_source;      // TrialApproachSpeed()
  double length = 0.0;        // [m]
  std::vector<ValidationRow> rows;
  int compared = 0;   // rows with U_V
  int validated = 0;  // of those, |E| <= U_V
  Json document;      // VALIDATE.json (`shipfit validate --summary`)
};

// Compares `predicted` (S) with `measured` (D), both characteristics of the same manoeuvre.
// A metric absent from either gives a row without E.
void Validate(const ManoeuvreCharacteristics& predicted, const ManoeuvreCharacteristics& measured,
              const ValidationOptions& options, ValidationSummary* summary);

struct TrialValidationOptions {
  SimulationConfig simulation;                    // integrator and inputs; the approach speed is the trial's
  std::vector<std::string> metrics;               // requested; empty = ValidationMetrics()'s defaults
  std::map<std::string, double> uncertainty_std;  // UQ.json std per metric (ReadUncertaintyStd)
  double data_uncertainty_percent = 0.0;
  std::string trial;                              // the trial's name in the document
  std::string uncertainty_file;                   // the document's "uncertainty" ("" = null)
  std::string source;                             // the database file, for messages
};

// `shipfit validate`: the trial's characteristics (D), the manoeuvre simulated at the trial's
// approach speed (S) and Validate(). The measured characteristics come first: a trial that does not
// fit the manoeuvre fails before the run. @throws InputError naming the trial, the metric, or the
// ship and set of a simulation that fails.
void RunValidation(const Ship& ship, const CoefficientSet& set, const Model& model, const Trajectory& trial,
                   const ManoeuvreSpec& spec, const TrialValidationOptions& options, ValidationSummary* summary);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_VALIDATION_H_
