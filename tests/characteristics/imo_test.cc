#include "shipfit/characteristics/imo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shipfit/core/error.h"

namespace shipfit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// L exactly representable in binary, so 4.5 L, 5 L, 2.5 L and 15 L are exact (standards.md T8).
constexpr double kLength = 160.0;

struct LimitRow {
  double length, speed, first_deg, second_deg;
};

// standards.md T7: exact values from MSC.137(76) §5.3 (branches as written).
TEST(ImoCriteria, T7OvershootLimitTable) {
  const LimitRow rows[] = {
      {150.0, 20.0, 10.0, 25.0}, {99.9, 10.0, 10.0, 25.0},  {100.0, 10.0, 10.0, 25.0},
      {200.0, 8.0, 17.5, 36.25}, {300.0, 10.0, 20.0, 40.0}, {320.0, 7.5, 20.0, 40.0},
  };
  for (const LimitRow& row : rows) {
    EXPECT_DOUBLE_EQ(ImoFirstOvershootLimitDeg(row.length, row.speed), row.first_deg) << row.length / row.speed;
    EXPECT_DOUBLE_EQ(ImoSecondOvershootLimitDeg(row.length, row.speed), row.second_deg)
        << row.length / row.speed;
  }
}

TEST(ImoCriteria, LimitsAreContinuousAtTheBranchPoints) {
  EXPECT_DOUBLE_EQ(ImoFirstOvershootLimitDeg(std::nextafter(10.0, 0.0), 1.0), 10.0);
  EXPECT_DOUBLE_EQ(ImoSecondOvershootLimitDeg(std::nextafter(10.0, 0.0), 1.0), 25.0);
  EXPECT_NEAR(ImoFirstOvershootLimitDeg(std::nextafter(30.0, 0.0), 1.0), 20.0, 1e-12);
  EXPECT_NEAR(ImoSecondOvershootLimitDeg(std::nextafter(30.0, 0.0), 1.0), 40.0, 1e-12);
}

// standards.md T8: equality passes, one ulp above fails.
TEST(ImoCriteria, T8EqualityPassesOneUlpAboveFails) {
  const auto expect_boundary = [](auto check, double at_limit) {
    const CriterionCheck equal = check(at_limit);
    EXPECT_TRUE(equal.evaluated);
    EXPECT_TRUE(equal.pass) << equal.key;
    EXPECT_EQ(equal.margin, 0.0) << equal.key;
    const CriterionCheck above = check(std::nextafter(at_limit, kInf));
    EXPECT_FALSE(above.pass) << above.key;
    EXPECT_LT(above.margin, 0.0) << above.key;
    EXPECT_TRUE(check(std::nextafter(at_limit, -kInf)).pass) << equal.key;
  };
  expect_boundary([](double v) { return CheckImoAdvance(v, kLength); }, 4.5 * kLength);
  expect_boundary([](double v) { return CheckImoTacticalDiameter(v, kLength); }, 5.0 * kLength);
  expect_boundary([](double v) { return CheckImoInitialTurningDistance(v, kLength); }, 2.5 * kLength);
  expect_boundary([](double v) { return CheckImoTrackReach(v, kLength); }, 15.0 * kLength);
  expect_boundary([](double v) { return CheckImoFirstOvershoot20(v); }, 25.0);
  // 10/10 at L/V = 25 s: 17.5 deg and 36.25 deg, both exact.
  expect_boundary([](double v) { return CheckImoFirstOvershoot10(v, 200.0, 8.0); }, 17.5);
  expect_boundary([](double v) { return CheckImoSecondOvershoot10(v, 200.0, 8.0); }, 36.25);
}

TEST(ImoCriteria, MarginIsLimitMinusValueAndUnitsAreReported) {
  const CriterionCheck advance = CheckImoAdvance(500.0, kLength);
  EXPECT_EQ(advance.key, "advance");
  EXPECT_EQ(advance.unit, "m");
  EXPECT_DOUBLE_EQ(advance.limit, 720.0);
  EXPECT_DOUBLE_EQ(advance.margin, 220.0);
  const CriterionCheck overshoot = CheckImoSecondOvershoot10(12.1, 150.0, 20.0);
  EXPECT_EQ(overshoot.unit, "deg");
  EXPECT_DOUBLE_EQ(overshoot.margin, 25.0 - 12.1);
}

TEST(ImoCriteria, NotReachedValueIsNotEvaluatedAndWrittenAsNull) {
  const CriterionCheck check = CheckImoTacticalDiameter(std::nullopt, kLength);
  EXPECT_FALSE(check.evaluated);
  EXPECT_FALSE(check.pass);
  const Json j = ToJson(check);
  EXPECT_TRUE(j["value"].IsNull());
  EXPECT_TRUE(j["pass"].IsNull());
  EXPECT_TRUE(j["margin"].IsNull());
  EXPECT_DOUBLE_EQ(j["limit"].AsNumber(), 800.0);

  const Json pass = ToJson(CheckImoAdvance(720.0, kLength));
  EXPECT_EQ(pass["pass"].type(), Json::Type::kBool);
  EXPECT_TRUE(pass["pass"].AsBool());
  EXPECT_DOUBLE_EQ(pass["margin"].AsNumber(), 0.0);
  const Json both = ToJson({CheckImoAdvance(1.0, kLength), check});
  EXPECT_TRUE(both.Has("advance"));
  EXPECT_TRUE(both.Has("tactical_diameter"));
}

TEST(ImoCriteria, RejectsNonPositiveLengthSpeedAndBadTrackReachLimit) {
  EXPECT_THROW(ImoFirstOvershootLimitDeg(0.0, 10.0), InputError);
  EXPECT_THROW(ImoSecondOvershootLimitDeg(100.0, -1.0), InputError);
  EXPECT_THROW(CheckImoAdvance(1.0, std::nan("")), InputError);
  EXPECT_THROW(CheckImoTrackReach(1.0, kLength, 21.0), InputError);
  EXPECT_TRUE(CheckImoTrackReach(20.0 * kLength, kLength, 20.0).pass);
}

}  // namespace
}  // namespace shipfit
