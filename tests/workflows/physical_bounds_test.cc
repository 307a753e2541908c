// The physical ranges of the coefficients (schema PhysicalRangeOf) as the fit's default bounds: applied,
// narrowed by a user's bound, reported at the bound, dropped by --no-default-bounds, and a start outside.
#include <cmath>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/coefficients/schema.h"
#include "shipfit/core/error.h"
#include "shipfit/workflows/fit.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

std::vector<Trial> SeaTrials() {
  std::vector<Trial> trials;
  for (const char* f : {"turn+35-raw.csv", "zigzag+20-raw.csv", "turn-20-raw.csv"}) {
    const std::string path = testing::SourcePath(std::string("trials/kvlcc2-sea/imported/") + f);
    trials.push_back(PrepareTrial(path, ReadTrajectoryCsv(path)));
  }
  return trials;
}

FitWorkflowOptions Options(bool default_bounds) {
  FitWorkflowOptions o;
  o.setup.free = "Yv,Yr,Nv,Nr";
  o.setup.sigma = "x=0.05,y=0.05,psi=0.3,u=0.01,v=0.01,r=0.2";
  o.setup.default_bounds = default_bounds;
  o.identification.initial_state = InitialStateMode::kPrior;
  o.identification.verbose = false;
  o.command = "test";
  return o;
}

TEST(PhysicalRanges, EveryFamilyStatesTheSignsOfItsDamping) {
  for (const char* family : {"abkowitz", "mmg", "mmg-harbour"}) {
    const FamilyTraits& f = *FindFamily(family);
    for (const char* name : {"Yv", "Nr"}) {
      const auto r = PhysicalRangeOf(f, name);
      ASSERT_TRUE(r.has_value()) << name;
      EXPECT_EQ(r->upper, 0.0);
      EXPECT_TRUE(std::isinf(r->lower));
    }
  }
  const FamilyTraits& abkowitz = *FindFamily("abkowitz");
  const FamilyTraits& mmg = *FindFamily("mmg");
  EXPECT_EQ(PhysicalRangeOf(mmg, "wP0")->lower, 0.0);
  EXPECT_EQ(PhysicalRangeOf(mmg, "wP0")->upper, 1.0);
  EXPECT_EQ(PhysicalRangeOf(mmg, "R0")->lower, 0.0);
  EXPECT_EQ(PhysicalRangeOf(*FindFamily("mmg-harbour"), "gammaP")->upper, 1.0);
  EXPECT_TRUE(PhysicalRangeOf(abkowitz, "Yvdot").has_value());
  EXPECT_FALSE(PhysicalRangeOf(abkowitz, "Yvd").has_value());  // Y_v delta, a rudder term
  EXPECT_FALSE(PhysicalRangeOf(mmg, "Yvvr").has_value());
}

// Fitted without the wind that blew during the trials, the hull tries to absorb it: Yv is driven to the
// wrong sign. The physical range stops it at 0, FIT.json says so and the summary explains it; without the
// default bounds it crosses to Yv > 0 (the failure the defaults exist for).
TEST(PhysicalRanges, AFitDrivenOutOfRangeStopsAtTheBoundAndSaysSo) {
  const Database db = ReadDatabase(testing::SourcePath("trials/kvlcc2-sea/start.xml"));
  const std::vector<Trial> trials = SeaTrials();
  FitWorkflowResult bounded;
  RunFitWorkflow(db, "", "", trials, Options(true), &bounded);
  ASSERT_EQ(bounded.fitted[0].name, "Yv");
  EXPECT_LE(bounded.fitted[0].value, 0.0);
  EXPECT_TRUE(bounded.fitted[0].at_bound);
  ASSERT_EQ(bounded.report["at_bound"].size(), 1u);
  EXPECT_EQ(bounded.report["at_bound"][0].AsString(), "Yv");
  EXPECT_TRUE(bounded.report["default_bounds"].AsBool());
  bool noted = false;
  for (const std::string& n : bounded.summary.notes) noted = noted || n.find("Yv ended at its bound") != std::string::npos;
  EXPECT_TRUE(noted);

  FitWorkflowResult free;
  RunFitWorkflow(db, "", "", trials, Options(false), &free);
  EXPECT_GT(free.fitted[0].value, 0.1);  // Yv +0.19: the wrong sign
  EXPECT_EQ(free.report["at_bound"].size(), 0u);
  EXPECT_EQ(free.report["bounds"].size(), 0u);
}

TEST(PhysicalRanges, AUserBoundNarrowsTheRangeAndAStartOutsideIsAnError) {
  Database db = ReadDatabase(testing::SourcePath("trials/kvlcc2-sea/start.xml"));
  const std::vector<Trial> trials = SeaTrials();
  const auto model = BuildModel(db.ships[0], db.ships[0].sets[0], ModelOptions());
  FitSetupOptions setup = Options(true).setup;
  setup.bounds = {"Yv=-1:0.5"};
  FitConfig config = MakeFitConfig(*model, db.ships[0].sets[0], setup);
  EXPECT_EQ(config.bounds["Yv"].first, -1.0);
  EXPECT_EQ(config.bounds["Yv"].second, 0.0);  // narrowed to the physical range
  EXPECT_EQ(config.bound_sources["Yv"], "user, within physical");
  setup.bounds = {"Yv=0.1:0.5"};
  EXPECT_THROW(MakeFitConfig(*model, db.ships[0].sets[0], setup), InputError);
  // A start value on the wrong side is an error that names the coefficient and the range.
  db.ships[0].sets[0].Find("Yv")->quantity = Quantity::FromValue(0.2);
  const auto wrong = BuildModel(db.ships[0], db.ships[0].sets[0], ModelOptions());
  setup.bounds.clear();
  try {
    MakeFitConfig(*wrong, db.ships[0].sets[0], setup);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'Yv' starts at 0.2, outside its physical range"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--no-default-bounds"), std::string::npos);
  }
  setup.default_bounds = false;
  EXPECT_NO_THROW(MakeFitConfig(*wrong, db.ships[0].sets[0], setup));
}

}  // namespace
}  // namespace shipfit
