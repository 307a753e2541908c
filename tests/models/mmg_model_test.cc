// The MMG family (docs/mmg.md) pinned to directions, to an independent implementation and to the
// published SIMMAN free-running tests of the KVLCC2.
#include "shipfit/models/mmg_model.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/linear_analysis.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

constexpr double kL = 7.0;

Database Kvlcc2() { return ReadDatabase(testing::SourcePath("coefficients/kvlcc2.xml")); }

std::shared_ptr<const Model> Kvlcc2Model(const Database& db, const std::string& id = "kvlcc2-7m") {
  const Ship& ship = db.FindShip(id);
  return BuildModel(ship, ship.FindSet(""), ModelOptions());
}

// A straight run: a rudder table holding midships.
ManoeuvreSpec Straight(const std::string& test) {
  // A folder per test: ctest runs the tests in parallel processes.
  const std::string path = testing::TempDir("mmg_straight_" + test) + "/straight.csv";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("t_s,delta_deg\n0,0\n1000,0\n", f);
  std::fclose(f);
  return ManoeuvreSpec::Parse("rudder:" + path);
}

SimulationConfig SelfPropelled() {
  SimulationConfig config;
  config.inputs.SetSelfPropelled();
  return config;
}

ManoeuvreCharacteristics Turn(const Model& model, const std::string& spec) {
  Trajectory run;
  const SimulationStatus status = Simulate(model, ManoeuvreSpec::Parse(spec), SelfPropelled(), &run);
  EXPECT_TRUE(status.ok()) << status.message;
  std::string text;
  return ComputeCharacteristics(run, ManoeuvreSpec::Parse(spec), model.length(), model.design_speed(), &text);
}

TEST(MmgModel, KvlccLoadsAsAnMmgModel) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  EXPECT_EQ(&model->family(), FindFamily("mmg"));
  EXPECT_TRUE(model->NeedsRevolutions());
  EXPECT_EQ(model->NumParameters(), 39);
  EXPECT_NE(dynamic_cast<const MmgModel*>(model.get()), nullptr);
}

// Self-propulsion of the 7 m model at U0 = 1.179 m/s: mmg.md says "about 11.9 rps"; an independent
// numpy/scipy implementation of the same equations (bench/kvlcc2_scipy.py) gives 11.8516 rps.
TEST(MmgModel, SelfPropulsionRevolutionsOfTheKvlcc2Model) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  const auto n = model->SelfPropulsionRevolutions(1.179);
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(*n, 11.8516, 2e-3);
  InputSample in;
  in.n = *n;
  double a[3];
  model->Accelerations<double>(model->parameters().data(), 1.179, 0.0, 0.0, 0.0, 0.0, in, 1.179, a, nullptr);
  EXPECT_NEAR(a[0], 0.0, 1e-12);
  EXPECT_NEAR(a[1], 0.0, 1e-12);  // symmetric hull: no sway or yaw in straight motion
  EXPECT_NEAR(a[2], 0.0, 1e-12);
}

// mmg.md, "Check of the signs": delta > 0 gives F_N > 0, Y_R < 0 (stern pushed to port) and N_R > 0.
TEST(MmgModel, StarboardRudderPushesTheSternToPortAndYawsToStarboard) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  InputSample in;
  in.n = *model->SelfPropulsionRevolutions(1.179);
  double a[3];
  model->Accelerations<double>(model->parameters().data(), 1.179, 0.0, 0.0, 0.0, DegToRad(10.0), in, 1.179, a,
                               nullptr);
  EXPECT_LT(a[0], 0.0);  // rudder drag
  EXPECT_LT(a[1], 0.0);  // Y_R < 0 dominates the sway acceleration at midship
  EXPECT_GT(a[2], 0.0);  // turning to starboard
  for (const char* spec : {"turn:35", "turn:-35"}) {
    Trajectory run;
    ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse(spec), SelfPropelled(), &run).ok());
    const double sign = spec[5] == '-' ? -1.0 : 1.0;
    EXPECT_GT(sign * run[Channel::kPsi].back(), DegToRad(500.0)) << spec;
    EXPECT_GT(sign * run[Channel::kY].back(), -1e-9) << spec;  // the track bends to the turn's side first
  }
}

