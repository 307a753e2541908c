#include "shipfit/workflows/prediction.h"

#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/version.h"

namespace shipfit {

void RunPredictionWorkflow(const Ship& ship, const CoefficientSet& set, const Model& model,
                           const std::vector<PredictionTrial>& trials, const PredictionWorkflowOptions& options,
                           PredictionWorkflowResult* result) {
  *result = PredictionWorkflowResult();
  try {
    Predict(model, trials, options.prediction, &result->summary);
  } catch (const InputError& e) {
    throw InputError((options.source.empty() ? "" : options.source + ": ") + e.what());
  }
  Json& report = result->report;
  report = ToJson(result->summary);
  report.Set("ship", ship.id).Set("set", set.name);
  report.Set("closed_loop", EnumToString(kClosedLoopTable, options.prediction.closed_loop));
  report.Set("initial_window_s", options.prediction.initial_window).Set("command", options.command);
  report.Set("shipfit", std::string(SHIPFIT_VERSION_STRING));
  for (const TrialPrediction& t : result->summary.trials) {
    Trajectory run = t.predicted;
    run.comments.insert(run.comments.begin(), {"shipfit " + std::string(SHIPFIT_VERSION_STRING) + " predict",
                                               "ship: " + ship.id, "set: " + set.name,
                                               "L_m: " + FormatDouble(model.length())});
    result->runs.push_back(std::move(run));
  }
}

}  // namespace shipfit
