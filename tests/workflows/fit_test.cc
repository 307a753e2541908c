// The fit workflow: free-set presets, the setup's conversion to the internal convention and its
// messages, and a whole fit to a synthetic Mariner trial.
#include "shipfit/workflows/fit.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/workflows/simulation.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

using Names = std::vector<std::string>;

Database Mariner() { return ReadDatabase(testing::SourcePath("coefficients/mariner.xml")); }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SelectFreeCoefficients, MarinerPresetsAndLists) {
  const Database db = Mariner();
  const CoefficientSet& set = db.ships[0].FindSet("chislett1965-nonlinear");
  const Names linear = SelectFreeCoefficients(set, "linear", "");
  // Degree counts every factor of the term: the asymmetry terms Y0u, N0u are linear in u.
  EXPECT_EQ(linear, (Names{"Xu", "Yv", "Nv", "Yr", "Nr", "Yd", "Nd", "Y0u", "N0u"}));
  const Names nonlinear = SelectFreeCoefficients(set, " nonlinear ", "Xuu");
  EXPECT_EQ(std::count(nonlinear.begin(), nonlinear.end(), "Yvvv"), 1);
  EXPECT_EQ(std::count(nonlinear.begin(), nonlinear.end(), "Xuu"), 0);
  EXPECT_EQ(std::count(nonlinear.begin(), nonlinear.end(), "Yv"), 0);
  EXPECT_EQ(std::count(nonlinear.begin(), nonlinear.end(), "Xudot"), 0);
  EXPECT_EQ(SelectFreeCoefficients(set, "Nr,Yv", "Yv"), (Names{"Nr"}));
}

TEST(SelectFreeCoefficients, MmgHullNames) {
  const Database db = ReadDatabase(testing::SourcePath("coefficients/kvlcc2.xml"));
  const CoefficientSet& set = db.ships[0].sets[0];
  EXPECT_EQ(SelectFreeCoefficients(set, "linear", ""), (Names{"Yv", "Yr", "Nv", "Nr"}));
  EXPECT_EQ(SelectFreeCoefficients(set, "nonlinear", ""),
            (Names{"Xvv", "Xvr", "Xrr", "Xvvvv", "Yvvv", "Yvvr", "Yvrr", "Yrrr", "Nvvv", "Nvvr", "Nvrr", "Nrrr"}));
}

TEST(SelectFreeCoefficients, Messages) {
  const Database db = Mariner();
  const CoefficientSet& set = db.ships[0].sets[0];
  EXPECT_EQ(ErrorOf([&] { SelectFreeCoefficients(set, "Nr,Nope", "", " of ship 'mariner' (m.xml)"); }),
            "--free: coefficient 'Nope' is not in set 'chislett1965-nonlinear' of ship 'mariner' (m.xml)" +
                UnknownNameHint("Nope", set.Names(), "the set has"));
  // The closest name and the set's names (issue 20).
  const std::string typo = ErrorOf([&] { SelectFreeCoefficients(set, "Yv,Nrr", ""); });
  EXPECT_NE(typo.find("'Nrr' is not in set 'chislett1965-nonlinear'; did you mean Nr? (the set has Xudot, "),
            std::string::npos)
      << typo;
  EXPECT_EQ(ErrorOf([&] { SelectFreeCoefficients(set, "Nr,Nr", ""); }), "--free: 'Nr' twice");
  EXPECT_EQ(ErrorOf([&] { SelectFreeCoefficients(set, "Nr", "Zz"); }),
            "--fixed: coefficient 'Zz' is not in the set" + UnknownNameHint("Zz", set.Names(), "the set has"));
  EXPECT_EQ(ErrorOf([&] { SelectFreeCoefficients(set, "Nr", "Nr"); }), "--free selects no coefficient (Nr)");
  EXPECT_EQ(ErrorOf([&] { SelectFreeCoefficients(set, "missing", ""); }),
            "--free selects no coefficient (missing)");
}

