// Identification of an MMG model (any family by name) with the wind as an input: gradient checks
// of every cost function over MMG parameters and wind coefficients, and recovery of the hull
// derivatives and wind coefficients a synthetic KVLCC2 trial set was made with.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/identification/identify.h"
#include "shipfit/manoeuvres/simulate.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// The KVLCC2 7 m model with windage areas and wind coefficients (typical tanker values: the
// superstructure is small, c_X 0.7, c_Y 0.85, c_N 0.1).
struct WindyKvlcc2 {
  Database db = ReadDatabase(testing::SourcePath("coefficients/kvlcc2.xml"));
  std::shared_ptr<const Model> model;
  WindyKvlcc2() {
    Ship& ship = db.FindShip("kvlcc2-7m");
    ship.SetParticular("A_T", 0.12);
    ship.SetParticular("A_L", 0.55);
    CoefficientSet& set = ship.FindSet("");
    for (const auto& [name, value] : {std::pair<const char*, double>{"wind_cx", 0.7}, {"wind_cy", 0.85}, {"wind_cn", 0.1}}) {
      Coefficient c;
      c.name = name;
      c.quantity = Quantity::FromValue(value);
      set.coefficients.push_back(c);
    }
    model = BuildModel(ship, set, ModelOptions());
  }
};

constexpr double kRevolutions = 11.85;

// A synthetic free-running trial: constant revolutions, a gusting wind of about 1.5 m/s (the
// ship's speed is 1.18 m/s) from the north-east, recorded as channels, noise on every state.
// Samples at 4 Hz (the rudder is an input interpolated between samples: at 1 Hz its fast ramps of
// the 7 m model would bias the weakly excited wind coefficients); `t_from` drops the samples before it.
Trial WindyTrial(const Model& model, const std::vector<double>& p, const std::string& spec, double duration,
                 unsigned seed, double t_from = 0.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Trajectory wind;
  wind.t.clear();
  ExtraColumn speed{"wind_true_mps", {}}, from{"wind_true_dir_deg", {}}, n{"n_rps", {}};
  for (double t = 0.0; t <= duration + 1e-9; t += 1.0) {
    wind.t.push_back(t);
    speed.values.push_back(1.5 + 0.4 * std::sin(0.05 * t + seed) + 0.2 * std::sin(0.31 * t));
    from.values.push_back(45.0 + 20.0 * std::sin(0.013 * t + 2.0 * seed));
    n.values.push_back(kRevolutions);
  }
  wind.extra = {speed, from, n};
  SimulationConfig config;
  config.integrator.tolerance = 1e-10;
  config.duration = duration;
  config.extra_channels = false;
  config.sample = 0.25;
  config.approach_speed = 1.179;
  config.inputs.AddRecorded(wind, "wind");
  Trajectory run;
  const SimulationStatus status = Simulate(model, ManoeuvreSpec::Parse(spec), config, &run, &p);
  EXPECT_TRUE(status.ok()) << status.message;
  const double sigma[] = {0.02, 0.02, DegToRad(0.2), 0.005, 0.005, DegToRad(0.05)};
  const Channel order[] = {Channel::kX, Channel::kY, Channel::kPsi, Channel::kU, Channel::kV, Channel::kR};
  for (int c = 0; c < 6; ++c) {
    for (double& v : run[order[c]]) v += sigma[c] * normal(rng);
  }
  run.extra = wind.extra;  // the recorded inputs travel with the trial (1 Hz channels)
  for (ExtraColumn& e : run.extra) {
    std::vector<double> resampled;
    for (double t : run.t) resampled.push_back(InterpolateLinear(wind.t, e.values, t));
    e.values = resampled;
  }
  std::size_t first = 0;
  while (first < run.t.size() && run.t[first] < t_from - 1e-9) ++first;
  if (first > 0) {
    run.t.erase(run.t.begin(), run.t.begin() + static_cast<long>(first));
    for (auto& channel : run.data) {
      if (!channel.empty()) channel.erase(channel.begin(), channel.begin() + static_cast<long>(first));
    }
    for (ExtraColumn& e : run.extra) e.values.erase(e.values.begin(), e.values.begin() + static_cast<long>(first));
  }
  return PrepareTrial(spec, run);
}

IdentificationOptions Options() {
  IdentificationOptions options;
  options.verbose = false;
  options.sigmas.x = 0.02;
  options.sigmas.y = 0.02;
  options.sigmas.psi_deg = 0.2;
  options.sigmas.u = 0.005;
  options.sigmas.v = 0.005;
  options.sigmas.r_degps = 0.05;
  options.max_step = 0.25;
  return options;
}

TEST(IdentifyMmg, CostFunctionsPassGradientChecksForMmgParametersAndWindCoefficients) {
  WindyKvlcc2 k;
  const Model& model = *k.model;
  std::vector<double> truth = model.parameters();
  // Inside a steady turn (from 20 s on), away from the sign switches of beta_P and beta_R
  // (C2+/C2-, gamma_R+/-), where central differences straddle a kink of the model.
  const std::vector<Trial> trials = {WindyTrial(model, truth, "turn:35", 60, 1, 20.0)};
  for (ShootingType shooting : {ShootingType::kSingle, ShootingType::kMultiple}) {
    FitConfig config;
    config.free = {"Yv", "Nr", "tP", "kappa", "gammaRpos", "my", "wind_cy", "wind_cn"};
    IdentificationOptions options = Options();
    options.shooting = shooting;
    options.segment_length = 20.0;
    options.check_gradients = true;
    options.max_iterations = 3;
    std::vector<double> p = truth;
    for (const std::string& name : config.free) p[static_cast<std::size_t>(model.IndexOf(name))] *= 1.05;
    IdentificationSummary summary;
    Identify(model, trials, config, options, &p, &summary);
    EXPECT_NE(summary.termination, IdentificationTermination::kFailure) << summary.message;
    EXPECT_TRUE(summary.usable) << summary.message;
  }
}

TEST(IdentifyMmg, RecoversHullDerivativesAndWindCoefficientsFromWindyTrials) {
  WindyKvlcc2 k;
  const Model& model = *k.model;
  const std::vector<std::string> free = {"Yv", "Yr", "Nv", "Nr", "wind_cx", "wind_cy", "wind_cn"};
  std::vector<double> truth = model.parameters();
  const std::vector<Trial> trials = {WindyTrial(model, truth, "turn:35", 120, 1),
                                     WindyTrial(model, truth, "zigzag:20/20", 150, 2),
                                     WindyTrial(model, truth, "zigzag:-10/10", 150, 3),
                                     WindyTrial(model, truth, "turn:-20", 100, 4)};
  FitConfig config;
  config.free = free;
  std::vector<double> p = truth;
  const double changes[] = {1.2, 0.85, 1.15, 0.8, 0.7, 1.3, 1.5};
  for (std::size_t j = 0; j < free.size(); ++j) p[static_cast<std::size_t>(model.IndexOf(free[j]))] *= changes[j];
  IdentificationSummary summary;
  ASSERT_TRUE(Identify(model, trials, config, Options(), &p, &summary)) << summary.BriefReport();
  ASSERT_TRUE(summary.covariance_ok);
  for (const auto& e : summary.coefficients) {
    const double t = truth[static_cast<std::size_t>(e.index)];
    EXPECT_LT(std::abs(e.value - t), 4.0 * e.std_error + 1e-12) << e.name << " fitted " << e.value << " truth " << t
                                                                << " se " << e.std_error;
    EXPECT_LT(std::abs(e.value - t), 0.1 * std::abs(t)) << e.name;
  }
}

}  // namespace
}  // namespace shipfit
