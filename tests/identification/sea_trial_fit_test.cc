// Fitting real-trial records (issue "Sea trials"): per-sample weights (masks), the measured
// initial state, and an approach that is not at the reference speed.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/identification/identify.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

struct Mariner {
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  std::shared_ptr<const Model> model = BuildModel(db.FindShip(""), db.FindShip("").FindSet(""), ModelOptions());
};

Trajectory NoisyRun(const Model& model, const std::vector<double>& p, const std::string& spec, double duration,
               unsigned seed) {
  SimulationConfig config;
  config.integrator.tolerance = 1e-10;
  config.duration = duration;
  config.extra_channels = false;
  Trajectory run;
  EXPECT_TRUE(Simulate(model, ManoeuvreSpec::Parse(spec), config, &run, &p).ok());
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sigma[] = {1.0, 1.0, DegToRad(0.1), 0.02, 0.02, DegToRad(0.01)};
  const Channel order[] = {Channel::kX, Channel::kY, Channel::kPsi, Channel::kU, Channel::kV, Channel::kR};
  for (int c = 0; c < 6; ++c) {
    for (double& v : run[order[c]]) v += sigma[c] * normal(rng);
  }
  return run;
}

IdentificationOptions Quiet() {
  IdentificationOptions options;
  options.verbose = false;
  options.shooting = ShootingType::kSingle;
  return options;
}

// Masked samples (weight 0) may hold anything, a GNSS jump of 500 m included: the fit is the same
// as with clean values there, to the last digits, and their residuals are exactly zero.
TEST(SeaTrialFit, MaskingChangesNothingButTheMaskedResiduals) {
  Mariner m;
  std::vector<double> truth = m.model->parameters();
  truth[static_cast<std::size_t>(m.model->IndexOf("Nr"))] *= 0.9;
  Trajectory clean = NoisyRun(*m.model, truth, "zigzag:20/20", 300, 5);
  clean.weight.assign(clean.size(), 1.0);
  Trajectory corrupted = clean;
  for (std::size_t i = 40; i < 60; ++i) {
    clean.weight[i] = corrupted.weight[i] = 0.0;
    corrupted[Channel::kX][i] += 500.0;
    corrupted[Channel::kPsi][i] += 1.0;
  }
  FitConfig config;
  config.free = {"Yv", "Yr", "Nv", "Nr", "Yd", "Nd"};
  std::vector<double> p_clean = m.model->parameters(), p_corrupted = p_clean;
  IdentificationSummary a, b;
  ASSERT_TRUE(Identify(*m.model, {PrepareTrial("clean", clean)}, config, Quiet(), &p_clean, &a)) << a.BriefReport();
  ASSERT_TRUE(Identify(*m.model, {PrepareTrial("corrupted", corrupted)}, config, Quiet(), &p_corrupted, &b));
  for (std::size_t i = 0; i < p_clean.size(); ++i) EXPECT_NEAR(p_clean[i], p_corrupted[i], 1e-12 * std::abs(p_clean[i]) + 1e-15);
  EXPECT_NEAR(a.final_cost, b.final_cost, 1e-9 * a.final_cost);
  // Without the mask the jumps dominate the cost.
  Trajectory unmasked = corrupted;
  unmasked.weight.clear();
  std::vector<double> p = m.model->parameters();
  IdentificationSummary c;
  Identify(*m.model, {PrepareTrial("unmasked", unmasked)}, config, Quiet(), &p, &c);
  EXPECT_GT(c.final_cost, 100.0 * a.final_cost);
  // Empty cells (NaN) are missing samples in the same way.
  Trajectory missing = clean;
  for (std::size_t i = 40; i < 60; ++i) missing[Channel::kX][i] = missing[Channel::kY][i] = std::nan("");
  std::vector<double> p_missing = m.model->parameters();
  IdentificationSummary d;
  ASSERT_TRUE(Identify(*m.model, {PrepareTrial("missing", missing)}, config, Quiet(), &p_missing, &d));
  for (std::size_t i = 0; i < p_clean.size(); ++i) EXPECT_NEAR(p_clean[i], p_missing[i], 1e-3 * std::abs(p_clean[i]) + 1e-15);
}

