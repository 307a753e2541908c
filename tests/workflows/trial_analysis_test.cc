// The characteristics of a measured record (workflows/trial_analysis.h): the scale's fallbacks in
// order, the zigzag check, the execute warning and the summary without L.
#include "shipfit/workflows/trial_analysis.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/trials/trajectory.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// A straight run at 5 m/s to the north, 1 s samples, rudder at `rudder_deg` from t = 10 s.
Trajectory StraightRun(double rudder_deg, bool with_u) {
  Trajectory t;
  for (int k = 0; k <= 60; ++k) t.t.push_back(k);
  std::vector<double> x, y, psi, delta, u;
  for (int k = 0; k <= 60; ++k) {
    x.push_back(5.0 * k);
    y.push_back(0.0);
    psi.push_back(0.0);
    delta.push_back(k >= 10 ? DegToRad(rudder_deg) : 0.0);
    u.push_back(4.0);
  }
  t[Channel::kX] = x;
  t[Channel::kY] = y;
  t[Channel::kPsi] = psi;
  t[Channel::kDelta] = delta;
  if (with_u) t[Channel::kU] = u;
  return t;
}

TEST(TrialCharacteristicsScale, GivenThenShipThenCommentsThenSamples) {
  Trajectory t = StraightRun(0.0, /*with_u=*/true);
  t.comments = {"L_m: 120", "U0_mps: 6"};
  const Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  const Ship& ship = db.FindShip("");
  TrialScale s = TrialCharacteristicsScale(t, &ship, 100.0, 3.0);
  EXPECT_EQ(s.length, 100.0);
  EXPECT_EQ(s.speed, 3.0);
  s = TrialCharacteristicsScale(t, &ship, 0.0, 0.0);
  EXPECT_EQ(s.length, *ship.Get("L"));
  EXPECT_EQ(s.speed, *ship.Get("U0"));
  s = TrialCharacteristicsScale(t, nullptr, 0.0, 0.0);
  EXPECT_EQ(s.length, 120.0);
  EXPECT_EQ(s.speed, 6.0);
  t.comments.clear();
  s = TrialCharacteristicsScale(t, nullptr, 0.0, 0.0);
  EXPECT_EQ(s.length, 0.0);  // unknown
  EXPECT_EQ(s.speed, 4.0);   // the first u sample
  const Trajectory no_u = StraightRun(0.0, /*with_u=*/false);
  EXPECT_DOUBLE_EQ(TrialCharacteristicsScale(no_u, nullptr, 0.0, 0.0).speed, 5.0);  // over ground
}

TEST(CheckZigzagRudder, ATurnIsNotAZigzag) {
  const Trajectory turn = StraightRun(35.0, true);
  try {
    CheckZigzagRudder("turn.csv", turn, ManoeuvreSpec::Parse("zigzag:10/10"));
    FAIL() << "a record whose rudder never reverses passed as a zigzag";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "turn.csv: the rudder never reverses (delta_deg from 0 to 35 deg), so the record is not a zigzag:10/10 "
              "zigzag: the zigzag criteria are not applicable (give the trial's own manoeuvre, e.g. turn:35)");
  }
  EXPECT_NO_THROW(CheckZigzagRudder("turn.csv", turn, ManoeuvreSpec::Parse("turn:35")));
}

TEST(ExecuteTimeWarning, ARudderStepAwayFromTheDefaultExecuteWarns) {
  Trajectory t = StraightRun(35.0, true);
  const std::string w = ExecuteTimeWarning("run.csv", t);
  EXPECT_NE(w.find("run.csv: the rudder steps at t = "), std::string::npos) << w;
  EXPECT_NE(w.find("give --execute-time"), std::string::npos) << w;
  t.execute_time = 10.0;
  EXPECT_EQ(ExecuteTimeWarning("run.csv", t), "");
  EXPECT_EQ(ExecuteTimeWarning("run.csv", StraightRun(0.0, true)), "");
}

TEST(AnalyseTrial, WithoutLengthTheRelativeQuantitiesAndImoAreLeftOut) {
  const Trajectory trial = ReadTrajectoryCsv(testing::SourcePath("trials/mariner/turn35.csv"));
  TrialAnalysisOptions options;
  options.file = "turn35.csv";
  options.length = 160.93;
  TrialAnalysis with_l;
  AnalyseTrial(trial, ManoeuvreSpec::Parse("turn:35"), options, &with_l);
  ASSERT_TRUE(with_l.length_known);
  EXPECT_EQ(with_l.summary["trial"].AsString(), "turn35.csv");
  EXPECT_EQ(with_l.summary["L_m"].AsNumber(), 160.93);
  EXPECT_TRUE(with_l.summary["imo"].Has("tactical_diameter"));
  const double advance = with_l.summary["advance_m"].AsNumber();
  EXPECT_GT(advance, 400.0);
  EXPECT_NEAR(with_l.summary["advance_L"].AsNumber(), advance / 160.93, 1e-9);

  Trajectory no_comments = trial;
  no_comments.comments.clear();
  options.length = 0.0;
  TrialAnalysis without_l;
  AnalyseTrial(no_comments, ManoeuvreSpec::Parse("turn:35"), options, &without_l);
  EXPECT_FALSE(without_l.length_known);
  EXPECT_EQ(without_l.summary["advance_m"].AsNumber(), advance);
  EXPECT_FALSE(without_l.summary.Has("advance_L"));
  EXPECT_FALSE(without_l.summary.Has("L_m"));
  EXPECT_TRUE(without_l.summary["imo"].members().empty());
  EXPECT_NE(without_l.text.find("L unknown"), std::string::npos);
}

}  // namespace
}  // namespace shipfit
