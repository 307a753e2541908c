// Identification checked by recovering known truth from synthetic trials.
#include "shipfit/models/abkowitz_model.h"
#include "shipfit/identification/identify.h"

#include <cmath>
#include <cstdio>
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

// Truth of the eight-derivative tests: the Mariner with kEight changed by up to 15 %.
std::vector<double> PerturbedEight(const AbkowitzModel& model) {
  std::vector<double> truth = model.parameters();
  const double changes[] = {1.10, 0.90, 1.12, 0.92, 1.08, 0.95, 1.15, 0.88};
  for (std::size_t k = 0; k < kEight.size(); ++k) truth[static_cast<std::size_t>(model.IndexOf(kEight[k]))] *= changes[k];
  return truth;
}

// Fits kEight to a 600 s turn and a 600 s 20/20 zigzag of `truth` from the published values.
bool FitEight(const AbkowitzModel& model, const std::vector<double>& truth, unsigned seed, std::vector<double>* p,
              IdentificationSummary* summary) {
  const std::vector<Trial> trials = {SyntheticTrial(model, truth, "turn:35", 600, kNoise, seed),
                                     SyntheticTrial(model, truth, "zigzag:20/20", 600, kNoise, seed + 1)};
  FitConfig config;
  config.free = kEight;
  IdentificationOptions options;
  options.verbose = false;
  *p = model.parameters();
  return Identify(model, trials, config, options, p, summary);
}

TEST(Identify, RecoversPerturbedMarinerFromNoisyTrials) {
  Mariner m;
  const std::vector<double> truth = PerturbedEight(m.model);
  std::vector<double> p;
  IdentificationSummary summary;
  ASSERT_TRUE(FitEight(m.model, truth, 1, &p, &summary)) << summary.BriefReport();
  ASSERT_TRUE(summary.covariance_ok);
  for (const auto& e : summary.coefficients) {
    const double t = truth[static_cast<std::size_t>(e.index)];
    EXPECT_LT(std::abs(e.value - t), 4.0 * e.std_error) << e.name << " fitted " << e.value << " truth " << t
                                                        << " se " << e.std_error;
  }
  // Whitened residuals: the final cost is about half the number of residuals.
  EXPECT_NEAR(2.0 * summary.final_cost / summary.num_residuals, 1.0, 0.15);
}

// A converging fit reports kConvergence (FIT.json's "CONVERGENCE"), and FullReport() holds the
// brief line, every free coefficient, the condition number and the trials.
TEST(Identify, ConvergedFitHasTheConvergenceTerminationAndAFullReport) {
  Mariner m;
  std::vector<double> p;
  IdentificationSummary summary;
  ASSERT_TRUE(FitEight(m.model, PerturbedEight(m.model), 1, &p, &summary)) << summary.BriefReport();
  EXPECT_EQ(summary.termination, IdentificationTermination::kConvergence);
  EXPECT_EQ(EnumToString(kIdentificationTerminationTable, summary.termination), "CONVERGENCE");
  const std::string brief = summary.BriefReport();
  EXPECT_NE(brief.find("CONVERGENCE"), std::string::npos) << brief;
  const std::string full = summary.FullReport();
  EXPECT_EQ(full.rfind(brief, 0), 0u) << full;
  for (const std::string& name : kEight) {
    EXPECT_NE(full.find("  " + name + " "), std::string::npos) << name << "\n" << full;
  }
  ASSERT_GT(summary.condition_number, 1.0);
  char condition[64];
  std::snprintf(condition, sizeof(condition), "condition number %.4g", summary.condition_number);
  EXPECT_NE(full.find(condition), std::string::npos) << condition << "\n" << full;
  EXPECT_NE(full.find("turn:35"), std::string::npos) << full;
  EXPECT_NE(full.find("zigzag:20/20"), std::string::npos) << full;
  EXPECT_NE(full.find("weakest combination"), std::string::npos) << full;
}

}  // namespace
}  // namespace shipfit

