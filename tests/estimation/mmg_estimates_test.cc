#include "shipfit/estimation/mmg_estimates.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace shipfit {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The hand calculations below are carried to 7 significant digits or more.
constexpr double kHand = 2e-7;
// Scaling changes only the rounding of the ratios.
constexpr double kScale = 1e-12;

double Relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

double Value(const std::vector<EstimatedValue>& values, const std::string& name) {
  const EstimatedValue* v = FindEstimate(values, name);
  EXPECT_NE(v, nullptr) << name;
  return v == nullptr ? std::nan("") : v->value;
}

// KVLCC2 full scale (docs/mmg.md; Yasukawa & Yoshimura 2015, Table 1).
MmgParticulars Kvlcc2() {
  MmgParticulars p;
  p.L = 320.0;
  p.B = 58.0;
  p.T = 20.8;
  p.C_B = 0.81;
  p.x_G = 11.2;
  p.D_P = 9.86;
  p.A_R = 112.5;
  p.H_R = 15.8;  // 0.345 m x 45.7
  return p;
}

// Ratios of the KVLCC2 used by every hand calculation below:
//   C_B B/L = 0.81 x 58/320 = 0.1468125,  k = 2d/L = 41.6/320 = 0.13,  L/B = 5.517241379,
//   d/B = 0.3586206897,  m' = 2 C_B B/L = 0.293625.

// Kijima et al. (1990), even keel, hand calculation:
//   Y'v = -(pi/2 x 0.13 + 1.4 x 0.1468125) = -(0.2042035225 + 0.2055375) = -0.4097410225
//   Y'r = m' + m'x - 1.5 C_B B/L = 0.293625 + 0.02312524199 - 0.22021875 = 0.09653149199
//         (m'x from the added-mass hand calculation below)
//   N'v = -k = -0.13
//   N'r = -(0.54 x 0.13 - 0.13^2) = -(0.0702 - 0.0169) = -0.0533
// Published (Yasukawa & Yoshimura 2015, 7 m model): Y'v = -0.315, Y'r = 0.083, N'v = -0.137,
// N'r = -0.049; ratios 1.30, 1.16, 0.95, 1.09.
TEST(MmgEstimates, Kvlcc2LinearHullMatchesHandCalculationAndPublishedValues) {
  const std::vector<EstimatedValue> hull = EstimateMmgHull(Kvlcc2());
  EXPECT_LT(Relative(Value(hull, "Yv"), -0.4097410225), kHand);
  EXPECT_LT(Relative(Value(hull, "Yr"), 0.09653149199), kHand);
  EXPECT_LT(Relative(Value(hull, "Nv"), -0.13), kHand);
  EXPECT_LT(Relative(Value(hull, "Nr"), -0.0533), kHand);

  struct Published {
    const char* name;
    double value;
  };
  for (const Published& pub : {Published{"Yv", -0.315}, Published{"Yr", 0.083}, Published{"Nv", -0.137},
                               Published{"Nr", -0.049}}) {
    const double estimate = Value(hull, pub.name);
    EXPECT_GT(estimate / pub.value, 0.5) << pub.name << " sign or size";  // same sign, within factor 2
    EXPECT_LT(estimate / pub.value, 2.0) << pub.name;
  }
  EXPECT_LT(Value(hull, "Yv"), 0.0);
  EXPECT_GT(Value(hull, "Yr"), 0.0);
  EXPECT_LT(Value(hull, "Nv"), 0.0);
  EXPECT_LT(Value(hull, "Nr"), 0.0);
}

// The trap of the brief: Kijima's regression is for the total Y'r - (m' + m'x) = -1.5 C_B B/L,
// negative; mmg.md's Y'r (the pure hull derivative) is positive.
TEST(MmgEstimates, YrIsThePureHullDerivativeNotKijimasTotal) {
  const std::vector<EstimatedValue> hull = EstimateMmgHull(Kvlcc2());
  const double m_prime = 2.0 * 0.81 * 58.0 / 320.0;
  EXPECT_NEAR(Value(hull, "Yr") - (m_prime + Value(hull, "mx")), -1.5 * 0.1468125, 1e-15);
  EXPECT_GT(Value(hull, "Yr"), 0.0);
}

