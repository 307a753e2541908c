// The session logic of shipfit-gui without a window: opening databases, edits and their
// write-back, model choices, elasticities and the background fit.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "app_state.h"
#include "elasticity.h"
#include "fit_job.h"
#include "session.h"
#include "shipfit/models/abkowitz_model.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/file.h"
#include "test_utilities/test_paths.h"

namespace shipfit::gui {
namespace {

namespace fs = std::filesystem;

std::string Mariner() { return shipfit::testing::SourcePath("coefficients/mariner.xml"); }

bool HasError(AppState& state, const std::string& fragment) {
  for (const Message& m : state.log().messages()) {
    if (m.level == MessageLevel::kError && m.text.find(fragment) != std::string::npos) return true;
  }
  return false;
}

TEST(AppState, OpensTheMarinerAndSimulatesLikeTheLibrary) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  ASSERT_NE(state.ship(), nullptr);
  EXPECT_EQ(state.ship()->id, "mariner");
  EXPECT_EQ(state.set()->name, "chislett1965-nonlinear");
  ASSERT_TRUE(state.SetManoeuvreSpec("turn:35"));
  const SimulationRun& run = state.Current();
  ASSERT_TRUE(run.valid) << run.error;
  EXPECT_TRUE(run.error.empty());
  ASSERT_TRUE(run.characteristics.turning.has_value());
  EXPECT_TRUE(run.characteristics.turning->advance.has_value());

  const Database db = ReadDatabase(Mariner());
  const AbkowitzModel model = AbkowitzModel::Build(db.ships[0], db.ships[0].sets[0], ModelOptions());
  Trajectory expected;
  Simulate(model, ManoeuvreSpec::Parse("turn:35"), SimulationConfig(), &expected);
  ASSERT_EQ(run.trajectory.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(run.trajectory[Channel::kX][i], expected[Channel::kX][i]);
    EXPECT_EQ(run.trajectory[Channel::kY][i], expected[Channel::kY][i]);
  }
  // Cached until something changes.
  const std::uint64_t generation = state.generation();
  EXPECT_EQ(&state.Current(), &run);
  EXPECT_EQ(state.generation(), generation);
}

TEST(AppState, ADatabaseThatFailsToLoadKeepsTheOpenOne) {
  const std::string dir = shipfit::testing::TempDir("gui_bad_db");
  AppState state;
  EXPECT_FALSE(state.OpenDatabase(dir + "/missing.xml", false));
  EXPECT_FALSE(state.HasDatabase());
  EXPECT_TRUE(HasError(state, "missing.xml"));
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  WriteFileAtomically(dir + "/broken.xml", "<shipfit_database version=\"1\"><ship id=\"x\"><particulars>");
  EXPECT_FALSE(state.OpenDatabase(dir + "/broken.xml", false));
  EXPECT_TRUE(HasError(state, "broken.xml"));
  EXPECT_EQ(state.database().path, Mariner());
  EXPECT_TRUE(state.Current().valid);
}

TEST(AppState, MissingShipSetOrCoefficientIsAMessage) {
  AppState state;
  EXPECT_FALSE(state.SelectShip("mariner"));  // nothing open yet
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  EXPECT_FALSE(state.SelectShip("titanic"));
  EXPECT_TRUE(HasError(state, "titanic"));
  EXPECT_FALSE(state.SelectSet("no-such-set"));
  EXPECT_FALSE(state.SetCoefficient("Yqq", 1.0));
  EXPECT_TRUE(HasError(state, "Yqq"));
  EXPECT_FALSE(state.SetCoefficient("Nd", std::nan("")));
  EXPECT_EQ(state.NumEdits(), 0);
  EXPECT_EQ(state.set()->name, "chislett1965-nonlinear");
}

TEST(AppState, EditsChangeTheRunAndRevertToTheFileText) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  const double advance = state.Current().characteristics.turning->advance.value();
  ASSERT_TRUE(state.SetCoefficient("Nd", -0.002));
  EXPECT_TRUE(state.IsEdited("Nd"));
  EXPECT_EQ(state.NumEdits(), 1);
  EXPECT_EQ(state.EditedNames(), std::vector<std::string>{"Nd"});
  EXPECT_EQ(state.set()->Find("Nd")->quantity.text, "-0.002");
  const double edited = state.Current().characteristics.turning->advance.value();
  EXPECT_GT(std::abs(edited - advance), 1.0);
  ASSERT_TRUE(state.ScaleCoefficient("Yv", 1.1));
  EXPECT_NEAR(state.set()->Find("Yv")->value(), 1.1 * -1160e-5, 1e-15);
  // Back to the file value by the slider: the original text is kept, no edit is left.
  ASSERT_TRUE(state.ScaleCoefficient("Yv", 1.0));
  EXPECT_EQ(state.set()->Find("Yv")->quantity.text, "-1160e-5");
  EXPECT_FALSE(state.IsEdited("Yv"));
  ASSERT_TRUE(state.RevertCoefficient("Nd"));
  EXPECT_EQ(state.set()->Find("Nd")->quantity.text, "-139e-5");
  EXPECT_EQ(state.NumEdits(), 0);
  EXPECT_DOUBLE_EQ(state.Current().characteristics.turning->advance.value(), advance);
  ASSERT_TRUE(state.SetCoefficient("Nr", -0.002));
  ASSERT_TRUE(state.SelectSet("chislett1965-linear"));
  ASSERT_TRUE(state.SetCoefficient("Nr", -0.003));
  EXPECT_EQ(state.NumEdits(), 2);  // edits of every set count
  state.RevertAll();
  EXPECT_EQ(state.NumEdits(), 0);
}