namespace shipfit {
namespace {

// Every cost function (segments with and without continuity, initial-state anchors, priors) is
// checked by Ceres' GradientChecker at every evaluation of these fits.
TEST(Identify, CostFunctionsPassGradientChecks) {
  Mariner m;
  std::vector<double> truth = m.model.parameters();
  truth[static_cast<std::size_t>(m.model.IndexOf("Nr"))] *= 0.9;
  const std::vector<Trial> trials = {SyntheticTrial(m.model, truth, "zigzag:20/20", 120, kNoise, 3)};
  for (ShootingType shooting : {ShootingType::kSingle, ShootingType::kMultiple}) {
    FitConfig config;
    config.free = {"Yv", "Nr", "Nd"};
    config.priors["Yv"] = Prior{m.model.parameters()[static_cast<std::size_t>(m.model.IndexOf("Yv"))], 1e-3};
    IdentificationOptions options;
    options.verbose = false;
    options.shooting = shooting;
    options.segment_length = 40.0;
    options.check_gradients = true;
    options.max_iterations = 5;
    std::vector<double> p = m.model.parameters();
    IdentificationSummary summary;
    Identify(m.model, trials, config, options, &p, &summary);
    EXPECT_NE(summary.termination, IdentificationTermination::kFailure) << summary.message.substr(0, 3000);
    EXPECT_TRUE(summary.usable) << summary.message;
  }
}

// IdentificationOptions::solver reaches Ceres: loose tolerances stop the same fit earlier.
TEST(Identify, SolverSettingsReachTheSolver) {
  Mariner m;
  std::vector<double> truth = m.model.parameters();
  truth[static_cast<std::size_t>(m.model.IndexOf("Nr"))] *= 0.9;
  const std::vector<Trial> trials = {SyntheticTrial(m.model, truth, "zigzag:20/20", 120, kNoise, 3)};
  FitConfig config;
  config.free = {"Yv", "Nr", "Nd"};
  auto fit = [&](const SolverSettings& solver, IdentificationSummary* summary) {
    IdentificationOptions options;
    options.verbose = false;
    options.shooting = ShootingType::kSingle;
    options.solver = solver;
    std::vector<double> p = m.model.parameters();
    Identify(m.model, trials, config, options, &p, summary);
  };
  IdentificationSummary tight, loose;
  fit(SolverSettings(), &tight);
  SolverSettings settings;
  settings.function_tolerance = 0.5;
  fit(settings, &loose);
  EXPECT_EQ(tight.termination, IdentificationTermination::kConvergence) << tight.message;
  EXPECT_EQ(loose.termination, IdentificationTermination::kConvergence) << loose.message;
  EXPECT_LT(loose.iterations, tight.iterations);
  EXPECT_GE(loose.final_cost, tight.final_cost);
}

// A long fit notes the time of an iteration before it starts; an ordinary one prints no note.
TEST(Identify, ALongFitNotesTheTimeOfAnIteration) {
  Mariner m;
  const std::vector<Trial> trials = {SyntheticTrial(m.model, m.model.parameters(), "zigzag:20/20", 120, kNoise, 3)};
  FitConfig config;
  config.free = {"Yv", "Nr", "Nd"};
  auto fit_stderr = [&](const SolverSettings& solver) {
    IdentificationOptions options;
    options.shooting = ShootingType::kSingle;
    options.solver = solver;
    options.max_iterations = 2;
    std::vector<double> p = m.model.parameters();
    IdentificationSummary summary;
    ::testing::internal::CaptureStderr();
    Identify(m.model, trials, config, options, &p, &summary);
    return ::testing::internal::GetCapturedStderr();
  };
  const std::string ordinary = fit_stderr(SolverSettings());
  EXPECT_NE(ordinary.find("[single] iter"), std::string::npos) << ordinary;
  EXPECT_EQ(ordinary.find("note: one iteration"), std::string::npos) << ordinary;
  SolverSettings always;  // every fit "long": the note, before the first iteration
  always.time_iteration_above = 0.0;
  always.note_iteration_above_s = -1.0;
  const std::string noted = fit_stderr(always);
  const std::size_t note = noted.find("note: one iteration will take about ");
  ASSERT_NE(note, std::string::npos) << noted;
  EXPECT_LT(note, noted.find("[single] iter")) << noted;
  EXPECT_NE(noted.find(" s (" + std::to_string(trials[0].data.size()) + " samples, 3 free coefficients)\n"),
            std::string::npos)
      << noted;
}

// The common sea-trial case: DGPS positions and compass heading only.
TEST(Identify, FitsFromPositionsAndHeadingOnly) {
  Mariner m;
  std::vector<double> truth = m.model.parameters();
  const std::vector<std::string> free = {"Yv", "Nv", "Nr", "Nd"};
  const double changes[] = {1.08, 1.1, 0.93, 0.95};
  for (std::size_t k = 0; k < free.size(); ++k) truth[static_cast<std::size_t>(m.model.IndexOf(free[k]))] *= changes[k];
  const std::vector<Channel> gps = {Channel::kX, Channel::kY, Channel::kPsi};
  std::vector<Trial> trials = {SyntheticTrial(m.model, truth, "turn:35", 500, kNoise, 4, gps),
                               SyntheticTrial(m.model, truth, "zigzag:20/20", 400, kNoise, 5, gps)};
  ASSERT_FALSE(trials[0].data.Has(Channel::kU));
  FitConfig config;
  config.free = free;
  IdentificationOptions options;
  options.verbose = false;
  std::vector<double> p = m.model.parameters();
  IdentificationSummary summary;
  ASSERT_TRUE(Identify(m.model, trials, config, options, &p, &summary)) << summary.BriefReport();
  for (const auto& e : summary.coefficients) {
    const double t = truth[static_cast<std::size_t>(e.index)];
    EXPECT_LT(std::abs(e.value - t), 4.0 * e.std_error) << e.name;
    EXPECT_LT(std::abs(e.value - t), 0.03 * std::abs(t)) << e.name;
  }
  // The estimated initial surge speed absorbs the unmeasured start.
  EXPECT_NEAR(summary.trials[0].initial_state[kU], 7.7175, 0.05);
}

TEST(Identify, HeldOutManoeuvreIsPredicted) {
  Mariner m;
  std::vector<double> truth = PerturbedEight(m.model);
  std::vector<double> p;
  IdentificationSummary summary;
  ASSERT_TRUE(FitEight(m.model, truth, 6, &p, &summary)) << summary.BriefReport();
  // Held out: a 10/10 zigzag, compared noise-free with the truth.
  SimulationConfig sim;
  sim.integrator.tolerance = 1e-9;
  Trajectory fitted_run, true_run;
  ASSERT_TRUE(Simulate(m.model, ManoeuvreSpec::Parse("zigzag:10/10"), sim, &fitted_run, &p).ok());
  ASSERT_TRUE(Simulate(m.model, ManoeuvreSpec::Parse("zigzag:10/10"), sim, &true_run, &truth).ok());
  const std::size_t n = std::min(fitted_run.size(), true_run.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    worst = std::max(worst, std::abs(fitted_run[Channel::kPsi][i] - true_run[Channel::kPsi][i]));
  }
  EXPECT_LT(RadToDeg(worst), 0.3);
}

// A course-unstable ship (stability criterion C < 0) from a poor start: single shooting diverges
// or stalls; multiple shooting converges to the truth.
TEST(Identify, MultipleShootingFitsACourseUnstableShipWhereSingleShootingFails) {
  Mariner m;
  std::vector<double> truth = m.model.parameters();
  truth[static_cast<std::size_t>(m.model.IndexOf("Nv"))] *= 2.0;  // C = Yv Nr - Nv Yr < 0: unstable
  truth[static_cast<std::size_t>(m.model.IndexOf("Nr"))] *= 0.7;
  std::vector<Trial> trials = {SyntheticTrial(m.model, truth, "zigzag:5/5", 900, kNoise, 8),
                               SyntheticTrial(m.model, truth, "zigzag:-10/10", 900, kNoise, 9)};
  FitConfig config;
  config.free = {"Yv", "Yr", "Nv", "Nr", "Yd", "Nd"};
  // The start: the published, course-STABLE Mariner, as a user with a sister ship's set would have.
  const std::vector<double> start = m.model.parameters();
  IdentificationOptions single;
  single.verbose = false;
  single.shooting = ShootingType::kSingle;
  // The formulation this test was written for: U0 of the prime system tied to each trial's
  // estimated initial surge speed. With the set's fixed reference speed (the default since the
  // model-family seam) single shooting from the published start succeeds on these trials.
  single.reference = ReferenceSpeedSource::kFirstSample;
  std::vector<double> p_single = start;
  IdentificationSummary s_single;
  bool single_ok = false;
  try {
    single_ok = Identify(m.model, trials, config, single, &p_single, &s_single);
  } catch (const InputError&) {
    single_ok = false;  // the start does not even simulate the record
  }
  double single_error = 0.0;
  for (const auto& name : config.free) {
    const auto i = static_cast<std::size_t>(m.model.IndexOf(name));
    single_error = std::max(single_error, std::abs(p_single[i] - truth[i]) / std::abs(truth[i]));
  }
  EXPECT_TRUE(!single_ok || single_error > 0.05) << "single shooting unexpectedly recovered the truth: "
                                                  << s_single.BriefReport();

  IdentificationOptions multiple;
  multiple.verbose = false;
  multiple.reference = ReferenceSpeedSource::kFirstSample;
  multiple.shooting = ShootingType::kAuto;  // multiple shooting, then the single-shooting polish
  multiple.segment_length = 30.0;
  std::vector<double> p = start;
  IdentificationSummary summary;
  ASSERT_TRUE(Identify(m.model, trials, config, multiple, &p, &summary)) << summary.BriefReport();
  for (const auto& e : summary.coefficients) {
    const double t = truth[static_cast<std::size_t>(e.index)];
    EXPECT_LT(std::abs(e.value - t), 4.0 * e.std_error) << e.name << " " << e.value << " vs " << t;
  }
}

TEST(Identify, BadConfigurationsAreRejected) {
  Mariner m;
  const std::vector<Trial> trials = {SyntheticTrial(m.model, m.model.parameters(), "turn:35", 60, kNoise, 10)};
  IdentificationOptions options;
  options.verbose = false;
  auto fails = [&](FitConfig config, const std::string& expected) {
    std::vector<double> p = m.model.parameters();
    IdentificationSummary summary;
    try {
      Identify(m.model, trials, config, options, &p, &summary);
      ADD_FAILURE() << "no error, expected " << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  FitConfig unknown;
  unknown.free = {"Yv", "Nxyz"};
  fails(unknown, "Nxyz");
  FitConfig bounds;
  bounds.free = {"Yv"};
  bounds.bounds["Yv"] = {0.0, -1.0};
  fails(bounds, "lower bound");
  FitConfig too_many;
  for (const auto& name : m.model.names()) too_many.free.push_back(name);
  Trajectory tiny = trials[0].data;
  std::vector<Trial> short_trials = {trials[0]};
  short_trials[0].data.t.resize(3);
  for (auto& c : short_trials[0].data.data) if (!c.empty()) c.resize(3);
  std::vector<double> p = m.model.parameters();
  IdentificationSummary summary;
  EXPECT_THROW(Identify(m.model, short_trials, too_many, options, &p, &summary), InputError);
  Trajectory no_rudder = trials[0].data;
  no_rudder[Channel::kDelta].clear();
  EXPECT_THROW(PrepareTrial("no_rudder.csv", no_rudder), InputError);
}

}  // namespace
}  // namespace shipfit

#include "shipfit/identification/regression.h"

namespace shipfit {
namespace {

// Equation-error regression on noisy trials lands near the truth from a start 40 % off, and the
// output-error fit from there converges to it.
TEST(Regression, EquationErrorStartIsCloseAndTheFitConvergesFromIt) {
  Mariner m;
  std::vector<double> truth = m.model.parameters();
  const std::vector<std::string> free = {"Yv", "Yr", "Nv", "Nr", "Yd", "Nd"};
  const std::array<double, 6> low_noise = {0.2, 0.2, DegToRad(0.01), 0.002, 0.002, DegToRad(0.001)};
  std::vector<Trial> trials = {SyntheticTrial(m.model, truth, "turn:35", 400, low_noise, 21),
                               SyntheticTrial(m.model, truth, "zigzag:20/20", 400, low_noise, 22),
                               SyntheticTrial(m.model, truth, "zigzag:-10/10", 400, low_noise, 23)};
  std::vector<double> p = truth;
  for (const auto& name : free) p[static_cast<std::size_t>(m.model.IndexOf(name))] *= 1.4;
  RegressionSummary reg;
  EquationErrorStart(m.model, trials, free, &p, &reg);
  EXPECT_EQ(reg.regressed.size(), free.size());
  for (const auto& name : free) {
    const auto i = static_cast<std::size_t>(m.model.IndexOf(name));
    EXPECT_LT(std::abs(p[i] - truth[i]), 0.15 * std::abs(truth[i])) << name << " " << p[i] << " vs " << truth[i];
  }
  FitConfig config;
  config.free = free;
  IdentificationOptions options;
  options.verbose = false;
  options.reference = ReferenceSpeedSource::kFirstSample;  // the formulation the 4-sigma bound was set for
  IdentificationSummary summary;
  ASSERT_TRUE(Identify(m.model, trials, config, options, &p, &summary)) << summary.BriefReport();
  for (const auto& e : summary.coefficients) {
    EXPECT_LT(std::abs(e.value - truth[static_cast<std::size_t>(e.index)]), 4.0 * e.std_error) << e.name;
  }
}

TEST(Regression, NeedsVelocitiesOrPositionsAndHeading) {
  Mariner m;
  Trial only_rate = SyntheticTrial(m.model, m.model.parameters(), "turn:35", 60, kNoise, 24, {Channel::kR});
  std::vector<double> p = m.model.parameters();
  RegressionSummary reg;
  EXPECT_THROW(EquationErrorStart(m.model, {only_rate}, {"Yv"}, &p, &reg), InputError);
}

}  // namespace
}  // namespace shipfit

#include <fstream>

#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// identification.md §14: a coefficient the trials do not excite (Yd with the rudder held at
// midship) makes the covariance uncomputable, and the weakest combination names it.
TEST(Identify, UnexcitedCoefficientIsReportedNotIdentifiable) {
  Mariner m;
  const std::string table = testing::TempDir("unexcited") + "/zero.csv";
  {
    std::ofstream f(table);
    f << "t_s,delta_deg\n0,0\n300,0\n";
  }
  // The Mariner yaws slowly with zero rudder (asymmetry terms), which excites Nv and Nr.
  std::vector<Trial> trials = {SyntheticTrial(m.model, m.model.parameters(), "rudder:" + table, 300, kNoise, 31)};
  FitConfig config;
  config.free = {"Nr", "Yd"};
  IdentificationOptions options;
  options.verbose = false;
  std::vector<double> p = m.model.parameters();
  IdentificationSummary summary;
  Identify(m.model, trials, config, options, &p, &summary);
  EXPECT_FALSE(summary.covariance_ok);
  EXPECT_NE(summary.message.find("not identifiable"), std::string::npos) << summary.message;
  ASSERT_EQ(summary.weakest_combination.size(), 2);
  EXPECT_GT(std::abs(summary.weakest_combination[1]), 0.99);  // Yd
}

}  // namespace
}  // namespace shipfit

namespace shipfit {
namespace {

TEST(Identify, CoefficientEndingOnABoundIsReportedAtBound) {
  Mariner m;
  std::vector<double> truth = m.model.parameters();
  const std::size_t nr = static_cast<std::size_t>(m.model.IndexOf("Nr"));
  truth[nr] *= 0.85;  // -0.00141: outside the bound below
  std::vector<Trial> trials = {SyntheticTrial(m.model, truth, "zigzag:20/20", 300, kNoise, 32)};
  FitConfig config;
  config.free = {"Nr", "Nd"};
  config.bounds["Nr"] = {-0.00170, -0.00160};
  IdentificationOptions options;
  options.verbose = false;
  std::vector<double> p = m.model.parameters();
  IdentificationSummary summary;
  Identify(m.model, trials, config, options, &p, &summary);
  ASSERT_EQ(summary.coefficients.size(), 2u);
  EXPECT_TRUE(summary.coefficients[0].at_bound);
  EXPECT_NEAR(p[nr], -0.00160, 1e-12);
  EXPECT_FALSE(summary.coefficients[1].at_bound);
}

}  // namespace
}  // namespace shipfit