// Trim tau' = trim/d = 2.08/20.8 = 0.1 (stern down), Kijima's factors (1 + b tau'):
//   b(Y'v) = 25 x 0.1468125 - 2.25 = 1.4203125  -> Y'v = -0.4097410225 x 1.14203125 = -0.4679370521
//   x = d(1-C_B)/B = 0.3586206897 x 0.19 = 0.06813793103,
//   b(Y'r) = 571 x^2 - 81 x + 2.1 = 2.651003 - 5.519172 + 2.1 = -0.7681464
//     -> Y'r = 0.293625 + 0.02312524 - 0.22021875 (1 - 0.07681464) = 0.1134475155
//   N'v = -0.13 (1 - 0.1) = -0.117
//   b(N'r) = 34 x 0.1468125 - 3.4 = 1.591625 -> N'r = -0.0533 x 1.1591625 = -0.06178336125
// Trim by the stern adds lateral area aft: more sway damping |Y'v| and less destabilising |N'v|.
TEST(MmgEstimates, TrimCorrectionMatchesHandCalculation) {
  MmgParticulars p = Kvlcc2();
  p.trim = 2.08;
  const std::vector<EstimatedValue> hull = EstimateMmgHull(p);
  EXPECT_LT(Relative(Value(hull, "Yv"), -0.4679370521), kHand);
  EXPECT_LT(Relative(Value(hull, "Yr"), 0.1134475155), kHand);
  EXPECT_LT(Relative(Value(hull, "Nv"), -0.117), kHand);
  EXPECT_LT(Relative(Value(hull, "Nr"), -0.06178336125), kHand);
}

// Zhou et al. (1983), hand calculation for the KVLCC2:
//   m_x/m = 0.01 (0.398 + 11.97(0.81)(1 + 3.73 x 0.3586207) - 2.89(0.81)(5.517241)(1 + 1.13 x 0.3586207)
//           + 0.175(0.81)(30.439952)(1 + 0.541 x 0.3586207) - 1.107(5.517241)(0.3586207))
//         = 0.01 (0.398 + 22.665203 - 18.149129 + 5.152006 - 2.190307) = 0.07875774200
//   m_y/m = 0.882 - 0.1864229 - 0.3915019 + 1.2369443 - 0.7771841 = 0.7638354408
//   sqrt(J_z/m)/L = 0.01 (33 - 22.7182126 + 9.2671503) = 0.1954893778
//   m'x = 0.078757742 x 0.293625 = 0.02312524199; m'y = 0.2242811813;
//   J'z = 0.293625 x 0.1954893778^2 = 0.01122120144.
// Published: 0.022, 0.223, 0.011 (within 5 %, 1 %, 2 %).
TEST(MmgEstimates, AddedMassesMatchHandCalculationAndPublishedValues) {
  const std::vector<EstimatedValue> hull = EstimateMmgHull(Kvlcc2());
  EXPECT_LT(Relative(Value(hull, "mx"), 0.02312524199), kHand);
  EXPECT_LT(Relative(Value(hull, "my"), 0.2242811813), kHand);
  EXPECT_LT(Relative(Value(hull, "Jz"), 0.01122120144), kHand);
  EXPECT_LT(Relative(Value(hull, "mx"), 0.022), 0.06);
  EXPECT_LT(Relative(Value(hull, "my"), 0.223), 0.01);
  EXPECT_LT(Relative(Value(hull, "Jz"), 0.011), 0.03);
}