// Against the independent numpy/scipy implementation (bench/kvlcc2_scipy.py --dump, DOP853 at
// rtol 1e-12 agrees with it to 4e-6 m): the 120 s 35 deg starboard turn, with the rudder a pure
// rate limit in both (shipfit's closed-form servo for a piecewise-constant command).
TEST(MmgModel, AgreesWithAnIndependentImplementation) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  SimulationConfig config = SelfPropelled();
  config.duration = 120.0;
  config.integrator.tolerance = 1e-9;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run).ok());
  struct Row { double t, x, y, psi_deg, u; };
  const Row rows[] = {{30, 22.0432638, 12.2002225, 105.859895, 0.641184138},
                      {60, 11.184671, 22.1590586, 208.747409, 0.471743643},
                      {120, 15.4521392, 6.20996422, 401.364451, 0.429285817}};
  for (const Row& row : rows) {
    const std::size_t i = static_cast<std::size_t>(row.t);
    ASSERT_DOUBLE_EQ(run.t[i], row.t);
    EXPECT_NEAR(run[Channel::kX][i], row.x, 1e-3) << row.t;
    EXPECT_NEAR(run[Channel::kY][i], row.y, 1e-3) << row.t;
    EXPECT_NEAR(RadToDeg(run[Channel::kPsi][i]), row.psi_deg, 5e-3) << row.t;
    EXPECT_NEAR(run[Channel::kU][i], row.u, 1e-5) << row.t;
  }
}

// SIMMAN 2008 free-running tests of the 7 m KVLCC2 (mmg.md): 35 deg turn to starboard, advance
// 3.02 L and tactical diameter 3.07 L; to port 3.09 L and 3.33 L. Within 10 %.
TEST(MmgModel, TurningCircleMatchesTheSimmanFreeRunningTests) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  const ManoeuvreCharacteristics stbd = Turn(*model, "turn:35");
  const ManoeuvreCharacteristics port = Turn(*model, "turn:-35");
  EXPECT_NEAR(NumericMetrics(stbd).at("advance_m") / kL, 3.02, 0.302);
  EXPECT_NEAR(NumericMetrics(stbd).at("tactical_diameter_m") / kL, 3.07, 0.307);
  EXPECT_NEAR(NumericMetrics(port).at("advance_m") / kL, 3.09, 0.309);
  EXPECT_NEAR(NumericMetrics(port).at("tactical_diameter_m") / kL, 3.33, 0.333);
}

TEST(MmgModel, ZigzagsRunBothWays) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  for (const char* spec : {"zigzag:10/10", "zigzag:-10/10", "zigzag:20/20", "zigzag:-20/20"}) {
    Trajectory run;
    const SimulationStatus status = Simulate(*model, ManoeuvreSpec::Parse(spec), SelfPropelled(), &run);
    EXPECT_EQ(status.reason, SimulationStatus::kManoeuvreComplete) << spec << ": " << status.message;
    std::string text;
    const ManoeuvreCharacteristics c = ComputeCharacteristics(run, ManoeuvreSpec::Parse(spec), kL, 1.179, &text);
    ASSERT_GE(c.zigzag->overshoots.size(), 2u) << spec;
    EXPECT_GT(NumericMetrics(c).at("overshoots_deg_1"), 1.0) << spec;
  }
}

// The full-scale ship shares the non-dimensional set: Froude similarity of the trajectory in L.
TEST(MmgModel, FullScaleTurnIsSimilarToTheModel) {
  const Database db = Kvlcc2();
  const ManoeuvreCharacteristics model_scale = Turn(*Kvlcc2Model(db), "turn:35");
  const auto full = Kvlcc2Model(db, "kvlcc2-320m");
  const ManoeuvreCharacteristics full_scale = Turn(*full, "turn:35");
  // Not exact: U0 = 15.5 kn is Fn 0.142 like the model, but the rudder rate is 2.32 deg/s (not
  // 15.68 / sqrt(45.7) = 2.32 exactly) and the full-scale ship's D_P/L, A_R/(L d) differ slightly.
  EXPECT_NEAR(NumericMetrics(full_scale).at("tactical_diameter_m") / 320.0,
              NumericMetrics(model_scale).at("tactical_diameter_m") / kL, 0.1 * NumericMetrics(model_scale).at("tactical_diameter_m") / kL);
}

