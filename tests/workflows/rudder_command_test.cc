// SimulationConfig::rudder_command: a commanded rudder angle from the time and the state (the
// Python package's rudder=delta_c(t, state), docs/python.md) in place of the manoeuvre's orders.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/manoeuvres/simulate.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

std::shared_ptr<const Model> Mariner() {
  const Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  return BuildModel(db.ships.front(), db.ships.front().FindSet(""), ModelOptions());
}

const std::vector<double>& Extra(const Trajectory& run, const std::string& name) {
  for (const auto& e : run.extra) {
    if (e.name == name) return e.values;
  }
  static const std::vector<double> none;
  ADD_FAILURE() << "no column " << name;
  return none;
}

TEST(RudderCommand, AConstant35CallbackIsTheTurn35) {
  const auto model = Mariner();
  const ManoeuvreSpec turn = ManoeuvreSpec::Parse("turn:35");
  SimulationConfig config;
  Trajectory reference, run;
  const SimulationStatus expected = Simulate(*model, turn, config, &reference);
  int calls = 0;
  config.rudder_command = [&calls](double, const ModelState<double>&) {
    ++calls;
    return DegToRad(35.0);
  };
  const SimulationStatus status = Simulate(*model, turn, config, &run);
  ASSERT_TRUE(status.ok());
  EXPECT_EQ(status.reason, SimulationStatus::kManoeuvreComplete);
  EXPECT_GT(calls, 100);
  EXPECT_EQ(status.statistics.steps, expected.statistics.steps);
  ASSERT_EQ(run.t, reference.t);
  // The Mariner's servo lag (1 s) runs the servo ODE for the turn too: bit-identical histories.
  for (int c = 0; c < kNumChannels; ++c) EXPECT_EQ(run.data[c], reference.data[c]) << "channel " << c;
  EXPECT_EQ(Extra(run, "delta_c_deg"), Extra(reference, "delta_c_deg"));
  EXPECT_EQ(Extra(run, "delta_c_deg").back(), 35.0);
  EXPECT_NEAR(RadToDeg(run[Channel::kDelta].back()), 35.0, 1e-3);  // the lags tail
  EXPECT_NEAR(RadToDeg(run[Channel::kPsi].back()), 540.0, 1e-6);
}

TEST(RudderCommand, IsClippedToTheRudderLimitAndRateLimited) {
  const auto model = Mariner();
  SimulationConfig config;
  config.duration = 60.0;
  config.sample = 0.5;
  config.rudder_command = [](double, const ModelState<double>&) { return DegToRad(90.0); };
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run).ok());
  const double limit = RadToDeg(model->rudder_max());
  EXPECT_DOUBLE_EQ(Extra(run, "delta_c_deg").back(), limit);
  const auto& delta = run[Channel::kDelta];
  EXPECT_LE(RadToDeg(*std::max_element(delta.begin(), delta.end())), limit + 1e-3);  // integrated servo
  // The rate limit: after 2 s the rudder has moved at most 2 s x the rate limit.
  EXPECT_LE(delta[4], 2.0 * model->rudder_rate_max() + 1e-12);
  EXPECT_NEAR(delta[4], 2.0 * model->rudder_rate_max(), 1e-9);
}

TEST(RudderCommand, APControllerHoldsAHeading) {
  const auto model = Mariner();
  SimulationConfig config;
  config.duration = 600.0;
  const double target = DegToRad(20.0);
  config.rudder_command = [target](double, const ModelState<double>& x) {
    return -3.0 * (x[kPsi] - target) - 20.0 * x[kR];  // P on heading, D on yaw rate [rad]
  };
  Trajectory run;
  const SimulationStatus status = Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run);
  ASSERT_TRUE(status.ok()) << status.message;
  EXPECT_EQ(status.reason, SimulationStatus::kReachedEndTime);
  // The Mariner needs the neutral rudder angle to run straight (its asymmetry terms): a
  // P-controller holds the heading off the target by exactly that angle / the gain.
  double v0 = 0.0, delta0 = 0.0;
  ASSERT_TRUE(FindNeutralRudder(*model, model->parameters().data(), model->design_speed(), &v0, &delta0));
  ASSERT_GT(std::abs(RadToDeg(delta0)), 0.5);
  EXPECT_NEAR(RadToDeg(run[Channel::kDelta].back()), RadToDeg(delta0), 0.01);
  EXPECT_NEAR(run[Channel::kPsi].back() - target, -run[Channel::kDelta].back() / 3.0, 1e-6);
  EXPECT_NEAR(run[Channel::kR].back(), 0.0, 1e-4);
}

TEST(RudderCommand, AnExceptionFromTheCallbackEndsTheSimulation) {
  const auto model = Mariner();
  SimulationConfig config;
  config.rudder_command = [](double t, const ModelState<double>&) -> double {
    if (t > 10.0) throw std::runtime_error("autopilot failed");
    return 0.1;
  };
  Trajectory run;
  EXPECT_THROW(Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run), std::runtime_error);
}

}  // namespace
}  // namespace shipfit
