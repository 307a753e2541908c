#include "shipfit/estimation/rudder_lift.h"

#include <cmath>

#include <gtest/gtest.h>

namespace shipfit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTight = 1e-14;  // closed forms evaluated twice

// Hand calculation, Lambda = 1.25:
//   Helmbold: 2 pi 1.25 / (2 + sqrt(1.5625 + 4)) = 7.853981634 / 4.358495283 = 1.801993836
//   Prandtl:  2 pi 1.25 / 3.25                                                = 2.416609734
TEST(RudderLift, LiftSlopeHandCalculation) {
  EXPECT_NEAR(RudderLiftSlope(1.25, LiftSlopeFormula::kHelmbold), 1.801993836, 1e-9);
  EXPECT_NEAR(RudderLiftSlope(1.25, LiftSlopeFormula::kPrandtl), 2.416609734, 1e-9);
}

// Helmbold tends to Jones' slender wing (pi Lambda / 2) and to the 2-D slope 2 pi.
TEST(RudderLift, HelmboldLimits) {
  const double small = 1e-6;
  EXPECT_NEAR(RudderLiftSlope(small, LiftSlopeFormula::kHelmbold) / (kPi * small / 2.0), 1.0, 1e-6);
  EXPECT_NEAR(RudderLiftSlope(1e8, LiftSlopeFormula::kHelmbold) / (2.0 * kPi), 1.0, 1e-7);
  EXPECT_NEAR(RudderLiftSlope(1e8, LiftSlopeFormula::kPrandtl) / (2.0 * kPi), 1.0, 1e-7);
}

// Hand calculation for L = 100 m, A_R = 20 m^2, span 5 m (Lambda = 1.25), x_R = -L/2:
//   Y'delta = -A_R C_L_alpha / L^2 = -0.002 (1.801993836) = -0.003603987672  (starboard-positive)
//   N'delta = x_R/L Y'delta = -0.5 (-0.003603987672)      = +0.001801993836
TEST(RudderLift, DerivativesHandCalculationAndSign) {
  const RudderDerivatives d = EstimateRudderDerivatives(100.0, 20.0, 25.0 / 20.0, -50.0, LiftSlopeFormula::kHelmbold);
  EXPECT_NEAR(d.yd, -0.003603987672, 1e-12);
  EXPECT_NEAR(d.nd, 0.001801993836, 1e-12);
  // Starboard rudder turns the ship to starboard: positive yaw moment from a stern rudder.
  EXPECT_LT(d.yd, 0.0);
  EXPECT_GT(d.nd, 0.0);
}

// Prime values are unchanged when the ship and its rudder are scaled geometrically.
TEST(RudderLift, GeometricallySimilarShipsHaveEqualPrimeValues) {
  const RudderDerivatives a = EstimateRudderDerivatives(7.0, 0.0098, 1.6, -3.4, LiftSlopeFormula::kHelmbold);
  for (double k : {0.5, 20.0, 300.0}) {
    const RudderDerivatives b =
        EstimateRudderDerivatives(7.0 * k, 0.0098 * k * k, 1.6, -3.4 * k, LiftSlopeFormula::kHelmbold);
    EXPECT_NEAR(b.yd / a.yd, 1.0, kTight) << k;
    EXPECT_NEAR(b.nd / a.nd, 1.0, kTight) << k;
  }
}

}  // namespace
}  // namespace shipfit