// Yoshimura & Masumoto (2012), hand calculation for the KVLCC2 (C_B/(L/B) = 0.1468125):
//   X'vv = 1.15 x 0.1468125 - 0.18 = -0.011165625    X'vr = 0.2242811813 - 0.28041188 + 0.08 = 0.02386930632
//   X'rr = -0.085 x 0.1468125 + 0.008 = -0.0044790625  X'vvvv = -6.68 x 0.1468125 + 1.1 = 0.1192925
//   Y'vvv = -0.185 x 5.517241 + 0.48 = -0.5406896552   Y'vvr = -0.75   Y'rrr = -0.051
//   Y'vrr = -(0.26 x 0.19 x 5.517241 + 0.11) = -0.3825517241
//   N'vvv = -(-0.69 x 0.81 + 0.66) = -0.1011          N'vvr = 1.55 x 0.1468125 - 0.76 = -0.532440625
//   N'vrr = -0.075 x 0.19 x 5.517241 - 0.098 = -0.1766206897   N'rrr = 0.25 x 0.1468125 - 0.056 = -0.01929688
// (The Yoshimura & Masumoto set of the Y and N terms is the alternative MmgNonlinearHull; the X
// terms are the same in both.)
TEST(MmgEstimates, NonlinearHullMatchesHandCalculation) {
  const std::vector<EstimatedValue> hull = EstimateMmgHull(Kvlcc2(), MmgNonlinearHull::kYoshimuraMasumoto2012);
  EXPECT_LT(Relative(Value(hull, "Xvv"), -0.011165625), kHand);
  EXPECT_LT(Relative(Value(hull, "Xvr"), 0.02386930632), kHand);
  EXPECT_LT(Relative(Value(hull, "Xrr"), -0.0044790625), kHand);
  EXPECT_LT(Relative(Value(hull, "Xvvvv"), 0.1192925), kHand);
  EXPECT_LT(Relative(Value(hull, "Yvvv"), -0.5406896552), kHand);
  EXPECT_LT(Relative(Value(hull, "Yvvr"), -0.75), kHand);
  EXPECT_LT(Relative(Value(hull, "Yvrr"), -0.3825517241), kHand);
  EXPECT_LT(Relative(Value(hull, "Yrrr"), -0.051), kHand);
  EXPECT_LT(Relative(Value(hull, "Nvvv"), -0.1011), kHand);
  EXPECT_LT(Relative(Value(hull, "Nvvr"), -0.532440625), kHand);
  EXPECT_LT(Relative(Value(hull, "Nvrr"), -0.1766206897), kHand);
  EXPECT_LT(Relative(Value(hull, "Nrrr"), -0.019296875), kHand);
  // Every name of the hull group is present once, with a source naming its formula.
  const char* names[] = {"Yv", "Yr", "Nv", "Nr", "Xvv", "Xvr", "Xrr", "Xvvvv", "Yvvv", "Yvvr",
                         "Yvrr", "Yrrr", "Nvvv", "Nvvr", "Nvrr", "Nrrr", "mx", "my", "Jz"};
  EXPECT_EQ(hull.size(), std::size(names));
  for (const char* name : names) {
    const EstimatedValue* v = FindEstimate(hull, name);
    ASSERT_NE(v, nullptr) << name;
    EXPECT_NE(v->source.find('['), std::string::npos) << name;
  }
}

