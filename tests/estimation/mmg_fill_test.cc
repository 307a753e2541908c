// `FillShip` with method mmg (docs/filling.md, "MMG sets"): the KVLCC2 filled from its particulars
// against Yasukawa & Yoshimura's published set, the filled model's turns against the published
// model's, the family choosing the method, errors, normalisation, and a fit of the hull
// derivatives started from the estimates with them as priors.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shipfit/characteristics/turning.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/estimation/clarke1983.h"
#include "shipfit/estimation/fill.h"
#include "shipfit/estimation/mmg_estimates.h"
#include "shipfit/identification/identify.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

Database Bare() { return ReadDatabase(testing::SourcePath("coefficients/kvlcc2-bare.xml")); }
Database Published() { return ReadDatabase(testing::SourcePath("coefficients/kvlcc2.xml")); }

FillOptions ByFamily() {
  FillOptions options;
  options.method.reset();
  return options;
}

// The bare KVLCC2 7 m model filled completely (method chosen by the set's family).
Ship FilledKvlcc2(FillSummary* summary) {
  Database db = Bare();
  Ship ship = db.FindShip("");
  FillShip(ByFamily(), &ship, summary);
  return ship;
}

void RemoveParticular(Ship* ship, const std::string& name) {
  ship->particulars.erase(std::remove_if(ship->particulars.begin(), ship->particulars.end(),
                                         [&](const Particular& p) { return p.name == name; }),
                          ship->particulars.end());
}

constexpr double kPi = 3.14159265358979323846;

double ValueOf(const CoefficientSet& set, const std::string& name) {
  const shipfit::Coefficient* c = set.Find(name);
  EXPECT_NE(c, nullptr) << name;
  return c == nullptr ? std::nan("") : c->value();
}

// ---- what is filled ---------------------------------------------------------------------------

TEST(MmgFill, BareShipBecomesACompleteMmgSetOfEstimates) {
  FillSummary summary;
  const Ship ship = FilledKvlcc2(&summary);
  EXPECT_EQ(summary.method, FillMethod::kMmg);
  EXPECT_FALSE(summary.created_set);  // the declared empty set "estimated" is filled
  const CoefficientSet& set = ship.FindSet("estimated");
  EXPECT_EQ(set.model, "mmg");
  EXPECT_EQ(set.coefficients.size(), 36u);
  EXPECT_EQ(summary.filled.size(), 36u);
  for (const shipfit::Coefficient& c : set.coefficients) {
    EXPECT_EQ(c.provenance, Provenance::kEstimated) << c.name;
    EXPECT_NE(c.source.find('['), std::string::npos) << c.name << ": the source names its formula";
    EXPECT_EQ(c.quantity.text.size() <= 13, true) << c.name;  // 6 significant digits
  }
  EXPECT_TRUE(summary.still_missing.empty()) << summary.FullReport();
  // The propeller is the ship's own: no typical values assumed.
  EXPECT_EQ(set.Find("k0")->source.find("typical propeller"), std::string::npos);
  EXPECT_NE(set.Find("k0")->source.find("B4-43"), std::string::npos) << set.Find("k0")->source;
  // The KVLCC2 (C_B = 0.81) is outside Yoshimura & Masumoto's database: one warning, for the
  // formula that filled the X terms and the rudder interaction factors.
  ASSERT_EQ(summary.warnings.size(), 1u) << summary.FullReport();
  EXPECT_NE(summary.warnings[0].find("yoshimura2012"), std::string::npos);
  EXPECT_NE(summary.FullReport().find("warning: "), std::string::npos);
  // What was written is a valid database.
  Database db = Bare();
  db.ships[0] = ship;
  ParseDatabase(DatabaseToXml(db), "filled");
}

// Published values of Yasukawa & Yoshimura (2015) for the KVLCC2 7 m model (coefficients/kvlcc2.xml).
struct PublishedValue {
  const char* name;
  double value;
};
constexpr PublishedValue kLinearHull[] = {{"Yv", -0.315}, {"Yr", 0.083}, {"Nv", -0.137}, {"Nr", -0.049}};

