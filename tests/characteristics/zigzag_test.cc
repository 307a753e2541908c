#include "shipfit/characteristics/zigzag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {
namespace {

// The synthetic heading is piecewise linear and quadratic, which both interpolants reproduce, so
// only rounding remains in times and overshoots.
constexpr double kExactTimeTol = 1e-9;   // [s]
constexpr double kExactAngleTol = 1e-9;  // [deg]
// Path length of the Hermite track vs. the exact (RK4-integrated) path.
constexpr double kPathTol = 1e-3;  // [m]

// A zigzag heading history g(t) = s*dpsi [deg] with exactly known peaks (standards.md T10): zero
// before the execute at t = 0, then a quadratic start, straight legs of constant yaw rate
// +-omega and quadratic caps of half-width w centred on each extremum, joined with continuous
// slope. Peaks, peak times and the +-psi_c crossings (on the straight legs) are analytic.
class SyntheticZigzag {
 public:
  SyntheticZigzag(const std::vector<double>& extrema_deg, double omega_degps, double half_width, double t_end)
      : omega_(omega_degps), w_(half_width), t_end_(t_end) {
    // Start cap: g = q0 t^2 on [0, w], slope omega at its end.
    pieces_.push_back({-1e9, 0.0, 0.0, 0.0, 0.0, 0.0});
    pieces_.push_back({0.0, w_, 0.0, omega_ / (2.0 * w_), 0.0, 0.0});
    double t_a = w_, g_a = 0.5 * omega_ * w_;
    int sigma = 1;  // direction of the next leg
    for (double p : extrema_deg) {
      const double cap_edge = p - sigma * 0.5 * omega_ * w_;
      const double t_cap = t_a + (cap_edge - g_a) / (sigma * omega_);
      pieces_.push_back({t_a, t_cap, g_a, 0.0, sigma * omega_, t_a});  // straight leg
      const double t_peak = t_cap + w_;
      peaks_.push_back(t_peak);
      pieces_.push_back({t_cap, t_peak + w_, p, -sigma * omega_ / (2.0 * w_), 0.0, t_peak});  // cap
      t_a = t_peak + w_;
      g_a = cap_edge;
      sigma = -sigma;
    }
    pieces_.push_back({t_a, 1e9, g_a, 0.0, sigma * omega_, t_a});
  }

  // g [deg] and g' [deg/s].
  double Value(double t) const {
    const Piece& p = Find(t);
    const double d = t - p.t_ref;
    return p.g0 + p.slope * d + p.q * d * d;
  }
  double Slope(double t) const {
    const Piece& p = Find(t);
    return p.slope + 2.0 * p.q * (t - p.t_ref);
  }
  const std::vector<double>& peak_times() const { return peaks_; }
  // The `which`-th time (0-based) a straight leg crosses `g_deg` rising (direction +1) or falling
  // (direction -1).
  double Crossing(double g_deg, int direction, int which) const {
    int count = 0;
    for (const Piece& p : pieces_) {
      if (p.q != 0.0 || p.slope * direction <= 0.0) continue;
      const double t = p.t_ref + (g_deg - p.g0) / p.slope;
      if (t >= p.t_from && t < p.t_to && count++ == which) return t;
    }
    ADD_FAILURE() << "no crossing of " << g_deg;
    return 0.0;
  }

