// Validate: the ITTC comparison E = D - S against U_V, and the trial's approach speed.
#include "shipfit/workflows/validation.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/models/model.h"
#include "test_utilities/shipped_ship.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

TEST(Validate, HandMadeCase) {
  ManoeuvreCharacteristics predicted, measured;
  predicted.turning.emplace();
  predicted.turning->advance = 110.0;
  predicted.turning->transfer = 50.0;  // t90 not reached
  measured.turning.emplace();
  measured.turning->advance = 100.0;
  measured.turning->transfer = 52.0;
  measured.turning->t90 = 30.0;
  ValidationOptions options;
  options.metrics = {"advance_m", "transfer_m", "t90_s"};
  options.uncertainty_std = {{"advance_m", 3.0}, {"transfer_m", 2.0}};
  options.data_uncertainty_percent = 4.0;
  options.ship = "s";
  options.u0 = 7.5;
  ValidationSummary summary;
  Validate(predicted, measured, options, &summary);
  ASSERT_EQ(summary.rows.size(), 3u);
  const ValidationRow& a = summary.rows[0];
  EXPECT_DOUBLE_EQ(*a.e, -10.0);
  EXPECT_DOUBLE_EQ(*a.error_percent, 10.0);
  EXPECT_DOUBLE_EQ(*a.u_sn, 6.0);
  EXPECT_DOUBLE_EQ(*a.u_d, 4.0);
  EXPECT_DOUBLE_EQ(*a.u_v, std::sqrt(52.0));  // 7.21 < 10
  EXPECT_FALSE(*a.validated);
  const ValidationRow& t = summary.rows[1];
  EXPECT_DOUBLE_EQ(*t.e, 2.0);
  EXPECT_DOUBLE_EQ(*t.u_v, std::hypot(2.08, 4.0));
  EXPECT_TRUE(*t.validated);
  const ValidationRow& n = summary.rows[2];  // not reached in the prediction
  EXPECT_FALSE(n.predicted.has_value());
  EXPECT_FALSE(n.e.has_value());
  EXPECT_FALSE(n.validated.has_value());
  EXPECT_EQ(summary.compared, 2);
  EXPECT_EQ(summary.validated, 1);
  const Json& doc = summary.document;
  EXPECT_EQ(doc["ship"].AsString(), "s");
  EXPECT_EQ(doc["U0_mps"].AsNumber(), 7.5);
  EXPECT_EQ(doc["coverage_factor"].AsNumber(), 2.0);
  EXPECT_TRUE(doc["uncertainty"].IsNull());
  EXPECT_EQ(doc["E_definition"].AsString(), "D - S");
  EXPECT_EQ(doc["rows"][0]["E"].AsNumber(), -10.0);
  EXPECT_EQ(doc["rows"][1]["validated"].AsBool(), true);
  EXPECT_TRUE(doc["rows"][2]["U_V"].IsNull());
}

TEST(TrialApproachSpeed, CommentThenFirstUThenTheShip) {
  Trajectory trial;
  std::string source;
  EXPECT_EQ(TrialApproachSpeed(trial, 7.0, &source), 7.0);
  EXPECT_EQ(source, "ship's U0");
  trial.t = {0.0, 1.0};
  trial.data[static_cast<int>(Channel::kU)] = {6.5, 6.4};
  EXPECT_EQ(TrialApproachSpeed(trial, 7.0, &source), 6.5);
  EXPECT_EQ(source, "trial's first u sample");
  trial.comments = {"U0_mps: 6.25"};
  EXPECT_EQ(TrialApproachSpeed(trial, 7.0, &source), 6.25);
  EXPECT_EQ(source, "trial comment U0_mps");
}

TEST(ReadUncertaintyStd, ObjectArrayAndMismatch) {
  const std::string path = testing::TempDir("workflows_uq") + "/uq.json";
  {
    std::ofstream f(path);
    f << R"({"ship": "mariner", "metrics": {"advance_m": {"mean": 1, "std": 2.5}, "t90_s": {"std": null}}})";
  }
  const auto stds = ReadUncertaintyStd(path, "mariner", "x", "turn:35");
  ASSERT_EQ(stds.size(), 1u);
  EXPECT_EQ(stds.at("advance_m"), 2.5);
  EXPECT_THROW(ReadUncertaintyStd(path, "esso", "x", "turn:35"), InputError);
}