// Kijima et al. (1990), non-linear terms (the default MmgNonlinearHull), hand calculation for the
// KVLCC2: d/B = 0.3586206897, x = d(1 - C_B)/B = 0.06813793103, C_B d/B = 0.2904827586,
// C_B B/L = 0.1468125.
//   Y'bb  = 2.5 x + 0.5 = 0.6703448276          -> Y'vvv = -(7/3) Y'bb = -1.564137931   (published -1.607)
//   Y'bbr = 1.5 (0.2904827586) - 0.65 = -0.2142758621 -> Y'vvr = Y'bbr                  (published +0.379)
//   Y'brr = 5.95 x = 0.4054206897               -> Y'vrr = -Y'brr = -0.4054206897      (published -0.391)
//   Y'rr  = 0.343 (0.2904827586) - 0.07 = 0.0296355862 -> Y'rrr = (7/6) Y'rr = 0.03457485057 (0.008)
//   N'bb  = -0.96 x + 0.066 = 0.00058758621     -> N'vvv = -(7/3) N'bb = -0.001371034483 (-0.030)
//   N'bbr = -(57.5 (0.02155391016) - 18.4 (0.1468125) + 1.6) = -(1.239349834 - 2.70135 + 1.6)
//         = -0.137999834                        -> N'vvr = N'bbr                        (published -0.294)
//   N'brr = -(0.5 (0.2904827586) - 0.05) = -0.09524137931 -> N'vrr = +0.09524137931    (published 0.055)
//   N'rr  = 0.5 (0.1468125) - 0.09 = -0.01659375 -> N'rrr = (7/6) N'rr = -0.019359375  (published -0.013)
// beta = -v' turns Kijima's b^2 r' into v'^2 r' and b r'^2 into -v' r'^2; 7/3 and 7/6 are the
// least-squares cubics of |x|x on |x| <= 0.5 and 1 (pinned by the next test).
TEST(MmgEstimates, KijimaNonlinearHullMatchesHandCalculation) {
  const std::vector<EstimatedValue> hull = EstimateMmgHull(Kvlcc2());
  EXPECT_LT(Relative(Value(hull, "Yvvv"), -1.564137931), kHand);
  EXPECT_LT(Relative(Value(hull, "Yvvr"), -0.2142758621), kHand);
  EXPECT_LT(Relative(Value(hull, "Yvrr"), -0.4054206897), kHand);
  EXPECT_LT(Relative(Value(hull, "Yrrr"), 0.03457485057), kHand);
  EXPECT_LT(Relative(Value(hull, "Nvvv"), -0.001371034483), 1e-6);  // a small difference of two terms
  EXPECT_LT(Relative(Value(hull, "Nvvr"), -0.137999834), kHand);
  EXPECT_LT(Relative(Value(hull, "Nvrr"), 0.09524137931), kHand);
  EXPECT_LT(Relative(Value(hull, "Nrrr"), -0.019359375), kHand);
  // The X terms are Yoshimura & Masumoto's in both sets.
  const std::vector<EstimatedValue> ym = EstimateMmgHull(Kvlcc2(), MmgNonlinearHull::kYoshimuraMasumoto2012);
  for (const char* name : {"Yv", "Yr", "Nv", "Nr", "Xvv", "Xvr", "Xrr", "Xvvvv", "mx", "my", "Jz"}) {
    EXPECT_EQ(Value(hull, name), Value(ym, name)) << name;
  }
  // The physical signs the KVLCC2 shows: sway damping grows with drift and with yaw, yaw damping
  // with yaw rate, and the drift-yaw coupling N'vvr reduces the yaw moment in a turn.
  for (const auto& [name, published] : {std::pair<const char*, double>{"Yvvv", -1.607}, {"Yvrr", -0.391},
                                        {"Yrrr", 0.008}, {"Nvvr", -0.294}, {"Nvrr", 0.055}, {"Nrrr", -0.013}}) {
    EXPECT_GT(Value(hull, name) / published, 0.0) << name;
  }
  EXPECT_LT(Relative(Value(hull, "Yvvv"), -1.607), 0.05);
  EXPECT_NE(FindEstimate(hull, "Yvvv")->source.find("[kijima1990:Yvvv]"), std::string::npos);
}

// The conversion factor of Kijima's |x|x terms: the least-squares b of |x|x ~ b x^3 on [-X, X] is
// (integral x^5) / (integral x^6) = 7/(6X), here checked by a numerical least-squares sum.
TEST(MmgEstimates, AbsSquareToCubicFactorIsTheLeastSquaresFit) {
  for (const double range : {0.5, 1.0}) {
    double num = 0.0, den = 0.0;
    const int n = 200000;
    for (int i = 0; i <= n; ++i) {
      const double x = -range + 2.0 * range * i / n;
      num += std::abs(x) * x * x * x * x;
      den += x * x * x * x * x * x;
    }
    EXPECT_NEAR(num / den, 7.0 / (6.0 * range), 1e-4) << range;
  }
  MmgParticulars p = Kvlcc2();
  const std::vector<EstimatedValue> hull = EstimateMmgHull(p);
  const double y_bb = 2.5 * (20.8 / 58.0) * 0.19 + 0.5;
  EXPECT_NEAR(Value(hull, "Yvvv"), -(7.0 / 3.0) * y_bb, 1e-12);
}