// The linear hull derivatives of the filled model have the published signs and lie within a
// factor 2 of the published ones (docs/filling.md lists every hull term).
TEST(MmgFill, Kvlcc2LinearHullDerivativesHavePublishedSignsWithinFactorTwo) {
  FillSummary summary;
  const Ship ship = FilledKvlcc2(&summary);
  const CoefficientSet& set = ship.FindSet("");
  const Database published_db = Published();
  const CoefficientSet& published = published_db.FindShip("kvlcc2-7m").FindSet("");
  for (const PublishedValue& pub : kLinearHull) {
    EXPECT_EQ(ValueOf(published, pub.name), pub.value);
    const double ratio = ValueOf(set, pub.name) / pub.value;
    EXPECT_GT(ratio, 0.5) << pub.name;
    EXPECT_LT(ratio, 2.0) << pub.name;
  }
  // Hand calculation for the 7 m model (L = 7, B = 1.27, d = 0.46, C_B = 0.81, V = 3.27 m^3):
  //   k = 2d/L = 0.1314285714, C_B B/L = 0.1469571429,
  //   Y'v = -(pi/2 k + 1.4 C_B B/L) = -(0.2064472 + 0.2057400) = -0.4121872
  //   N'v = -k = -0.1314286,  N'r = -(0.54 k - k^2) = -(0.0709714 - 0.0172735) = -0.0536980
  //   Y'r = (m' + m'x) - 1.5 C_B B/L with Kijima's total -1.5 x 0.1469571 = -0.2204357 and the
  //   ship's own m' = 2V/(L^2 d) = 6.54/22.54 = 0.2901508 and the filled m'x.
  EXPECT_NEAR(ValueOf(set, "Yv"), -0.412187, 1e-6);
  EXPECT_NEAR(ValueOf(set, "Nv"), -0.131429, 1e-6);
  EXPECT_NEAR(ValueOf(set, "Nr"), -0.053698, 1e-6);
  EXPECT_NEAR(ValueOf(set, "Yr"), -0.2204357 + 0.2901508 + ValueOf(set, "mx"), 2e-6);
  EXPECT_NE(set.Find("Yr")->source.find("[kijima1990:Yr]"), std::string::npos);
}

// Kijima's Y'r and Yoshimura & Masumoto's X'vr are regressions of totals; the pure values take the
// m'x, m'y the set holds, so a set with published added masses keeps the regressed total.
TEST(MmgFill, YrAndXvrUseTheAddedMassesOfTheSet) {
  Database db = Published();
  Ship ship = db.FindShip("kvlcc2-7m");
  CoefficientSet& set = ship.FindSet("");
  set.coefficients.erase(std::remove_if(set.coefficients.begin(), set.coefficients.end(),
                                        [](const shipfit::Coefficient& c) {
                                          return c.name == "Yr" || c.name == "Xvr";
                                        }),
                         set.coefficients.end());
  FillOptions options = ByFamily();
  options.only = {"Yr", "Xvr"};
  FillSummary summary;
  FillShip(options, &ship, &summary);
  ASSERT_EQ(summary.filled.size(), 2u);
  const double m_prime = 2.0 * 3.27 / (49.0 * 0.46);
  const double c = 0.81 * 1.27 / 7.0;
  EXPECT_NEAR(set.Find("Yr")->value(), m_prime + 0.022 - 1.5 * c, 1e-6);     // published m'x = 0.022
  EXPECT_NEAR(set.Find("Xvr")->value(), 0.223 - 1.91 * c + 0.08, 1e-6);      // published m'y = 0.223
  for (const FilledValue& f : summary.filled) {
    EXPECT_NE(f.note.find(f.name == "Yr" ? "mx of the set = 0.022" : "my of the set = 0.223"), std::string::npos)
        << f.name << ": " << f.note;
  }
  EXPECT_EQ(set.Find("Yv")->provenance, Provenance::kPublished);              // nothing present is touched
}

// ---- the filled model -------------------------------------------------------------------------

SimulationConfig TurnConfig() {
  SimulationConfig config;
  config.integrator.type = IntegratorType::kDormandPrince;
  config.integrator.tolerance = 1e-6;
  config.inputs.SetSelfPropelled();
  config.extra_channels = false;
  return config;
}

struct Turn {
  TurningCharacteristics turning;
  double final_heading_change = 0.0;  // [rad]
};