TEST(MakeFitConfig, StoredBoundsBecomeInternalAndPriors) {
  const Database db = Mariner();
  const Ship& ship = db.ships[0];
  const CoefficientSet& set = ship.sets[0];
  const auto model = BuildModel(ship, set, ModelOptions());
  const int yd = model->IndexOf("Yd");
  ASSERT_EQ(model->ConventionSign(yd), -1.0) << "port-positive rudder data";
  ASSERT_EQ(model->ConventionSign(model->IndexOf("Nr")), 1.0);
  FitSetupOptions setup;
  setup.free = "Yd,Nr";
  setup.bounds = {"Yd=0.001:0.004", "Nr=-0.01:0"};
  setup.priors = {"Nr=0.0002"};
  const FitConfig config = MakeFitConfig(*model, set, setup);
  EXPECT_EQ(config.free, (Names{"Yd", "Nr"}));
  EXPECT_EQ(config.bounds.at("Yd"), std::make_pair(-0.004, -0.001));
  EXPECT_EQ(config.bounds.at("Nr"), std::make_pair(-0.01, 0.0));
  EXPECT_DOUBLE_EQ(config.priors.at("Nr").mean, -166e-5);
  EXPECT_DOUBLE_EQ(config.priors.at("Nr").sigma, 0.0002);

  setup.bounds.clear();
  setup.priors.clear();
  setup.prior_sigma = 0.1;
  const FitConfig relative = MakeFitConfig(*model, set, setup);
  EXPECT_DOUBLE_EQ(relative.priors.at("Yd").mean, -278e-5);  // internal convention
  EXPECT_DOUBLE_EQ(relative.priors.at("Yd").sigma, 278e-6);
}

TEST(MakeFitConfig, MissingEstimatesGetPriors) {
  Database db = Mariner();
  Ship& ship = db.ships[0];
  CoefficientSet& set = ship.sets[0];
  set.Find("Nr")->provenance = Provenance::kEstimated;
  set.Find("Nr")->std_error = Quantity::FromValue(1e-4);
  set.Find("Yv")->provenance = Provenance::kEstimated;
  const auto model = BuildModel(ship, set, ModelOptions());
  FitSetupOptions setup;
  setup.free = "missing";
  const FitConfig config = MakeFitConfig(*model, set, setup);
  EXPECT_EQ(config.free, (Names{"Yv", "Nr"}));
  EXPECT_DOUBLE_EQ(config.priors.at("Nr").sigma, 1e-4);
  EXPECT_DOUBLE_EQ(config.priors.at("Yv").sigma, 0.3 * 1160e-5);
}

TEST(MakeFitConfig, Messages) {
  const Database db = Mariner();
  const CoefficientSet& set = db.ships[0].sets[0];
  const auto model = BuildModel(db.ships[0], set, ModelOptions());
  auto error = [&](FitSetupOptions setup) {
    if (setup.free.empty()) setup.free = "Nr";
    return ErrorOf([&] { MakeFitConfig(*model, set, setup); });
  };
  FitSetupOptions s;
  s.bounds = {"Nr=1"};
  EXPECT_EQ(error(s), "--bound: 'Nr=1' is not NAME=LO:HI");
  s.bounds = {"Zz=0:1"};
  EXPECT_EQ(error(s), "--bound: coefficient 'Zz' is not in the set" + UnknownNameHint("Zz", set.Names(), "the set has"));
  s.bounds = {"Nr=1:0"};
  EXPECT_EQ(error(s), "--bound: 'Nr=1:0': contradictory bounds (LO must be below HI)");
  s = FitSetupOptions();
  s.priors = {"Nr"};
  EXPECT_EQ(error(s), "--prior: 'Nr' is not NAME=SIGMA");
  s.priors = {"Zz=1"};
  EXPECT_EQ(error(s), "--prior: coefficient 'Zz' is not in the set" + UnknownNameHint("Zz", set.Names(), "the set has"));
  s.priors = {"Nr=0"};
  EXPECT_EQ(error(s), "--prior: the sigma of 'Nr' must be positive");
  s = FitSetupOptions();
  s.prior_sigma = -1;
  EXPECT_EQ(error(s), "--prior-sigma must be positive");
  s.prior_sigma = 0.1;
  s.free = "Xvd,Nr";
  Database zero = db;
  zero.ships[0].sets[0].Find("Xvd")->quantity = Quantity::FromValue(0.0);
  const auto zero_model = BuildModel(zero.ships[0], zero.ships[0].sets[0], ModelOptions());
  EXPECT_EQ(ErrorOf([&] { MakeFitConfig(*zero_model, zero.ships[0].sets[0], s); }),
            "--prior-sigma: 'Xvd' starts at zero; give --prior Xvd=SIGMA");
}

