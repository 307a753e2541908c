// Honest standard errors on correlated residuals (IdentificationOptions::cluster_length): on synthetic
// trials with AR(1) noise of correlation 0.95 between 10 Hz samples, the cluster-robust 95 % interval covers
// the truth in about 95 % of the fits, the classic one (residuals taken as independent) far less often.
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/identification/identify.h"
#include "shipfit/manoeuvres/simulate.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

TEST(RobustCovariance, CoversTheTruthUnderAr1NoiseWhereTheClassicDoesNot) {
  const Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  const Ship& ship = db.ships.front();
  const auto model = BuildModel(ship, ship.FindSet("chislett1965-linear"), ModelOptions());
  // The truth: the set; a 35 deg turn then the rudder back to midship, 300 s at 10 Hz.
  SimulationConfig config;
  config.duration = 300.0;
  config.sample = 0.1;
  config.integrator.tolerance = 1e-9;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("zigzag:20/20"), config, &run).ok());
  const std::vector<double> truth = model->parameters();
  const std::vector<std::string> free = {"Nr", "Nd"};
  const double phi = 0.95, sx = 1.0, spsi = 0.1 * M_PI / 180.0;
  int robust_cover = 0, classic_cover = 0, total = 0;
  double ratio_sum = 0.0;
  std::vector<double> errs[2], ses[2];
  const int seeds = 100;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937 rng(1000 + seed);
    std::normal_distribution<double> z(0.0, 1.0);
    Trajectory trial;
    trial.t = run.t;
    trial[Channel::kDelta] = run[Channel::kDelta];
    double ex = sx * z(rng), ey = sx * z(rng), ep = spsi * z(rng);
    const double k = std::sqrt(1.0 - phi * phi);
    for (std::size_t i = 0; i < run.size(); ++i) {
      if (i > 0) {
        ex = phi * ex + k * sx * z(rng);
        ey = phi * ey + k * sx * z(rng);
        ep = phi * ep + k * spsi * z(rng);
      }
      trial[Channel::kX].push_back(run[Channel::kX][i] + ex);
      trial[Channel::kY].push_back(run[Channel::kY][i] + ey);
      trial[Channel::kPsi].push_back(run[Channel::kPsi][i] + ep);
    }
    FitConfig fit;
    fit.free = free;
    IdentificationOptions options;
    options.shooting = ShootingType::kSingle;
    options.verbose = false;
    options.sigmas.x = options.sigmas.y = sx;
    options.sigmas.psi_deg = 0.1;
    options.cluster_length = 10.0;
    std::vector<double> p = truth;
    for (const std::string& n : free) p[static_cast<std::size_t>(model->IndexOf(n))] *= 1.05;
    IdentificationSummary summary;
    Identify(*model, {PrepareTrial("ar1.csv", trial)}, fit, options, &p, &summary);
    ASSERT_TRUE(summary.covariance_ok) << summary.message;
    ASSERT_NE(summary.covariance_kind.find("cluster-robust"), std::string::npos) << summary.covariance_kind;
    for (const CoefficientEstimate& e : summary.coefficients) {
      const double err = std::abs(e.value - truth[static_cast<std::size_t>(e.index)]);
      robust_cover += err <= 1.96 * e.std_error ? 1 : 0;
      classic_cover += err <= 1.96 * e.std_error_classic ? 1 : 0;
      ratio_sum += e.std_error / e.std_error_classic;
      const std::size_t which = e.name == free[0] ? 0 : 1;
      errs[which].push_back(e.value - truth[static_cast<std::size_t>(e.index)]);
      ses[which].push_back(e.std_error);
      ++total;
    }
  }
  const double robust = static_cast<double>(robust_cover) / total, classic = static_cast<double>(classic_cover) / total;
  std::printf("95 %% intervals over %d fits x %zu coefficients: robust covers %.1f %%, classic %.1f %%; robust / "
              "classic std error %.2f on average\n",
              seeds, free.size(), 100.0 * robust, 100.0 * classic, ratio_sum / total);
  for (int c = 0; c < 2; ++c) {
    double m = 0, v = 0, se = 0;
    for (double x : errs[c]) m += x;
    m /= errs[c].size();
    for (double x : errs[c]) v += (x - m) * (x - m);
    for (double x : ses[c]) se += x * x;
    std::printf("%s: bias %.3g, empirical sd %.3g, rms robust se %.3g\n", free[static_cast<std::size_t>(c)].c_str(), m,
                std::sqrt(v / (errs[c].size() - 1)), std::sqrt(se / ses[c].size()));
  }
  RecordProperty("robust_coverage", std::to_string(robust));
  RecordProperty("classic_coverage", std::to_string(classic));
  EXPECT_GE(robust, 0.90);
  EXPECT_LE(robust, 0.98);
  EXPECT_LT(classic, 0.75);
}

