// Cross-validation of a fit (`shipfit crossval`, docs/identification.md "Fitting real records"): the trials
// are split into folds; for each fold the coefficients are fitted to the other trials with the fit's options
// and the held-out trials are predicted in windows (PredictionOptions::horizons) by the start model and by the
// fitted one. A fit is worth having only if it predicts what it has not seen better than its start.
//
//   CrossValidationOptions options;
//   options.fit.setup.free = "auto";
//   options.folds = "loto";                    // leave one trial out, or "K" folds
//   options.prediction.horizons = {10, 30, 60};
//   CrossValidationResult cv;
//   RunCrossValidation(db, "kvlcc2-7m-start", "", trials, options, &cv);
//   std::puts(cv.verdict.c_str());             // "the fit improves the held-out 60 s endpoint MSE ..."
//   WriteFileAtomically("CV.json", ToJson(cv).Dump());
#ifndef SHIPFIT_WORKFLOWS_CROSSVAL_H_
#define SHIPFIT_WORKFLOWS_CROSSVAL_H_

#include <string>
#include <vector>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/prediction/predict.h"
#include "shipfit/workflows/fit.h"

namespace shipfit {

struct CrossValidationOptions {
  FitWorkflowOptions fit;       // the fit of every fold (free set, bounds, shooting, identification, inputs)
  std::string folds = "loto";   // loto: one fold per trial; K (2 <= K <= trials): trial i in fold i mod K
  PredictionOptions prediction;  // the held-out windows (horizons, initial window, inputs); closed loop off
  int threads = 0;              // folds in parallel (0 = all cores); each fold's fit on one thread
  bool IsValid(std::string* why) const;
};

struct FoldResult {
  int fold = 0;
  std::vector<std::string> held_out, trained;  // trial files
  bool converged = false;
  std::string message;                         // the fit's message, or the error that stopped the fold
  std::vector<std::string> free;               // the fitted coefficients (the chosen subset with --free auto)
  std::vector<std::string> at_bound;
  std::vector<std::string> out_of_range;       // fitted outside their physical range (possible with --no-default-bounds)
  std::vector<FittedCoefficient> fitted;
  std::vector<HorizonSummary> start, after;    // held-out windows per horizon: start model, fitted model
};
Json ToJson(const FoldResult& fold);

struct CrossValidationResult {
  std::vector<FoldResult> folds;
  std::vector<HorizonSummary> start, after;  // over the windows of every fold
  double verdict_horizon = 0.0;              // [s] the horizon of the verdict (the one closest to 60 s)
  int folds_improved = 0;                    // folds whose fitted endpoint MSE at that horizon is below the start's
  bool improves = false;  // pooled fitted MSE below the start's, no more diverged windows, nothing out of range
  std::string verdict;
  std::string Table() const;
};
// CV.json
Json ToJson(const CrossValidationResult& result);

// @throws InputError for bad options or fewer than two trials (each fold's own errors are reported in it).
void RunCrossValidation(const Database& database, const std::string& ship_id, const std::string& set_name,
                        const std::vector<PredictionTrial>& trials, const CrossValidationOptions& options,
                        CrossValidationResult* result);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_CROSSVAL_H_
