#include "shipfit/workflows/fill.h"
#include "shipfit/workflows/verification.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

TEST(VerificationWorkflow, ParseConvergenceStepsChecksRefinementAndRange) {
  const std::array<double, 3> h = ParseConvergenceSteps("0.4, 0.8,1.6");
  EXPECT_DOUBLE_EQ(h[0], 0.4);
  EXPECT_DOUBLE_EQ(h[2], 1.6);
  EXPECT_THROW(ParseConvergenceSteps("0.4,0.8"), InputError);
  EXPECT_THROW(ParseConvergenceSteps("0.8,0.4,1.6"), InputError);
  try {
    ParseConvergenceSteps("1e-9,1e-8,1e-7");
    FAIL() << "steps below 1e-4 s accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--steps '1e-9,1e-8,1e-7'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
}

// The VERIFY.json document of `shipfit verify --ship coefficients/mariner.xml --manoeuvre turn:35
// --steps 0.4,0.8,1.6 --metrics advance_m,tactical_diameter_m`.
TEST(VerificationWorkflow, StepConvergenceDocumentOfTheMarinerTurn) {
  const Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  const Ship& ship = db.FindShip("");
  const CoefficientSet& set = ship.FindSet("");
  const auto model = BuildModel(ship, set, ModelOptions());
  StepConvergenceOptions options;
  options.steps = ParseConvergenceSteps("0.4,0.8,1.6");
  options.metrics = {"advance_m", "tactical_diameter_m"};
  StepConvergenceResult result;
  RunStepConvergence(ship, set, *model, ManoeuvreSpec::Parse("turn:35"), options, &result);

  const Json& doc = result.document;
  for (const char* key : {"ship", "set", "manoeuvre", "U0_mps", "integrator", "formal_order", "steps", "rk4_steps",
                          "metrics", "notes"}) {
    EXPECT_TRUE(doc.Has(key)) << key;
  }
  EXPECT_EQ(doc["ship"].AsString(), "mariner");
  EXPECT_EQ(doc["integrator"].AsString(), "rk4");
  EXPECT_DOUBLE_EQ(doc["formal_order"].AsNumber(), 4.0);
  EXPECT_DOUBLE_EQ(doc["U0_mps"].AsNumber(), 7.7175);
  EXPECT_DOUBLE_EQ(doc["rk4_steps"][2].AsNumber(), 525.0);  // 840 s of turn at 1.6 s
  ASSERT_EQ(doc["metrics"].size(), 2u);
  const Json& advance = doc["metrics"]["advance_m"];
  EXPECT_EQ(advance["convergence"].AsString(), "oscillatory");
  EXPECT_NEAR(advance["fine"].AsNumber(), 570.179, 0.01);
  ASSERT_EQ(advance["values"].size(), 3u);
  EXPECT_DOUBLE_EQ(advance["values"][0].AsNumber(), advance["fine"].AsNumber());
  // The rudder leaves its rate limit at t = 6 s: inside a step of 0.8 s and 1.6 s.
  ASSERT_EQ(result.notes.size(), 1u);
  EXPECT_NE(result.notes[0].find("t = 6 s"), std::string::npos) << result.notes[0];
  EXPECT_NE(result.report.find("advance_m"), std::string::npos);
  EXPECT_EQ(result.unchanged, 0);  // metrics requested: nothing left out
}

TEST(VerificationWorkflow, StepConvergenceRefusesAMetricTheManoeuvreLacks) {
  const Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  const Ship& ship = db.FindShip("");
  const CoefficientSet& set = ship.FindSet("");
  const auto model = BuildModel(ship, set, ModelOptions());
  StepConvergenceOptions options;
  options.steps = {0.4, 0.8, 1.6};
  options.metrics = {"overshoots_deg_1"};
  StepConvergenceResult result;
  EXPECT_THROW(RunStepConvergence(ship, set, *model, ManoeuvreSpec::Parse("turn:35"), options, &result), InputError);
}

// Roache's NPARC example (the footer of `shipfit gci --help`).
TEST(VerificationWorkflow, ThreeSolutionStudyOfRoachesExample) {
  ThreeSolutionResult result;
  RunThreeSolutionStudy({0.970500, 0.968540, 0.961780, 2.0, 2.0}, ConvergenceOptions(), &result);
  EXPECT_EQ(result.document["convergence"].AsString(), "monotonic");
  EXPECT_NEAR(result.document["p"].AsNumber(), 1.78617, 1e-5);
  EXPECT_NEAR(100.0 * result.study.gci_fine21, 0.1031, 1e-4);
  EXPECT_EQ(result.report, result.study.FullReport());
  EXPECT_THROW(RunThreeSolutionStudy({1.0, 1.0, 1.0, 1.0, 2.0}, ConvergenceOptions(), &result), InputError);
}

TEST(VerificationWorkflow, FillOptionsFromTextNameTheOption) {
  FillTextOptions text;
  text.only = "Yr, Nr";
  const FillOptions options = ParseFillOptions(text);
  EXPECT_FALSE(options.method.has_value());  // the set's family chooses
  ASSERT_EQ(options.only.size(), 2u);
  EXPECT_EQ(options.only[1], "Nr");
  text.only = "Yr,,Nr";
  try {
    ParseFillOptions(text);
    FAIL() << "an empty name accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--only 'Yr,,Nr': empty name");
  }
  text.only.clear();
  text.method = "holtrop";
  EXPECT_THROW(ParseFillOptions(text), InputError);
}

TEST(VerificationWorkflow, FillWorkflowLeavesTheInputAndDescribesTheFill) {
  const Database db = ReadDatabase(testing::SourcePath("coefficients/partial-example.xml"));
  FillTextOptions text;
  text.method = "clarke1983";
  FillWorkflowResult result;
  RunFillWorkflow(db, "example-bare", ParseFillOptions(text), &result);
  EXPECT_TRUE(db.FindShip("example-bare").sets.empty());  // the input is not changed
  ASSERT_EQ(result.database.FindShip("example-bare").sets.size(), 1u);

  const Json& doc = result.document;
  for (const char* key : {"method", "ship", "set", "created_set", "filled", "kept", "not_requested", "still_missing",
                          "warnings", "notes"}) {
    EXPECT_TRUE(doc.Has(key)) << key;
  }
  EXPECT_EQ(doc["method"].AsString(), "clarke1983");
  EXPECT_EQ(doc["set"].AsString(), "clarke1983-estimated");
  EXPECT_TRUE(doc["created_set"].AsBool());
  ASSERT_EQ(doc["filled"].size(), 12u);
  EXPECT_EQ(doc["filled"][0]["name"].AsString(), "m_prime");
  EXPECT_TRUE(doc["filled"][0]["particular"].AsBool());
  EXPECT_NEAR(doc["filled"][0]["value"].AsNumber(), 0.0121644, 1e-7);  // m' = 2 V / L^3
  EXPECT_EQ(doc["filled"][0]["text"].AsString(), "0.0121644");
  EXPECT_EQ(doc["still_missing"].size(), 2u);  // Xudot, Xu
  EXPECT_EQ(result.report, result.summary.FullReport());
}

}  // namespace
}  // namespace shipfit
