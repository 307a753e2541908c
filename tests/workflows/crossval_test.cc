// Cross-validation (workflows/crossval.h): the folds partition the trials, each fold is fitted without its
// held-out trials, and a start 15 % off the truth is improved on the held-out windows in every fold.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/workflows/crossval.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

std::vector<PredictionTrial> SeaTrials() {
  std::vector<PredictionTrial> trials;
  for (const char* f : {"turn+35-raw.csv", "zigzag+20-raw.csv", "turn-20-raw.csv"}) {
    const std::string path = testing::SourcePath(std::string("trials/kvlcc2-sea/imported/") + f);
    trials.push_back({path, ReadTrajectoryCsv(path)});
  }
  return trials;
}

CrossValidationOptions Options(const std::string& folds) {
  CrossValidationOptions o;
  o.fit.setup.free = "Yv,Nr";
  o.fit.setup.shooting = "single";
  o.fit.setup.sigma = "x=0.05,y=0.05,psi=0.3,u=0.01,v=0.01,r=0.2";
  o.fit.identification.initial_state = InitialStateMode::kPrior;
  o.folds = folds;
  o.prediction.horizons = {10.0, 30.0};
  return o;
}

TEST(CrossValidation, EveryFoldImprovesAStartOffTheTruth) {
  Database db = ReadDatabase(testing::SourcePath("trials/kvlcc2-sea/truth.xml"));
  CoefficientSet& set = db.ships[0].sets[0];
  for (const char* n : {"Yv", "Nr"}) set.Find(n)->quantity = Quantity::FromValue(1.15 * set.Find(n)->value());
  const std::vector<PredictionTrial> trials = SeaTrials();
  CrossValidationResult cv;
  RunCrossValidation(db, "", "", trials, Options("loto"), &cv);
  ASSERT_EQ(cv.folds.size(), 3u);
  for (std::size_t f = 0; f < 3; ++f) {
    const FoldResult& fold = cv.folds[f];
    ASSERT_EQ(fold.held_out.size(), 1u) << fold.message;
    EXPECT_EQ(fold.held_out[0], trials[f].file);
    EXPECT_EQ(fold.trained.size(), 2u);
    EXPECT_TRUE(std::find(fold.trained.begin(), fold.trained.end(), fold.held_out[0]) == fold.trained.end());
    EXPECT_TRUE(fold.converged) << fold.message;
    ASSERT_EQ(fold.after.size(), 2u);
    EXPECT_LT(fold.after[1].endpoint_mse_m2, fold.start[1].endpoint_mse_m2) << f;
  }
  EXPECT_EQ(cv.verdict_horizon, 30.0);  // the horizon closest to 60 s
  EXPECT_EQ(cv.folds_improved, 3);
  EXPECT_TRUE(cv.improves);
  EXPECT_NE(cv.verdict.find("improves the held-out 30 s endpoint MSE"), std::string::npos) << cv.verdict;
  const Json j = ToJson(cv);
  EXPECT_EQ(j["folds"].size(), 3u);
  EXPECT_EQ(j["subsets"]["in_every_fold"].size(), 2u);

  // K = 2 folds: trial i in fold i mod 2.
  RunCrossValidation(db, "", "", trials, Options("2"), &cv);
  ASSERT_EQ(cv.folds.size(), 2u);
  EXPECT_EQ(cv.folds[0].held_out.size(), 2u);
  EXPECT_EQ(cv.folds[1].held_out.size(), 1u);
  EXPECT_THROW(RunCrossValidation(db, "", "", trials, Options("4"), &cv), InputError);
  EXPECT_THROW(RunCrossValidation(db, "", "", trials, Options("one"), &cv), InputError);
}

}  // namespace
}  // namespace shipfit
