// Stopping characteristics (characteristics/stopping.h) on a record whose answers are known in closed form.
#include "shipfit/characteristics/stopping.h"

#include <cmath>

#include <gtest/gtest.h>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {
namespace {

// Heading 30 deg (north-east), order at t = 10 s; then u = V - a (t - 10) while the ship slides to starboard at
// w m/s: head reach V^2 / (2 a) (to 1 % of V: the distance at u = 0.01 V), lateral deviation w t_s.
Trajectory Decelerating(double V, double a, double w) {
  Trajectory t;
  const double psi = DegToRad(30.0);
  for (int i = 0; i <= 2000; ++i) {
    const double time = 0.1 * i;
    const double s = std::max(0.0, time - 10.0);
    const double t_stop = V / a;
    const double ss = std::min(s, t_stop);
    const double along = (time < 10.0 ? V * (time - 10.0) : V * ss - 0.5 * a * ss * ss);
    const double across = w * ss;
    t.t.push_back(time);
    t[Channel::kX].push_back(std::cos(psi) * along - std::sin(psi) * across);
    t[Channel::kY].push_back(std::sin(psi) * along + std::cos(psi) * across);
    t[Channel::kPsi].push_back(psi);
    t[Channel::kU].push_back(time < 10.0 ? V : V - a * ss);
    t[Channel::kV].push_back(time < 10.0 ? 0.0 : w);
    t[Channel::kR].push_back(0.0);
    t[Channel::kDelta].push_back(0.0);
  }
  return t;
}

TEST(Stopping, HeadReachTrackReachAndLateralDeviationOfAKnownRecord) {
  const double V = 2.0, a = 0.05, w = 0.01;
  const Trajectory rec = Decelerating(V, a, w);
  StoppingInput in;
  in.order_time = 10.0;
  in.length = 10.0;
  in.approach_speed = V;
  StoppingCharacteristics c;
  ComputeStopping(rec, in, &c);
  const double ts = 0.99 * V / a;  // u = 0.01 V
  ASSERT_TRUE(c.time_to_stop.has_value());
  EXPECT_NEAR(*c.time_to_stop, ts, 1e-6);
  EXPECT_NEAR(*c.head_reach, V * ts - 0.5 * a * ts * ts, 1e-3);
  EXPECT_NEAR(*c.lateral_deviation, w * ts, 1e-3);
  EXPECT_EQ(c.lateral_side, 1);
  EXPECT_NEAR(*c.track_reach, std::hypot(V * ts - 0.5 * a * ts * ts, w * ts), 0.05);  // the path is nearly straight
  EXPECT_GE(*c.track_reach, *c.head_reach);
  // 39.6 m of track against 15 L = 150 m: pass; with L = 2 m (30 m) it fails.
  EXPECT_TRUE(ToJson(c)["imo_stopping_pass"].AsBool());
  in.length = 2.0;
  ComputeStopping(rec, in, &c);
  EXPECT_FALSE(ToJson(c)["imo_stopping_pass"].AsBool());
}

TEST(Stopping, AShipThatDoesNotStopHasNoDistancesAndNoVerdict) {
  const Trajectory rec = Decelerating(2.0, 0.001, 0.0);  // would need 2000 s
  StoppingInput in;
  in.order_time = 10.0;
  in.length = 10.0;
  StoppingCharacteristics c;
  ComputeStopping(rec, in, &c);
  EXPECT_FALSE(c.time_to_stop.has_value());
  const Json j = ToJson(c);
  EXPECT_TRUE(j["head_reach_m"].IsNull());
  EXPECT_TRUE(j["imo_stopping_pass"].IsNull());
  in.order_time = 500.0;
  EXPECT_THROW(ComputeStopping(rec, in, &c), InputError);
}

}  // namespace
}  // namespace shipfit