TEST(AppState, OpeningAnotherDatabaseNeverDropsEditsSilently) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  ASSERT_TRUE(state.SetCoefficient("Nd", -0.002));
  EXPECT_FALSE(state.OpenDatabase(Mariner(), false));
  EXPECT_TRUE(HasError(state, "unsaved"));
  EXPECT_EQ(state.set()->Find("Nd")->value(), -0.002);
  EXPECT_TRUE(state.OpenDatabase(Mariner(), true));
  EXPECT_EQ(state.NumEdits(), 0);
}

TEST(AppState, SaveWritesAtomicallyWithBackupAndMarksHandEdits) {
  const std::string dir = shipfit::testing::TempDir("gui_save");
  const std::string path = dir + "/mariner.xml";
  fs::copy_file(Mariner(), path);
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(path, false));
  ASSERT_TRUE(state.SetCoefficient("Nd", -0.0015));
  ASSERT_TRUE(state.Save(""));
  EXPECT_EQ(state.NumEdits(), 0);
  EXPECT_TRUE(fs::exists(path + ".bak"));
  EXPECT_EQ(ReadFile(path + ".bak"), ReadFile(Mariner()));
  const Database saved = ReadDatabase(path);
  const CoefficientSet& set = saved.ships[0].sets[0];
  const Coefficient* nd = set.Find("Nd");
  EXPECT_EQ(nd->quantity.text, "-0.0015");
  EXPECT_EQ(nd->provenance, Provenance::kPublished);  // kept
  EXPECT_NE(nd->source.find("Chislett and Strom-Tejsen 1965; edited in shipfit-gui "), std::string::npos) << nd->source;
  EXPECT_NE(nd->source.find("(file value -139e-5)"), std::string::npos) << nd->source;
  EXPECT_EQ(set.Find("Yv")->quantity.text, "-1160e-5");  // untouched values keep their text
  EXPECT_EQ(set.Find("Yv")->source, "Chislett and Strom-Tejsen 1965");
  // A second edit replaces the marker instead of adding another.
  ASSERT_TRUE(state.SetCoefficient("Nd", -0.0016));
  ASSERT_TRUE(state.Save(""));
  const std::string source = ReadDatabase(path).ships[0].sets[0].Find("Nd")->source;
  EXPECT_EQ(source.find("edited in shipfit-gui"), source.rfind("edited in shipfit-gui")) << source;
  EXPECT_NE(source.find("(file value -0.0015)"), std::string::npos) << source;
}