// Holtrop (1984) thrust deduction for the KVLCC2, hand calculation (lcb = 0):
//   C_M = 1.006 - 0.0056 x 0.81^-3.56 = 0.9941428214, C_P = 0.81 / C_M = 0.8147722666
//   (B/L)^0.28956 = 0.18125^0.28956 = 0.6098555523
//   (sqrt(58 x 20.8)/9.86)^0.2624 = 3.522643951^0.2624 = 1.391548539
//   (1 - C_P)^0.01762 = 0.1852277334^0.01762 = 0.9707267107
//   t = 0.25014 x 0.6098555523 x 1.391548539 / 0.9707267107 = 0.2186812298   (published 0.220)
// Taylor: w_P0 = 0.5 x 0.81 - 0.05 = 0.355 (published 0.40)
// Quadvlieg: a_H = 0.627 x 0.81 - 0.153 = 0.35487 (published 0.312)
// Kijima: epsilon = -156.5 x 0.1468125^2 + 41.6 x 0.1468125 - 1.76 = 0.9742130605 (published 1.09)
// kappa = 0.55 - 0.8 x 0.1468125 = 0.43255 (0.50); gamma_R = 2.06 x 0.1468125 + 0.14 = 0.44243375
// (0.395 / 0.640); t_R = 0.39 (0.387); l'_R = -0.9 (-0.71); x'_H = -0.45 (-0.464); x'_R = -0.5;
// x'_P = -0.48. Fujii at Lambda = H_R^2/A_R = 249.64/112.5 = 2.219022222:
//   f_alpha = 6.13 x 2.219022222 / 4.469022222 = 3.043754438.
TEST(MmgEstimates, Kvlcc2InteractionMatchesHandCalculation) {
  const std::vector<EstimatedValue> inter = EstimateMmgInteraction(Kvlcc2());
  EXPECT_LT(Relative(Value(inter, "tP"), 0.2186812298), kHand);
  EXPECT_LT(Relative(Value(inter, "wP0"), 0.355), kHand);
  EXPECT_LT(Relative(Value(inter, "tR"), 0.39), kHand);
  EXPECT_LT(Relative(Value(inter, "aH"), 0.35487), kHand);
  EXPECT_LT(Relative(Value(inter, "xH"), -0.45), kHand);
  EXPECT_LT(Relative(Value(inter, "epsilon"), 0.9742130605), kHand);
  EXPECT_LT(Relative(Value(inter, "kappa"), 0.43255), kHand);
  EXPECT_LT(Relative(Value(inter, "gammaRneg"), 0.44243375), kHand);
  EXPECT_LT(Relative(Value(inter, "gammaRpos"), 0.44243375), kHand);
  EXPECT_LT(Relative(Value(inter, "lR"), -0.9), kHand);
  EXPECT_LT(Relative(Value(inter, "xR"), -0.5), kHand);
  EXPECT_LT(Relative(Value(inter, "xP"), -0.48), kHand);
  EXPECT_LT(Relative(Value(inter, "falpha"), 3.043754438), kHand);
  EXPECT_EQ(inter.size(), 13u);
  // Without D_P the thrust deduction says which diameter it assumed.
  MmgParticulars p = Kvlcc2();
  p.D_P.reset();
  EXPECT_NE(FindEstimate(EstimateMmgInteraction(p), "tP")->source.find("0.7 T assumed"), std::string::npos);
}

// R0 for the KVLCC2, hand calculation:
//   V = 0.81 x 320 x 58 x 20.8 = 312698.88 m^3, S = 1.7 x 320 x 20.8 + V/20.8 = 11315.2 + 15033.6
//     = 26348.8 m^2, S/(L d) = 3.958653846
//   1 + k1 = 0.93 + 0.487118 (0.18125)^1.06806 (0.065)^0.46106 (1/0.1852277)^0.121563
//            (104.7908)^0.36486 (0.1852277)^-0.604247 = 1.343765235
//   ship, U0 = 15.5 kn = 7.97475 m/s, nu = 1.19e-6: Rn = 2.144471e9, C_F = 0.075/7.331326^2 = 0.001395394
//     R0' = 1.343765235 x 0.001395394 x 3.958653846 = 0.007422801
//   model, L = 7 m, U0 = 1.18 m/s: Rn = 6.941176e6, C_F = 0.003199730, R0' = 0.01702097
// Published R0' = 0.022 (7 m model; it includes wave resistance, which this estimate omits).
TEST(MmgEstimates, ResistanceMatchesHandCalculation) {
  EXPECT_LT(Relative(Value(EstimateMmgResistance(Kvlcc2(), 7.97475), "R0"), 0.007422801193), 1e-8);
  MmgParticulars model = Kvlcc2();
  const double scale = 7.0 / 320.0;
  model.L *= scale;
  model.B *= scale;
  model.T *= scale;
  const double r0_model = Value(EstimateMmgResistance(model, 1.18), "R0");
  EXPECT_LT(Relative(r0_model, 0.01702097073), 1e-8);
  EXPECT_GT(r0_model / 0.022, 0.67);
  EXPECT_LT(r0_model / 0.022, 1.5);
}

