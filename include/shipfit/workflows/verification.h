// The verification workflows: what `shipfit verify` and `shipfit gci` compute and write beyond
// their argument handling, so that the CLI and the Python package return the same documents
// (docs/verification.md).
//
//   StepConvergenceOptions options;
//   options.steps = ParseConvergenceSteps("0.4,0.8,1.6");   // fine, medium, coarse [s]
//   options.metrics = {"advance_m", "tactical_diameter_m"};  // empty: every one that changes with h
//   StepConvergenceResult result;
//   RunStepConvergence(ship, set, *model, ManoeuvreSpec::Parse("turn:35"), options, &result);
//   result.document;  // VERIFY.json
//   result.report;    // the table `shipfit verify` prints
//
//   ThreeSolutionResult gci;
//   RunThreeSolutionStudy({0.9705, 0.96854, 0.96178, 2.0, 2.0}, ConvergenceOptions(), &gci);
//   gci.document;     // GCI.json (ConvergenceStudyToJson)
#ifndef SHIPFIT_WORKFLOWS_VERIFICATION_H_
#define SHIPFIT_WORKFLOWS_VERIFICATION_H_

#include <array>
#include <string>
#include <vector>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/inputs.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/models/model.h"
#include "shipfit/verification/convergence.h"

namespace shipfit {

// ---------------------------------------------------------------------------------------------
// Metric names of the characteristics (the metric table of shipfit/characteristics/characteristics.h:
// DefinedMetricNames(), lists flattened to key_1, key_2, ...); `shipfit verify` and `shipfit
// validate` check --metrics with them.

// @throws InputError "metric 'x' is not defined for manoeuvre 'turn:35' (available: ...)" for the
// first of `names` that is not in `available`.
void CheckMetricsDefined(const std::vector<std::string>& names, const std::vector<std::string>& available,
                         const ManoeuvreSpec& spec);

// ---------------------------------------------------------------------------------------------
// Time-step convergence of simulated characteristics (`shipfit verify`, docs/verification.md §10)

// RK4 is fourth order; the characteristics come from cubic-Hermite dense output and event location
// on it, which keep that order.
inline constexpr double kRk4FormalOrder = 4.0;

// "0.4,0.8,1.6" -> {0.4, 0.8, 1.6}.
// @throws InputError "--steps '...': ..." unless three positive, strictly increasing steps, each in
//   [1e-4, 10] s.
std::array<double, 3> ParseConvergenceSteps(const std::string& text);

struct StepConvergenceOptions {
  std::array<double, 3> steps{};     // RK4 steps [s], fine to coarse (H1 < H2 < H3)
  std::vector<std::string> metrics;  // NumericMetrics() names; empty: every one that changes with the step
  double approach_speed = 0.0;       // [m/s]; 0 = the ship's design speed U0
  double sample = 1.0;               // [s] output sample interval of each run
  InputSchedule inputs;              // revolutions, wind, current (as --rpm, --wind, --current)
};

struct StepConvergenceResult {
  Json document;                     // VERIFY.json: ship, set, manoeuvre, U0_mps, integrator, formal_order,
                                     // steps, rk4_steps, metrics {name: ConvergenceStudyToJson + values}, notes
  std::string report;                // what `shipfit verify` prints: header, table, notes
  std::vector<std::string> metrics;  // the metrics assessed, in order
  std::vector<std::string> notes;    // e.g. the rudder's rate-limit kink inside a step
  int unchanged = 0;                 // characteristics identical at the three steps (left out by default)
};

// Runs the manoeuvre with fixed-step RK4 at the three steps, each to its event-based completion,
// and assesses every metric with AssessSteps() (formal order kRk4FormalOrder). The coarse run goes
// first and the metric names are checked against it. Nothing is written to disk.
// @throws InputError for a rudder order beyond the ship's limit, a metric not defined for the
//   manoeuvre, invalid settings, or a run that fails ("the run with RK4 step 1.6 s failed: ...").
void RunStepConvergence(const Ship& ship, const CoefficientSet& set, const Model& model, const ManoeuvreSpec& spec,
                        const StepConvergenceOptions& options, StepConvergenceResult* result);

// ---------------------------------------------------------------------------------------------
// Three solutions given as numbers (`shipfit gci`)

struct ThreeSolutions {
  double fine = 0.0;    // S1, the solution with the smallest step or cell size
  double medium = 0.0;  // S2
  double coarse = 0.0;  // S3
  double r21 = 0.0;     // h2/h1 > 1
  double r32 = 0.0;     // h3/h2 > 1
};

struct ThreeSolutionResult {
  ConvergenceStudy study;
  Json document;       // GCI.json: ToJson(study)
  std::string report;  // study.FullReport(), what `shipfit gci` prints
};

// AssessConvergence() of the three solutions. Divergent or not-assessable solutions are a result.
// @throws InputError for a ratio <= 1, a non-finite value or Fs < 1.
void RunThreeSolutionStudy(const ThreeSolutions& solutions, const ConvergenceOptions& options,
                           ThreeSolutionResult* result);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_VERIFICATION_H_