TEST(AppState, AFailedSaveKeepsTheEdits) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  ASSERT_TRUE(state.SetCoefficient("Nd", -0.002));
  EXPECT_FALSE(state.Save("/nonexistent-directory/x.xml"));
  EXPECT_TRUE(HasError(state, "x.xml"));
  EXPECT_EQ(state.NumEdits(), 1);
  EXPECT_EQ(state.set()->Find("Nd")->value(), -0.002);
}

TEST(AppState, LinearTermsAreTheSetsDegreeOneTerms) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  const SimulationRun full = state.Current();
  state.SetEquations(EquationSet::kLinearTerms);
  ASSERT_NE(state.model(), nullptr);
  std::vector<std::string> expected;
  for (const Coefficient& c : state.set()->coefficients) {
    if (c.term.IsLinear()) expected.push_back(c.name);
  }
  EXPECT_EQ(state.model()->names(), expected);
  // The published linear set's 12 coefficients are among them (with Y0u, N0u, degree 1 in u').
  const Database db = ReadDatabase(Mariner());
  for (const Coefficient& c : db.ships[0].FindSet("chislett1965-linear").coefficients) {
    EXPECT_GE(state.model()->IndexOf(c.name), 0) << c.name;
  }
  const SimulationRun& linear = state.Current();
  ASSERT_TRUE(linear.valid) << linear.error;
  EXPECT_GT(std::abs(linear.characteristics.turning->tactical_diameter.value() -
                     full.characteristics.turning->tactical_diameter.value()),
            10.0);
}

TEST(AppState, DriftCorrectionAndIntegratorSettingsReachTheRun) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  const double plain = state.Current().characteristics.turning->tactical_diameter.value();
  state.SetDriftCorrection(true);
  EXPECT_TRUE(state.model()->options().drift_correction);
  const double corrected = state.Current().characteristics.turning->tactical_diameter.value();
  EXPECT_GT(std::abs(corrected - plain), 1.0);
  state.SetIntegrator(IntegratorType::kRk4);
  EXPECT_TRUE(state.SetStep(0.1));
  EXPECT_FALSE(state.SetStep(-1.0));
  EXPECT_FALSE(state.SetTolerance(2.0));
  EXPECT_TRUE(state.Current().valid);
  EXPECT_NEAR(state.Current().characteristics.turning->tactical_diameter.value(), corrected, 0.5);
}

TEST(AppState, ManoeuvreSpecAndInputsRoundTrip) {
  AppState state;
  ASSERT_TRUE(state.SetManoeuvreSpec("zigzag:-20/20"));
  EXPECT_EQ(state.manoeuvre().type, ManoeuvreType::kZigzag);
  EXPECT_EQ(state.manoeuvre().side, -1);
  EXPECT_EQ(state.manoeuvre().Spec(), "zigzag:-20/20");
  EXPECT_FALSE(state.SetManoeuvreSpec("loop:3"));
  EXPECT_EQ(state.spec().text, "zigzag:-20/20");
  ManoeuvreInput in = state.manoeuvre();
  in.type = ManoeuvreType::kPullout;
  in.rudder_deg = 30;
  ASSERT_TRUE(state.SetManoeuvre(in));
  EXPECT_EQ(state.spec().text, "pullout:-30");
  EXPECT_FALSE(state.SetManoeuvreSpec("rudder:/no/such/table.csv"));
  EXPECT_TRUE(HasError(state, "table.csv"));
}