TEST(ValidationMetrics, DefaultsPerManoeuvreAndRequestedNamesChecked) {
  EXPECT_EQ(DefaultValidationMetrics(ManoeuvreSpec::Parse("turn:35")),
            (std::vector<std::string>{"advance_m", "transfer_m", "t90_s", "t180_s", "tactical_diameter_m"}));
  EXPECT_EQ(DefaultValidationMetrics(ManoeuvreSpec::Parse("zigzag:10/10")).front(), "overshoots_deg_1");
  EXPECT_TRUE(DefaultValidationMetrics(ManoeuvreSpec::Parse("spiral")).empty());
  ManoeuvreCharacteristics c;
  c.turning.emplace();
  c.turning->advance = 500.0;
  c.turning->transfer = 200.0;
  c.turning->t90 = 60.0;
  c.turning->t180 = 120.0;
  c.turning->tactical_diameter = 900.0;
  const ManoeuvreSpec turn = ManoeuvreSpec::Parse("turn:35");
  EXPECT_EQ(ValidationMetrics({}, turn, c, c).size(), 5u);
  EXPECT_EQ(ValidationMetrics({"t90_s"}, turn, c, c), std::vector<std::string>{"t90_s"});
  EXPECT_THROW(ValidationMetrics({"bogus"}, turn, c, c), InputError);
}

TEST(RunValidation, TheTruthAgainstItsOwnNoisyTurnAgreesToAFewPerCent) {
  // The shipped trials are simulations of this "truth" set with measurement noise.
  const testing::ShippedShip truth("trials/mariner/truth.xml");
  const Ship& ship = truth.ship;
  const CoefficientSet& set = truth.set;
  const std::shared_ptr<const Model> model = truth.model;
  const Trajectory trial = ReadTrajectoryCsv(testing::SourcePath("trials/mariner/turn35.csv"));
  TrialValidationOptions options;
  options.simulation.integrator.type = IntegratorType::kDormandPrince;
  options.simulation.integrator.tolerance = 1e-8;
  options.trial = "turn35.csv";
  options.data_uncertainty_percent = 2.0;
  options.uncertainty_std = {{"advance_m", 5.0}, {"tactical_diameter_m", 10.0}};
  ValidationSummary summary;
  RunValidation(ship, set, *model, trial, ManoeuvreSpec::Parse("turn:35"), options, &summary);
  EXPECT_EQ(summary.length, *ship.Get("L"));
  EXPECT_GT(summary.u0, 0.0);
  ASSERT_EQ(summary.rows.size(), 5u);
  EXPECT_EQ(summary.compared, 2);
  for (const ValidationRow& r : summary.rows) {
    ASSERT_TRUE(r.predicted && r.measured) << r.metric;
    EXPECT_LT(std::abs(*r.error_percent), 2.0) << r.metric;
    EXPECT_EQ(*r.e, *r.measured - *r.predicted) << r.metric;
  }
  EXPECT_EQ(summary.document["rows"].size(), 5u);
  EXPECT_EQ(summary.document["U0_source"].AsString(), summary.u0_source);
  // A turn is not a zigzag: refused before the run, naming the record.
  try {
    RunValidation(ship, set, *model, trial, ManoeuvreSpec::Parse("zigzag:10/10"), options, &summary);
    FAIL() << "a turn validated as a zigzag";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("turn35.csv: the rudder never reverses"), std::string::npos) << e.what();
  }
}

TEST(UncertaintyStd, NullStdIsLeftOutAndABadOneNamesTheDocument) {
  Json doc = Json::Parse(R"({"metrics": {"advance_m": {"std": 2.5}, "t90_s": {"std": null}}})", "uq");
  const std::map<std::string, double> s = UncertaintyStd(doc, "uq");
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s.at("advance_m"), 2.5);
  doc = Json::Parse(R"({"metrics": {"advance_m": {"std": -1}}})", "uq");
  try {
    UncertaintyStd(doc, "UQ.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "UQ.json: metrics.advance_m.std must be a non-negative number");
  }
}

}  // namespace
}  // namespace shipfit