// A multiple-shooting fit of two AR(1)-noisy records with 5 s segments (about 130 parameters).
struct ShootingFit {
  std::shared_ptr<const Model> model;
  std::vector<Trial> trials;
  FitConfig fit;
  IdentificationOptions options;
};

ShootingFit MakeShootingFit() {
  const Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  const Ship& ship = db.ships.front();
  ShootingFit f;
  f.model = BuildModel(ship, ship.FindSet("chislett1965-linear"), ModelOptions());
  std::mt19937 rng(7);
  std::normal_distribution<double> z(0.0, 1.0);
  for (const char* spec : {"zigzag:20/20", "turn:-35"}) {
    SimulationConfig config;
    config.duration = 60.0;
    config.sample = 0.5;
    config.integrator.tolerance = 1e-9;
    Trajectory run;
    EXPECT_TRUE(Simulate(*f.model, ManoeuvreSpec::Parse(spec), config, &run).ok());
    double e[3] = {0, 0, 0};
    for (std::size_t i = 0; i < run.size(); ++i) {
      const Channel channels[3] = {Channel::kX, Channel::kY, Channel::kPsi};
      const double sigma[3] = {1.0, 1.0, 0.1 * M_PI / 180.0};
      for (int c = 0; c < 3; ++c) {
        e[c] = 0.95 * e[c] + std::sqrt(1 - 0.95 * 0.95) * sigma[c] * z(rng);
        run[channels[c]][i] += e[c];
      }
    }
    f.trials.push_back(PrepareTrial(std::string(spec) + ".csv", run));
  }
  f.fit.free = {"Nr", "Nd", "Yv"};
  f.options.shooting = ShootingType::kMultiple;
  f.options.segment_length = 5.0;
  f.options.verbose = false;
  f.options.sigmas.x = f.options.sigmas.y = 1.0;
  f.options.sigmas.psi_deg = 0.1;
  return f;
}

IdentificationSummary RunShootingFit(const ShootingFit& f) {
  std::vector<double> p = f.model->parameters();
  for (const std::string& n : f.fit.free) p[static_cast<std::size_t>(f.model->IndexOf(n))] *= 1.05;
  IdentificationSummary summary;
  Identify(*f.model, f.trials, f.fit, f.options, &p, &summary);
  return summary;
}

// The covariance does not depend on where the parameter blocks sit in memory (Ceres's Covariance orders them
// by address): the same fit after different allocations and on other threads gives the same bits.
TEST(RobustCovariance, StandardErrorsDoNotDependOnTheHeap) {
  const ShootingFit f = MakeShootingFit();
  const IdentificationSummary reference = RunShootingFit(f);
  ASSERT_TRUE(reference.covariance_ok) << reference.message;
  std::vector<std::vector<char>> ballast;
  std::vector<IdentificationSummary> others(3);
  for (int k = 0; k < 40; ++k) ballast.emplace_back(static_cast<std::size_t>(1000 + 3 * k));
  others[0] = RunShootingFit(f);
  std::thread a([&] { others[1] = RunShootingFit(f); });
  std::thread b([&] { others[2] = RunShootingFit(f); });
  a.join();
  b.join();
  for (const IdentificationSummary& s : others) {
    ASSERT_EQ(s.coefficients.size(), reference.coefficients.size());
    for (std::size_t i = 0; i < s.coefficients.size(); ++i) {
      EXPECT_EQ(s.coefficients[i].std_error, reference.coefficients[i].std_error) << s.coefficients[i].name;
      EXPECT_EQ(s.coefficients[i].std_error_classic, reference.coefficients[i].std_error_classic);
    }
  }
}

// The Schur complement (node states eliminated by a sparse factorisation, used for long records) gives the
// covariance of the dense SVD, classic and CR1 alike.
TEST(RobustCovariance, SchurComplementEqualsTheDenseCovariance) {
  ShootingFit f = MakeShootingFit();
  f.options.solver.jackknife_covariance_parameters = 0;  // CR1 in both
  const IdentificationSummary dense = RunShootingFit(f);
  f.options.solver.dense_covariance_parameters = 0;
  const IdentificationSummary schur = RunShootingFit(f);
  ASSERT_TRUE(dense.covariance_ok && schur.covariance_ok);
  for (std::size_t i = 0; i < dense.coefficients.size(); ++i) {
    const CoefficientEstimate& a = dense.coefficients[i];
    const CoefficientEstimate& b = schur.coefficients[i];
    EXPECT_GT(a.std_error_classic, 0.0);
    EXPECT_NEAR(b.std_error_classic / a.std_error_classic, 1.0, 1e-8) << a.name;
    EXPECT_NEAR(b.std_error / a.std_error, 1.0, 1e-8) << a.name;
    EXPECT_NE(a.std_error, a.std_error_classic);
  }
}

}  // namespace
}  // namespace shipfit