TEST(ApplyFitSetup, TextSettings) {
  FitSetupOptions setup;
  setup.loss = "huber:2";
  setup.shooting = "multiple:45";
  setup.sigma = "psi=0.2";
  IdentificationOptions options;
  ApplyFitSetup(setup, &options);
  EXPECT_EQ(options.loss, LossType::kHuber);
  EXPECT_EQ(options.loss_scale, 2.0);
  EXPECT_EQ(options.shooting, ShootingType::kMultiple);
  EXPECT_EQ(options.segment_length, 45.0);
  setup.loss = "l2";
  EXPECT_NE(ErrorOf([&] { ApplyFitSetup(setup, &options); }).find("--loss: 'l2'"), std::string::npos);
  setup.loss = "none";
  setup.shooting = "double";
  EXPECT_NE(ErrorOf([&] { ApplyFitSetup(setup, &options); }).find("--shooting: 'double'"), std::string::npos);
  setup.shooting = "auto";
  setup.sigma = "q=1";
  EXPECT_EQ(ErrorOf([&] { ApplyFitSetup(setup, &options); }).rfind("--sigma: ", 0), 0u);
}

TEST(RunFitWorkflow, RecoversASyntheticMarinerTruth) {
  const Database db = Mariner();
  // The truth: Nr and Yd 15 % larger than the database's start values (stored convention).
  Database truth = db;
  CoefficientSet& tset = truth.ships[0].sets[0];
  const double nr = 1.15 * tset.Find("Nr")->value(), yd = 1.15 * tset.Find("Yd")->value();
  tset.Find("Nr")->quantity = Quantity::FromValue(nr);
  tset.Find("Yd")->quantity = Quantity::FromValue(yd);
  const auto truth_model = BuildModel(truth.ships[0], tset, ModelOptions());
  ManoeuvreRunOptions run_options;
  run_options.simulation.integrator.tolerance = 1e-10;
  run_options.simulation.duration = 300.0;
  ManoeuvreRunResult run;
  RunManoeuvre(truth.ships[0], tset, *truth_model, ManoeuvreSpec::Parse("turn:35"), run_options, &run);
  const std::vector<Trial> trials = {PrepareTrial("synthetic.csv", run.run)};

  FitWorkflowOptions options;
  options.setup.free = "Nr,Yd";
  options.setup.shooting = "single";
  options.identification.verbose = false;
  options.command = "test";
  options.write_back.date = "2026-12-16";
  FitWorkflowResult result;
  RunFitWorkflow(db, "mariner", "", trials, options, &result);
  ASSERT_TRUE(result.summary.converged) << result.summary.message;
  ASSERT_EQ(result.fitted.size(), 2u);
  EXPECT_EQ(result.fitted[0].name, "Nr");
  EXPECT_NEAR(result.fitted[0].value, nr, 1e-4 * std::abs(nr));
  EXPECT_NEAR(result.fitted[1].value, yd, 1e-4 * std::abs(yd));  // stored convention: positive
  EXPECT_GT(result.fitted[1].value, 0.0);
  EXPECT_NEAR(result.fitted[0].start, -166e-5, 1e-15);
  EXPECT_EQ(result.start_note, "database values");

  const Coefficient* written = result.database.ships[0].sets[0].Find("Yd");
  EXPECT_EQ(written->provenance, Provenance::kFitted);
  EXPECT_EQ(written->source, "shipfit fit to synthetic.csv");
  EXPECT_EQ(written->date, "2026-12-16");
  EXPECT_NEAR(written->value(), yd, 1e-4 * std::abs(yd));
  EXPECT_EQ(db.ships[0].sets[0].Find("Yd")->provenance, Provenance::kPublished) << "the input is not changed";

  const Json& r = result.report;
  for (const char* key : {"shipfit_version", "command", "ship", "set", "start", "shooting", "initial_cost",
                          "final_cost", "iterations", "termination", "converged", "message", "time_s",
                          "rejected_simulations", "model_family", "reference_speed", "initial_state", "notes",
                          "num_residuals", "residual_variance", "coefficients", "correlation", "covariance_ok",
                          "condition_number", "singular_values", "weakest_combination", "trials"}) {
    EXPECT_TRUE(r.Has(key)) << key;
  }
  EXPECT_EQ(r["termination"].AsString(), "CONVERGENCE");
  EXPECT_EQ(r["initial_state"].AsString(), "estimated");
  EXPECT_EQ(r["model_family"].AsString(), "abkowitz");
  EXPECT_EQ(r["coefficients"][1]["name"].AsString(), "Yd");
  EXPECT_NEAR(r["coefficients"][1]["value"].AsNumber(), yd, 1e-4 * std::abs(yd));
  EXPECT_EQ(r["correlation"]["matrix"].size(), 2u);
  const Json& trial = r["trials"][0];
  EXPECT_EQ(trial["file"].AsString(), "synthetic.csv");
  EXPECT_LT(trial["rms"]["psi_deg"].AsNumber(), 1e-3);
  EXPECT_FALSE(trial["diverged"].AsBool());
  EXPECT_EQ(trial["manoeuvre"].AsString(), "turn:35");
  EXPECT_TRUE(trial["characteristics_measured"].Has("advance_m"));
  EXPECT_TRUE(trial["characteristics_resimulated"].Has("advance_m"));
}


