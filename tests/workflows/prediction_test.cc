// RunPredictionWorkflow: PRED.json and the predicted runs as `shipfit predict` writes them.
#include "shipfit/workflows/prediction.h"

#include <string>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"
#include "shipfit/workflows/simulation.h"
#include "test_utilities/shipped_ship.h"

namespace shipfit {
namespace {

TEST(RunPredictionWorkflow, ASimulatedRunIsPredictedWithTheDocumentKeysAndComments) {
  const testing::ShippedShip mariner("coefficients/mariner.xml");
  const Ship& ship = mariner.ship;
  const CoefficientSet& set = mariner.set;
  const std::shared_ptr<const Model> model = mariner.model;
  ManoeuvreRunOptions run_options;
  run_options.simulation.duration = 300.0;
  ManoeuvreRunResult run;
  RunManoeuvre(ship, set, *model, ManoeuvreSpec::Parse("turn:35"), run_options, &run);

  PredictionWorkflowOptions options;
  options.command = "test";
  PredictionWorkflowResult result;
  RunPredictionWorkflow(ship, set, *model, {{"turn.csv", run.run}}, options, &result);
  ASSERT_EQ(result.summary.trials.size(), 1u);
  const TrialPrediction& p = result.summary.trials[0];
  EXPECT_FALSE(p.diverged);
  // Its own simulation, predicted from its own exact state: the same track to well below a metre.
  EXPECT_LT(p.position_rms_m, 0.5);
  const Json& report = result.report;
  EXPECT_EQ(report["ship"].AsString(), ship.id);
  EXPECT_EQ(report["set"].AsString(), set.name);
  EXPECT_EQ(report["closed_loop"].AsString(), "auto");
  EXPECT_EQ(report["initial_window_s"].AsNumber(), options.prediction.initial_window);
  EXPECT_EQ(report["command"].AsString(), "test");
  EXPECT_TRUE(report.Has("shipfit"));
  ASSERT_EQ(result.runs.size(), 1u);
  EXPECT_EQ(result.runs[0].Comment("ship"), ship.id);
  EXPECT_EQ(result.runs[0].Comment("set"), set.name);
  EXPECT_FALSE(result.runs[0].Comment("L_m").empty());
  EXPECT_EQ(result.runs[0].size(), p.predicted.size());
}

TEST(RunPredictionWorkflow, ErrorsNameTheDatabaseFile) {
  const testing::ShippedShip mariner("coefficients/mariner.xml");
  const Ship& ship = mariner.ship;
  const CoefficientSet& set = mariner.set;
  const std::shared_ptr<const Model> model = mariner.model;
  Trajectory empty;
  empty.t = {0.0, 1.0};
  PredictionWorkflowOptions options;
  options.source = "DB.xml";
  PredictionWorkflowResult result;
  try {
    RunPredictionWorkflow(ship, set, *model, {{"bad.csv", empty}}, options, &result);
    FAIL() << "a trial without channels was predicted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("DB.xml: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace shipfit