// Wageningen B4-70, P/D = 1, J = 0.5: with P/D = 1 every (P/D)^t is 1, and grouping the 39 terms of
// Oosterveld & van Oossanen (1975) by the power of J (AE/A0 = 0.7, Z = 4):
//   J^0: 0.00880496 + 0.166351 + 0.158114 + 0.415437(0.7) + 0.0144043(4) + 0.0143481(4)
//        - 0.0125894(2.8) - 0.133698 + 0.00638407 - 0.0507214(0.49) - 0.00841728(4) - 0.0317791(2.8)
//        - 0.00410798(1.96) - 0.000606848(16) + 0.000690904(11.2) + 0.00421749(11.2)
//        - 0.00146564(7.84)                                                        = 0.4547393104
//   J^1: -0.204554 - 0.481497(0.7) + 0.0606826(4) + 0.0109689(2.8) + 0.010465(0.49) + 0.0168424(4)
//        + 0.018604(1.96) - 0.0049819(16) - 0.00163652(16) - 0.000328787(16)       = -0.2703526020
//   J^2: -0.147581(0.7) - 0.0530054(4) - 0.00132718 + 0.0854559(0.49) - 0.00648272(0.49)
//        + 0.0025983(16) + 0.000116502(16)                                         = -0.2345217898
//   J^3: 0.168496(0.7) - 0.0504475(0.49) - 0.00102296(4) - 0.000560528(16) + 0.0000565229(11.2)
//                                                                                  = 0.0808006935
//   K_T(0.5) = 0.4547393104 - 0.1351763010 - 0.0586304475 + 0.0101000867 = 0.2710326486
// The quadratic fit must reproduce this published-polynomial value within 0.003 at J = 0.5.
TEST(MmgEstimates, WageningenPolynomialAndFitAtB470) {
  EXPECT_LT(Relative(WageningenKT(0.5, 1.0, 0.7, 4), 0.2710326486), 1e-9);
  const std::vector<EstimatedValue> kt = EstimatePropellerKT(9.86, 1.0, 0.7, 4);
  const double k0 = Value(kt, "k0"), k1 = Value(kt, "k1"), k2 = Value(kt, "k2");
  EXPECT_NEAR(k0 + 0.5 * k1 + 0.25 * k2, 0.2710326486, 0.003);
  // The quadratic stays close to the polynomial over the fitted range (0 .. K_T = 0 at J = 1.06).
  for (double j = 0.0; j <= 1.0; j += 0.05) {
    EXPECT_NEAR(k0 + k1 * j + k2 * j * j, WageningenKT(j, 1.0, 0.7, 4), 0.01) << j;
  }
  EXPECT_LT(k1, 0.0);
}

// An independent published open-water curve: the KVLCC2 propeller (Z = 4, P/D = 0.721,
// AE/A0 = 0.431) of Yasukawa & Yoshimura (2015), K_T = 0.2931 - 0.2753 J - 0.1385 J^2, is a
// B-series-like propeller; the fit agrees within 0.02 in K_T (8 % at J = 0.4) over J = 0..0.5.
TEST(MmgEstimates, WageningenFitIsNearTheKvlcc2OpenWaterCurve) {
  const std::vector<EstimatedValue> kt = EstimatePropellerKT(9.86, 0.721, 0.431, 4);
  for (double j = 0.0; j <= 0.5; j += 0.05) {
    const double fitted = Value(kt, "k0") + Value(kt, "k1") * j + Value(kt, "k2") * j * j;
    EXPECT_NEAR(fitted, 0.2931 - 0.2753 * j - 0.1385 * j * j, 0.02) << j;
  }
}

