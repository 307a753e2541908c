// The typed characteristics and their metric table: the typed fields are the metrics, and every
// name of the table round-trips through ToJson() (the JSON edge) with the same value, for every
// kind of manoeuvre, reached and not reached.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/manoeuvres/inputs.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// The JSON side, as the library read it before the metrics came from the table: every numeric
// top-level value; numeric arrays as key_1, key_2, ...
std::map<std::string, double> FlattenJson(const Json& j) {
  std::map<std::string, double> out;
  for (const auto& [key, value] : j.members()) {
    if (value.type() == Json::Type::kNumber) {
      out[key] = value.AsNumber();
    } else if (value.type() == Json::Type::kArray) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (value[i].type() == Json::Type::kNumber) out[key + "_" + std::to_string(i + 1)] = value[i].AsNumber();
      }
    }
  }
  return out;
}

// The numeric or null keys of the JSON in its order (arrays flattened), non-numeric nulls aside.
std::vector<std::string> NumericOrNullKeys(const Json& j) {
  static const char* const kNotNumbers[] = {"lateral_deviation_side", "imo_stopping_pass"};
  std::vector<std::string> out;
  for (const auto& [key, value] : j.members()) {
    if (std::find(std::begin(kNotNumbers), std::end(kNotNumbers), key) != std::end(kNotNumbers)) continue;
    if (value.type() == Json::Type::kNumber || value.IsNull()) {
      out.push_back(key);
    } else if (value.type() == Json::Type::kArray) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (value[i].type() == Json::Type::kNumber) out.push_back(key + "_" + std::to_string(i + 1));
      }
    }
  }
  return out;
}

struct TestShip {
  Database db;
  std::shared_ptr<const Model> model;
  explicit TestShip(const std::string& file)
      : db(ReadDatabase(testing::SourcePath(file))), model(BuildModel(db.FindShip(""), db.FindShip("").FindSet(""), ModelOptions())) {}
};

ManoeuvreCharacteristics Characterise(const TestShip& ship, const std::string& spec_text, SimulationConfig config = SimulationConfig(),
                             double u0 = 0.0) {
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse(spec_text);
  Trajectory run;
  const SimulationStatus status = Simulate(*ship.model, spec, config, &run);
  EXPECT_TRUE(status.ok()) << status.message;
  std::string executes;
  for (double t : status.execute_times) executes += (executes.empty() ? "" : " ") + std::to_string(t);
  run.comments.push_back("execute_times_s: " + executes);
  std::string text;
  return ComputeCharacteristics(run, spec, ship.model->length(), u0 > 0 ? u0 : ship.model->design_speed(), &text);
}

void ExpectRoundTrip(const ManoeuvreCharacteristics& c, const std::string& what) {
  const Json j = ToJson(c);
  EXPECT_EQ(NumericMetrics(c), FlattenJson(j)) << what;  // the same names and the same doubles
  EXPECT_EQ(DefinedMetricNames(c), NumericOrNullKeys(j)) << what;
  for (const MetricValue& m : Metrics(c)) {
    const std::optional<double> v = FindMetric(c, m.name);
    EXPECT_EQ(v.has_value(), m.value.has_value()) << what << " " << m.name;
    if (v && m.value && std::isfinite(*v)) EXPECT_EQ(*v, *m.value) << what << " " << m.name;
    EXPECT_TRUE(KindDefinesMetric(c.kind(), m.name)) << what << " " << m.name;
  }
}

TEST(ManoeuvreCharacteristics, TurnAdvanceIsTheAdvanceMetric) {
  const TestShip mariner("coefficients/mariner.xml");
  const ManoeuvreCharacteristics c = Characterise(mariner, "turn:35");
  ASSERT_EQ(c.kind(), CharacteristicsKind::kTurning);
  ASSERT_TRUE(c.turning->advance.has_value());
  const std::map<std::string, double> m = NumericMetrics(c);
  EXPECT_EQ(*c.turning->advance, m.at("advance_m"));
  EXPECT_EQ(*c.turning->tactical_diameter, m.at("tactical_diameter_m"));
  EXPECT_EQ(*c.turning->advance / c.turning->length, m.at("advance_L"));
  EXPECT_EQ(RadToDeg(*c.turning->steady_drift), m.at("steady_drift_deg"));
  EXPECT_EQ(m.at("steady_window_s_1"), *c.turning->steady_window_start);
  EXPECT_EQ(c.FindCriterion("advance"), &c.turning->imo[0]);
  EXPECT_TRUE(c.has_imo());
  ExpectRoundTrip(c, "turn:35");
  const ManoeuvreCharacteristics port = Characterise(mariner, "turn:-35");
  EXPECT_LT(NumericMetrics(port).at("steady_drift_deg"), 0.0);
  ExpectRoundTrip(port, "turn:-35");
}

