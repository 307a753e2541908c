#include "shipfit/estimation/rudder_lift.h"

#include <cmath>

#include "shipfit/core/error.h"

namespace shipfit {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double RudderLiftSlope(double aspect_ratio, LiftSlopeFormula formula) {
  SHIPFIT_CHECK(aspect_ratio > 0 && std::isfinite(aspect_ratio));
  switch (formula) {
    case LiftSlopeFormula::kHelmbold:
      return 2.0 * kPi * aspect_ratio / (2.0 + std::sqrt(aspect_ratio * aspect_ratio + 4.0));
    case LiftSlopeFormula::kPrandtl:
      return 2.0 * kPi * aspect_ratio / (aspect_ratio + 2.0);
  }
  SHIPFIT_CHECK(false);
  return 0.0;
}

RudderDerivatives EstimateRudderDerivatives(double length, double rudder_area, double aspect_ratio,
                                            double x_rudder, LiftSlopeFormula formula) {
  SHIPFIT_CHECK(length > 0 && std::isfinite(length));
  SHIPFIT_CHECK(rudder_area > 0 && std::isfinite(rudder_area));
  SHIPFIT_CHECK(std::isfinite(x_rudder));
  // Side force 1/2 rho U^2 A_R C_L_alpha delta with inflow speed U, over 1/2 rho L^2 U^2; a stern
  // rudder deflected to starboard (delta > 0) is pushed to port, so Y'delta < 0 in shipfit's sign.
  RudderDerivatives d;
  d.yd = -rudder_area * RudderLiftSlope(aspect_ratio, formula) / (length * length);
  d.nd = (x_rudder / length) * d.yd;
  return d;
}

}  // namespace shipfit