// A synthetic turn of the Mariner whose Nr and Yd are 15 % larger than the database's.
std::vector<Trial> SyntheticTurn(const Database& db) {
  Database truth = db;
  CoefficientSet& tset = truth.ships[0].sets[0];
  tset.Find("Nr")->quantity = Quantity::FromValue(1.15 * tset.Find("Nr")->value());
  tset.Find("Yd")->quantity = Quantity::FromValue(1.15 * tset.Find("Yd")->value());
  const auto truth_model = BuildModel(truth.ships[0], tset, ModelOptions());
  ManoeuvreRunOptions run_options;
  run_options.simulation.integrator.tolerance = 1e-10;
  run_options.simulation.duration = 300.0;
  ManoeuvreRunResult run;
  RunManoeuvre(truth.ships[0], tset, *truth_model, ManoeuvreSpec::Parse("turn:35"), run_options, &run);
  return {PrepareTrial("synthetic.csv", run.run)};
}

FitWorkflowOptions NrYdSingle() {
  FitWorkflowOptions options;
  options.setup.free = "Nr,Yd";
  options.setup.shooting = "single";
  options.identification.verbose = false;
  options.command = "test";
  options.write_back.date = "2026-12-16";
  return options;
}

// The subject entry on the database's own ship and set is the database entry, to the last bit;
// only FIT.json's "start" names where the values came from.
TEST(RunFitWorkflow, ASubjectWithTheDatabaseValuesFitsAsTheDatabase) {
  const Database db = Mariner();
  const std::vector<Trial> trials = SyntheticTurn(db);
  FitWorkflowResult by_id, by_value;
  RunFitWorkflow(db, "mariner", "", trials, NrYdSingle(), &by_id);
  const FitSubject subject{db.ships[0], db.ships[0].sets[0], ModelOptions()};
  RunFitWorkflow(subject, trials, NrYdSingle(), &by_value);
  ASSERT_TRUE(by_value.summary.converged) << by_value.summary.message;
  EXPECT_EQ(by_value.parameters, by_id.parameters);
  EXPECT_EQ(by_value.summary.final_cost, by_id.summary.final_cost);
  EXPECT_EQ(by_value.summary.iterations, by_id.summary.iterations);
  ASSERT_EQ(by_value.summary.coefficients.size(), by_id.summary.coefficients.size());
  for (std::size_t j = 0; j < by_id.summary.coefficients.size(); ++j) {
    EXPECT_EQ(by_value.summary.coefficients[j].std_error, by_id.summary.coefficients[j].std_error);
    EXPECT_EQ(by_value.summary.coefficients[j].std_error_classic, by_id.summary.coefficients[j].std_error_classic);
  }
  EXPECT_EQ(by_value.summary.trials[0].initial_state, by_id.summary.trials[0].initial_state);
  EXPECT_EQ(by_id.start_note, "database values");
  EXPECT_EQ(by_value.start_note, "set values");
  Json a = by_id.report, b = by_value.report;
  for (Json* r : {&a, &b}) r->Set("time_s", 0.0).Set("start", std::string());
  EXPECT_EQ(a.Dump(), b.Dump());
  // The written-back set is the one in the database result; the subject entry has no database.
  EXPECT_TRUE(by_value.database.ships.empty());
  for (const char* name : {"Nr", "Yd"}) {
    const Coefficient* in_db = by_id.database.ships[0].sets[0].Find(name);
    EXPECT_EQ(by_id.set.Find(name)->value(), in_db->value());
    EXPECT_EQ(by_value.set.Find(name)->value(), in_db->value());
    EXPECT_EQ(by_value.set.Find(name)->provenance, Provenance::kFitted);
  }
  ASSERT_NE(by_value.model, nullptr);
  EXPECT_EQ(by_value.model->parameters(), by_id.model->parameters()) << "the model of the start values";
}

