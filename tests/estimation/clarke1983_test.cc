#include "shipfit/estimation/clarke1983.h"

#include <cmath>

#include <gtest/gtest.h>

namespace shipfit {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The hand calculations below are carried to 10 significant digits.
constexpr double kHandTolerance = 1e-9;
// Scaling changes only the rounding of the ratios B/L, T/L, B/T.
constexpr double kScaleTolerance = 1e-14;

double Relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Independent hand calculation for L = 100 m, B = 16 m, T = 6 m, C_B = 0.7, written out term by
// term from the published regressions of Clarke, Gedling & Hine (1983), Trans. RINA 125, as
// reproduced in Fossen's MSS toolbox (VESSELS/clarke83.m). No published worked example with all
// eight values was found (docs/filling.md §6), hence a hand calculation:
//   T/L = 0.06, B/L = 0.16, B/T = 8/3, S = pi (T/L)^2 = 0.0036 pi = 0.01130973355
//   -Y'v/S    = 1 + 0.40 (0.7)(8/3)                  = 1.746666667   -> Y'v    = -0.01975433461
//   -Y'r/S    = -0.5 + 2.2 (0.16) - 0.080 (8/3)      = -0.3613333333 -> Y'r    = +0.004086583724
//   -N'v/S    = 0.5 + 2.4 (0.06)                     = 0.644         -> N'v    = -0.007283468408
//   -N'r/S    = 0.25 + 0.039 (8/3) - 0.56 (0.16)     = 0.2644        -> N'r    = -0.002990293551
//   -Y'vdot/S = 1 + 0.16 (0.7)(8/3) - 5.1 (0.0256)   = 1.168106667   -> Y'vdot = -0.01321097516
//   -Y'rdot/S = 0.67 (0.16) - 0.0033 (64/9)          = 0.08373333333 -> Y'rdot = -0.0009470016895
//   -N'vdot/S = 1.1 (0.16) - 0.041 (8/3)             = 0.06666666667 -> N'vdot = -0.0007539822369
//   -N'rdot/S = 1/12 + 0.017 (0.7)(8/3) - 0.33(0.16) = 0.06226666667 -> N'rdot = -0.0007042194092
TEST(Clarke1983, MatchesHandCalculation) {
  const HullForm hull{100.0, 16.0, 6.0, 0.7};
  EXPECT_NEAR(Clarke1983Scale(hull), 0.0036 * kPi, 1e-17);
  const LinearHullDerivatives d = Clarke1983Derivatives(hull);
  EXPECT_LT(Relative(d.yv, -0.01975433461), kHandTolerance);
  EXPECT_LT(Relative(d.yr, 0.004086583724), kHandTolerance);
  EXPECT_LT(Relative(d.nv, -0.007283468408), kHandTolerance);
  EXPECT_LT(Relative(d.nr, -0.002990293551), kHandTolerance);
  EXPECT_LT(Relative(d.yvdot, -0.01321097516), kHandTolerance);
  EXPECT_LT(Relative(d.yrdot, -0.0009470016895), kHandTolerance);
  EXPECT_LT(Relative(d.nvdot, -0.0007539822369), kHandTolerance);
  EXPECT_LT(Relative(d.nrdot, -0.0007042194092), kHandTolerance);
}

// Prime values are non-dimensional: a geometrically similar hull (L, B, T all scaled by k) has the
// same derivatives. A normalisation mistake (L T instead of L^2 reference area, a missing L in the
// rotary or acceleration derivatives) would make them scale with k.
TEST(Clarke1983, GeometricallySimilarHullsHaveEqualPrimeValues) {
  const HullForm model{7.0, 1.12, 0.42, 0.7};  // a 7 m model of the hull above (scale 1/14.2857)
  const LinearHullDerivatives a = Clarke1983Derivatives(model);
  for (double k : {0.01, 3.0, 14.2857142857, 250.0}) {
    const HullForm ship{k * model.length, k * model.breadth, k * model.draught, model.block_coefficient};
    const LinearHullDerivatives b = Clarke1983Derivatives(ship);
    EXPECT_LT(Relative(b.yv, a.yv), kScaleTolerance) << k;
    EXPECT_LT(Relative(b.yr, a.yr), kScaleTolerance) << k;
    EXPECT_LT(Relative(b.nv, a.nv), kScaleTolerance) << k;
    EXPECT_LT(Relative(b.nr, a.nr), kScaleTolerance) << k;
    EXPECT_LT(Relative(b.yvdot, a.yvdot), kScaleTolerance) << k;
    EXPECT_LT(Relative(b.yrdot, a.yrdot), kScaleTolerance) << k;
    EXPECT_LT(Relative(b.nvdot, a.nvdot), kScaleTolerance) << k;
    EXPECT_LT(Relative(b.nrdot, a.nrdot), kScaleTolerance) << k;
  }
}

// Dimensional check of the normalisation against slender-body theory. For a thin hull (B -> 0)
// each section is a flat plate of draught T whose added mass, with its mirror image in the free
// surface, is m(x) = rho pi T^2 / 2. So -Y_vdot = rho pi T^2 L / 2 and -N_rdot = rho pi T^2 L^3 / 24;
// Jones' low-aspect-ratio wing gives -Y_v = rho pi T^2 U / 2. Divided by 1/2 rho L^3, 1/2 rho L^5
// and 1/2 rho L^2 U these are pi (T/L)^2, pi (T/L)^2 / 12 and pi (T/L)^2: the leading terms 1, 1/12
// and 1 of Clarke's brackets. The dimensional values are built here, then normalised.
TEST(Clarke1983, ThinHullLimitIsSlenderBodyTheory) {
  const double rho = 1025.0, length = 120.0, draught = 7.5, speed = 6.0;
  const HullForm thin{length, 1e-9, draught, 0.7};
  const LinearHullDerivatives d = Clarke1983Derivatives(thin);
  const double section_added_mass = rho * kPi * draught * draught / 2.0;       // [kg/m]
  const double y_vdot = -section_added_mass * length;                          // [kg]
  const double n_rdot = -section_added_mass * length * length * length / 12.0;  // [kg m^2]
  const double y_v = -section_added_mass * speed;                              // [kg/s]
  constexpr double kThin = 1e-9;  // the B/L and B/T terms left at B = 1e-9 m
  EXPECT_LT(Relative(d.yvdot, y_vdot / (0.5 * rho * std::pow(length, 3))), kThin);
  EXPECT_LT(Relative(d.nrdot, n_rdot / (0.5 * rho * std::pow(length, 5))), kThin);
  EXPECT_LT(Relative(d.yv, y_v / (0.5 * rho * length * length * speed)), kThin);
}

TEST(Clarke1983, HullFormValidation) {
  std::string why;
  EXPECT_TRUE((HullForm{100, 16, 6, 0.7}).IsValid(&why));
  EXPECT_FALSE((HullForm{100, 0, 6, 0.7}).IsValid(&why));
  EXPECT_NE(why.find("B"), std::string::npos);
  EXPECT_FALSE((HullForm{100, 16, -6, 0.7}).IsValid(&why));
  EXPECT_FALSE((HullForm{100, 16, 6, 1.2}).IsValid(&why));
  EXPECT_NE(why.find("C_B"), std::string::npos);
}

}  // namespace
}  // namespace shipfit
