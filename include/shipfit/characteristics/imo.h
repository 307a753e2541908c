// IMO Resolution MSC.137(76) "Standards for ship manoeuvrability" criteria (standards.md §2.3,
// verified against the resolution text; section numbering unverified).
//
// "Should not exceed" means value <= limit passes: inclusive, compared in the criterion's own unit
// (metres for lengths, degrees for overshoot angles) with no hidden tolerance. Every check reports
// the margin limit - value next to pass/fail. L is the length between perpendiculars [m] and V the
// test (approach) speed [m/s], so L/V is in seconds.
//
//   criterion                  manoeuvre      limit
//   advance                    35 deg turn    4.5 L
//   tactical diameter          35 deg turn    5 L
//   initial turning distance   10 deg rudder  2.5 L (path length until the heading changed 10 deg)
//   first overshoot            10/10 zigzag   10 deg if L/V < 10 s; 5 + 0.5 L/V if 10 <= L/V < 30 s;
//                                             20 deg if L/V >= 30 s
//   second overshoot           10/10 zigzag   25 deg if L/V < 10 s; 17.5 + 0.75 L/V if 10 <= L/V < 30 s;
//                                             40 deg if L/V >= 30 s
//   first overshoot            20/20 zigzag   25 deg
//   track reach                crash stop     15 L (the Administration may relax it, never beyond 20 L)
//
//   CriterionCheck c = CheckImoAdvance(advance, length);
//   if (c.evaluated && !c.pass) ...;                 // c.margin < 0
//
// Common mistakes: comparing advance / L against 4.5 (rounding can flip an exact tie; the check
// compares advance against 4.5 * L); using a flat 25 deg or "first + 15 deg" for the second
// overshoot (both wrong: the laws above are continuous at 10 s and 30 s).
#ifndef SHIPFIT_CHARACTERISTICS_IMO_H_
#define SHIPFIT_CHARACTERISTICS_IMO_H_

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/core/json.h"

namespace shipfit {

constexpr double kImoAdvanceLimitL = 4.5;                 // advance <= 4.5 L
constexpr double kImoTacticalDiameterLimitL = 5.0;        // tactical diameter <= 5 L
constexpr double kImoInitialTurningDistanceLimitL = 2.5;  // initial turning distance <= 2.5 L
constexpr double kImoZigzag20FirstOvershootLimitDeg = 25.0;
constexpr double kImoTrackReachLimitL = 15.0;
constexpr double kImoTrackReachMaxRelaxedLimitL = 20.0;

// One "value <= limit" criterion.
struct CriterionCheck {
  std::string key;         // JSON key, e.g. "advance"
  std::string rule;        // human-readable rule, e.g. "advance <= 4.5 L (MSC.137(76) 5.3)"
  std::string unit;        // "m" or "deg"
  bool evaluated = false;  // false when the value was not reached in the record
  double value = std::numeric_limits<double>::quiet_NaN();
  double limit = std::numeric_limits<double>::quiet_NaN();
  bool pass = false;                                         // value <= limit; false if !evaluated
  double margin = std::numeric_limits<double>::quiet_NaN();  // limit - value
};

// The generic check: evaluated iff value has a value; pass = value <= limit.
CriterionCheck CheckAtMost(const std::string& key, const std::optional<double>& value, double limit,
                           const std::string& unit, const std::string& rule);

// The L/V-dependent 10/10 zigzag overshoot limits [deg]. @throws InputError unless length > 0 and
// speed > 0 (finite).
double ImoFirstOvershootLimitDeg(double length, double speed);
double ImoSecondOvershootLimitDeg(double length, double speed);

// Length criteria [m]; @throws InputError unless length > 0 (finite).
CriterionCheck CheckImoAdvance(const std::optional<double>& advance, double length);
CriterionCheck CheckImoTacticalDiameter(const std::optional<double>& tactical_diameter, double length);
CriterionCheck CheckImoInitialTurningDistance(const std::optional<double>& distance, double length);
// limit_L: 15 by default; an Administration may relax it for large ships, up to 20.
// @throws InputError unless 0 < limit_L <= 20.
CriterionCheck CheckImoTrackReach(const std::optional<double>& track_reach, double length,
                                  double limit_L = kImoTrackReachLimitL);

// Overshoot criteria [deg].
CriterionCheck CheckImoFirstOvershoot10(const std::optional<double>& overshoot_deg, double length,
                                        double speed);
CriterionCheck CheckImoSecondOvershoot10(const std::optional<double>& overshoot_deg, double length,
                                         double speed);
CriterionCheck CheckImoFirstOvershoot20(const std::optional<double>& overshoot_deg);

// {"value": v, "limit": l, "pass": bool, "margin": l - v, "unit": ..., "rule": ...}; value, pass
// and margin are null (plus "note": "not reached") when the check was not evaluated.
Json ToJson(const CriterionCheck& check);
// An object keyed by CriterionCheck::key, in order.
Json ToJson(const std::vector<CriterionCheck>& checks);

}  // namespace shipfit

#endif  // SHIPFIT_CHARACTERISTICS_IMO_H_
