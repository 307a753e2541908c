// Identifiable subsets (SelectIdentifiableSubset): on a problem with a known collinear pair the collinearity
// index jumps when the pair is complete and the chosen subset keeps only one of them; a candidate the trials
// do not excite is left out.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/identification/identify.h"
#include "shipfit/manoeuvres/simulate.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

bool Has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// In the MMG rudder moment N_R = -(x_R + a_H x_H) L F_N cos(delta), x_R and x_H enter only as x_R + a_H x_H:
// their sensitivity columns are proportional (an exactly collinear pair). The wind coefficients do nothing in
// calm air (no wind input): zero sensitivity.
TEST(SubsetSelection, KeepsOneOfACollinearPairAndLeavesOutWhatTheTrialsDoNotExcite) {
  const Database db = ReadDatabase(testing::SourcePath("trials/kvlcc2-sea/truth.xml"));
  const Ship& ship = db.ships.front();
  const auto model = BuildModel(ship, ship.FindSet(""), ModelOptions());
  SimulationConfig config;
  config.duration = 200.0;
  config.inputs.SetSelfPropelled();
  config.sample = 0.5;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("zigzag:20/20"), config, &run).ok());
  IdentificationOptions options;
  options.verbose = false;
  options.inputs.SetSelfPropelled();
  SubsetSelection s;
  SelectIdentifiableSubset(*model, {PrepareTrial("zz.csv", run)}, {"Yv", "Nr", "xR", "xH", "Nv", "wind_cy"},
                           model->parameters(), options, SubsetSelectionOptions(), &s);
  ASSERT_EQ(s.sensitivity.size(), 6u);
  EXPECT_EQ(s.sensitivity[5], 0.0);           // wind_cy in calm air
  EXPECT_FALSE(Has(s.order, "wind_cy"));       // left out of the ranking
  ASSERT_EQ(s.order.size(), 5u);
  // The index never falls as the subset grows, and is huge once both of the pair are in.
  for (std::size_t k = 1; k < s.collinearity.size(); ++k) EXPECT_GE(s.collinearity[k], s.collinearity[k - 1] - 1e-9);
  const std::size_t with_both = std::max(std::find(s.order.begin(), s.order.end(), "xR") - s.order.begin(),
                                         std::find(s.order.begin(), s.order.end(), "xH") - s.order.begin());
  EXPECT_GT(s.collinearity[with_both], 1e3);
  EXPECT_NE(Has(s.chosen, "xR"), Has(s.chosen, "xH"));  // exactly one of the pair
  for (std::size_t k = 0; k < s.chosen.size(); ++k) {
    EXPECT_EQ(s.chosen[k], s.order[k]);        // a prefix of the QR order
    EXPECT_LE(s.collinearity[k], 15.0);
  }
  const Json j = s.ToJson();
  EXPECT_EQ(j["chosen"].size(), s.chosen.size());
  EXPECT_EQ(j["subsets"].size(), s.order.size());
  EXPECT_NE(s.Explain().find("<- chosen"), std::string::npos);
}

}  // namespace
}  // namespace shipfit