  // psi = psi0 + s*g, r = s*g', u = U, v = 0; x, y integrated with RK4 at 1/100 of the sampling.
  // delta switches sign at the executes (rudder order = heading crossing).
  Trajectory Sample(int side, double psi0, double speed, double dt, const std::vector<double>& executes,
                    double rudder_deg, double t_start = -20.0) const {
    Trajectory traj;
    const int n = static_cast<int>(std::floor((t_end_ - t_start) / dt + 1e-9)) + 1;
    for (Channel c :
         {Channel::kX, Channel::kY, Channel::kPsi, Channel::kU, Channel::kV, Channel::kR, Channel::kDelta}) {
      traj[c].resize(n);
    }
    const auto psi_at = [&](double t) { return psi0 + side * DegToRad(Value(t)); };
    double x = 0.0, y = 0.0;
    const int substeps = 100;
    for (int k = 0; k < n; ++k) {
      const double t = t_start + k * dt;
      if (k > 0) {
        const double h = dt / substeps;
        for (int i = 0; i < substeps; ++i) {
          const double ti = t - dt + i * h;
          const double p1 = psi_at(ti), p2 = psi_at(ti + 0.5 * h), p3 = psi_at(ti + h);
          x += h * speed * (std::cos(p1) + 4.0 * std::cos(p2) + std::cos(p3)) / 6.0;
          y += h * speed * (std::sin(p1) + 4.0 * std::sin(p2) + std::sin(p3)) / 6.0;
        }
      }
      traj.t.push_back(t);
      traj[Channel::kX][k] = x;
      traj[Channel::kY][k] = y;
      traj[Channel::kPsi][k] = psi_at(t);
      traj[Channel::kU][k] = speed;
      traj[Channel::kV][k] = 0.0;
      traj[Channel::kR][k] = side * DegToRad(Slope(t));
      int legs = 0;
      for (double te : executes) legs += t >= te;
      traj[Channel::kDelta][k] = legs == 0 ? 0.0 : side * (legs % 2 == 1 ? 1.0 : -1.0) * DegToRad(rudder_deg);
    }
    return traj;
  }

 private:
  struct Piece {
    double t_from, t_to;
    double g0;     // value at t_ref
    double q;      // quadratic coefficient [deg/s^2]
    double slope;  // linear coefficient [deg/s]
    double t_ref;
  };
  const Piece& Find(double t) const {
    for (const Piece& p : pieces_) {
      if (t >= p.t_from && t < p.t_to) return p;
    }
    return pieces_.back();
  }