TEST(AppState, AcceptedFitValuesAreWrittenAsShipfitFitWritesThem) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  const std::uint64_t generation = state.database_generation();
  EXPECT_FALSE(state.ApplyFittedValues(generation + 1, "mariner", "chislett1965-nonlinear", {}, {}));
  FittedValue v;
  v.name = "Nd";
  v.value = -0.00141234567;
  v.std_error = 1.234567e-6;
  ASSERT_TRUE(state.ApplyFittedValues(generation, "mariner", "chislett1965-nonlinear", {v}, {"a.csv", "b.csv"}));
  const Coefficient* nd = state.set()->Find("Nd");
  EXPECT_EQ(nd->quantity.text, "-0.001412346");
  EXPECT_EQ(nd->std_error->text, "1.23e-06");
  EXPECT_EQ(nd->provenance, Provenance::kFitted);
  EXPECT_EQ(nd->source, "shipfit-gui fit to a.csv b.csv");
  EXPECT_EQ(nd->date, TodayIso());
  EXPECT_TRUE(state.IsEdited("Nd"));
}

TEST(Elasticity, AreTheLibrarysAtTheWorkingValues) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  ASSERT_TRUE(state.SetCoefficient("Nd", -0.0016));  // the base point is the edited set
  ElasticityRequest request;
  request.model = state.shared_model();
  request.spec = ManoeuvreSpec::Parse("turn:35");
  request.options = ElasticityOptions(state.Config());
  ElasticityResult result;
  ComputeElasticities(request, &result);
  ASSERT_TRUE(result.ok) << result.error;
  const auto metric = std::find(result.metrics.begin(), result.metrics.end(), "advance_m");
  ASSERT_NE(metric, result.metrics.end());
  EXPECT_EQ(std::find(result.metrics.begin(), result.metrics.end(), "length_m"), result.metrics.end());
  const std::size_t m = static_cast<std::size_t>(metric - result.metrics.begin());
  // By hand, for Nd, with the library's simulation configuration for differences.
  const int nd = request.model->IndexOf("Nd");
  EXPECT_EQ(result.values[static_cast<std::size_t>(nd)], -0.0016);
  auto advance = [&](double factor) {
    std::vector<double> p = request.model->parameters();
    p[static_cast<std::size_t>(nd)] *= factor;
    Trajectory run;
    Simulate(*request.model, request.spec, request.options.simulation, &run, &p);
    std::string text;
    return ComputeCharacteristics(run, request.spec, request.model->length(), request.model->design_speed(), &text)
        .turning->advance.value();
  };
  const double expected = (advance(1 + 1e-3) - advance(1 - 1e-3)) / (2e-3 * advance(1.0));
  ASSERT_TRUE(result.elasticity[static_cast<std::size_t>(nd)][m]);
  EXPECT_NEAR(*result.elasticity[static_cast<std::size_t>(nd)][m], expected, 1e-6 * std::abs(expected));
  ASSERT_TRUE(result.plus[static_cast<std::size_t>(nd)][m]);
  EXPECT_NEAR(*result.plus[static_cast<std::size_t>(nd)][m], advance(1.1), 1e-6 * advance(1.1));
  const std::vector<int> ranked = result.Ranked(static_cast<int>(m));
  ASSERT_GE(ranked.size(), 10u);
  for (std::size_t k = 1; k < ranked.size(); ++k) {
    EXPECT_GE(std::abs(*result.elasticity[static_cast<std::size_t>(ranked[k - 1])][m]),
              std::abs(*result.elasticity[static_cast<std::size_t>(ranked[k])][m]));
  }
}

TEST(Elasticity, AFailedBaseRunIsAMessage) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  ElasticityRequest request;
  request.model = state.shared_model();
  request.spec = ManoeuvreSpec::Parse("turn:35");
  request.options = ElasticityOptions(state.Config());
  request.options.relative_step = 0.5;  // invalid
  ElasticityResult result;
  ComputeElasticities(request, &result);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("relative step"), std::string::npos) << result.error;
}

