// Identification checked by recovering known truth from synthetic trials.
#include "shipfit/identification/identify.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/manoeuvres/simulate.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

struct Mariner {
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  AbkowitzModel model = AbkowitzModel::Build(db.FindShip(""), db.FindShip("").FindSet(""), ModelOptions());
};

// A synthetic trial of `model` with parameters p: tight Dormand-Prince run sampled at 1 s, with
// Gaussian noise of the given sigmas (SI) on each channel; channels with sigma < 0 are dropped.
Trial SyntheticTrial(const AbkowitzModel& model, const std::vector<double>& p, const std::string& spec,
                     double duration, const std::array<double, 6>& noise, unsigned seed,
                     const std::vector<Channel>& keep = {Channel::kX, Channel::kY, Channel::kPsi, Channel::kU,
                                                         Channel::kV, Channel::kR}) {
  SimulationConfig config;
  config.integrator.tolerance = 1e-10;
  config.duration = duration;
  config.extra_channels = false;
  Trajectory run;
  const SimulationStatus status = Simulate(model, ManoeuvreSpec::Parse(spec), config, &run, &p);
  EXPECT_TRUE(status.ok()) << status.message;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Channel order[6] = {Channel::kX, Channel::kY, Channel::kPsi, Channel::kU, Channel::kV, Channel::kR};
  for (int c = 0; c < 6; ++c) {
    if (std::find(keep.begin(), keep.end(), order[c]) == keep.end()) {
      run[order[c]].clear();
      continue;
    }
    for (double& v : run[order[c]]) v += noise[static_cast<std::size_t>(c)] * normal(rng);
  }
  return PrepareTrial(spec, run);
}

const std::array<double, 6> kNoise = {1.0, 1.0, DegToRad(0.1), 0.02, 0.02, DegToRad(0.01)};
const std::vector<std::string> kEight = {"Yv", "Yr", "Nv", "Nr", "Yd", "Nd", "Xuu", "Yvvv"};

TEST(Identify, RecoversPerturbedMarinerFromNoisyTrials) {
  Mariner m;
  std::vector<double> truth = m.model.parameters();
  // Truth: the Mariner with 8 derivatives changed by up to 15 %.
  const double changes[] = {1.10, 0.90, 1.12, 0.92, 1.08, 0.95, 1.15, 0.88};
  for (std::size_t k = 0; k < kEight.size(); ++k) truth[static_cast<std::size_t>(m.model.IndexOf(kEight[k]))] *= changes[k];
  std::vector<Trial> trials = {SyntheticTrial(m.model, truth, "turn:35", 600, kNoise, 1),
                               SyntheticTrial(m.model, truth, "zigzag:20/20", 600, kNoise, 2)};
  FitConfig config;
  config.free = kEight;
  IdentificationOptions options;
  options.verbose = false;
  std::vector<double> p = m.model.parameters();
  IdentificationSummary summary;
  ASSERT_TRUE(Identify(m.model, trials, config, options, &p, &summary)) << summary.BriefReport();
  ASSERT_TRUE(summary.covariance_ok);
  for (const auto& e : summary.coefficients) {
    const double t = truth[static_cast<std::size_t>(e.index)];
    EXPECT_LT(std::abs(e.value - t), 4.0 * e.std_error) << e.name << " fitted " << e.value << " truth " << t
                                                        << " se " << e.std_error;
  }
  // Whitened residuals: the final cost is about half the number of residuals.
  EXPECT_NEAR(2.0 * summary.final_cost / summary.num_residuals, 1.0, 0.15);
}

}  // namespace
}  // namespace shipfit