Turn RunTurn(const Model& model, double rudder_deg) {
  Trajectory run;
  const std::string spec =
      std::string("turn:") + (rudder_deg > 0 ? "" : "-") + std::to_string(static_cast<int>(std::abs(rudder_deg)));
  const SimulationStatus status = Simulate(model, ManoeuvreSpec::Parse(spec), TurnConfig(), &run);
  EXPECT_TRUE(status.ok()) << status.message;
  EXPECT_GT(status.revolutions, 0.0);
  Turn turn;
  TurningInput input;
  input.side = rudder_deg > 0 ? 1 : -1;
  input.length = model.length();
  input.approach_speed = model.design_speed();
  input.rudder_deg = std::abs(rudder_deg);
  ComputeTurning(run, input, TurningOptions(), &turn.turning);
  turn.final_heading_change = run[Channel::kPsi].back() - run[Channel::kPsi].front();
  return turn;
}

// The filled KVLCC2 turns to starboard with starboard rudder, and its 35 deg tactical diameter is
// within 30 % of the published model's (simulated alike: self-propelled, Dormand-Prince 1e-6).
// Values at the time of writing (docs/filling.md): filled 3.70 L both ways, drift 17.5 deg, speed
// 0.37 U0; published model 3.12 / 3.11 L, 19.0 deg, 0.38 U0; SIMMAN measured 3.07 / 3.33 L.
TEST(MmgFill, FilledKvlcc2TurnsLikeThePublishedModel) {
  FillSummary summary;
  const Ship ship = FilledKvlcc2(&summary);
  const std::shared_ptr<const Model> filled = BuildModel(ship, ship.FindSet(""), ModelOptions());
  const Database published_db = Published();
  const Ship& published_ship = published_db.FindShip("kvlcc2-7m");
  const std::shared_ptr<const Model> published = BuildModel(published_ship, published_ship.FindSet(""), ModelOptions());
  for (const double rudder : {35.0, -35.0}) {
    const Turn f = RunTurn(*filled, rudder);
    const Turn p = RunTurn(*published, rudder);
    // Starboard rudder: the heading increases (and decreases with port rudder), by a full turn.
    EXPECT_GT(f.final_heading_change * rudder, 0.0) << rudder;
    EXPECT_GT(std::abs(f.final_heading_change), DegToRad(360.0)) << rudder;
    ASSERT_TRUE(f.turning.tactical_diameter && p.turning.tactical_diameter);
    const double ratio = *f.turning.tactical_diameter / *p.turning.tactical_diameter;
    EXPECT_GT(ratio, 0.7) << rudder;
    EXPECT_LT(ratio, 1.3) << rudder;
    // A physically sensible turn: the drift and the speed loss of the published model's.
    ASSERT_TRUE(f.turning.steady_drift && f.turning.steady_speed_ratio);
    EXPECT_GT(RadToDeg(std::abs(*f.turning.steady_drift)), 12.0) << rudder;
    EXPECT_LT(RadToDeg(std::abs(*f.turning.steady_drift)), 26.0) << rudder;
    EXPECT_GT(*f.turning.steady_speed_ratio, 0.28) << rudder;
    EXPECT_LT(*f.turning.steady_speed_ratio, 0.5) << rudder;
  }
}

// Without P_D, AE_A0 and blades the typical B4-55, P/D = 0.8 propeller is assumed and said so;
// at self-propulsion it changes the turn very little (the thrust loading at U0 is set by R0).
TEST(MmgFill, TypicalPropellerIsAssumedAndNamedWhenNotGiven) {
  Database db = Bare();
  Ship ship = db.FindShip("");
  for (const char* name : {"P_D", "AE_A0", "blades"}) RemoveParticular(&ship, name);
  FillSummary summary;
  FillShip(ByFamily(), &ship, &summary);
  const CoefficientSet& set = ship.FindSet("");
  EXPECT_NE(set.Find("k0")->source.find("typical propeller assumed (not given: P_D = 0.8, AE_A0 = 0.55, blades = 4)"),
            std::string::npos)
      << set.Find("k0")->source;
  ASSERT_EQ(summary.notes.size(), 2u);  // the propeller, and no windage areas
  EXPECT_NE(summary.FullReport().find("note: k0, k1, k2: typical propeller"), std::string::npos);
  const std::vector<EstimatedValue> kt =
      EstimatePropellerKT(0.216, kTypicalPitchRatio, kTypicalBladeAreaRatio, kTypicalBlades);
  EXPECT_NEAR(set.Find("k0")->value(), FindEstimate(kt, "k0")->value, 1e-6);

  FillSummary own;
  const Ship with_propeller = FilledKvlcc2(&own);
  const std::shared_ptr<const Model> typical = BuildModel(ship, set, ModelOptions());
  const std::shared_ptr<const Model> actual = BuildModel(with_propeller, with_propeller.FindSet(""), ModelOptions());
  const Turn a = RunTurn(*typical, 35.0), b = RunTurn(*actual, 35.0);
  EXPECT_NEAR(*a.turning.tactical_diameter / *b.turning.tactical_diameter, 1.0, 0.02);
}