TEST(Elasticity, TheWorkerKeepsOnlyTheNewestRequest) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  ElasticityWorker worker;
  for (std::uint64_t g = 1; g <= 3; ++g) {
    ElasticityRequest request;
    request.generation = g;
    request.model = state.shared_model();
    request.spec = ManoeuvreSpec::Parse("zigzag:10/10");
    request.options = ElasticityOptions(state.Config());
    worker.Request(std::move(request));
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while ((worker.busy() || worker.latest_generation() != 3) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(worker.latest_generation(), 3u);
  const ElasticityResult r = worker.Latest();
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_NE(std::find(r.metrics.begin(), r.metrics.end(), "overshoots_deg_1"), r.metrics.end());
}

TEST(FitJob, FitsInTheBackgroundWithProgressAndAcceptsIntoTheSet) {
  Session session;
  AppState& state = session.state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  session.fit_setup.free = {"Nd", "Nr"};
  session.ui.fit_trials = shipfit::testing::SourcePath("trials/mariner/turn35.csv");
  ASSERT_TRUE(session.StartFit());
  EXPECT_FALSE(session.StartFit());  // one at a time
  session.fit.Join();
  EXPECT_FALSE(session.fit.running());
  EXPECT_GE(session.fit.iteration(), 1);
  EXPECT_GE(session.fit.CostHistory().size(), 2u);
  session.BeginFrame();
  ASSERT_TRUE(session.fit_outcome.has_value());
  const FitOutcome& o = *session.fit_outcome;
  ASSERT_TRUE(o.ok) << o.error;
  EXPECT_TRUE(o.summary.converged) << o.summary.message;
  EXPECT_LT(o.summary.final_cost, o.summary.initial_cost);
  ASSERT_EQ(o.values.size(), 2u);
  EXPECT_TRUE(o.before.valid && o.after.valid);
  EXPECT_EQ(o.comparison_manoeuvre, "turn:35");
  const double fitted_nd = o.values[0].name == "Nd" ? o.values[0].value : o.values[1].value;
  EXPECT_EQ(state.NumEdits(), 0);  // nothing changes before the designer accepts
  ASSERT_TRUE(session.AcceptFit());
  EXPECT_EQ(state.NumEdits(), 2);
  EXPECT_EQ(state.set()->Find("Nd")->provenance, Provenance::kFitted);
  EXPECT_NEAR(state.set()->Find("Nd")->value(), fitted_nd, 1e-6 * std::abs(fitted_nd));
}

// The fit job is the library's fit workflow on the session's working values: an edited (unsaved)
// value starts it, and its outcome is RunFitWorkflow's of that working set, to the last bit.
TEST(FitJob, FitsTheEditedWorkingValuesThroughTheFitWorkflow) {
  Session session;
  AppState& state = session.state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  const double nd = state.set()->Find("Nd")->value();
  ASSERT_TRUE(state.SetCoefficient("Nd", 0.9 * nd));
  session.fit_setup.free = {"Nd", "Nr"};
  session.ui.fit_trials = shipfit::testing::SourcePath("trials/mariner/turn35.csv");
  ASSERT_TRUE(session.StartFit());
  session.fit.Join();
  session.BeginFrame();
  ASSERT_TRUE(session.fit_outcome.has_value());
  const FitOutcome& o = *session.fit_outcome;
  ASSERT_TRUE(o.ok) << o.error;

  ASSERT_NE(state.model_subject(), nullptr);
  const FitSubject& subject = *state.model_subject();
  EXPECT_EQ(subject.set.Find("Nd")->value(), 0.9 * nd) << "the working value, not the file's";
  FitWorkflowOptions options;
  options.setup.free = "Nd,Nr";
  options.setup.default_bounds = false;
  options.identification.verbose = false;
  options.identification.threads = 1;
  FitWorkflowResult direct;
  const std::vector<Trial> trials = {PrepareTrial(session.ui.fit_trials, ReadTrajectoryCsv(session.ui.fit_trials))};
  RunFitWorkflow(subject, trials, options, &direct);
  EXPECT_EQ(o.start, direct.model->parameters());
  EXPECT_EQ(o.fitted, direct.parameters);
  EXPECT_EQ(o.summary.final_cost, direct.summary.final_cost);
  ASSERT_EQ(o.values.size(), direct.fitted.size());
  for (std::size_t j = 0; j < o.values.size(); ++j) {
    EXPECT_EQ(o.values[j].name, direct.fitted[j].name);
    EXPECT_EQ(o.values[j].value, direct.fitted[j].value);
    EXPECT_EQ(o.values[j].start, direct.fitted[j].start);
  }
  EXPECT_EQ(o.values[0].name == "Nd" ? o.values[0].start : o.values[1].start, 0.9 * nd);
  EXPECT_EQ(o.report["set"].AsString(), "chislett1965-nonlinear");
  EXPECT_EQ(o.report["start"].AsString(), "set values");
  // ... and what the job computed when it called Identify() itself: the free names alone, no bounds.
  FitConfig config;
  config.free = {"Nd", "Nr"};
  std::vector<double> p = o.start;
  IdentificationSummary summary;
  Identify(*state.model(), trials, config, options.identification, &p, &summary);
  EXPECT_EQ(p, o.fitted);
  EXPECT_EQ(summary.final_cost, o.summary.final_cost);
}

TEST(FitJob, CancelStopsTheFitAndChangesNothing) {
  Session session;
  AppState& state = session.state;
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  session.fit_setup.free = FitSetup::Preset(*state.set(), false);
  session.fit_setup.shooting = ShootingType::kSingle;
  session.ui.fit_trials = shipfit::testing::SourcePath("trials/mariner/zigzag10.csv");
  ASSERT_TRUE(session.StartFit());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (session.fit.running() && session.fit.iteration() < 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  session.fit.Cancel();
  session.fit.Join();
  session.BeginFrame();
  ASSERT_TRUE(session.fit_outcome.has_value());
  EXPECT_TRUE(session.fit_outcome->cancelled);
  EXPECT_FALSE(session.fit_outcome->summary.converged);
  EXPECT_EQ(state.NumEdits(), 0);
}

TEST(FitJob, BadFitInputIsAMessage) {
  Session session;
  AppState& state = session.state;
  EXPECT_FALSE(session.StartFit());  // no database
  ASSERT_TRUE(state.OpenDatabase(Mariner(), false));
  session.ui.fit_trials = shipfit::testing::SourcePath("trials/mariner/turn35.csv");
  EXPECT_FALSE(session.StartFit());  // nothing free
  session.fit_setup.free = {"Nd"};
  session.ui.fit_trials = "/no/such/trial.csv";
  EXPECT_FALSE(session.StartFit());
  EXPECT_TRUE(HasError(state, "trial.csv"));
  state.SetEquations(EquationSet::kLinearTerms);
  session.fit_setup.free = {"Nvvr"};
  session.ui.fit_trials = shipfit::testing::SourcePath("trials/mariner/turn35.csv");
  EXPECT_FALSE(session.StartFit());
  EXPECT_TRUE(HasError(state, "Nvvr"));
}

}  // namespace
}  // namespace shipfit::gui

namespace shipfit::gui {
namespace {

// An MMG ship in the GUI: self-propelled by default, the revolutions and wind controls change the run.
TEST(AppState, SimulatesAnMmgShipWithRevolutionsAndWindControls) {
  AppState state;
  ASSERT_TRUE(state.OpenDatabase(shipfit::testing::SourcePath("coefficients/kvlcc2.xml"), false));
  ASSERT_TRUE(state.SetManoeuvreSpec("turn:35"));
  const double td_self = state.Current().characteristics.turning->tactical_diameter.value();
  ASSERT_TRUE(state.Current().valid) << state.Current().error;
  EXPECT_NEAR(td_self / 7.0, 3.118, 0.01);
  ASSERT_TRUE(state.SetRevolutions(14.0));
  ASSERT_TRUE(state.Current().valid) << state.Current().error;
  EXPECT_NE(state.Current().characteristics.turning->tactical_diameter.value(), td_self);
  EXPECT_FALSE(state.SetRevolutions(-1.0));
  EXPECT_TRUE(state.SetWind(3.0, 90.0));
  EXPECT_TRUE(state.Current().valid) << state.Current().error;
}

}  // namespace
}  // namespace shipfit::gui
