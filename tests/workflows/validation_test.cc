// Validate: the ITTC comparison E = D - S against U_V, and the trial's approach speed.
#include "shipfit/workflows/validation.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

TEST(Validate, HandMadeCase) {
  Json predicted = Json::Object();
  predicted.Set("advance_m", 110.0).Set("transfer_m", 50.0).Set("t90_s", Json());
  Json measured = Json::Object();
  measured.Set("advance_m", 100.0).Set("transfer_m", 52.0).Set("t90_s", 30.0);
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

}  // namespace
}  // namespace shipfit