// A record that starts in the middle of a manoeuvre (not from the approach): with the measured
// initial state (held fixed) or a tight prior on it, the fit recovers the truth, and the
// reported initial state is the measured average.
TEST(SeaTrialFit, MeasuredAndPriorInitialStatesRecoverTheTruth) {
  Mariner m;
  std::vector<double> truth = m.model->parameters();
  truth[static_cast<std::size_t>(m.model->IndexOf("Nr"))] *= 0.9;
  truth[static_cast<std::size_t>(m.model->IndexOf("Yv"))] *= 1.1;
  Trajectory run = NoisyRun(*m.model, truth, "zigzag:20/20", 700, 7);
  // Drop the first 100 s: the record starts in the middle of the zigzag, turning at reduced speed.
  Trajectory late;
  late.t.assign(run.t.begin() + 100, run.t.end());
  for (int c = 0; c < kNumChannels; ++c) {
    if (!run.data[c].empty()) late.data[c].assign(run.data[c].begin() + 100, run.data[c].end());
  }
  for (InitialStateMode mode : {InitialStateMode::kMeasured, InitialStateMode::kPrior}) {
    IdentificationOptions options = Quiet();
    options.initial_state = mode;
    options.initial_window = 3.0;
    options.sigmas.u = 0.02;
    FitConfig config;
    config.free = {"Yv", "Yr", "Nv", "Nr", "Yd", "Nd"};
    std::vector<double> p = m.model->parameters();
    IdentificationSummary summary;
    ASSERT_TRUE(Identify(*m.model, {PrepareTrial("late", late)}, config, options, &p, &summary)) << summary.BriefReport();
    // Held fixed, the measured state carries its own noise (1 Hz samples, sigma_v = 0.02 m/s here)
    // into the coefficients; the prior lets the fit correct it within its sigmas.
    const double tolerance = mode == InitialStateMode::kPrior ? 0.03 : 0.15;
    for (const char* name : {"Yv", "Nr"}) {
      const auto i = static_cast<std::size_t>(m.model->IndexOf(name));
      EXPECT_NEAR(p[i], truth[i], tolerance * std::abs(truth[i])) << name << " mode " << static_cast<int>(mode);
    }
    // The initial surge speed is the measured one (below U0 in the zigzag), not U0.
    EXPECT_NEAR(summary.trials[0].initial_state[kU], run[Channel::kU][100], 0.02);
    EXPECT_FALSE(summary.trials[0].diverged);
  }
}

// A sample of 1e300 m (a corrupted record) makes the cost infinite: a failure with a message,
// never "converged" with a null cost.
TEST(SeaTrialFit, ANonFiniteCostIsAFailureNotAConvergence) {
  Mariner m;
  Trajectory run = NoisyRun(*m.model, m.model->parameters(), "zigzag:10/10", 200, 3);
  run[Channel::kX][50] = 1e300;
  FitConfig config;
  config.free = {"Yv", "Nr"};
  std::vector<double> p = m.model->parameters();
  IdentificationSummary summary;
  EXPECT_FALSE(Identify(*m.model, {PrepareTrial("corrupted", run)}, config, Quiet(), &p, &summary));
  EXPECT_FALSE(summary.converged);
  EXPECT_FALSE(summary.usable);
  EXPECT_NE(summary.message.find("not finite"), std::string::npos) << summary.message;
}

// Limits that keep a fit finite in time and memory: a gap of 1e12 s is an error naming the time.
TEST(SeaTrialFit, AHugeTimeGapIsAnError) {
  Mariner m;
  Trajectory run = NoisyRun(*m.model, m.model->parameters(), "turn:35", 100, 4);
  run.t.back() = 1e12;
  try {
    PrepareTrial("gap.csv", run);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gap.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shipfit