// Fujii at the KVLCC2's published aspect ratio: 6.13 x 1.827 / 4.077 = 2.746997792; the published
// f_alpha = 2.747.
TEST(MmgEstimates, FujiiAtKvlcc2AspectRatio) {
  const EstimatedValue f = FujiiNormalForceSlope(1.827);
  EXPECT_EQ(f.name, "falpha");
  EXPECT_LT(Relative(f.value, 2.746997792), 1e-9);
  EXPECT_LT(Relative(f.value, 2.747), 0.05);
  MmgParticulars p = Kvlcc2();
  p.rudder_aspect_ratio = 1.827;  // given: takes precedence over H_R^2 / A_R
  EXPECT_LT(Relative(Value(EstimateMmgInteraction(p), "falpha"), 2.746997792), 1e-9);
}

// Isherwood (1972) for a tanker-like profile: L_oa = L = 320 m, B = 58 m, A_T = 1200 m^2,
// A_L = 4000 m^2, defaults S = L + 2 A_L/L = 345 m, C = 160 m, M = 1, A_SS = 800 m^2. Hand check of
// two table rows: 2A_L/L^2 = 0.078125, 2A_T/B^2 = 0.7134364, L/B = 5.5172414, S/L = 1.078125,
//   head wind  C_X(0)  = 2.152 - 5.00(0.078125) + 0.243(0.7134364) - 0.164(5.5172414) = 1.0299125
//   beam wind  C_Y(90) = 0.889 + 0.138(0.7134364) - 0.66(0.5) = 0.6574542
// The least-squares fits (0.918, 0.706, 0.0593) lie near these and have the physical signs.
TEST(MmgEstimates, WindCoefficientsFromIsherwood) {
  const std::vector<EstimatedValue> wind = EstimateWindCoefficients(1200.0, 4000.0, 320.0, 58.0);
  const double cx = Value(wind, "wind_cx"), cy = Value(wind, "wind_cy"), cn = Value(wind, "wind_cn");
  EXPECT_NEAR(cx, 0.9181274625, 1e-9);
  EXPECT_NEAR(cy, 0.7059685529, 1e-9);
  EXPECT_NEAR(cn, 0.05929908919, 1e-9);
  EXPECT_LT(std::abs(cx / 1.0299125 - 1.0), 0.15);
  EXPECT_LT(std::abs(cy / 0.6574542 - 1.0), 0.15);
  EXPECT_GT(cn, 0.0);  // bow winds turn the bow away from the wind
  EXPECT_NE(FindEstimate(wind, "wind_cx")->source.find("M = 1"), std::string::npos);
  // The moment arm is referred to the model's L: with L_oa = 1.05 L, c_N grows by 1.05 at fixed
  // L_oa geometry.
  IsherwoodGeometry g;
  g.L_oa = 320.0;
  const double cn_lpp = Value(EstimateWindCoefficients(1200.0, 4000.0, 320.0 / 1.05, 58.0, g), "wind_cn");
  EXPECT_NEAR(cn_lpp, 1.05 * cn, 1e-12);
}

// Model (7 m, 1:45.7 of a 320 m ship) and ship have the same non-dimensional estimates; R0 alone
// depends on the Reynolds number and is equal only at equal U0 L / nu.
TEST(MmgEstimates, ModelAndFullScaleGiveTheSameNonDimensionalEstimates) {
  MmgParticulars ship = Kvlcc2();
  ship.trim = 1.5;
  ship.P_D = 0.721;
  ship.AE_A0 = 0.431;
  ship.A_T = 1200.0;
  ship.A_L = 4000.0;
  constexpr double kLambda = 45.7;
  MmgParticulars model = ship;
  model.L /= kLambda;
  model.B /= kLambda;
  model.T /= kLambda;
  model.trim /= kLambda;
  model.x_G /= kLambda;
  *model.D_P /= kLambda;
  *model.A_R /= kLambda * kLambda;
  *model.H_R /= kLambda;
  *model.A_T /= kLambda * kLambda;
  *model.A_L /= kLambda * kLambda;
  const double u_ship = 7.97475;
  const std::vector<EstimatedValue> a = EstimateMmgSet(ship, u_ship);
  const std::vector<EstimatedValue> b = EstimateMmgSet(model, u_ship / std::sqrt(kLambda));  // Froude scaling
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.size(), 19u + 1u + 13u + 3u + 3u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].name, b[i].name);
    if (a[i].name == "R0") {
      EXPECT_GT(b[i].value, 1.5 * a[i].value);  // the model's thicker boundary layer
      continue;
    }
    EXPECT_LT(Relative(b[i].value, a[i].value), kScale) << a[i].name;
  }
  // Equal Reynolds number: equal R0.
  EXPECT_LT(Relative(Value(EstimateMmgResistance(model, u_ship * kLambda), "R0"),
                     Value(EstimateMmgResistance(ship, u_ship), "R0")),
            kScale);
}