// Edited (unsaved) values of a working set that is not among the ship's sets, e.g. the GUI's: the fit
// starts from them, not from the database's, and writes back into the working set.
TEST(RunFitWorkflow, FitsTheEditedValuesOfAWorkingSet) {
  const Database db = Mariner();
  const std::vector<Trial> trials = SyntheticTurn(db);
  const double nr = 1.15 * db.ships[0].sets[0].Find("Nr")->value();
  FitSubject subject{db.ships[0], db.ships[0].sets[0], ModelOptions()};
  subject.set.name = "working";
  const double edited = 1.3 * subject.set.Find("Nr")->value();
  subject.set.Find("Nr")->quantity = Quantity::FromValue(edited);
  FitWorkflowResult result;
  RunFitWorkflow(subject, trials, NrYdSingle(), &result);
  ASSERT_TRUE(result.summary.converged) << result.summary.message;
  ASSERT_EQ(result.fitted.size(), 2u);
  EXPECT_EQ(result.fitted[0].name, "Nr");
  EXPECT_EQ(result.fitted[0].start, edited);
  EXPECT_NEAR(result.fitted[0].value, nr, 1e-4 * std::abs(nr));
  EXPECT_EQ(result.report["set"].AsString(), "working");
  EXPECT_EQ(result.set.name, "working");
  EXPECT_NEAR(result.set.Find("Nr")->value(), nr, 1e-4 * std::abs(nr));
  EXPECT_EQ(result.set.Find("Nr")->source, "shipfit fit to synthetic.csv");
  EXPECT_EQ(subject.set.Find("Nr")->value(), edited) << "the subject is not changed";
}

}  // namespace
}  // namespace shipfit
