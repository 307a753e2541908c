// The study workflow: ReadStudy on the shipped studies and on bad input (messages with the study's
// line), RunStudy on a small study (fit, predictions, analyses).
#include "shipfit/workflows/study.h"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

void Write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

// The message of the InputError ReadStudy throws ("" when it reads).
std::string ReadError(const std::string& path) {
  try {
    ReadStudy(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadStudy, ReadsTheShippedMarinerStudy) {
  const Study s = ReadStudy(testing::SourcePath("trials/mariner-study.xml"));
  EXPECT_EQ(s.ship_id, "mariner");
  EXPECT_EQ(s.set_name, "chislett1965-nonlinear");
  ASSERT_EQ(s.manoeuvres.size(), 4u);
  EXPECT_EQ(s.manoeuvres[1].spec.text, "turn:-35");
  ASSERT_EQ(s.trials.size(), 4u);
  EXPECT_EQ(s.trials[0].label, "turn35");
  EXPECT_EQ(s.trials[2].data_uncertainty_percent, 2.0);
  EXPECT_GT(s.trials[0].data.size(), 100u);
  ASSERT_TRUE(s.fit.has_value());
  EXPECT_EQ(s.fit->free, (std::vector<std::string>{"Yv", "Yr", "Nv", "Nr", "Yd", "Nd", "Yvvv", "Nvvr"}));
  EXPECT_EQ(s.fit->trials, (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(s.fit->shooting, ShootingType::kAuto);
  EXPECT_EQ(s.fit->max_iterations, 100);
  ASSERT_EQ(s.sensitivities.size(), 2u);
  EXPECT_EQ(s.sensitivities[1].metrics.size(), 3u);
  ASSERT_EQ(s.uncertainties.size(), 2u);
  EXPECT_EQ(s.uncertainties[0].sigma, 0.05);
  EXPECT_EQ(s.uncertainties[0].samples, 300);
  EXPECT_TRUE(s.uncertainties[1].from_fit);
  EXPECT_TRUE(s.uncertainties[1].fitted);
  EXPECT_EQ(s.uncertainties[1].seed, 2u);
  ASSERT_TRUE(s.reference.has_value());
  EXPECT_EQ(s.reference->label, "truth");
  // The study, the database, four trials and the reference.
  EXPECT_EQ(s.input_files.size(), 7u);
}

TEST(ReadStudy, ReadsTheShippedKvlcc2Study) {
  const Study s = ReadStudy(testing::SourcePath("trials/kvlcc2-study.xml"));
  EXPECT_EQ(s.ship_id, "kvlcc2-7m");
  EXPECT_EQ(s.set_name, "yasukawa2015");
  EXPECT_EQ(s.manoeuvres.size(), 4u);
  EXPECT_TRUE(s.trials.empty());
  EXPECT_FALSE(s.fit.has_value());
  ASSERT_EQ(s.sensitivities.size(), 1u);
  EXPECT_EQ(s.sensitivities[0].coefficients.size(), 10u);
  ASSERT_EQ(s.uncertainties.size(), 1u);
  EXPECT_EQ(s.uncertainties[0].samples, 100);
}

TEST(ReadStudy, ReadsTheShippedSeaTrialStudy) {
  const Study s = ReadStudy(testing::SourcePath("trials/kvlcc2-sea-study.xml"));
  EXPECT_EQ(s.ship_id, "kvlcc2-7m-start");
  ASSERT_EQ(s.trials.size(), 5u);
  ASSERT_TRUE(s.crossval.has_value());
  EXPECT_EQ(s.crossval->setup.free, "Yv,Yr,Nv,Nr,wind_cx,wind_cy,wind_cn");
  EXPECT_EQ(s.crossval->trials.size(), 5u);
  EXPECT_EQ(s.crossval->folds, "loto");
  EXPECT_EQ(s.crossval->horizons, (std::vector<double>{10.0, 30.0, 60.0}));
  EXPECT_EQ(s.crossval->initial_state, InitialStateMode::kPrior);
  EXPECT_FALSE(s.fit.has_value());
}

TEST(ReadStudy, ErrorsNameTheStudyLineAndElement) {
  const std::string dir = testing::TempDir("workflows_study_errors");
  const std::string ship = testing::SourcePath("coefficients/mariner.xml");
  const std::string trial = testing::SourcePath("trials/mariner/turn35.csv");
  const std::string head = "<study ship=\"" + ship + "\">\n<manoeuvre spec=\"turn:35\"/>\n";
  const std::string two_trials = "<trial file=\"" + trial + "\" manoeuvre=\"turn:35\" label=\"a\"/>\n<trial file=\"" +
                                 trial + "\" manoeuvre=\"turn:35\" label=\"b\"/>\n";
  const struct {
    std::string body, message;
  } cases[] = {
      {"<fit free=\"Nr\" shooting=\"sometimes\"/>\n<trial file=\"" + trial + "\" manoeuvre=\"turn:35\"/>\n",
       "study.xml:3: <fit>: shooting=\"sometimes\": expected auto, single or multiple:SEGMENT_S"},
      {"<trial file=\"" + trial + "\"/>\n<fit free=\"Nr,Xyz\"/>\n",
       "study.xml:4: <fit>: free: coefficient 'Xyz' is not in set"},
      {"<uncertainty manoeuvre=\"turn:35\" sigma=\"2\"/>\n",
       "study.xml:3: <uncertainty>: sigma=\"2\" must be in (0, 1] (relative)"},
      {"<sensitivity manoeuvre=\"turn:35\" model=\"fitted\"/>\n",
       "study.xml:3: <sensitivity>: model=\"fitted\" needs a <fit>"},
      {"<manoeuvre spec=\"turn:35\"/>\n", "study.xml:3: <manoeuvre>: manoeuvre \"turn:35\" twice"},
      {"<trial file=\"" + trial + "\" manoeuvre=\"turn:35\"/>\n<crossval free=\"Nr\"/>\n",
       "study.xml:4: <crossval>: cross-validation needs at least two trials"},
      {two_trials + "<crossval free=\"Nr\" folds=\"3\" horizon=\"10,-5\"/>\n",
       "study.xml:5: <crossval>: horizon '10,-5': expected horizons in seconds"},
      {two_trials + "<crossval free=\"Nr\" initial_state=\"guessed\"/>\n",
       "study.xml:5: <crossval>: initial_state=\"guessed\": expected estimated, measured or prior"},
      {"<crossval file=\"cv.json\" free=\"Nr\"/>\n",
       "study.xml:3: <crossval>: free= goes with a computed crossval, not with file="},
      {"<crossval free=\"Nr\" folds=\"3\" colinearity=\"4\"/>\n",
       "study.xml:3: <crossval>: unknown attribute 'colinearity'"},
      {two_trials + "<crossval free=\"auto:Nr,Nx\"/>\n",
       "study.xml:5: <crossval>: free: coefficient 'Nx' is not in set"},
  };
  for (const auto& c : cases) {
    const std::string path = dir + "/study.xml";
    Write(path, head + c.body + "</study>\n");
    const std::string message = ReadError(path);
    EXPECT_NE(message.find(c.message), std::string::npos) << message << "\nexpected: " << c.message;
  }
  EXPECT_NE(ReadError(dir + "/absent.xml").find("absent.xml: no such study file"), std::string::npos);
  // A preset or auto is expanded by the fit, not checked as names.
  for (const char* free : {"linear", "auto", "auto:Nr,Yv"}) {
    Write(dir + "/study.xml", head + two_trials + "<crossval free=\"" + free + "\"/>\n</study>\n");
    EXPECT_EQ(ReadError(dir + "/study.xml"), "") << free;
  }
}

TEST(RunStudy, FitsAndPredictsASmallStudy) {
  const std::string dir = testing::TempDir("workflows_study_run");
  const std::string path = dir + "/small.xml";
  Write(path, "<study ship=\"" + testing::SourcePath("coefficients/mariner.xml") +
                  "\">\n"
                  "<trial file=\"" + testing::SourcePath("trials/mariner/turn35.csv") +
                  "\" manoeuvre=\"turn:35\" data_uncertainty_percent=\"1\"/>\n"
                  "<fit free=\"Nr,Nd\" shooting=\"single\" max_iterations=\"30\"/>\n"
                  "<sensitivity manoeuvre=\"turn:35\" coefficients=\"Nr\" metrics=\"tactical_diameter_m\"/>\n"
                  "</study>\n");
  const Study study = ReadStudy(path);
  StudyOptions options;
  std::vector<std::string> lines;
  options.progress = [&lines](const std::string& line) { lines.push_back(line); };
  StudyResult result;
  RunStudy(study, options, &result);

  ASSERT_TRUE(result.has_fit);
  EXPECT_TRUE(result.fit.converged);
  ASSERT_EQ(result.fit.coefficients.size(), 2u);
  EXPECT_LT(result.fit.final_cost, result.fit.initial_cost);
  EXPECT_EQ(result.fit_report["coefficients"].size(), 2u);
  // The fitted set carries the fitted values exactly, with their provenance.
  for (const CoefficientEstimate& e : result.fit.coefficients) {
    const Coefficient* c = result.fitted_set.Find(e.name);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->value(), e.value * result.db_model->ConventionSign(e.index));
    EXPECT_EQ(c->provenance, Provenance::kFitted);
    EXPECT_EQ(c->source, "shipfit report fit");
  }
  ASSERT_TRUE(result.fit_model != nullptr);

  ASSERT_EQ(result.trials.size(), 1u);
  const StudyTrialResult& t = result.trials[0];
  EXPECT_EQ(t.u0_source, "trial comment U0_mps");
  EXPECT_GT(t.u0, 0.0);
  ASSERT_TRUE(t.has_fit) << t.fit_error;
  ASSERT_TRUE(t.db_prediction.has_value()) << t.prediction_error;
  ASSERT_TRUE(t.fit_prediction.has_value()) << t.prediction_error;
  EXPECT_FALSE(t.fit_prediction->diverged);
  // The fit to this very trial predicts it at least as well as the database does.
  EXPECT_LE(t.fit_prediction->position_rms_m, t.db_prediction->position_rms_m * 1.01);
  // The Mariner's measured and predicted tactical diameters: about 1000 m, within 20 % of each other.
  const double measured = t.measured_c.turning->tactical_diameter.value();
  const double fitted = t.fit_c.turning->tactical_diameter.value();
  EXPECT_GT(measured, 500.0);
  EXPECT_NEAR(fitted, measured, 0.2 * measured);

  ASSERT_EQ(result.sensitivities.size(), 1u);
  EXPECT_TRUE(result.sensitivities[0].computed);
  EXPECT_EQ(result.sensitivities[0].data["elasticities"].size(), 1u);
  EXPECT_FALSE(lines.empty());

  // The ITTC comparison of both predictions over the turn's five characteristics; no uncertainty
  // analysis of turn:35 in this study, so E without U_V.
  EXPECT_EQ(t.validation_uncertainty, -1);
  ASSERT_EQ(t.db_validation.rows.size(), 5u);
  ASSERT_EQ(t.fit_validation.rows.size(), 5u);
  EXPECT_EQ(t.db_validation.rows[4].metric, "tactical_diameter_m");
  EXPECT_EQ(*t.fit_validation.rows[4].predicted, fitted);
  EXPECT_EQ(*t.fit_validation.rows[4].e, measured - fitted);
  EXPECT_FALSE(t.fit_validation.rows[4].u_v.has_value());
  EXPECT_EQ(t.db_validation.compared, 0);
}

// <crossval>: the folds of `shipfit crossval` over the study's trials, its CV.json in the result; the same
// element with file= reuses that CV.json.
TEST(RunStudy, CrossValidatesOverTheStudysTrials) {
  const std::string dir = testing::TempDir("workflows_study_crossval");
  const std::string path = dir + "/cv.xml";
  std::string trials;
  for (const char* t : {"turn+35-raw.csv|turn:35", "zigzag+20-raw.csv|zigzag:20/20", "turn-20-raw.csv|turn:-20"}) {
    const std::string entry = t;
    trials += "<trial file=\"" + testing::SourcePath("trials/kvlcc2-sea/imported/" + entry.substr(0, entry.find('|'))) +
              "\" manoeuvre=\"" + entry.substr(entry.find('|') + 1) + "\"/>\n";
  }
  Write(path, "<study ship=\"" + testing::SourcePath("trials/kvlcc2-sea/truth.xml") + "\">\n" + trials +
                  "<crossval free=\"Yv,Nr\" shooting=\"single\" horizon=\"10,30\" initial_state=\"prior\" "
                  "sigma=\"x=0.05,y=0.05,psi=0.3,u=0.01,v=0.01,r=0.2\" max_iterations=\"30\"/>\n</study>\n");
  const Study study = ReadStudy(path);
  ASSERT_TRUE(study.crossval.has_value());
  EXPECT_EQ(study.crossval->trials, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(study.crossval->horizons, (std::vector<double>{10.0, 30.0}));
  EXPECT_EQ(study.crossval->initial_state, InitialStateMode::kPrior);
  EXPECT_TRUE(study.crossval->setup.default_bounds);
  StudyResult result;
  RunStudy(study, StudyOptions(), &result);
  ASSERT_TRUE(result.crossval.has_value());
  EXPECT_TRUE(result.crossval->computed);
  const Json& cv = result.crossval->data;
  ASSERT_EQ(cv["folds"].size(), 3u);
  EXPECT_EQ(cv["folds"][0]["held_out"][0].AsString(), study.trials[0].path);
  EXPECT_EQ(cv["start"].size(), 2u);
  // The truth is the start: the fit can only match it (within the noise), never improve much.
  EXPECT_NE(cv["verdict"].AsString().find("held-out 30 s endpoint MSE"), std::string::npos) << cv["verdict"].AsString();

  // Reused: the CV.json as written by shipfit crossval.
  const std::string cv_path = dir + "/cv.json";
  Write(cv_path, cv.Dump());
  const std::string reuse = dir + "/reuse.xml";
  Write(reuse, "<study ship=\"" + testing::SourcePath("trials/kvlcc2-sea/truth.xml") + "\">\n<crossval file=\"cv.json\"/>\n</study>\n");
  const Study again = ReadStudy(reuse);
  StudyResult reused;
  RunStudy(again, StudyOptions(), &reused);
  ASSERT_TRUE(reused.crossval.has_value());
  EXPECT_FALSE(reused.crossval->computed);
  EXPECT_EQ(reused.crossval->data.Dump(), cv.Dump());
}

TEST(RunStudy, AnUncertaintyOfTheTrialsManoeuvreGivesU_V) {
  const std::string dir = testing::TempDir("workflows_study_uv");
  const std::string path = dir + "/uv.xml";
  Write(path, "<study ship=\"" + testing::SourcePath("coefficients/mariner.xml") +
                  "\">\n"
                  "<trial file=\"" + testing::SourcePath("trials/mariner/turn35.csv") +
                  "\" manoeuvre=\"turn:35\" data_uncertainty_percent=\"2\"/>\n"
                  "<uncertainty manoeuvre=\"turn:35\" sigma=\"0.05\" samples=\"40\" seed=\"3\" band_samples=\"0\"/>\n"
                  "</study>\n");
  StudyResult result;
  RunStudy(ReadStudy(path), StudyOptions(), &result);
  ASSERT_EQ(result.trials.size(), 1u);
  const StudyTrialResult& t = result.trials[0];
  EXPECT_EQ(t.validation_uncertainty, 0);
  ASSERT_EQ(t.db_validation.rows.size(), 5u);
  EXPECT_EQ(t.db_validation.compared, 5);
  const ValidationRow& td = t.db_validation.rows[4];
  const double std_dev = result.uncertainties[0].data["metrics"]["tactical_diameter_m"]["std"].AsNumber();
  EXPECT_DOUBLE_EQ(*td.u_v, std::hypot(0.02 * std::abs(*td.measured), 2.0 * std_dev));
  EXPECT_EQ(*td.validated, std::abs(*td.e) <= *td.u_v);
}

}  // namespace
}  // namespace shipfit