TEST(MmgEstimates, ValidityWarnsOutsideTheFittedRanges) {
  // A fine, fast hull: C_B = 0.45 is below every hull regression's range.
  MmgParticulars fine = Kvlcc2();
  fine.L = 150.0;
  fine.B = 25.0;
  fine.T = 8.0;
  fine.C_B = 0.45;
  const std::vector<ValidityWarning> w = CheckMmgValidity(fine);
  auto has = [&](const std::string& formula) {
    for (const ValidityWarning& v : w) {
      if (v.formula == formula) return v.message.find("C_B = 0.450") != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(has("kijima1990"));
  EXPECT_TRUE(has("yoshimura2012"));
  EXPECT_TRUE(has("zhou1983"));
  EXPECT_TRUE(has("taylor"));

  // A conventional cargo ship is inside every range.
  MmgParticulars cargo;
  cargo.L = 150.0;
  cargo.B = 25.0;
  cargo.T = 9.0;
  cargo.C_B = 0.70;
  cargo.P_D = 0.9;
  cargo.AE_A0 = 0.55;
  EXPECT_TRUE(CheckMmgValidity(cargo).empty());

  // The KVLCC2 (C_B = 0.81) is just outside Yoshimura & Masumoto's fishing/merchant database,
  // which their poor non-linear Y, N estimates reflect (Y'vvv -0.54 against -1.607; the default
  // Kijima terms give -1.56). The warning names what that formula estimated: with the default
  // the X terms and rudder factors, with MmgNonlinearHull::kYoshimuraMasumoto2012 also the Y, N terms.
  const std::vector<ValidityWarning> k = CheckMmgValidity(Kvlcc2());
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].formula, "yoshimura2012");
  auto names = [](const ValidityWarning& w, const std::string& name) {
    return std::find(w.names.begin(), w.names.end(), name) != w.names.end();
  };
  EXPECT_TRUE(names(k[0], "Xvvvv") && names(k[0], "tR"));
  EXPECT_FALSE(names(k[0], "Yvvv"));
  const std::vector<ValidityWarning> ym = CheckMmgValidity(Kvlcc2(), MmgNonlinearHull::kYoshimuraMasumoto2012);
  ASSERT_EQ(ym.size(), 1u);
  EXPECT_TRUE(names(ym[0], "Yvvv"));

  // A propeller outside the tested B-series: B4 exists from AE/A0 = 0.40.
  cargo.AE_A0 = 0.35;
  const std::vector<ValidityWarning> prop = CheckMmgValidity(cargo);
  ASSERT_EQ(prop.size(), 1u);
  EXPECT_EQ(prop[0].formula, "wageningen");
}

TEST(MmgEstimates, ParticularsValidation) {
  std::string why;
  EXPECT_TRUE(Kvlcc2().IsValid(&why)) << why;
  MmgParticulars p = Kvlcc2();
  p.B = -1.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_EQ(why, "B must be positive");
  p = Kvlcc2();
  p.D_P = 0.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_EQ(why, "D_P must be positive");
  p = Kvlcc2();
  p.blades = 8;
  EXPECT_FALSE(p.IsValid(&why));
  p = Kvlcc2();
  p.C_B = 1.2;
  EXPECT_FALSE(p.IsValid(nullptr));
}

// The slender-body limit that anchors Kijima's linear terms: for a flat plate (B -> 0, C_B B/L
// -> 0) Y'v -> -pi k/2 = -pi d/L, Jones' low-aspect-ratio wing of span 2d in the L d normalisation.
TEST(MmgEstimates, ThinHullLimitIsJonesSlenderWing) {
  MmgParticulars plate;
  plate.L = 100.0;
  plate.B = 1e-6;
  plate.T = 5.0;
  plate.C_B = 0.7;
  EXPECT_NEAR(Value(EstimateMmgHull(plate), "Yv"), -kPi * 5.0 / 100.0, 1e-8);
}

}  // namespace
}  // namespace shipfit
