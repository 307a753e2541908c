#include "shipfit/characteristics/crossings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shipfit/core/angles.h"

namespace shipfit {
namespace {

// Cubic Hermite reproduces cubics: only rounding remains.
constexpr double kExactTol = 1e-11;

double Cubic(double t) { return t * t * t - 2.0 * t * t + 0.5 * t + 1.0; }
double CubicSlope(double t) { return 3.0 * t * t - 4.0 * t + 0.5; }

PiecewiseSignal SampledCubic(double t0, double t1, double dt) {
  std::vector<double> t, v, s;
  for (double ti = t0; ti <= t1 + 1e-12; ti += dt) {
    t.push_back(ti);
    v.push_back(Cubic(ti));
    s.push_back(CubicSlope(ti));
  }
  return PiecewiseSignal(t, v, s);
}

TEST(PiecewiseSignal, LinearCrossingIsInterpolatedNotFirstSamplePast) {
  const PiecewiseSignal g({0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, 3.0, 4.0});
  ASSERT_TRUE(g.FindUpCrossing(2.0, 0.0));
  EXPECT_DOUBLE_EQ(*g.FindUpCrossing(2.0, 0.0), 1.5);
  // A threshold equal to a sample is crossed in the interval that ends on it.
  EXPECT_DOUBLE_EQ(*g.FindUpCrossing(3.0, 0.0), 2.0);
  // From inside an interval, the partial interval counts.
  EXPECT_DOUBLE_EQ(*g.FindUpCrossing(2.0, 1.25), 1.5);
  EXPECT_FALSE(g.FindUpCrossing(5.0, 0.0));
  // Starting above the threshold: the signal has to come from below first.
  EXPECT_FALSE(g.FindUpCrossing(2.0, 1.75));
}

TEST(PiecewiseSignal, HermiteIsExactOnACubic) {
  const PiecewiseSignal f = SampledCubic(1.2, 4.2, 0.5);
  ASSERT_TRUE(f.IsHermite());
  for (double t : {1.3, 1.77, 2.5, 3.141, 4.19}) {
    EXPECT_NEAR(f.Value(t), Cubic(t), kExactTol) << t;
    EXPECT_NEAR(f.Derivative(t), CubicSlope(t), kExactTol) << t;
  }
  const std::optional<double> t_cross = f.FindUpCrossing(Cubic(2.37), 1.2);
  ASSERT_TRUE(t_cross);
  EXPECT_NEAR(*t_cross, 2.37, kExactTol);
  // The exact integral of the cubic over a window that cuts intervals.
  const auto integral = [](double t) { return t * t * t * t / 4 - 2 * t * t * t / 3 + 0.25 * t * t + t; };
  EXPECT_NEAR(f.Mean(1.33, 3.91), (integral(3.91) - integral(1.33)) / (3.91 - 1.33), kExactTol);
}

TEST(PiecewiseSignal, PeakOfAQuadraticIsExactWithSlopesAndWithParabola) {
  // g = 5 - 0.3 (t - 2.37)^2, sampled at 1 s.
  std::vector<double> t, v, s;
  for (int k = 0; k <= 6; ++k) {
    t.push_back(k);
    v.push_back(5.0 - 0.3 * (k - 2.37) * (k - 2.37));
    s.push_back(-0.6 * (k - 2.37));
  }
  const std::optional<Extremum> hermite = PiecewiseSignal(t, v, s).FindMaximum(0.5, 5.5);
  ASSERT_TRUE(hermite);
  EXPECT_EQ(hermite->method, ExtremumMethod::kSlopeZero);
  EXPECT_NEAR(hermite->time, 2.37, kExactTol);
  EXPECT_NEAR(hermite->value, 5.0, kExactTol);
  const std::optional<Extremum> parabola = PiecewiseSignal(t, v).FindMaximum(0.5, 5.5);
  ASSERT_TRUE(parabola);
  EXPECT_EQ(parabola->method, ExtremumMethod::kParabola);
  EXPECT_NEAR(parabola->time, 2.37, kExactTol);
  EXPECT_NEAR(parabola->value, 5.0, kExactTol);
}

TEST(PiecewiseSignal, NoPeakWhileStillRisingAtTheEndOfTheRecord) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0};
  const std::vector<double> v = {0.0, 1.0, 1.8, 2.4};
  EXPECT_FALSE(PiecewiseSignal(t, v).FindMaximum(0.0, 3.0));
  EXPECT_FALSE(PiecewiseSignal(t, v, {1.0, 0.9, 0.7, 0.5}).FindMaximum(0.0, 3.0));
  // A window without samples has no peak either.
  EXPECT_FALSE(PiecewiseSignal(t, v).FindMaximum(1.2, 1.8));
}

TEST(PiecewiseSignal, ScaledNegatesValuesAndSlopes) {
  const PiecewiseSignal f = SampledCubic(1.2, 4.2, 0.5).Scaled(-1.0);
  EXPECT_NEAR(f.Value(2.2), -Cubic(2.2), kExactTol);
  EXPECT_NEAR(f.Derivative(2.2), -CubicSlope(2.2), kExactTol);
}

TEST(ArcLength, StraightLineIsExactAndHermiteCircleIsNearlySo) {
  const PiecewiseSignal x({0.0, 1.0, 2.0}, {0.0, 3.0, 6.0});
  const PiecewiseSignal y({0.0, 1.0, 2.0}, {0.0, 4.0, 8.0});
  EXPECT_NEAR(ArcLength(x, y, 0.25, 1.75), 7.5, kExactTol);

  // Radius 500 m at 5 m/s sampled at 1 s: the Hermite track is within 1e-8 m of the circle.
  const double radius = 500.0, omega = 0.01;
  std::vector<double> t, xs, ys, xd, yd;
  for (int k = 0; k <= 40; ++k) {
    t.push_back(k);
    xs.push_back(radius * std::sin(omega * k));
    ys.push_back(radius * (1.0 - std::cos(omega * k)));
    xd.push_back(radius * omega * std::cos(omega * k));
    yd.push_back(radius * omega * std::sin(omega * k));
  }
  const PiecewiseSignal cx(t, xs, xd), cy(t, ys, yd);
  EXPECT_NEAR(ArcLength(cx, cy, 0.0, 17.4532925), radius * omega * 17.4532925, 1e-6);
}

}  // namespace
}  // namespace shipfit