TEST(ManoeuvreCharacteristics, ZigzagListsFlattenAndValuesNotReachedAreAbsent) {
  const TestShip mariner("coefficients/mariner.xml");
  const ManoeuvreCharacteristics c = Characterise(mariner, "zigzag:10/10");
  ASSERT_EQ(c.kind(), CharacteristicsKind::kZigzag);
  const std::map<std::string, double> m = NumericMetrics(c);
  ASSERT_GE(c.zigzag->overshoots.size(), 2u);
  EXPECT_EQ(RadToDeg(c.zigzag->overshoots[0]), m.at("overshoots_deg_1"));
  EXPECT_EQ(RadToDeg(c.zigzag->overshoots[1]), m.at("overshoots_deg_2"));
  const std::string beyond = "overshoots_deg_" + std::to_string(c.zigzag->overshoots.size() + 1);
  EXPECT_EQ(m.count(beyond), 0u);
  EXPECT_FALSE(FindMetric(c, beyond).has_value());
  EXPECT_TRUE(KindDefinesMetric(CharacteristicsKind::kZigzag, beyond));  // a list entry, not reached
  EXPECT_FALSE(KindDefinesMetric(CharacteristicsKind::kZigzag, "advance_m"));
  EXPECT_FALSE(KindDefinesMetric(CharacteristicsKind::kZigzag, "overshoots_deg_0"));
  ExpectRoundTrip(c, "zigzag:10/10");
  // A record that ends early: the turn's steady values are not reached, and absent from the metrics.
  SimulationConfig short_run;
  short_run.duration = 150.0;
  const ManoeuvreCharacteristics early = Characterise(mariner, "turn:35", short_run);
  EXPECT_FALSE(early.turning->steady_turning_diameter.has_value());
  EXPECT_EQ(NumericMetrics(early).count("steady_turning_diameter_m"), 0u);
  ExpectRoundTrip(early, "turn:35 for 150 s");
}

TEST(ManoeuvreCharacteristics, PullOutSpiralRudderTableRoundTrip) {
  const TestShip mariner("coefficients/mariner.xml");
  const ManoeuvreCharacteristics pull = Characterise(mariner, "pullout:20");
  ASSERT_EQ(pull.kind(), CharacteristicsKind::kPullOut);
  EXPECT_EQ(NumericMetrics(pull).at("fit_points"), static_cast<double>(pull.pull_out->fit_points));
  ExpectRoundTrip(pull, "pullout:20");
  const ManoeuvreCharacteristics spiral = Characterise(mariner, "spiral:10/60");
  ASSERT_EQ(spiral.kind(), CharacteristicsKind::kSpiral);
  EXPECT_TRUE(spiral.spiral->complete);
  EXPECT_EQ(NumericMetrics(spiral).at("loop_width_deg"), spiral.spiral->loop_width_deg);
  EXPECT_FALSE(spiral.has_imo());
  EXPECT_TRUE(spiral.imo().empty());
  ExpectRoundTrip(spiral, "spiral:10/60");
  SimulationConfig short_run;
  short_run.duration = 150.0;
  const ManoeuvreCharacteristics part = Characterise(mariner, "spiral:10/60", short_run);
  EXPECT_FALSE(part.spiral->complete);
  EXPECT_EQ(NumericMetrics(part).count("loop_width_deg"), 0u);
  EXPECT_EQ(ToJson(part)["note"].type(), Json::Type::kString);
  EXPECT_EQ(FlattenJson(ToJson(part)), NumericMetrics(part));
}

TEST(ManoeuvreCharacteristics, StoppingRoundTrips) {
  const TestShip esso("coefficients/esso-osaka.xml");
  SimulationConfig config;
  config.inputs.n = InputChannel::Constant(8.0);
  config.approach_speed = 0.3163326254;
  config.sample = 0.5;
  const ManoeuvreCharacteristics c = Characterise(esso, "stop:-8/0", config, config.approach_speed);
  ASSERT_EQ(c.kind(), CharacteristicsKind::kStopping);
  EXPECT_EQ(*c.stopping->track_reach, NumericMetrics(c).at("track_reach_m"));
  ASSERT_NE(c.FindCriterion("track_reach"), nullptr);
  ExpectRoundTrip(c, "stop:-8/0");
}

TEST(ManoeuvreCharacteristics, EveryTableHasUniqueNamesWithOneAccessorAndEmptyIsNull) {
  for (CharacteristicsKind kind : {CharacteristicsKind::kTurning, CharacteristicsKind::kZigzag,
                                   CharacteristicsKind::kPullOut, CharacteristicsKind::kSpiral,
                                   CharacteristicsKind::kStopping, CharacteristicsKind::kRudderTable}) {
    std::set<std::string> names;
    for (const MetricDefinition& row : MetricTable(kind)) {
      EXPECT_TRUE(names.insert(row.name).second) << row.name;
      EXPECT_NE(row.value == nullptr, row.values == nullptr) << row.name;
      EXPECT_TRUE(KindDefinesMetric(kind, row.value != nullptr ? std::string(row.name) : std::string(row.name) + "_1"));
    }
    EXPECT_FALSE(names.empty()) << KindPluralName(kind);
  }
  const ManoeuvreCharacteristics empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_TRUE(ToJson(empty).IsNull());
  EXPECT_TRUE(Metrics(empty).empty());
  EXPECT_TRUE(empty.imo().empty());
  RudderTableCharacteristics table;
  table.duration = 120.0;
  ManoeuvreCharacteristics rudder;
  rudder.rudder_table = table;
  EXPECT_EQ(NumericMetrics(rudder), (std::map<std::string, double>{{"duration_s", 120.0}}));
  EXPECT_EQ(DefinedMetricNames(rudder), (std::vector<std::string>{"duration_s", "final_heading_change_deg"}));
  EXPECT_EQ(FlattenJson(ToJson(rudder)), NumericMetrics(rudder));
}

}  // namespace
}  // namespace shipfit
