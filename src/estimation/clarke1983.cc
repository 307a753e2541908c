#include "shipfit/estimation/clarke1983.h"

#include <cmath>

#include "shipfit/core/error.h"

namespace shipfit {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

bool HullForm::IsValid(std::string* why) const {
  auto fail = [&](const char* reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (!(length > 0) || !std::isfinite(length)) return fail("L must be positive");
  if (!(breadth > 0) || !std::isfinite(breadth)) return fail("B must be positive");
  if (!(draught > 0) || !std::isfinite(draught)) return fail("T must be positive");
  if (!(block_coefficient > 0) || !(block_coefficient <= 1.0)) return fail("C_B must be in (0, 1]");
  return true;
}

double Clarke1983Scale(const HullForm& hull) {
  const double t_over_l = hull.draught / hull.length;
  return kPi * t_over_l * t_over_l;
}

LinearHullDerivatives Clarke1983Derivatives(const HullForm& hull) {
  SHIPFIT_CHECK(hull.IsValid(nullptr));
  const double s = Clarke1983Scale(hull);
  const double cb = hull.block_coefficient;
  const double b_t = hull.breadth / hull.draught;
  const double b_l = hull.breadth / hull.length;
  const double t_l = hull.draught / hull.length;
  LinearHullDerivatives d;
  // Rotary-arm and PMM regressions, Clarke, Gedling & Hine (1983); each bracket is -X'/(pi (T/L)^2).
  d.yv = -s * (1.0 + 0.40 * cb * b_t);
  d.yr = -s * (-0.5 + 2.2 * b_l - 0.080 * b_t);
  d.nv = -s * (0.5 + 2.4 * t_l);
  d.nr = -s * (0.25 + 0.039 * b_t - 0.56 * b_l);
  d.yvdot = -s * (1.0 + 0.16 * cb * b_t - 5.1 * b_l * b_l);
  d.yrdot = -s * (0.67 * b_l - 0.0033 * b_t * b_t);
  d.nvdot = -s * (1.1 * b_l - 0.041 * b_t);
  d.nrdot = -s * (1.0 / 12.0 + 0.017 * cb * b_t - 0.33 * b_l);
  return d;
}

}  // namespace shipfit