// A ship with particulars only and no set at all: --method mmg creates the MMG set, and the model
// it makes simulates (the library path of `shipfit simulate`).
TEST(MmgFill, ShipWithoutSetGetsANewMmgSetThatSimulates) {
  Database db = Bare();
  Ship ship = db.FindShip("");
  ship.sets.clear();
  FillOptions options;
  options.method = FillMethod::kMmg;
  FillSummary summary;
  FillShip(options, &ship, &summary);
  ASSERT_EQ(ship.sets.size(), 1u);
  EXPECT_TRUE(summary.created_set);
  EXPECT_EQ(ship.sets[0].name, kDefaultMmgSetName);
  EXPECT_EQ(ship.sets[0].model, "mmg");
  EXPECT_NE(summary.FullReport().find("model mmg"), std::string::npos);
  const std::shared_ptr<const Model> model = BuildModel(ship, ship.sets[0], ModelOptions());
  for (const char* spec : {"turn:35", "zigzag:10/10", "zigzag:-20/20"}) {
    Trajectory run;
    SimulationConfig config = TurnConfig();
    const SimulationStatus status = Simulate(*model, ManoeuvreSpec::Parse(spec), config, &run);
    EXPECT_TRUE(status.ok()) << spec << ": " << status.message;
    EXPECT_GT(run.t.size(), 10u) << spec;
  }
  // Without the displacement particular, fill adds it (C_B L B T), which the model needs.
  Ship no_volume = Bare().FindShip("");
  RemoveParticular(&no_volume, "displacement");
  FillShip(ByFamily(), &no_volume, &summary);
  ASSERT_TRUE(no_volume.Get("displacement").has_value());
  EXPECT_NEAR(*no_volume.Get("displacement"), 0.81 * 7.0 * 1.27 * 0.46, 1e-5);
  EXPECT_NE(no_volume.source.find("displacement"), std::string::npos);
  BuildModel(no_volume, no_volume.FindSet(""), ModelOptions());
}

// ---- the method, --only, what is kept -----------------------------------------------------------

