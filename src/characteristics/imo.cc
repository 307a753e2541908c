#include "shipfit/characteristics/imo.h"

#include <cmath>

#include "report_helpers.h"
#include "shipfit/core/error.h"

namespace shipfit {

namespace {

void RequirePositive(double x, const char* what) {
  if (!(x > 0.0) || !std::isfinite(x)) {
    throw InputError(std::string("IMO criteria: ") + what + " must be finite and > 0, got " +
                     internal::FormatNumber(x));
  }
}

}  // namespace

CriterionCheck CheckAtMost(const std::string& key, const std::optional<double>& value, double limit,
                           const std::string& unit, const std::string& rule) {
  CriterionCheck check;
  check.key = key;
  check.rule = rule;
  check.unit = unit;
  check.limit = limit;
  if (value) {
    check.evaluated = true;
    check.value = *value;
    check.pass = *value <= limit;
    check.margin = limit - *value;
  }
  return check;
}

double ImoFirstOvershootLimitDeg(double length, double speed) {
  RequirePositive(length, "length L");
  RequirePositive(speed, "speed V");
  const double l_over_v = length / speed;
  if (l_over_v < 10.0) return 10.0;
  if (l_over_v < 30.0) return 5.0 + 0.5 * l_over_v;
  return 20.0;
}

double ImoSecondOvershootLimitDeg(double length, double speed) {
  RequirePositive(length, "length L");
  RequirePositive(speed, "speed V");
  const double l_over_v = length / speed;
  if (l_over_v < 10.0) return 25.0;
  if (l_over_v < 30.0) return 17.5 + 0.75 * l_over_v;
  return 40.0;
}

CriterionCheck CheckImoAdvance(const std::optional<double>& advance, double length) {
  RequirePositive(length, "length L");
  return CheckAtMost("advance", advance, kImoAdvanceLimitL * length, "m",
                     "advance <= 4.5 L, 35 deg turning circle (MSC.137(76) 5.3)");
}

CriterionCheck CheckImoTacticalDiameter(const std::optional<double>& tactical_diameter, double length) {
  RequirePositive(length, "length L");
  return CheckAtMost("tactical_diameter", tactical_diameter, kImoTacticalDiameterLimitL * length, "m",
                     "tactical diameter <= 5 L, 35 deg turning circle (MSC.137(76) 5.3)");
}

CriterionCheck CheckImoInitialTurningDistance(const std::optional<double>& distance, double length) {
  RequirePositive(length, "length L");
  return CheckAtMost("initial_turning_distance", distance, kImoInitialTurningDistanceLimitL * length, "m",
                     "distance travelled by the time the heading has changed 10 deg <= 2.5 L, 10 deg rudder "
                     "(MSC.137(76) 5.3)");
}

CriterionCheck CheckImoTrackReach(const std::optional<double>& track_reach, double length, double limit_L) {
  RequirePositive(length, "length L");
  if (!(limit_L > 0.0 && limit_L <= kImoTrackReachMaxRelaxedLimitL)) {
    throw InputError("IMO criteria: the track-reach limit must be in (0, 20] L, got " +
                     internal::FormatNumber(limit_L));
  }
  return CheckAtMost(
      "track_reach", track_reach, limit_L * length, "m",
      "track reach <= " + internal::FormatNumber(limit_L) + " L, full-astern stop (MSC.137(76) 5.3)");
}

CriterionCheck CheckImoFirstOvershoot10(const std::optional<double>& overshoot_deg, double length,
                                        double speed) {
  return CheckAtMost("first_overshoot", overshoot_deg, ImoFirstOvershootLimitDeg(length, speed), "deg",
                     "10/10 zigzag first overshoot <= 10 deg (L/V < 10 s), 5 + 0.5 L/V (10 <= L/V < 30 s), "
                     "20 deg (L/V >= 30 s) (MSC.137(76) 5.3)");
}

CriterionCheck CheckImoSecondOvershoot10(const std::optional<double>& overshoot_deg, double length,
                                         double speed) {
  return CheckAtMost("second_overshoot", overshoot_deg, ImoSecondOvershootLimitDeg(length, speed), "deg",
                     "10/10 zigzag second overshoot <= 25 deg (L/V < 10 s), 17.5 + 0.75 L/V "
                     "(10 <= L/V < 30 s), 40 deg (L/V >= 30 s) (MSC.137(76) 5.3)");
}

CriterionCheck CheckImoFirstOvershoot20(const std::optional<double>& overshoot_deg) {
  return CheckAtMost("first_overshoot", overshoot_deg, kImoZigzag20FirstOvershootLimitDeg, "deg",
                     "20/20 zigzag first overshoot <= 25 deg (MSC.137(76) 5.3)");
}

Json ToJson(const CriterionCheck& check) {
  Json j = Json::Object();
  j.Set("value", check.evaluated ? Json(check.value) : Json());
  j.Set("limit", check.limit);
  j.Set("pass", check.evaluated ? Json(check.pass) : Json());
  j.Set("margin", check.evaluated ? Json(check.margin) : Json());
  j.Set("unit", check.unit);
  j.Set("rule", check.rule);
  if (!check.evaluated) j.Set("note", "not reached in the record");
  return j;
}

Json ToJson(const std::vector<CriterionCheck>& checks) {
  Json j = Json::Object();
  for (const CriterionCheck& check : checks) j.Set(check.key, ToJson(check));
  return j;
}

}  // namespace shipfit
