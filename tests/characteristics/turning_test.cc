#include "shipfit/characteristics/turning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {
namespace {

// standards.md T9: Hermite interpolation gives the circle to 1e-6 m.
constexpr double kHermiteTol = 1e-6;
// Crossing times on a heading that is linear in t: only root-finding rounding remains.
constexpr double kTimeTol = 1e-9;
// standards.md T9 tolerance for the linearly interpolated values.
constexpr double kLinearTol = 0.01;
constexpr double kLength = 160.0;

// A steady circle of radius R at speed U with zero drift (standards.md T9), optionally preceded by
// a straight approach, in any earth orientation and with the execute at any time.
struct CircleSpec {
  int side = 1;
  double radius = 500.0;      // [m]
  double speed = 5.0;         // [m/s]
  double dt = 1.0;            // [s]
  double duration = 1000.0;   // [s] after the execute
  double approach = 0.0;      // [s] straight run before the execute
  double execute_time = 0.0;  // [s]
  double psi0 = 0.0;          // [rad]
  double x0 = 0.0, y0 = 0.0;  // [m] midship at the execute
  bool velocities = true;     // u, v, r channels
  bool rudder = true;         // delta channel
};

Trajectory MakeCircle(const CircleSpec& c) {
  Trajectory traj;
  const double omega = c.speed / c.radius;
  const int n = static_cast<int>(std::floor((c.approach + c.duration) / c.dt + 1e-9)) + 1;
  for (Channel ch :
       {Channel::kX, Channel::kY, Channel::kPsi, Channel::kU, Channel::kV, Channel::kR, Channel::kDelta}) {
    if (!c.velocities && (ch == Channel::kU || ch == Channel::kV || ch == Channel::kR)) continue;
    if (!c.rudder && ch == Channel::kDelta) continue;
    traj[ch].resize(n);
  }
  traj.t.resize(n);
  for (int k = 0; k < n; ++k) {
    const double t = c.execute_time - c.approach + k * c.dt;
    const double tau = t - c.execute_time;
    double xi, eta, dpsi, r;
    if (tau < 0.0) {
      xi = c.speed * tau;
      eta = 0.0;
      dpsi = 0.0;
      r = 0.0;
    } else {
      const double theta = omega * tau;
      xi = c.radius * std::sin(theta);
      eta = c.side * c.radius * (1.0 - std::cos(theta));
      dpsi = c.side * theta;
      r = c.side * omega;
    }
    traj.t[k] = t;
    traj[Channel::kX][k] = c.x0 + std::cos(c.psi0) * xi - std::sin(c.psi0) * eta;
    traj[Channel::kY][k] = c.y0 + std::sin(c.psi0) * xi + std::cos(c.psi0) * eta;
    traj[Channel::kPsi][k] = c.psi0 + dpsi;
    if (c.velocities) {
      traj[Channel::kU][k] = c.speed;
      traj[Channel::kV][k] = 0.0;
      traj[Channel::kR][k] = r;
    }
    if (c.rudder) traj[Channel::kDelta][k] = tau < 0.0 ? 0.0 : c.side * DegToRad(35.0);
  }
  return traj;
}

TurningInput Input(int side) {
  TurningInput input;
  input.side = side;
  input.length = kLength;
  input.approach_speed = 5.0;
  input.rudder_deg = 35.0;
  return input;
}

TurningCharacteristics Compute(const Trajectory& traj, const TurningInput& input,
                               const TurningOptions& options = TurningOptions{}) {
  TurningCharacteristics result;
  ComputeTurning(traj, input, options, &result);
  return result;
}

void ExpectExactCircle(const TurningCharacteristics& r) {
  ASSERT_TRUE(r.t90 && r.t180 && r.advance && r.transfer && r.tactical_diameter);
  EXPECT_NEAR(*r.t90, 157.07963267948966, kTimeTol);
  EXPECT_NEAR(*r.t180, 314.15926535897932, kTimeTol);
  EXPECT_NEAR(*r.advance, 500.0, kHermiteTol);
  EXPECT_NEAR(*r.transfer, 500.0, kHermiteTol);
  EXPECT_NEAR(*r.tactical_diameter, 1000.0, kHermiteTol);
  ASSERT_TRUE(r.max_advance && r.max_transfer);
  EXPECT_NEAR(*r.max_advance, 500.0, kHermiteTol);
  EXPECT_NEAR(*r.max_transfer, 1000.0, kHermiteTol);
  ASSERT_TRUE(r.steady_turning_diameter && r.steady_turning_diameter_fit);
  EXPECT_NEAR(*r.steady_turning_diameter, 1000.0, kHermiteTol);
  EXPECT_NEAR(*r.steady_turning_diameter_fit, 1000.0, kHermiteTol);
  ASSERT_TRUE(r.steady_speed_ratio && r.steady_drift);
  EXPECT_NEAR(*r.steady_speed_ratio, 1.0, 1e-12);
  EXPECT_NEAR(*r.steady_drift, 0.0, 1e-12);
  EXPECT_FALSE(r.steady_window_fallback);
}

TEST(Turning, T9SyntheticCircleStarboardWithHermiteInterpolation) {
  const TurningCharacteristics r = Compute(MakeCircle(CircleSpec{}), Input(+1));
  ExpectExactCircle(r);
  EXPECT_TRUE(r.rudder_side_checked);
  ASSERT_TRUE(r.steady_window_start && r.steady_window_end);
  EXPECT_NEAR(*r.steady_window_start, 2.0 * kPi / 0.01, kTimeTol);
  EXPECT_NEAR(*r.steady_window_end, 3.0 * kPi / 0.01, kTimeTol);
  // IMO with L = 160 m: advance 500 <= 720 passes, tactical diameter 1000 > 800 fails.
  ASSERT_EQ(r.imo.size(), 2u);
  EXPECT_EQ(r.imo[0].key, "advance");
  EXPECT_TRUE(r.imo[0].pass);
  EXPECT_NEAR(r.imo[0].margin, 220.0, kHermiteTol);
  EXPECT_EQ(r.imo[1].key, "tactical_diameter");
  EXPECT_FALSE(r.imo[1].pass);
  EXPECT_NEAR(r.imo[1].margin, -200.0, kHermiteTol);
}

TEST(Turning, T9PortMirrorGivesTheSamePositiveNumbers) {
  CircleSpec spec;
  spec.side = -1;
  const TurningCharacteristics r = Compute(MakeCircle(spec), Input(-1));
  ExpectExactCircle(r);
  EXPECT_EQ(r.frame.side, -1);
}

TEST(Turning, T9LinearInterpolationWithoutVelocities) {
  CircleSpec spec;
  spec.velocities = false;
  const TurningCharacteristics r = Compute(MakeCircle(spec), Input(+1));
  ASSERT_TRUE(r.t90 && r.t180 && r.advance && r.tactical_diameter);
  // The heading is linear in t, so linear interpolation still gives T90 exactly.
  EXPECT_NEAR(*r.t90, 157.07963267948966, kTimeTol);
  EXPECT_NEAR(*r.advance, 499.9982, kLinearTol);
  EXPECT_NEAR(*r.tactical_diameter, 999.9967, kLinearTol);
  EXPECT_NEAR(*r.advance, 499.99816772901556, 1e-9);  // the chord value itself
  ASSERT_TRUE(r.steady_turning_diameter);
  EXPECT_NEAR(*r.steady_turning_diameter, 1000.0, 0.01);  // 2 V_s / |r_s| from the track and heading
  EXPECT_FALSE(r.steady_drift);                           // needs u, v
}

TEST(Turning, FrameFollowsApproachHeadingOriginAndExecuteTime) {
  CircleSpec spec;
  spec.psi0 = 1.1;
  spec.x0 = 1234.5;
  spec.y0 = -678.9;
  spec.execute_time = 30.0;
  spec.approach = 40.0;
  TurningInput input = Input(+1);
  input.execute_time = 30.0;
  const TurningCharacteristics r = Compute(MakeCircle(spec), input);
  ExpectExactCircle(r);
  EXPECT_DOUBLE_EQ(r.frame.execute_time, 30.0);
  EXPECT_NEAR(r.frame.psi0, 1.1, 1e-15);
  EXPECT_NEAR(r.frame.x_origin, 1234.5, 1e-9);
  EXPECT_NEAR(r.frame.y_origin, -678.9, 1e-9);
}

TEST(Turning, ApproachWindowGivesTheMeanApproachHeading) {
  CircleSpec spec;
  spec.psi0 = -0.4;
  spec.approach = 60.0;
  spec.velocities = false;  // measured-style record: positions and heading only
  TurningOptions options;
  options.frame.approach_window = 30.0;
  TurningInput input = Input(+1);
  input.execute_time = 0.0;
  const TurningCharacteristics r = Compute(MakeCircle(spec), input, options);
  EXPECT_NEAR(r.frame.psi0, -0.4, 1e-14);
  EXPECT_DOUBLE_EQ(r.frame.approach_window_used, 30.0);
  ASSERT_TRUE(r.advance);
  EXPECT_NEAR(*r.advance, 499.9982, kLinearTol);
}

TEST(Turning, RecordTooShortReportsNotReachedNotZero) {
  CircleSpec spec;
  spec.duration = 250.0;  // 143 deg
  const TurningCharacteristics r = Compute(MakeCircle(spec), Input(+1));
  ASSERT_TRUE(r.t90 && r.advance);
  EXPECT_NEAR(*r.advance, 500.0, kHermiteTol);
  EXPECT_FALSE(r.t180);
  EXPECT_FALSE(r.tactical_diameter);
  EXPECT_FALSE(r.steady_turning_diameter);
  EXPECT_FALSE(r.steady_turning_diameter_fit);
  EXPECT_FALSE(r.max_transfer);  // s*eta still grows at the end
  ASSERT_TRUE(r.max_advance);
  EXPECT_NEAR(*r.max_advance, 500.0, kHermiteTol);
  EXPECT_FALSE(r.notes.empty());
  EXPECT_FALSE(r.imo[1].evaluated);

  const Json j = ToJson(r);
  for (const char* key : {"tactical_diameter_m", "t180_s", "tactical_diameter_L", "steady_turning_diameter_m",
                          "steady_turning_diameter_L", "max_transfer_m", "max_transfer_L"}) {
    EXPECT_TRUE(j.Has(key)) << key;
    EXPECT_TRUE(j[key].IsNull()) << key;
  }
  EXPECT_TRUE(j["imo"]["tactical_diameter"]["pass"].IsNull());
  EXPECT_NEAR(j["advance_m"].AsNumber(), 500.0, kHermiteTol);
}

TEST(Turning, ShortRecordUsesTheLastHalfTurnAsSteadyWindow) {
  CircleSpec spec;
  spec.duration = 800.0;  // 458 deg: [360, 540] not reached, [278, 458] used
  const TurningCharacteristics r = Compute(MakeCircle(spec), Input(+1));
  EXPECT_TRUE(r.steady_window_fallback);
  ASSERT_TRUE(r.steady_window_start_heading && r.steady_window_end_heading);
  EXPECT_NEAR(RadToDeg(*r.steady_window_end_heading), RadToDeg(8.0), 1e-9);
  EXPECT_NEAR(RadToDeg(*r.steady_window_end_heading - *r.steady_window_start_heading), 180.0, 1e-9);
  ASSERT_TRUE(r.steady_turning_diameter && r.steady_turning_diameter_fit);
  EXPECT_NEAR(*r.steady_turning_diameter, 1000.0, kHermiteTol);
  EXPECT_NEAR(*r.steady_turning_diameter_fit, 1000.0, kHermiteTol);
}

TEST(Turning, RecordBelowThreeHundredSixtyDegreesHasNoSteadyWindow) {
  CircleSpec spec;
  spec.duration = 600.0;  // 344 deg: the last 180 deg would start at 164 deg < 180 deg
  const TurningCharacteristics r = Compute(MakeCircle(spec), Input(+1));
  EXPECT_FALSE(r.steady_turning_diameter);
  EXPECT_FALSE(r.steady_speed_ratio);
  ASSERT_TRUE(r.tactical_diameter);
  EXPECT_NEAR(*r.tactical_diameter, 1000.0, kHermiteTol);
}

TEST(Turning, JsonHasEveryContractKey) {
  const Json j = ToJson(Compute(MakeCircle(CircleSpec{}), Input(+1)));
  for (const char* key :
       {"advance_m", "transfer_m", "tactical_diameter_m", "t90_s", "t180_s", "steady_turning_diameter_m",
        "steady_turning_diameter_fit_m", "steady_speed_ratio", "steady_drift_deg", "max_advance_m",
        "max_transfer_m", "advance_L", "transfer_L", "tactical_diameter_L", "steady_turning_diameter_L",
        "max_advance_L", "max_transfer_L", "imo"}) {
    EXPECT_TRUE(j.Has(key)) << key;
  }
  EXPECT_NEAR(j["tactical_diameter_L"].AsNumber(), 1000.0 / kLength, 1e-8);
  EXPECT_NEAR(j["t90_s"].AsNumber(), 157.07963267948966, kTimeTol);
  for (const char* key : {"advance", "tactical_diameter"}) {
    const Json& c = j["imo"][key];
    ASSERT_EQ(c.type(), Json::Type::kObject) << key;
    for (const char* field : {"value", "limit", "pass", "margin"}) EXPECT_TRUE(c.Has(field)) << key << field;
  }
  EXPECT_EQ(j["imo"]["advance"]["pass"].type(), Json::Type::kBool);
  // The dump parses back.
  const Json back = Json::Parse(j.Dump(), "turning");
  EXPECT_NEAR(back["advance_m"].AsNumber(), 500.0, 1e-6);
}

TEST(Turning, RudderSignMismatchIsAnInputError) {
  // Starboard data (delta > 0, psi increasing) declared as a port turn.
  const Trajectory traj = MakeCircle(CircleSpec{});
  try {
    Compute(traj, Input(-1));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rudder"), std::string::npos) << e.what();
  }
  // Without a rudder channel the side is taken on trust, and the note says so.
  CircleSpec spec;
  spec.rudder = false;
  const TurningCharacteristics r = Compute(MakeCircle(spec), Input(+1));
  EXPECT_FALSE(r.rudder_side_checked);
}

TEST(Turning, BadInputIsAnInputError) {
  Trajectory no_psi = MakeCircle(CircleSpec{});
  no_psi[Channel::kPsi].clear();
  EXPECT_THROW(Compute(no_psi, Input(+1)), InputError);

  Trajectory one_sample;
  one_sample.t = {0.0};
  one_sample[Channel::kPsi] = {0.0};
  EXPECT_THROW(Compute(one_sample, Input(+1)), InputError);

  TurningInput late = Input(+1);
  late.execute_time = 5000.0;
  EXPECT_THROW(Compute(MakeCircle(CircleSpec{}), late), InputError);

  TurningInput sideways = Input(+1);
  sideways.side = 0;
  EXPECT_THROW(Compute(MakeCircle(CircleSpec{}), sideways), InputError);

  TurningInput no_length = Input(+1);
  no_length.length = 0.0;
  EXPECT_THROW(Compute(MakeCircle(CircleSpec{}), no_length), InputError);

  TurningOptions inverted;
  inverted.steady_window_end_deg = 300.0;
  EXPECT_THROW(Compute(MakeCircle(CircleSpec{}), Input(+1), inverted), InputError);
}

}  // namespace
}  // namespace shipfit