TEST(MmgFill, FamilyChoosesTheMethodAndAMismatchIsAnError) {
  const Database db = Bare();
  EXPECT_EQ(ResolveFillMethod(ByFamily(), db.FindShip("")), FillMethod::kMmg);
  const Database example = ReadDatabase(testing::SourcePath("coefficients/partial-example.xml"));
  EXPECT_EQ(ResolveFillMethod(ByFamily(), example.FindShip("example-partial")), FillMethod::kClarke1983);
  EXPECT_EQ(ResolveFillMethod(ByFamily(), example.FindShip("example-bare")), FillMethod::kClarke1983);
  // An explicit method of the other family names the set and the way out; the ship is untouched.
  Ship ship = db.FindShip("");
  FillOptions clarke;  // clarke1983
  FillSummary summary;
  try {
    FillShip(clarke, &ship, &summary);
    FAIL() << "clarke1983 filled an MMG set";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is an MMG set"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--method mmg"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(ship.FindSet("").coefficients.empty());
  Ship partial = example.FindShip("example-partial");
  FillOptions mmg;
  mmg.method = FillMethod::kMmg;
  EXPECT_THROW(FillShip(mmg, &partial, &summary), InputError);
  // A name of the other method in --only.
  FillOptions wrong = ByFamily();
  wrong.only = {"Yvdot"};
  EXPECT_THROW(FillShip(wrong, &ship, &summary), InputError);
  FillOptions unknown = ByFamily();
  unknown.only = {"Xuuu"};
  std::string why;
  EXPECT_FALSE(unknown.IsValid(&why));
}

TEST(MmgFill, OnlyRestrictsAndPresentValuesAreKept) {
  Database db = Published();
  Ship ship = db.FindShip("kvlcc2-7m");
  const std::string before = DatabaseToXml(db);
  FillSummary summary;
  FillShip(ByFamily(), &ship, &summary);
  EXPECT_TRUE(summary.filled.empty());  // the published set is complete (C1, C2 are not estimated)
  EXPECT_EQ(summary.kept.size(), 36u + 1u);
  db.ships[0] = ship;
  EXPECT_EQ(DatabaseToXml(db), before);

  Database bare = Bare();
  Ship& b = bare.FindShip("");
  FillOptions options = ByFamily();
  options.only = {"Yv", "Nr", "falpha"};
  FillShip(options, &b, &summary);
  EXPECT_EQ(b.FindSet("").Names(), (std::vector<std::string>{"Yv", "Nr", "falpha"}));
  EXPECT_EQ(summary.not_requested.size(), 36u - 3u + 0u);  // displacement is present: kept
  EXPECT_NE(std::find(summary.still_missing.begin(), summary.still_missing.end(), "R0"), summary.still_missing.end());
  // Idempotent: a second fill adds nothing.
  FillShip(ByFamily(), &b, &summary);
  const std::string once = DatabaseToXml(bare);
  FillShip(ByFamily(), &b, &summary);
  EXPECT_TRUE(summary.filled.empty());
  EXPECT_EQ(DatabaseToXml(bare), once);
}

// Removes `particular` from the bare KVLCC2, fills with `only` and expects an InputError naming
// every string of `expected`, with the ship untouched.
void ExpectMmgFillError(const std::string& particular, const std::vector<std::string>& only,
                        const std::vector<std::string>& expected) {
  Database db = Bare();
  Ship& ship = db.FindShip("");
  RemoveParticular(&ship, particular);
  const std::string before = DatabaseToXml(db);
  FillOptions options = ByFamily();
  options.only = only;
  FillSummary summary;
  try {
    FillShip(options, &ship, &summary);
    FAIL() << "expected an InputError without " << particular;
  } catch (const InputError& e) {
    for (const auto& s : expected) EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
  }
  EXPECT_EQ(DatabaseToXml(db), before);
}

TEST(MmgFill, MissingParticularsAreErrorsNamingThem) {
  ExpectMmgFillError("B", {}, {"kvlcc2-7m-bare", "method mmg", "particular B (moulded breadth, m)", "Yv"});
  ExpectMmgFillError("T", {}, {"particular T (mean draught, m)"});
  ExpectMmgFillError("D_P", {}, {"particular D_P (propeller diameter, m)", "tP, k0, k1, k2"});
  ExpectMmgFillError("H_R", {}, {"particular H_R", "rudder_aspect_ratio", "falpha"});
  ExpectMmgFillError("A_R", {"falpha"}, {"particular A_R", "falpha"});
  ExpectMmgFillError("A_T", {"wind_cx"}, {"particular A_T", "wind_cx"});
  // Only what a requested estimate needs: the constants need nothing, falpha no hull.
  Database db = Bare();
  Ship& ship = db.FindShip("");
  for (const char* name : {"B", "T", "CB", "D_P"}) RemoveParticular(&ship, name);
  FillOptions options = ByFamily();
  options.only = {"tR", "xH", "xR", "xP", "lR", "falpha"};
  FillSummary summary;
  FillShip(options, &ship, &summary);
  EXPECT_EQ(summary.filled.size(), 6u);
  EXPECT_TRUE(summary.warnings.empty());
  // A rudder aspect ratio given stands in for H_R and A_R (Fujii at 1.827: 2.747).
  Database db2 = Bare();
  Ship& ship2 = db2.FindShip("");
  RemoveParticular(&ship2, "H_R");
  ship2.SetParticular("rudder_aspect_ratio", 1.827);
  FillOptions falpha = ByFamily();
  falpha.only = {"falpha"};
  FillShip(falpha, &ship2, &summary);
  EXPECT_NEAR(ship2.FindSet("").Find("falpha")->value(), 2.747, 5e-4);
  // blades must be a whole number of the B-series.
  Database db3 = Bare();
  Ship& ship3 = db3.FindShip("");
  ship3.SetParticular("blades", 4.5);
  EXPECT_THROW(FillShip(ByFamily(), &ship3, &summary), InputError);
}

// Wind coefficients are filled for either family when A_T and A_L are given, from Isherwood
// (1972) by EstimateWindCoefficients, and left out (with a note) otherwise.
TEST(MmgFill, WindCoefficientsForEitherFamilyWhenWindageAreasAreGiven) {
  const std::vector<EstimatedValue> wind = EstimateWindCoefficients(0.12, 0.55, 7.0, 1.27);
  Database db = Bare();
  Ship& ship = db.FindShip("");
  ship.SetParticular("A_T", 0.12);
  ship.SetParticular("A_L", 0.55);
  FillSummary summary;
  FillShip(ByFamily(), &ship, &summary);
  EXPECT_EQ(ship.FindSet("").coefficients.size(), 39u);
  for (const char* name : {"wind_cx", "wind_cy", "wind_cn"}) {
    // 6 significant digits
    EXPECT_NEAR(ship.FindSet("").Find(name)->value(), FindEstimate(wind, name)->value,
                5e-6 * std::abs(FindEstimate(wind, name)->value));
    EXPECT_NE(ship.FindSet("").Find(name)->source.find("isherwood1972"), std::string::npos);
  }
  const std::shared_ptr<const Model> model = BuildModel(ship, ship.FindSet(""), ModelOptions());
  EXPECT_TRUE(model->UsesWind());

  Database example = ReadDatabase(testing::SourcePath("coefficients/partial-example.xml"));
  Ship& bare = example.FindShip("example-bare");
  bare.SetParticular("A_T", 450.0);
  bare.SetParticular("A_L", 2200.0);
  FillShip(FillOptions(), &bare, &summary);  // clarke1983
  EXPECT_EQ(summary.filled.size(), 12u + 3u);
  const std::vector<EstimatedValue> ship_wind = EstimateWindCoefficients(450.0, 2200.0, 150.0, 23.0);
  EXPECT_NEAR(bare.FindSet("").Find("wind_cy")->value(), FindEstimate(ship_wind, "wind_cy")->value,
              5e-6 * FindEstimate(ship_wind, "wind_cy")->value);
  ParseDatabase(DatabaseToXml(example), "clarke with wind");
  BuildModel(bare, bare.FindSet(""), ModelOptions());
}

// ---- normalisation ------------------------------------------------------------------------------

// MMG normalises forces by 1/2 rho L d U^2, the Abkowitz prime system of Clarke's derivatives by
// 1/2 rho L^2 U^2: for the same ship X'(L d) = X'(L^2) L/d. In the slender-plate limit (B -> 0)
// both regressions reduce to Jones' low-aspect-ratio wing, -Y_v = 1/2 rho pi d^2 U: the filled
// MMG Y'v and the filled Clarke Y'v then give the same dimensional force.
TEST(MmgFill, NormalisationMmgByLdAbkowitzByL2) {
  const double L = 100.0, B = 1e-5, T = 5.0, rho = 1025.0, U = 5.0, v = 0.1;
  Ship plate;
  plate.id = "plate";
  for (const auto& [name, value] : {std::pair<const char*, double>{"L", L}, {"B", B}, {"T", T}, {"CB", 0.7},
                                    {"U0", U}, {"rudder_max_deg", 35.0}, {"rudder_rate_max_degps", 2.3}}) {
    plate.SetParticular(name, value);
  }
  Ship clarke_ship = plate;
  FillOptions clarke;
  clarke.only = {"Yv"};
  FillSummary summary;
  FillShip(clarke, &clarke_ship, &summary);
  FillOptions mmg;
  mmg.method = FillMethod::kMmg;
  mmg.only = {"Yv"};
  Ship mmg_ship = plate;
  FillShip(mmg, &mmg_ship, &summary);
  const double yv_l2 = clarke_ship.sets[0].Find("Yv")->value();
  const double yv_ld = mmg_ship.sets[0].Find("Yv")->value();
  const double jones = 0.5 * rho * kPi * T * T * U;  // -dY/dv [N s/m]
  EXPECT_NEAR(-yv_l2 * 0.5 * rho * L * L * U, jones, 1e-5 * jones);  // Y = Y'v 1/2 rho L^2 U v
  EXPECT_NEAR(-yv_ld * 0.5 * rho * L * T * U, jones, 1e-5 * jones);  // Y = Y'v 1/2 rho L d U v
  EXPECT_NEAR(yv_ld, yv_l2 * L / T, 1e-5 * std::abs(yv_ld));
  (void)v;
}

// Geometric similarity: the 7 m model and the 320 m ship (1:45.7) get the same MMG estimates, all
// non-dimensional (R0 alone depends on the Reynolds number).
TEST(MmgFill, GeometricallySimilarShipsGetTheSameEstimates) {
  FillSummary summary;
  const Ship model = FilledKvlcc2(&summary);
  Database db = Bare();
  Ship ship = db.FindShip("");
  constexpr double kScale = 45.7;
  for (Particular& p : ship.particulars) {
    double factor = 1.0;
    if (p.name == "L" || p.name == "B" || p.name == "T" || p.name == "xG" || p.name == "k_zz" || p.name == "D_P" ||
        p.name == "H_R") {
      factor = kScale;
    } else if (p.name == "A_R") {
      factor = kScale * kScale;
    } else if (p.name == "displacement") {
      factor = kScale * kScale * kScale;
    } else if (p.name == "U0") {
      factor = std::sqrt(kScale);
    }
    p.quantity = Quantity::FromValue(p.quantity.value * factor);
  }
  FillShip(ByFamily(), &ship, &summary);
  const CoefficientSet& a = model.FindSet("");
  const CoefficientSet& b = ship.FindSet("");
  ASSERT_EQ(a.coefficients.size(), b.coefficients.size());
  for (std::size_t i = 0; i < a.coefficients.size(); ++i) {
    ASSERT_EQ(a.coefficients[i].name, b.coefficients[i].name);
    if (a.coefficients[i].name == "R0") {
      EXPECT_LT(b.coefficients[i].value(), a.coefficients[i].value());  // thinner boundary layer at full scale
      continue;
    }
    EXPECT_NEAR(b.coefficients[i].value(), a.coefficients[i].value(), 2e-6 * std::abs(a.coefficients[i].value()))
        << a.coefficients[i].name;
  }
}

// ---- a fit started from the estimates -----------------------------------------------------------

// A synthetic KVLCC2 trial of the published model: self-propelled, sampled every `sample` s,
// small noise on every state. The revolutions travel with the trial as its n_rps column.
Trial SyntheticTrial(const Model& model, const std::string& spec, double duration, double sample, unsigned seed) {
  SimulationConfig config;
  config.integrator.tolerance = 1e-9;
  config.inputs.SetSelfPropelled();
  config.duration = duration;
  config.sample = sample;
  config.extra_channels = false;
  Trajectory run;
  const SimulationStatus status = Simulate(model, ManoeuvreSpec::Parse(spec), config, &run);
  EXPECT_TRUE(status.ok()) << status.message;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sigma[] = {0.02, 0.02, DegToRad(0.1), 0.003, 0.003, DegToRad(0.03)};
  const Channel order[] = {Channel::kX, Channel::kY, Channel::kPsi, Channel::kU, Channel::kV, Channel::kR};
  for (int c = 0; c < 6; ++c) {
    for (double& value : run[order[c]]) value += sigma[c] * normal(rng);
  }
  run.extra = {ExtraColumn{"n_rps", std::vector<double>(run.t.size(), status.revolutions)}};
  return PrepareTrial(spec, run);
}

struct FitFromEstimates {
  std::vector<CoefficientEstimate> fitted;
  std::vector<double> truth;  // published, in the order of `fitted`
};

// The published KVLCC2 set with Yv, Yr, Nv, Nr removed and filled (method mmg, provenance
// estimated), fitted to synthetic turn:35 and zigzag:20/20 trials of the published model with the
// estimates as priors of 30 % (what `shipfit fit --free missing` does with estimated values).
FitFromEstimates FitHullDerivatives(double sample) {
  Database db = Published();
  Ship& ship = db.FindShip("kvlcc2-7m");
  const std::shared_ptr<const Model> truth_model = BuildModel(ship, ship.FindSet(""), ModelOptions());
  const std::vector<Trial> trials = {SyntheticTrial(*truth_model, "turn:35", 150.0, sample, 1),
                                     SyntheticTrial(*truth_model, "zigzag:20/20", 0.0, sample, 2)};

  const std::vector<std::string> free = {"Yv", "Yr", "Nv", "Nr"};
  CoefficientSet& set = ship.FindSet("");
  set.coefficients.erase(std::remove_if(set.coefficients.begin(), set.coefficients.end(),
                                        [&](const shipfit::Coefficient& c) {
                                          return std::find(free.begin(), free.end(), c.name) != free.end();
                                        }),
                         set.coefficients.end());
  FillOptions options = ByFamily();
  options.only = free;
  FillSummary summary;
  FillShip(options, &ship, &summary);
  EXPECT_EQ(summary.filled.size(), 4u);
  const std::shared_ptr<const Model> start_model = BuildModel(ship, set, ModelOptions());

  FitConfig config;
  for (const shipfit::Coefficient& c : set.coefficients) {
    if (c.provenance != Provenance::kPublished) config.free.push_back(c.name);  // --free missing
  }
  EXPECT_EQ(config.free, free);
  std::vector<double> p = start_model->parameters();
  for (const std::string& name : config.free) {
    const double start = p[static_cast<std::size_t>(start_model->IndexOf(name))];
    config.priors[name] = Prior{start, 0.3 * std::abs(start)};
  }
  IdentificationOptions id;
  id.verbose = false;
  id.inputs.SetSelfPropelled();  // the same n as the trials' (X = 0 at U0 does not involve Y, N)
  id.max_step = 0.25;
  id.sigmas.x = 0.02;
  id.sigmas.y = 0.02;
  id.sigmas.psi_deg = 0.1;
  id.sigmas.u = 0.003;
  id.sigmas.v = 0.003;
  id.sigmas.r_degps = 0.03;
  IdentificationSummary result;
  EXPECT_TRUE(Identify(*start_model, trials, config, id, &p, &result)) << result.BriefReport();
  EXPECT_TRUE(result.covariance_ok);
  FitFromEstimates out;
  out.fitted = result.coefficients;
  const Database published_db = Published();
  const CoefficientSet& published = published_db.FindShip("kvlcc2-7m").FindSet("");
  for (const CoefficientEstimate& e : out.fitted) out.truth.push_back(ValueOf(published, e.name));
  return out;
}

// Started from the estimates (ratios 1.31, 1.11, 0.96, 1.10 to the truth), the fit of trials
// sampled at 1 s converges to within 2 % of the published values, the data and not the priors
// deciding. The remaining 1-2 % (up to about 4 standard errors) is the 1 s sampling of the
// recorded rudder, which the fit interpolates linearly across the corners of the 15.7 deg/s
// ramps: without noise it stays; at 4 Hz it vanishes (next test).
TEST(MmgFill, FitFromTheEstimatesWithPriorsConvergesToTheTruth) {
  const FitFromEstimates fit = FitHullDerivatives(1.0);
  ASSERT_EQ(fit.fitted.size(), 4u);
  for (std::size_t j = 0; j < fit.fitted.size(); ++j) {
    const CoefficientEstimate& e = fit.fitted[j];
    const double truth = fit.truth[j];
    EXPECT_LT(std::abs(e.value - truth), 0.03 * std::abs(truth))
        << e.name << " fitted " << e.value << " truth " << truth;
    EXPECT_LT(std::abs(e.value - truth), 0.2 * std::abs(e.start - truth) + 1e-4 * std::abs(truth)) << e.name;
    EXPECT_LT(std::abs(e.value - truth), 6.0 * e.std_error) << e.name << " se " << e.std_error;
    EXPECT_LT(e.posterior_prior_ratio, 0.2) << e.name << ": the data, not the prior, determine it";
  }
}

TEST(MmgFill, FitFromTheEstimatesAtFourHertzIsWithinItsStandardErrors) {
  const FitFromEstimates fit = FitHullDerivatives(0.25);
  ASSERT_EQ(fit.fitted.size(), 4u);
  for (std::size_t j = 0; j < fit.fitted.size(); ++j) {
    const CoefficientEstimate& e = fit.fitted[j];
    EXPECT_LT(std::abs(e.value - fit.truth[j]), 3.0 * e.std_error) << e.name << " fitted " << e.value << " se "
                                                                   << e.std_error;
    EXPECT_LT(std::abs(e.value - fit.truth[j]), 0.005 * std::abs(fit.truth[j])) << e.name;
  }
}

}  // namespace
}  // namespace shipfit
