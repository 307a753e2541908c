#include "shipfit/estimation/fill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/estimation/clarke1983.h"
#include "shipfit/models/abkowitz_model.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

const std::string kExample = "coefficients/partial-example.xml";

Database Example() { return ReadDatabase(testing::SourcePath(kExample)); }

// The value text FillShip writes: 6 significant digits.
std::string SixDigits(double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", value);
  return buf;
}

HullForm ExampleHull() { return HullForm{150.0, 23.0, 8.5, 0.7}; }  // the particulars of the example file

TEST(Fill, BareShipGetsNewFoldedSetWithClarkeValues) {
  Database db = Example();
  Ship& ship = db.FindShip("example-bare");
  ASSERT_TRUE(ship.sets.empty());
  FillSummary summary;
  FillShip(FillOptions(), &ship, &summary);

  ASSERT_EQ(ship.sets.size(), 1u);
  const CoefficientSet& set = ship.sets.front();
  EXPECT_EQ(set.name, kDefaultEstimatedSetName);
  EXPECT_TRUE(summary.created_set);
  EXPECT_EQ(set.model, "linear");
  EXPECT_EQ(set.normalisation, SpeedNormalisation::kApproach);
  EXPECT_EQ(set.rigid_body, RigidBodyTerms::kFolded);
  EXPECT_EQ(set.rudder_sign, RudderSign::kStarboard);
  EXPECT_FALSE(set.citation.empty());
  ASSERT_EQ(set.coefficients.size(), 10u);

  // A new (folded) set holds Clarke's values, with the rigid-body parts folded into Y'r and N'r.
  const LinearHullDerivatives d = Clarke1983Derivatives(ExampleHull());
  const double m = *ship.Get("m_prime"), xg = *ship.Get("xG_prime");
  const std::pair<const char*, double> expected[] = {
      {"Yvdot", d.yvdot}, {"Yrdot", d.yrdot}, {"Nvdot", d.nvdot},      {"Nrdot", d.nrdot},
      {"Yv", d.yv},       {"Yr", d.yr - m},   {"Nv", d.nv},            {"Nr", d.nr - m * xg}};
  for (const auto& [name, value] : expected) {
    const Coefficient* c = set.Find(name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_EQ(c->quantity.text, SixDigits(value)) << name;
    EXPECT_NEAR(c->value(), value, 5e-6 * std::abs(value)) << name;
    EXPECT_EQ(c->provenance, Provenance::kEstimated) << name;
    EXPECT_EQ(c->source, "clarke1983") << name;
  }
  // Rudder: A_R = 22 m^2, span 6.4 m, x_R = -L/2 by default, starboard-positive.
  const double lambda = 6.4 * 6.4 / 22.0;
  const RudderDerivatives r = EstimateRudderDerivatives(150.0, 22.0, lambda, -75.0, LiftSlopeFormula::kHelmbold);
  EXPECT_EQ(set.Find("Yd")->quantity.text, SixDigits(r.yd));
  EXPECT_EQ(set.Find("Nd")->quantity.text, SixDigits(r.nd));
  EXPECT_LT(set.Find("Yd")->value(), 0.0);
  EXPECT_EQ(set.Find("Yd")->source, "rudder lift-slope estimate (Helmbold)");

  // Particulars: m' = 2 V / L^3 = 2 (20527.5) / 150^3; Iz' = m' (0.25)^2 of the written m'.
  ASSERT_TRUE(ship.Get("m_prime").has_value());
  EXPECT_EQ(ship.FindParticular("m_prime")->quantity.text, SixDigits(2.0 * 20527.5 / (150.0 * 150.0 * 150.0)));
  EXPECT_EQ(ship.FindParticular("Iz_prime")->quantity.text, SixDigits(*ship.Get("m_prime") * 0.0625));
  EXPECT_NE(ship.source.find("estimated by shipfit fill"), std::string::npos);

  EXPECT_EQ(summary.still_missing, (std::vector<std::string>{"Xudot", "Xu"}));
  EXPECT_EQ(summary.filled.size(), 12u);
  EXPECT_TRUE(summary.kept.empty());
  EXPECT_NE(summary.FullReport().find("still missing: Xudot, Xu"), std::string::npos);
}

TEST(Fill, FoldedPortSetKeepsPublishedAndConvertsConventions) {
  Database db = Example();
  Ship& ship = db.FindShip("example-partial");
  FillSummary summary;
  FillShip(FillOptions(), &ship, &summary);
  ASSERT_EQ(ship.sets.size(), 1u);
  const CoefficientSet& set = ship.sets.front();
  EXPECT_FALSE(summary.created_set);
  EXPECT_EQ(set.name, "partial-published");

  // Published values untouched, text and provenance included.
  EXPECT_EQ(set.Find("Yv")->quantity.text, "-0.0165");
  EXPECT_EQ(set.Find("Yv")->provenance, Provenance::kPublished);
  EXPECT_EQ(set.Find("Nv")->quantity.text, "-0.0060");
  EXPECT_EQ(set.Find("Xu")->quantity.text, "-0.0020");
  EXPECT_EQ(ship.FindParticular("m_prime")->quantity.text, "0.012164");

  // Folded set: rigid-body parts added with the ship's own m' and xG'.
  const LinearHullDerivatives d = Clarke1983Derivatives(ExampleHull());
  const double m_prime = 0.012164, xg_prime = -0.01;
  EXPECT_EQ(set.Find("Yr")->quantity.text, SixDigits(d.yr - m_prime));
  EXPECT_EQ(set.Find("Nr")->quantity.text, SixDigits(d.nr - m_prime * xg_prime));
  EXPECT_EQ(set.Find("Yvdot")->quantity.text, SixDigits(d.yvdot));  // acceleration terms have no rigid part

  // Port-positive set: the starboard-positive estimate changes sign; x_R = -73 m is the particular.
  const RudderDerivatives r =
      EstimateRudderDerivatives(150.0, 22.0, 6.4 * 6.4 / 22.0, -73.0, LiftSlopeFormula::kHelmbold);
  EXPECT_EQ(set.Find("Yd")->quantity.text, SixDigits(-r.yd));
  EXPECT_EQ(set.Find("Nd")->quantity.text, SixDigits(-r.nd));
  EXPECT_GT(set.Find("Yd")->value(), 0.0);
  EXPECT_LT(set.Find("Nd")->value(), 0.0);

  EXPECT_TRUE(summary.still_missing.empty());
  EXPECT_EQ(summary.kept, (std::vector<std::string>{"m_prime (particular)", "Yv (published)", "Nv (published)"}));
}

// The two rigid-body conventions must describe the same ship. At u = U0 (u_t' = 1) and with the
// approach speed normalisation the explicit form Y' = Y'r r' - m' r', N' = N'r r' - m' xG' r' and
// the folded form (Y'r - m') r', (N'r - m' xG') r' coincide, so the sway and yaw accelerations of
// a model built from each filled set are equal to the rounding of the written values.
TEST(Fill, ExplicitAndFoldedFillsGiveTheSameSwayYawAccelerations) {
  Database db = Example();
  Ship explicit_ship = db.FindShip("example-bare");
  CoefficientSet explicit_set;
  explicit_set.name = "explicit";
  explicit_set.model = "linear";
  explicit_set.normalisation = SpeedNormalisation::kApproach;
  explicit_set.rigid_body = RigidBodyTerms::kExplicit;
  explicit_set.rudder_sign = RudderSign::kStarboard;
  {
    Coefficient seed;  // Xu does not enter Y, N
    seed.name = "Xu";
    std::string why;
    ASSERT_TRUE(ParseTermName("Xu", &seed.term, &why));
    seed.quantity = Quantity{"-0.002", -0.002};
    explicit_set.coefficients.push_back(seed);
  }
  explicit_ship.sets.push_back(explicit_set);
  FillSummary summary;
  FillShip(FillOptions(), &explicit_ship, &summary);
  ASSERT_EQ(explicit_ship.sets.front().rigid_body, RigidBodyTerms::kExplicit);

  Ship folded_ship = db.FindShip("example-bare");
  CoefficientSet folded;
  folded.name = "folded";
  folded.model = "linear";
  folded.normalisation = SpeedNormalisation::kApproach;
  folded.rigid_body = RigidBodyTerms::kFolded;
  folded.rudder_sign = RudderSign::kPort;
  Coefficient seed;  // a folded set needs at least one coefficient to exist; Xu does not enter Y, N
  seed.name = "Xu";
  std::string why;
  ASSERT_TRUE(ParseTermName("Xu", &seed.term, &why));
  seed.quantity = Quantity{"-0.002", -0.002};
  folded.coefficients.push_back(seed);
  folded_ship.sets.push_back(folded);
  FillShip(FillOptions(), &folded_ship, &summary);
  EXPECT_FALSE(summary.created_set);

  const AbkowitzModel a = AbkowitzModel::Build(explicit_ship, explicit_ship.sets.front(), ModelOptions());
  const AbkowitzModel b = AbkowitzModel::Build(folded_ship, folded_ship.sets.front(), ModelOptions());
  const double u0 = 7.7167;
  for (const auto& [v, r, delta] : {std::tuple<double, double, double>{-0.4, 0.004, 0.2},
                                    {0.3, -0.01, -0.35},
                                    {-0.8, 0.012, 0.6}}) {
    double acc_a[3], acc_b[3];
    a.Accelerations<double>(a.parameters().data(), u0, v, r, 0.0, delta, InputSample(), u0, acc_a, nullptr);
    b.Accelerations<double>(b.parameters().data(), u0, v, r, 0.0, delta, InputSample(), u0, acc_b, nullptr);
    // 6 significant digits on Yr - m' (about 0.008) leave ~1e-6 relative differences.
    EXPECT_NEAR(acc_b[1], acc_a[1], 1e-5 * std::abs(acc_a[1])) << v << " " << r;
    EXPECT_NEAR(acc_b[2], acc_a[2], 1e-5 * std::abs(acc_a[2])) << v << " " << r;
  }
}

TEST(Fill, OnlyRestrictsWhatIsFilled) {
  Database db = Example();
  Ship& ship = db.FindShip("example-bare");
  FillOptions options;
  options.only = {"Yd", "Nd"};
  FillSummary summary;
  FillShip(options, &ship, &summary);
  ASSERT_EQ(ship.sets.size(), 1u);
  EXPECT_EQ(ship.sets.front().Names(), (std::vector<std::string>{"Yd", "Nd"}));
  EXPECT_EQ(ship.FindParticular("m_prime"), nullptr);  // absent and not requested: stays absent
  EXPECT_EQ(ship.FindParticular("Iz_prime"), nullptr);
  EXPECT_EQ(summary.not_requested.size(), 10u);
  EXPECT_NE(std::find(summary.still_missing.begin(), summary.still_missing.end(), "Yv"), summary.still_missing.end());
}

TEST(Fill, OnlyParticularsCreatesNoEmptySet) {
  Database db = Example();
  Ship& ship = db.FindShip("example-bare");
  FillOptions options;
  options.only = {"m_prime"};
  FillSummary summary;
  FillShip(options, &ship, &summary);
  EXPECT_TRUE(ship.sets.empty());
  EXPECT_TRUE(summary.set_name.empty());
  EXPECT_TRUE(ship.Get("m_prime").has_value());
  // What FillShip produced is a valid database.
  ParseDatabase(DatabaseToXml(db), "after fill");
}

TEST(Fill, IsIdempotentAndRoundTrips) {
  Database db = Example();
  FillSummary summary;
  FillShip(FillOptions(), &db.FindShip("example-bare"), &summary);
  const std::string once = DatabaseToXml(db);
  Database back = ParseDatabase(once, "round trip");
  FillShip(FillOptions(), &back.FindShip("example-bare"), &summary);
  EXPECT_TRUE(summary.filled.empty());
  EXPECT_EQ(DatabaseToXml(back), once);
}

TEST(Fill, NamedNewSetIsCreatedBesideExistingOnes) {
  Database db = Example();
  Ship& ship = db.FindShip("example-partial");
  FillOptions options;
  options.set_name = "clarke-only";
  FillSummary summary;
  FillShip(options, &ship, &summary);
  ASSERT_EQ(ship.sets.size(), 2u);
  EXPECT_EQ(ship.sets.back().name, "clarke-only");
  EXPECT_EQ(ship.sets.back().rigid_body, RigidBodyTerms::kFolded);
  EXPECT_EQ(ship.sets.back().coefficients.size(), 10u);
  EXPECT_EQ(ship.sets.front().coefficients.size(), 4u);  // the published set is untouched
}

// Removes a particular from a ship of the example and expects FillShip to throw naming `expected`,
// leaving the ship untouched.
void ExpectFillError(const std::string& ship_id, const std::string& particular, const FillOptions& options,
                     const std::vector<std::string>& expected) {
  Database db = Example();
  Ship& ship = db.FindShip(ship_id);
  ship.particulars.erase(std::remove_if(ship.particulars.begin(), ship.particulars.end(),
                                        [&](const Particular& p) { return p.name == particular; }),
                         ship.particulars.end());
  const std::string before = DatabaseToXml(db);
  FillSummary summary;
  try {
    FillShip(options, &ship, &summary);
    FAIL() << "expected an InputError without " << particular;
  } catch (const InputError& e) {
    for (const auto& s : expected) EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
  }
  EXPECT_EQ(DatabaseToXml(db), before);
}

TEST(Fill, MissingParticularsAreErrorsNamingShipAndParticular) {
  ExpectFillError("example-bare", "B", FillOptions(), {"example-bare", "particular B", "clarke1983"});
  ExpectFillError("example-bare", "T", FillOptions(), {"example-bare", "particular T"});
  ExpectFillError("example-bare", "rudder_area", FillOptions(), {"example-bare", "rudder_area", "Yd, Nd"});
  ExpectFillError("example-bare", "rudder_span", FillOptions(), {"rudder_span"});
  // Folding Nr needs xG' (xG_prime or xG).
  ExpectFillError("example-partial", "xG_prime", FillOptions(), {"example-partial", "xG_prime (or xG)", "Nr"});
  // Without CB the displacement gives it; without both, the error names both.
  Database db = Example();
  Ship& ship = db.FindShip("example-bare");
  ship.particulars.erase(std::remove_if(ship.particulars.begin(), ship.particulars.end(),
                                        [](const Particular& p) { return p.name == "CB"; }),
                         ship.particulars.end());
  FillSummary summary;
  FillShip(FillOptions(), &ship, &summary);
  EXPECT_EQ(ship.sets.front().Find("Yv")->quantity.text, SixDigits(Clarke1983Derivatives(ExampleHull()).yv));
  FillOptions only_yv;
  only_yv.only = {"Yv"};
  Database db2 = Example();
  Ship& bare = db2.FindShip("example-bare");
  bare.particulars.erase(std::remove_if(bare.particulars.begin(), bare.particulars.end(),
                                        [](const Particular& p) { return p.name == "CB" || p.name == "displacement"; }),
                         bare.particulars.end());
  EXPECT_THROW(FillShip(only_yv, &bare, &summary), InputError);
}

TEST(Fill, RudderOnlyNeedsNoHullParticulars) {
  FillOptions options;
  options.only = {"Yd", "Nd"};
  Database db = Example();
  Ship& ship = db.FindShip("example-bare");
  ship.particulars.erase(std::remove_if(ship.particulars.begin(), ship.particulars.end(),
                                        [](const Particular& p) { return p.name == "B" || p.name == "T"; }),
                         ship.particulars.end());
  FillSummary summary;
  FillShip(options, &ship, &summary);
  EXPECT_EQ(summary.filled.size(), 2u);
}

TEST(Fill, OptionsValidation) {
  FillOptions options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why));
  options.only = {"Yv", "Yvvv"};
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("Yvvv"), std::string::npos);
  EXPECT_NE(why.find("m_prime"), std::string::npos);  // lists what can be filled
  Database db = Example();
  FillSummary summary;
  EXPECT_THROW(FillShip(options, &db.FindShip("example-bare"), &summary), InputError);
  options.only.clear();
  options.default_gyration_ratio = 0.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(FillableNames(FillMethod::kClarke1983).size(), 12u);
}

}  // namespace
}  // namespace shipfit
