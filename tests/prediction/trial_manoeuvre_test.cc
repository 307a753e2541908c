#include "shipfit/prediction/trial_manoeuvre.h"

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

Trajectory Simulated(const std::string& spec) {
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  Ship& ship = db.ships.front();
  const auto model = BuildModel(ship, ship.FindSet(""), ModelOptions());
  SimulationConfig config;
  config.sample = 0.5;
  Trajectory run;
  EXPECT_TRUE(Simulate(*model, ManoeuvreSpec::Parse(spec), config, &run).ok());
  run.comments.clear();
  return run;
}

TEST(ManoeuvreOfTrial, ReadsTheComment) {
  Trajectory trial = Simulated("turn:35");
  trial.comments.push_back("manoeuvre: zigzag:10/10 ");
  for (ManoeuvreLookup lookup : {ManoeuvreLookup::kComment, ManoeuvreLookup::kCommentElseRudder}) {
    const TrialManoeuvre m = ManoeuvreOfTrial(trial, lookup);
    ASSERT_TRUE(m.spec.has_value());
    EXPECT_EQ(m.spec->type, ManoeuvreType::kZigzag);
    EXPECT_EQ(m.text, "zigzag:10/10");
    EXPECT_EQ(m.source, "comment");
    EXPECT_TRUE(m.error.empty());
    EXPECT_DOUBLE_EQ(m.execute_time, 0.0);
  }
  const TrialManoeuvre text = ManoeuvreOfTrial(trial, ManoeuvreLookup::kCommentText);
  EXPECT_EQ(text.text, "zigzag:10/10");
  EXPECT_FALSE(text.spec.has_value());
}

TEST(ManoeuvreOfTrial, RecognisesAZigzagFromTheRudder) {
  const Trajectory trial = Simulated("zigzag:-20/20");
  const TrialManoeuvre m = ManoeuvreOfTrial(trial, ManoeuvreLookup::kCommentElseRudder);
  ASSERT_TRUE(m.spec.has_value());
  EXPECT_EQ(m.spec->type, ManoeuvreType::kZigzag);
  EXPECT_EQ(m.spec->side, -1);
  EXPECT_EQ(m.source, "recognised from the rudder");
  EXPECT_EQ(m.text, m.spec->text);
  EXPECT_TRUE(m.comment.empty());
  // Without recognition the trial names none.
  EXPECT_FALSE(ManoeuvreOfTrial(trial).spec.has_value());
}

TEST(ManoeuvreOfTrial, NoneWhenNeitherCommentNorRudderNamesOne) {
  Trajectory trial = Simulated("turn:35");
  for (double& d : trial[Channel::kDelta]) d = 0.0;
  trial.extra.clear();  // the commanded rudder too
  trial.execute_time = 12.0;
  const TrialManoeuvre m = ManoeuvreOfTrial(trial, ManoeuvreLookup::kCommentElseRudder);
  EXPECT_FALSE(m.spec.has_value());
  EXPECT_EQ(m.source, "none");
  EXPECT_TRUE(m.text.empty());
  EXPECT_DOUBLE_EQ(m.execute_time, 12.0);
}

TEST(ManoeuvreOfTrial, ABadCommentIsReportedAndTheRudderRecognised) {
  Trajectory trial = Simulated("turn:-35");
  trial.comments.push_back("manoeuvre: turn:0x10");
  const TrialManoeuvre m = ManoeuvreOfTrial(trial, ManoeuvreLookup::kCommentElseRudder);
  EXPECT_NE(m.error.find("turn:0x10"), std::string::npos) << m.error;
  EXPECT_EQ(m.comment, "turn:0x10");
  ASSERT_TRUE(m.spec.has_value());
  EXPECT_EQ(m.text, "turn:-35");
  EXPECT_EQ(m.source, "recognised from the rudder");
  const TrialManoeuvre c = ManoeuvreOfTrial(trial);
  EXPECT_FALSE(c.spec.has_value());
  EXPECT_EQ(c.text, "turn:0x10");
  EXPECT_FALSE(c.error.empty());
}

}  // namespace
}  // namespace shipfit
