// The prediction workflow: what `shipfit predict` and shipfit.predict() in Python do beyond
// Predict() (docs/prediction.md): the PRED.json document and the predicted runs with their file
// comments.
//
//   PredictionWorkflowOptions options;
//   PredictionWorkflowResult result;
//   RunPredictionWorkflow(ship, set, model, trials, options, &result);
//   result.report;     // PRED.json
//   result.runs[k];    // trial k predicted, as --out-dir writes it
#ifndef SHIPFIT_WORKFLOWS_PREDICTION_H_
#define SHIPFIT_WORKFLOWS_PREDICTION_H_

#include <string>
#include <vector>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/models/model.h"
#include "shipfit/prediction/predict.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

struct PredictionWorkflowOptions {
  PredictionOptions prediction;
  std::string source;   // the database file: errors say "FILE: ..."
  std::string command;  // PRED.json "command"
};

struct PredictionWorkflowResult {
  PredictionSummary summary;
  Json report;                  // PRED.json: the summary with ship, set, closed_loop, initial_window_s,
                                // command and the shipfit version
  std::vector<Trajectory> runs; // per trial, the prediction with the run file's comments
};

// Predicts every trial from its measured state (Predict()). @throws InputError as Predict(), with
// the database file in front.
void RunPredictionWorkflow(const Ship& ship, const CoefficientSet& set, const Model& model,
                           const std::vector<PredictionTrial>& trials, const PredictionWorkflowOptions& options,
                           PredictionWorkflowResult* result);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_PREDICTION_H_