// A constant n above the self-propulsion point accelerates the ship; a revolutions input is required.
TEST(MmgModel, RevolutionsAreAnInput) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  SimulationConfig config;
  config.duration = 10.0;
  Trajectory run;
  EXPECT_THROW(Simulate(*model, Straight("RevolutionsAreAnInput"), config, &run), InputError);
  // A propeller at rest is valid (a finite drag, the limit n -> 0 of the thrust) and slows the ship;
  // astern revolutions are for the four-quadrant family, and the message says so.
  config.inputs.n = InputChannel::Constant(0.0);
  ASSERT_TRUE(Simulate(*model, Straight("RevolutionsAreAnInput"), config, &run).ok());
  EXPECT_LT(run[Channel::kU].back(), 1.179 - 0.01);
  EXPECT_TRUE(std::isfinite(run[Channel::kU].back()));
  config.inputs.n = InputChannel::Constant(-3.0);
  try {
    Simulate(*model, Straight("RevolutionsAreAnInput"), config, &run);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mmg-harbour"), std::string::npos) << e.what();
  }
  config.inputs.n = InputChannel::Constant(14.0);
  ASSERT_TRUE(Simulate(*model, Straight("RevolutionsAreAnInput"), config, &run).ok());
  EXPECT_GT(run[Channel::kU].back(), 1.179 + 0.01);
  try {
    SimulationConfig none;
    Simulate(*model, ManoeuvreSpec::Parse("turn:35"), none, &run);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("revolutions"), std::string::npos) << e.what();
  }
}

// Wind (environment.md): a head wind pushes the ship astern, a wind from starboard pushes it to port
// and, with c_N > 0, turns its bow ... C_N = -c_N sin(2 gamma_A): from 45 deg on the starboard bow
// the yaw moment is negative (bow to port).
TEST(MmgModel, WindFromStarboardPushesToPortAndHeadWindAstern) {
  Database db = Kvlcc2();
  Ship& ship = db.FindShip("kvlcc2-7m");
  ship.SetParticular("A_T", 0.1);
  ship.SetParticular("A_L", 0.5);
  CoefficientSet& set = ship.FindSet("");
  for (const auto& [name, value] : {std::pair<const char*, double>{"wind_cx", 0.8}, {"wind_cy", 0.9}, {"wind_cn", 0.1}}) {
    Coefficient c;
    c.name = name;
    c.quantity = Quantity::FromValue(value);
    set.coefficients.push_back(c);
  }
  const auto model = BuildModel(ship, set, ModelOptions());
  ASSERT_TRUE(model->UsesWind());
  InputSample calm;
  calm.n = *model->SelfPropulsionRevolutions(1.179);
  double a0[3], a[3];
  const double* p = model->parameters().data();
  model->Accelerations<double>(p, 1.179, 0.0, 0.0, 0.0, 0.0, calm, 1.179, a0, nullptr);
  InputSample beam = calm;  // heading north, wind 10 m/s from the east = from starboard
  beam.wind_speed = 10.0;
  beam.wind_from = DegToRad(90.0);
  model->Accelerations<double>(p, 1.179, 0.0, 0.0, 0.0, 0.0, beam, 1.179, a, nullptr);
  EXPECT_LT(a[1], a0[1] - 1e-4);  // pushed to port
  InputSample head = calm;
  head.wind_speed = 10.0;
  head.wind_from = 0.0;
  model->Accelerations<double>(p, 1.179, 0.0, 0.0, 0.0, 0.0, head, 1.179, a, nullptr);
  EXPECT_LT(a[0], a0[0] - 1e-4);  // pushed astern
  EXPECT_NEAR(a[1], a0[1], 1e-12);
  // The same beam wind seen at heading 90 deg (east) comes from ahead.
  model->Accelerations<double>(p, 1.179, 0.0, 0.0, DegToRad(90.0), 0.0, beam, 1.179, a, nullptr);
  EXPECT_LT(a[0], a0[0] - 1e-4);
  EXPECT_NEAR(a[1], a0[1], 1e-9);
  // From 45 deg on the starboard bow: gamma_A = 45 deg (plus the ship's own speed), sin 2 gamma > 0.
  InputSample bow = calm;
  bow.wind_speed = 10.0;
  bow.wind_from = DegToRad(45.0);
  model->Accelerations<double>(p, 1.179, 0.0, 0.0, 0.0, 0.0, bow, 1.179, a, nullptr);
  EXPECT_LT(a[2], a0[2]);
}