  double omega_, w_, t_end_;
  std::vector<Piece> pieces_;
  std::vector<double> peaks_;
};

// T10: 10/10 to starboard, peaks +15.3 deg and -22.1 deg (alpha1 = 5.3, alpha2 = 12.1), then
// +17.0 and -19.0 (alpha3 = 7.0, alpha4 = 9.0); the record ends on the rising leg after the last
// peak, before a 6th execute.
constexpr double kOmega = 0.6;      // [deg/s]
constexpr double kHalfWidth = 3.7;  // [s]
const std::vector<double> kExtrema = {15.3, -22.1, 17.0, -19.0};
const std::vector<double> kAlphas = {5.3, 12.1, 7.0, 9.0};
constexpr double kLength = 160.0;
constexpr double kSpeed = 8.0;  // L/V = 20 s: limits 15 deg and 32.5 deg

ZigzagInput Input(int side, double rudder_deg = 10.0, double psi_c_deg = 10.0) {
  ZigzagInput input;
  input.side = side;
  input.rudder_deg = rudder_deg;
  input.check_heading_deg = psi_c_deg;
  input.length = kLength;
  input.approach_speed = kSpeed;
  return input;
}

std::vector<double> ExpectedExecutes(const SyntheticZigzag& z, double psi_c) {
  return {0.0, z.Crossing(psi_c, +1, 0), z.Crossing(-psi_c, -1, 0), z.Crossing(psi_c, +1, 1),
          z.Crossing(-psi_c, -1, 1)};
}

ZigzagCharacteristics Compute(const Trajectory& traj, const ZigzagInput& input) {
  ZigzagCharacteristics result;
  ComputeZigzag(traj, input, ZigzagOptions{}, &result);
  return result;
}

void ExpectT10(const ZigzagCharacteristics& r, const SyntheticZigzag& z) {
  const std::vector<double> executes = ExpectedExecutes(z, 10.0);
  ASSERT_EQ(r.execute_times.size(), executes.size());
  for (std::size_t k = 0; k < executes.size(); ++k) {
    EXPECT_NEAR(r.execute_times[k], executes[k], kExactTimeTol) << "execute " << k + 1;
  }
  ASSERT_EQ(r.overshoots.size(), kAlphas.size());
  ASSERT_EQ(r.overshoot_times.size(), kAlphas.size());
  ASSERT_EQ(r.time_to_check_yaw.size(), kAlphas.size());
  for (std::size_t k = 0; k < kAlphas.size(); ++k) {
    EXPECT_NEAR(RadToDeg(r.overshoots[k]), kAlphas[k], kExactAngleTol) << "alpha " << k + 1;
    EXPECT_NEAR(r.overshoot_times[k], z.peak_times()[k], kExactTimeTol) << "peak " << k + 1;
    EXPECT_NEAR(r.time_to_check_yaw[k], z.peak_times()[k] - executes[k + 1], kExactTimeTol);
  }
  ASSERT_TRUE(r.initial_turning_time && r.period && r.period2);
  EXPECT_NEAR(*r.initial_turning_time, executes[1], kExactTimeTol);
  EXPECT_NEAR(*r.period, executes[3] - executes[1], kExactTimeTol);
  EXPECT_NEAR(*r.period2, executes[4] - executes[2], kExactTimeTol);
}

TEST(Zigzag, T10BookkeepingWithYawRate) {
  const SyntheticZigzag z(kExtrema, kOmega, kHalfWidth, 260.0);
  const std::vector<double> executes = ExpectedExecutes(z, 10.0);
  const ZigzagCharacteristics r = Compute(z.Sample(+1, 0.3, kSpeed, 1.0, executes, 10.0), Input(+1));
  ExpectT10(r, z);
  EXPECT_TRUE(r.rudder_side_checked);
  EXPECT_NEAR(r.frame.psi0, 0.3, 1e-15);
  // Initial turning distance: constant speed, so the path length is U * t(10 deg) = U * t2.
  ASSERT_TRUE(r.initial_turning_distance && r.initial_turning_advance);
  EXPECT_NEAR(*r.initial_turning_distance, kSpeed * executes[1], kPathTol);
  EXPECT_LT(*r.initial_turning_advance, *r.initial_turning_distance);
  // IMO 10/10 at L/V = 20 s.
  ASSERT_EQ(r.imo.size(), 3u);
  EXPECT_EQ(r.imo[0].key, "first_overshoot");
  EXPECT_DOUBLE_EQ(r.imo[0].limit, 15.0);
  EXPECT_NEAR(r.imo[0].value, 5.3, kExactAngleTol);
  EXPECT_TRUE(r.imo[0].pass);
  EXPECT_EQ(r.imo[1].key, "second_overshoot");
  EXPECT_DOUBLE_EQ(r.imo[1].limit, 32.5);
  EXPECT_NEAR(r.imo[1].value, 12.1, kExactAngleTol);
  EXPECT_EQ(r.imo[2].key, "initial_turning_distance");
  EXPECT_DOUBLE_EQ(r.imo[2].limit, 400.0);
  EXPECT_TRUE(r.imo[2].pass);
}

TEST(Zigzag, T10BookkeepingWithoutYawRateUsesParabolas) {
  const SyntheticZigzag z(kExtrema, kOmega, kHalfWidth, 260.0);
  Trajectory traj = z.Sample(+1, 0.3, kSpeed, 1.0, ExpectedExecutes(z, 10.0), 10.0);
  traj[Channel::kR].clear();
  traj[Channel::kU].clear();
  traj[Channel::kV].clear();
  const ZigzagCharacteristics r = Compute(traj, Input(+1));
  ExpectT10(r, z);
  ASSERT_TRUE(r.initial_turning_distance);
  EXPECT_NEAR(*r.initial_turning_distance, kSpeed * z.Crossing(10.0, +1, 0), 0.01);  // chords
}

TEST(Zigzag, T10PortMirrorAndExecuteNotAtZero) {
  const SyntheticZigzag z(kExtrema, kOmega, kHalfWidth, 260.0);
  Trajectory traj = z.Sample(-1, -2.0, kSpeed, 0.5, ExpectedExecutes(z, 10.0), 10.0);
  for (double& t : traj.t) t += 1000.0;  // a record clock that does not start at the execute
  ZigzagInput input = Input(-1);
  input.execute_time = 1000.0;
  const ZigzagCharacteristics r = Compute(traj, input);
  ExpectT10(r, z);
  EXPECT_DOUBLE_EQ(r.frame.execute_time, 1000.0);
}

TEST(Zigzag, LastOvershootNotReachedBeforeTheYawRateChangesSign) {
  const SyntheticZigzag full(kExtrema, kOmega, kHalfWidth, 260.0);
  // End the record 1.5 s before the 4th peak: the heading still moves towards it.
  const SyntheticZigzag z(kExtrema, kOmega, kHalfWidth, full.peak_times()[3] - 1.5);
  const ZigzagCharacteristics r =
      Compute(z.Sample(+1, 0.0, kSpeed, 1.0, ExpectedExecutes(z, 10.0), 10.0), Input(+1));
  ASSERT_EQ(r.execute_times.size(), 5u);
  ASSERT_EQ(r.overshoots.size(), 3u);
  EXPECT_NEAR(RadToDeg(r.overshoots[2]), 7.0, kExactAngleTol);
  bool noted = false;
  for (const std::string& note : r.notes)
    noted = noted || note.find("overshoot 4 not reached") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Zigzag, SecondExecuteNotReached) {
  // The heading turns back at 8 deg, short of psi_c = 10 deg (and the record ends before the
  // rising leg after -8 deg reaches +10 deg).
  const SyntheticZigzag z({8.0, -8.0}, kOmega, kHalfWidth, 70.0);
  const ZigzagCharacteristics r = Compute(z.Sample(+1, 0.0, kSpeed, 1.0, {0.0}, 10.0), Input(+1));
  ASSERT_EQ(r.execute_times.size(), 1u);
  EXPECT_TRUE(r.overshoots.empty());
  EXPECT_FALSE(r.initial_turning_time);
  EXPECT_FALSE(r.period);
  EXPECT_FALSE(r.initial_turning_distance);
  const Json j = ToJson(r);
  EXPECT_TRUE(j["time_to_first_execute_s"].IsNull());
  EXPECT_EQ(j["overshoots_deg"].size(), 0u);
  EXPECT_TRUE(j["imo"]["first_overshoot"]["pass"].IsNull());
}

TEST(Zigzag, JsonHasEveryContractKey) {
  const SyntheticZigzag z(kExtrema, kOmega, kHalfWidth, 260.0);
  const std::vector<double> executes = ExpectedExecutes(z, 10.0);
  const Json j = ToJson(Compute(z.Sample(+1, 0.0, kSpeed, 1.0, executes, 10.0), Input(+1)));
  for (const char* key :
       {"overshoots_deg", "overshoot_times_s", "execute_times_s", "time_to_first_execute_s", "period_s",
        "period2_s", "time_to_check_yaw_s", "initial_turning_distance_m", "imo"}) {
    EXPECT_TRUE(j.Has(key)) << key;
  }
  ASSERT_EQ(j["overshoots_deg"].size(), 4u);
  EXPECT_NEAR(j["overshoots_deg"][0].AsNumber(), 5.3, kExactAngleTol);
  EXPECT_NEAR(j["overshoots_deg"][1].AsNumber(), 12.1, kExactAngleTol);
  EXPECT_EQ(j["execute_times_s"].size(), 5u);
  EXPECT_DOUBLE_EQ(j["execute_times_s"][0].AsNumber(), 0.0);
  EXPECT_NEAR(j["time_to_first_execute_s"].AsNumber(), executes[1], kExactTimeTol);
  EXPECT_NEAR(j["period_s"].AsNumber(), executes[3] - executes[1], kExactTimeTol);
  for (const char* key : {"first_overshoot", "second_overshoot", "initial_turning_distance"}) {
    const Json& c = j["imo"][key];
    ASSERT_EQ(c.type(), Json::Type::kObject) << key;
    EXPECT_EQ(c["pass"].type(), Json::Type::kBool) << key;
    for (const char* field : {"value", "limit", "pass", "margin"}) EXPECT_TRUE(c.Has(field)) << key << field;
  }
}

TEST(Zigzag, TwentyTwentyHasOnlyTheFirstOvershootCriterion) {
  // 20/20: peaks +32 deg and -41 deg (alpha1 = 12, alpha2 = 21).
  const SyntheticZigzag z({32.0, -41.0, 30.0}, 1.2, kHalfWidth, 200.0);
  const ZigzagCharacteristics r =
      Compute(z.Sample(+1, 0.0, kSpeed, 1.0, ExpectedExecutes(z, 20.0), 20.0), Input(+1, 20.0, 20.0));
  ASSERT_GE(r.overshoots.size(), 2u);
  EXPECT_NEAR(RadToDeg(r.overshoots[0]), 12.0, kExactAngleTol);
  EXPECT_NEAR(RadToDeg(r.overshoots[1]), 21.0, kExactAngleTol);
  ASSERT_EQ(r.imo.size(), 1u);
  EXPECT_EQ(r.imo[0].key, "first_overshoot");
  EXPECT_DOUBLE_EQ(r.imo[0].limit, 25.0);
  EXPECT_TRUE(r.imo[0].pass);
  const Json j = ToJson(r);
  EXPECT_EQ(j["imo"].size(), 1u);
  EXPECT_TRUE(j["imo"].Has("first_overshoot"));
}

TEST(Zigzag, OtherZigzagsHaveNoImoCriterion) {
  const SyntheticZigzag z({20.3, -27.0}, 1.0, kHalfWidth, 120.0);
  const ZigzagCharacteristics r = Compute(z.Sample(+1, 0.0, kSpeed, 1.0, {0.0}, 15.0), Input(+1, 15.0, 15.0));
  EXPECT_TRUE(r.imo.empty());
  ASSERT_GE(r.overshoots.size(), 1u);
  EXPECT_NEAR(RadToDeg(r.overshoots[0]), 5.3, kExactAngleTol);
  const Json j = ToJson(r);
  EXPECT_EQ(j["imo"].type(), Json::Type::kObject);
  EXPECT_EQ(j["imo"].size(), 0u);
}

TEST(Zigzag, RudderSignMismatchIsAnInputError) {
  const SyntheticZigzag z(kExtrema, kOmega, kHalfWidth, 260.0);
  const Trajectory traj = z.Sample(+1, 0.0, kSpeed, 1.0, ExpectedExecutes(z, 10.0), 10.0);
  EXPECT_THROW(Compute(traj, Input(-1)), InputError);
  // A data set in the opposite (SNAME) rudder convention fails the same way.
  Trajectory sname = traj;
  for (double& d : sname[Channel::kDelta]) d = -d;
  EXPECT_THROW(Compute(sname, Input(+1)), InputError);
}

TEST(Zigzag, BadInputIsAnInputError) {
  const SyntheticZigzag z(kExtrema, kOmega, kHalfWidth, 260.0);
  const Trajectory traj = z.Sample(+1, 0.0, kSpeed, 1.0, ExpectedExecutes(z, 10.0), 10.0);
  ZigzagInput no_check = Input(+1);
  no_check.check_heading_deg = 0.0;
  EXPECT_THROW(Compute(traj, no_check), InputError);
  ZigzagInput early = Input(+1);
  early.execute_time = -100.0;
  EXPECT_THROW(Compute(traj, early), InputError);
  Trajectory no_psi = traj;
  no_psi[Channel::kPsi].clear();
  EXPECT_THROW(Compute(no_psi, Input(+1)), InputError);
}

}  // namespace
}  // namespace shipfit
