// Integrators tested by their properties: exactness on polynomials, observed order of
// convergence, tolerance proportionality and dense-output accuracy.
#include "shipfit/integrators/integrator.h"

#include <cmath>

#include <gtest/gtest.h>

namespace shipfit {
namespace {

using Vec2 = Eigen::Matrix<double, 2, 1>;
using Vec1 = Eigen::Matrix<double, 1, 1>;

// Harmonic oscillator x'' = -x: exact solution (cos t, -sin t).
struct Oscillator {
  void operator()(double, const Vec2& x, Vec2* f) const { *f << x[1], -x[0]; }
};
// x' = 4 t^3 + 3 t^2: a cubic-plus-quartic quadrature.
struct Cubic {
  void operator()(double t, const Vec1&, Vec1* f) const { (*f)[0] = 3.0 * t * t; }
};

template <typename S, int N>
Eigen::Matrix<double, N, 1> Integrate(IntegratorOptions options, const S& system, const Eigen::Matrix<double, N, 1>& x0,
                                double t_end, long* steps = nullptr) {
  Eigen::Matrix<double, N, 1> scale = Eigen::Matrix<double, N, 1>::Ones();
  Integrator<N, S> integ(options, system, scale);
  integ.Reset(0.0, x0);
  while (integ.t() < t_end) {
    if (!integ.Step(t_end)) ADD_FAILURE() << "integration stopped";
  }
  if (steps != nullptr) *steps = integ.statistics().steps;
  return integ.x();
}

// Fixed steps of h for every method (adaptive ones pinned by max_step and a loose tolerance).
IntegratorOptions FixedStep(IntegratorType type, double h) {
  IntegratorOptions o;
  o.type = type;
  o.step = h;
  o.initial_step = h;
  o.max_step = h;
  o.tolerance = 0.5;
  return o;
}

TEST(Integrator, ExactOnCubicQuadrature) {
  const Oscillator unused;
  (void)unused;
  for (IntegratorType type : {IntegratorType::kRk4, IntegratorType::kCashKarp, IntegratorType::kDormandPrince}) {
    const Vec1 x = Integrate<Cubic, 1>(FixedStep(type, 0.5), Cubic(), Vec1::Zero(), 3.0);
    EXPECT_NEAR(x[0], 27.0, 1e-12) << EnumToString(kIntegratorTypeTable, type);
  }
}

double ObservedOrder(IntegratorType type, double h) {
  const Vec2 x0(1.0, 0.0);
  const double t_end = 10.0;
  const Vec2 exact(std::cos(t_end), -std::sin(t_end));
  const double e1 = (Integrate<Oscillator, 2>(FixedStep(type, h), Oscillator(), x0, t_end) - exact).norm();
  const double e2 = (Integrate<Oscillator, 2>(FixedStep(type, h / 2), Oscillator(), x0, t_end) - exact).norm();
  return std::log2(e1 / e2);
}

TEST(Integrator, Rk4ConvergesAtFourthOrder) { EXPECT_NEAR(ObservedOrder(IntegratorType::kRk4, 0.1), 4.0, 0.1); }
TEST(Integrator, CashKarpConvergesAtFifthOrder) {
  EXPECT_NEAR(ObservedOrder(IntegratorType::kCashKarp, 0.2), 5.0, 0.2);
}
TEST(Integrator, DormandPrinceConvergesAtFifthOrder) {
  EXPECT_NEAR(ObservedOrder(IntegratorType::kDormandPrince, 0.2), 5.0, 0.2);
}

TEST(Integrator, AdaptiveErrorFollowsTheTolerance) {
  const Vec2 x0(1.0, 0.0);
  const Vec2 exact(std::cos(20.0), -std::sin(20.0));
  for (IntegratorType type : {IntegratorType::kCashKarp, IntegratorType::kDormandPrince}) {
    double previous_error = 1.0;
    long previous_steps = 0;
    for (double tol : {1e-4, 1e-7, 1e-10}) {
      IntegratorOptions o;
      o.type = type;
      o.tolerance = tol;
      long steps = 0;
      const double err = (Integrate<Oscillator, 2>(o, Oscillator(), x0, 20.0, &steps) - exact).norm();
      EXPECT_LT(err, 200.0 * tol) << "tol " << tol;
      EXPECT_LT(err, previous_error);
      EXPECT_GT(steps, previous_steps);
      previous_error = err;
      previous_steps = steps;
    }
  }
}

TEST(Integrator, DenseOutputIsAccurateInsideTheStep) {
  for (IntegratorType type : {IntegratorType::kRk4, IntegratorType::kCashKarp, IntegratorType::kDormandPrince}) {
    const Oscillator osc;
    Integrator<2, Oscillator> integ(FixedStep(type, 0.2), osc, Vec2::Ones());
    integ.Reset(0.0, Vec2(1.0, 0.0));
    double worst = 0.0;
    for (int k = 0; k < 20; ++k) {
      integ.Step(100.0);
      EXPECT_NEAR((integ.Interpolate(integ.t()) - integ.x()).norm(), 0.0, 1e-14);
      EXPECT_NEAR((integ.Interpolate(integ.t_prev()) - integ.x_prev()).norm(), 0.0, 1e-14);
      for (double theta : {0.25, 0.5, 0.75}) {
        const double t = integ.t_prev() + theta * 0.2;
        worst = std::max(worst, (integ.Interpolate(t) - Vec2(std::cos(t), -std::sin(t))).norm());
      }
    }
    // Includes the global error of 20 steps. Cubic Hermite is O(h^4) locally; Dormand-Prince's
    // 4th-order extension on a 5th-order solution is better.
    EXPECT_LT(worst, type == IntegratorType::kDormandPrince ? 2e-6 : 1e-4) << EnumToString(kIntegratorTypeTable, type);
  }
}

TEST(Integrator, StepsEndExactlyAtTheLimit) {
  const Oscillator osc;
  IntegratorOptions o;
  Integrator<2, Oscillator> integ(o, osc, Vec2::Ones());
  integ.Reset(0.0, Vec2(1.0, 0.0));
  while (integ.t() < 3.3) integ.Step(3.3);
  EXPECT_EQ(integ.t(), 3.3);
}

TEST(IntegratorOptions, RejectsBadSettings) {
  IntegratorOptions o;
  std::string why;
  o.type = IntegratorType::kRk4;
  o.step = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  o.type = IntegratorType::kDormandPrince;
  o.tolerance = -1.0;
  EXPECT_FALSE(o.IsValid(&why));
}

// Steps of an adaptive run of the oscillator over 20 s at tolerance 1e-7 (and the rejections).
long OscillatorSteps(IntegratorOptions options, long* rejected = nullptr) {
  const Oscillator osc;
  Integrator<2, Oscillator> integ(options, osc, Vec2::Ones());
  integ.Reset(0.0, Vec2(1.0, 0.0));
  while (integ.t() < 20.0) {
    if (!integ.Step(20.0)) {
      ADD_FAILURE() << "integration stopped";
      break;
    }
  }
  if (rejected != nullptr) *rejected = integ.statistics().rejected;
  return integ.statistics().steps;
}

IntegratorOptions Adaptive(IntegratorType type) {
  IntegratorOptions o;
  o.type = type;
  o.tolerance = 1e-7;
  return o;
}

TEST(StepControl, DefaultPolicyKeepsTheStepCountsOfTheFixedConstants) {
  // The counts of the stepper before the policy was a struct (0.9 err^(-1/5) in [0.2, 5]).
  long rejected = -1;
  EXPECT_EQ(OscillatorSteps(Adaptive(IntegratorType::kDormandPrince), &rejected), 118);
  EXPECT_EQ(rejected, 0);
  EXPECT_EQ(OscillatorSteps(Adaptive(IntegratorType::kCashKarp), &rejected), 92);
  EXPECT_EQ(rejected, 0);
  const StepControl control;
  EXPECT_EQ(control.safety, 0.9);
  EXPECT_EQ(control.min_factor, 0.2);
  EXPECT_EQ(control.max_factor, 5.0);
  EXPECT_EQ(control.exponent, 0.2);
}

TEST(StepControl, ASmallerMaxStepGivesMoreSteps) {
  IntegratorOptions o = Adaptive(IntegratorType::kDormandPrince);
  const long free_steps = OscillatorSteps(o);
  o.max_step = 0.1;
  const long capped = OscillatorSteps(o);
  EXPECT_GT(capped, free_steps);
  EXPECT_GE(capped, 200);  // 20 s in steps of at most 0.1 s
}

TEST(StepControl, ALowerSafetyFactorGivesMoreSteps) {
  IntegratorOptions o = Adaptive(IntegratorType::kDormandPrince);
  const long default_steps = OscillatorSteps(o);
  o.step_control.safety = 0.5;
  const long cautious = OscillatorSteps(o);
  EXPECT_GT(cautious, default_steps);
  // Steps end at err ~ (0.5 / 0.9)^5 of the tolerance, so h shrinks by ~0.5 / 0.9.
  EXPECT_GT(static_cast<double>(cautious), 1.5 * static_cast<double>(default_steps));
}

TEST(StepControl, ATighterGrowthBoundStillMeetsTheTolerance) {
  IntegratorOptions o = Adaptive(IntegratorType::kDormandPrince);
  o.step_control.max_factor = 1.5;
  const Vec2 exact(std::cos(20.0), -std::sin(20.0));
  const Vec2 x = Integrate<Oscillator, 2>(o, Oscillator(), Vec2(1.0, 0.0), 20.0);
  EXPECT_LT((x - exact).norm(), 1e-5);
}

TEST(StepControl, BadPoliciesAreRejected) {
  std::string why;
  for (auto bad : {+[](StepControl* c) { c->safety = 0.0; }, +[](StepControl* c) { c->safety = 1.5; },
                   +[](StepControl* c) { c->min_factor = 0.0; }, +[](StepControl* c) { c->max_factor = 0.5; },
                   +[](StepControl* c) { c->exponent = 0.0; }, +[](StepControl* c) { c->min_relative_step = 0.0; }}) {
    IntegratorOptions o;
    bad(&o.step_control);
    EXPECT_FALSE(o.IsValid(&why));
    EXPECT_EQ(why.rfind("step_control.", 0), 0u) << why;
    o.type = IntegratorType::kRk4;  // fixed steps do not use the policy
    EXPECT_TRUE(o.IsValid(&why)) << why;
  }
  EXPECT_TRUE(IntegratorOptions().IsValid(&why));
}

}  // namespace
}  // namespace shipfit