// Current (environment.md): positions and u, v over ground; a ship going straight north at
// self-propulsion in a 0.3 m/s current towards the east drifts east at 0.3 m/s and keeps 1.179 m/s
// through the water.
TEST(MmgModel, CurrentCarriesTheShipOverGround) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  SimulationConfig config = SelfPropelled();
  config.duration = 100.0;
  config.inputs.current_speed = InputChannel::Constant(0.3);
  config.inputs.current_to = InputChannel::Constant(DegToRad(90.0));
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, Straight("CurrentCarriesTheShipOverGround"), config, &run).ok());
  EXPECT_NEAR(run[Channel::kX].back(), 117.9, 1e-3);
  EXPECT_NEAR(run[Channel::kY].back(), 30.0, 1e-3);
  EXPECT_NEAR(run[Channel::kV].back(), 0.3, 1e-9);
  EXPECT_NEAR(run[Channel::kPsi].back(), 0.0, 1e-9);
}

std::string Xml(const std::string& set_body, const std::string& model = "mmg", const std::string& extra = "") {
  return R"(<?xml version="1.0"?><shipfit_database version="1"><ship id="s"><particulars>
    <particular name="L" value="7" unit="m"/><particular name="U0" value="1.179" unit="m/s"/>)" +
         extra + R"(</particulars><coefficient_set name="x" model=")" + model + "\"" +
         (model == "mmg" ? "" : R"( normalisation="instantaneous" rigid_body="folded" rudder_sign="starboard")") +
         ">" + set_body + "</coefficient_set></ship></shipfit_database>";
}

void ExpectLoadError(const std::string& xml, const std::string& needle) {
  try {
    ParseDatabase(xml, "bad.xml");
    FAIL() << "no error for " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.xml:"), std::string::npos) << e.what();
  }
}

TEST(MmgModel, NamesOfTheOtherFamilyAreRejectedOnLoad) {
  ExpectLoadError(Xml(R"(<coefficient name="tP" value="0.2"/>)", "nonlinear"), "MMG coefficient");
  ExpectLoadError(Xml(R"(<coefficient name="Yd" value="0.2"/>)"), "Abkowitz term");
  ExpectLoadError(Xml(R"(<coefficient name="Xudot" value="0.2"/>)"), "Abkowitz term");
  EXPECT_NO_THROW(ParseDatabase(Xml(R"(<coefficient name="Yvvr" value="0.3"/><coefficient name="wind_cy" value="0.9"/>)"),
                                "ok.xml"));
  EXPECT_NO_THROW(ParseDatabase(Xml(""), "empty-mmg-set.xml"));  // declared MMG, to be filled
}

TEST(MmgModel, MissingParticularsAndWindAreasAreNamed) {
  for (const char* name : {"D_P", "A_R", "H_R", "T", "displacement"}) {
    Database db = Kvlcc2();
    Ship& ship = db.FindShip("kvlcc2-7m");
    ship.particulars.erase(std::remove_if(ship.particulars.begin(), ship.particulars.end(),
                                          [&](const Particular& p) { return p.name == name; }),
                           ship.particulars.end());
    try {
      BuildModel(ship, ship.FindSet(""), ModelOptions());
      FAIL() << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  Database db = Kvlcc2();
  Ship& ship = db.FindShip("kvlcc2-7m");
  Coefficient c;
  c.name = "wind_cy";
  c.quantity = Quantity::FromValue(0.9);
  ship.FindSet("").coefficients.push_back(c);
  try {
    BuildModel(ship, ship.FindSet(""), ModelOptions());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("A_L"), std::string::npos) << e.what();
  }
}

// The linear analysis works for any family: the KVLCC2 about its self-propelled straight run.
TEST(MmgModel, LinearAnalysisOfThePropelledModel) {
  const Database db = Kvlcc2();
  const auto model = Kvlcc2Model(db);
  const LinearAnalysis a = AnalyseLinear(*model, 1.179);
  EXPECT_FALSE(a.has_stability_criterion);
  EXPECT_GT(a.b(1), 0.0);  // starboard rudder, starboard yaw acceleration
  EXPECT_TRUE(std::isfinite(a.t1));
}

}  // namespace
}  // namespace shipfit
