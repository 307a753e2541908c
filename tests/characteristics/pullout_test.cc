#include "shipfit/characteristics/pullout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {
namespace {

// An exact exponential: the log-linear fit returns its time constant up to rounding.
constexpr double kFitTol = 1e-6;  // [s]
// The residual window still holds the exponential tail, exp(-(t_end - 60 - t_r) / T) ~ 1e-10.
constexpr double kResidualTol = 1e-10;  // [rad/s]

// Steady r0 until the release, then r = r_res + (r0 - r_res) exp(-(t - t_r) / T); psi integrated
// analytically.
Trajectory MakePullOut(double r0, double r_res, double time_constant, double release, double t_end, double dt) {
  Trajectory traj;
  for (double t = 0.0; t <= t_end + 1e-9; t += dt) {
    const double s = t - release;
    double r, psi;
    if (s < 0.0) {
      r = r0;
      psi = r0 * t;
    } else {
      const double decay = std::exp(-s / time_constant);
      r = r_res + (r0 - r_res) * decay;
      psi = r0 * release + r_res * s + (r0 - r_res) * time_constant * (1.0 - decay);
    }
    traj.t.push_back(t);
    traj[Channel::kR].push_back(r);
    traj[Channel::kPsi].push_back(psi);
  }
  return traj;
}

PullOutCharacteristics Compute(const Trajectory& traj, double release) {
  PullOutInput input;
  input.release_time = release;
  PullOutCharacteristics result;
  ComputePullOut(traj, input, PullOutOptions{}, &result);
  return result;
}

TEST(PullOut, StableShipDecaysToZeroWithTheGivenTimeConstant) {
  const double r0 = DegToRad(0.6);
  const PullOutCharacteristics r = Compute(MakePullOut(r0, 0.0, 25.0, 100.0, 700.0, 0.5), 100.0);
  EXPECT_NEAR(r.initial_yaw_rate, r0, 1e-15);
  ASSERT_TRUE(r.residual_yaw_rate && r.time_constant && r.fit_r_squared);
  EXPECT_NEAR(*r.residual_yaw_rate, 0.0, kResidualTol);
  EXPECT_NEAR(*r.time_constant, 25.0, kFitTol);
  EXPECT_NEAR(*r.fit_r_squared, 1.0, 1e-12);
  EXPECT_GE(r.fit_points, 3);
  // The fit spans the excess from 0.9 to 0.1 of its initial value.
  ASSERT_TRUE(r.fit_start && r.fit_end);
  EXPECT_NEAR(*r.fit_start, -25.0 * std::log(0.9), 0.5);
  EXPECT_NEAR(*r.fit_end, -25.0 * std::log(0.1), 0.5);
}

TEST(PullOut, UnstableShipKeepsAResidualYawRate) {
  const double r0 = DegToRad(-0.8), r_res = DegToRad(-0.15);
  const PullOutCharacteristics r = Compute(MakePullOut(r0, r_res, 30.0, 200.0, 900.0, 1.0), 200.0);
  ASSERT_TRUE(r.residual_yaw_rate && r.residual_ratio && r.time_constant && r.residual_yaw_rate_std);
  EXPECT_NEAR(*r.residual_yaw_rate, r_res, kResidualTol);
  EXPECT_NEAR(*r.residual_ratio, 0.15 / 0.8, 1e-9);
  EXPECT_NEAR(*r.time_constant, 30.0, kFitTol);
  EXPECT_LT(*r.residual_yaw_rate_std, kResidualTol);
  const Json j = ToJson(r);
  EXPECT_NEAR(j["residual_yaw_rate_degps"].AsNumber(), -0.15, 1e-9);
  EXPECT_NEAR(j["time_constant_s"].AsNumber(), 30.0, kFitTol);
}

TEST(PullOut, YawRateFromHeadingWhenRIsMissing) {
  Trajectory traj = MakePullOut(DegToRad(0.6), 0.0, 25.0, 100.0, 700.0, 0.5);
  traj[Channel::kR].clear();
  const PullOutCharacteristics r = Compute(traj, 100.0);
  EXPECT_TRUE(r.yaw_rate_from_heading);
  ASSERT_TRUE(r.time_constant);
  EXPECT_NEAR(*r.time_constant, 25.0, 0.01);  // central differences: O(dt^2 / T^2)
}

TEST(PullOut, ShortRecordHasNoResidual) {
  const PullOutCharacteristics r = Compute(MakePullOut(DegToRad(0.6), 0.0, 25.0, 100.0, 140.0, 0.5), 100.0);
  EXPECT_FALSE(r.residual_yaw_rate);
  EXPECT_FALSE(r.notes.empty());
  EXPECT_TRUE(ToJson(r)["residual_yaw_rate_degps"].IsNull());
}

TEST(PullOut, BadInputIsAnInputError) {
  const Trajectory traj = MakePullOut(DegToRad(0.6), 0.0, 25.0, 100.0, 700.0, 0.5);
  EXPECT_THROW(Compute(traj, 800.0), InputError);
  Trajectory empty = traj;
  empty[Channel::kR].clear();
  empty[Channel::kPsi].clear();
  EXPECT_THROW(Compute(empty, 100.0), InputError);
  PullOutOptions bad;
  bad.fit_lower_fraction = 0.95;
  PullOutCharacteristics result;
  EXPECT_THROW(ComputePullOut(traj, PullOutInput{100.0}, bad, &result), InputError);
}

}  // namespace
}  // namespace shipfit
