// The harbour family (docs/harbour.md) pinned to its contract: directions ahead and astern, the
// quadrant boundaries, the cross-flow hull at beta = 90 deg, the exact cross-flow integrals, the
// Fujiwara wind, exact derivatives for the fit, and an independent numpy implementation of the same
// equations (bench/esso_osaka_scipy.py: its runs tests/models/data/esso/*.csv are predicted by shipfit
// from their first sample with their recorded rudder, revolutions and wind).
#include "shipfit/models/harbour_model.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/prediction/predict.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

constexpr double kL = 3.0, kT = 0.20114, kRho = 998.0;

Database Esso() { return ReadDatabase(testing::SourcePath("coefficients/esso-osaka.xml")); }

std::shared_ptr<const Model> EssoModel(const Database& db) {
  const Ship& ship = db.FindShip("esso-osaka-3m");
  return BuildModel(ship, ship.FindSet(""), ModelOptions());
}

// The set without its wind coefficients (the ship then feels no air at all).
std::shared_ptr<const Model> EssoWithoutWind(const Database& db) {
  const Ship& ship = db.FindShip("esso-osaka-3m");
  CoefficientSet set = ship.FindSet("");
  std::vector<Coefficient> kept;
  for (const Coefficient& c : set.coefficients) {
    if (c.name.rfind("wind_", 0) != 0) kept.push_back(c);
  }
  set.coefficients = kept;
  return BuildModel(ship, set, ModelOptions());
}

void Accel(const Model& m, double u, double v, double r, double delta_deg, double n, double a[3],
           double wind = 0.0, double wind_from_deg = 0.0) {
  InputSample in;
  in.n = n;
  in.wind_speed = wind;
  in.wind_from = DegToRad(wind_from_deg);
  m.Accelerations<double>(m.parameters().data(), u, v, r, 0.0, DegToRad(delta_deg), in, m.design_speed(), a, nullptr);
}

// The mass matrix of §2 for the Esso Osaka set: forces from accelerations.
struct MassMatrix {
  double a11, a22, a33, mxg;
};
MassMatrix EssoMass(const Model& m) {
  const double q = 0.5 * kRho * kL * kL * kT;
  const double mass = kRho * 0.2450911014, xg = 0.09357;
  auto p = [&](const char* n) { return m.parameters()[static_cast<std::size_t>(m.IndexOf(n))]; };
  return {mass + p("mx") * q, mass + p("my") * q, p("IzJz") * q * kL * kL + xg * xg * mass, mass * xg};
}

TEST(HarbourModel, EssoOsakaLoadsAsAHarbourModel) {
  const Database db = Esso();
  const auto model = EssoModel(db);
  EXPECT_EQ(&model->family(), FindFamily("mmg-harbour"));
  EXPECT_STREQ(model->family().name, "mmg-harbour");
  EXPECT_TRUE(model->NeedsRevolutions());
  EXPECT_TRUE(model->UsesWind());
  EXPECT_EQ(model->NumParameters(), 61);  // 51 hydrodynamic coefficients and the 10 Fujiwara coefficients
  EXPECT_NE(dynamic_cast<const HarbourModel*>(model.get()), nullptr);
  EXPECT_NEAR(dynamic_cast<const HarbourModel&>(*model).mass(), 244.6009, 1e-3);  // FRT-DS-ESSO: 244.6 kg
  for (double n : {-20.0, -8.0, 0.0, 8.0}) EXPECT_EQ(model->RevolutionsProblem(n), "") << n;
}

// The particular U0 = 0.3163 m/s is the steady straight run at n = 8 rps (the independent
// implementation: 0.3163326 m/s, with the air resistance of the ship's own motion).
TEST(HarbourModel, SelfPropulsionAtTheApproachSpeedIsEightRps) {
  const Database db = Esso();
  const auto model = EssoModel(db);
  const auto n = model->SelfPropulsionRevolutions(0.3163326254);
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(*n, 8.0, 1e-5);
}

// harbour.md §1: +35 deg at n = 8 rps from 0.4 m/s turns the heading by +10.4 deg in 10 s (the
// independent implementation: +10.3545 deg); -35 deg turns it the other way by the same amount.
TEST(HarbourModel, StarboardRudderTurnsToStarboardAhead) {
  const Database db = Esso();
  const auto model = EssoModel(db);
  for (int side : {1, -1}) {
    const std::string path = testing::TempDir("harbour_turn_" + std::to_string(side + 1)) + "/rudder.csv";
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fprintf(f, "t_s,delta_deg\n0,%d\n20,%d\n", 35 * side, 35 * side);
    std::fclose(f);
    SimulationConfig config;
    config.inputs.n = InputChannel::Constant(8.0);
    config.duration = 10.0;
    config.integrator.tolerance = 1e-9;
    config.rudder_as_recorded = true;
    ModelState<double> x0 = ModelState<double>::Zero();
    x0[kU] = 0.4;
    x0[kDelta] = DegToRad(35.0 * side);
    config.initial_state = x0;
    Trajectory run;
    ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("rudder:" + path), config, &run).ok());
    // To port the turn is a little faster: the flow straightening differs by side (gammaP, gammaN).
    if (side > 0) EXPECT_NEAR(RadToDeg(run[Channel::kPsi].back()), 10.3545, 2e-3);
    if (side < 0) EXPECT_NEAR(RadToDeg(run[Channel::kPsi].back()), -10.3545, 0.05 * 10.3545);
    EXPECT_LT(side * run[Channel::kV].back(), 0.0);  // the stern is pushed out: midship drifts to the other side
  }
}

// Astern revolutions decelerate a ship going ahead, push one at rest astern, and a stopped propeller
// gives exactly no thrust (harbour.md §4).
TEST(HarbourModel, AsternThrustDeceleratesAndAStoppedPropellerGivesNone) {
  const Database db = Esso();
  const auto model = EssoWithoutWind(db);
  double ahead[3], stopped[3], astern[3], rest_astern[3];
  Accel(*model, 0.3, 0.0, 0.0, 0.0, 8.0, ahead);
  Accel(*model, 0.3, 0.0, 0.0, 0.0, 0.0, stopped);
  Accel(*model, 0.3, 0.0, 0.0, 0.0, -8.0, astern);
  Accel(*model, 0.0, 0.0, 0.0, 0.0, -8.0, rest_astern);
  EXPECT_GT(ahead[0], stopped[0]);
  EXPECT_LT(astern[0], stopped[0]);
  EXPECT_LT(astern[0], 0.0);
  EXPECT_LT(rest_astern[0], 0.0);
  // Stopped: only the hull resistance and the rudder (in its stopped-propeller inflow) act:
  // X = 1/2 rho L d X0F u^2 + X_R with X_R = 0 at delta = 0.
  const MassMatrix mm = EssoMass(*model);
  const double x_hull = 0.5 * kRho * kL * kT * -0.02139 * 0.3 * 0.3;
  EXPECT_NEAR(stopped[0] * mm.a11, x_hull, 1e-12 * std::abs(x_hull) + 1e-15);
  // The crash stop from the approach stops the ship (the independent implementation: 87.125 s, head reach
  // 11.198 m, track reach 12.157 m, lateral deviation 3.287 m).
  Trajectory run;
  SimulationConfig config;
  config.inputs.n = InputChannel::Constant(8.0);
  config.approach_speed = 0.3163326254;
  config.integrator.tolerance = 1e-8;
  config.sample = 0.1;
  const auto full = EssoModel(db);
  ASSERT_TRUE(Simulate(*full, ManoeuvreSpec::Parse("stop:-8/0"), config, &run).ok());
  std::string text;
  const ManoeuvreCharacteristics j = ComputeCharacteristics(run, ManoeuvreSpec::Parse("stop:-8/0"), kL, 0.3163326254, &text);
  EXPECT_NEAR(NumericMetrics(j).at("time_to_stop_s"), 87.125, 0.02);
  EXPECT_NEAR(NumericMetrics(j).at("head_reach_m"), 11.198, 2e-3);
  EXPECT_NEAR(NumericMetrics(j).at("track_reach_m"), 12.157, 2e-3);
  EXPECT_NEAR(NumericMetrics(j).at("lateral_deviation_m"), 3.287, 2e-3);
  ASSERT_TRUE(j.stopping->imo.front().evaluated);
  EXPECT_TRUE(j.stopping->imo.front().pass);
}

// The quadrants' boundaries: the thrust is continuous where u changes sign at n > 0 and at n < 0, at the
// astern break point J_s = c3 (c1 + c2 c3 = -0.2519 ~ c0 = -0.251), and where n passes 0 from below; the
// n < 0 lateral polynomials meet at J_s = -0.35 and -0.06 to 4 digits.
TEST(HarbourModel, QuadrantBoundariesAreContinuous) {
  const Database db = Esso();
  const auto model = EssoWithoutWind(db);
  const double h = 1e-9;
  auto jump = [&](double u1, double n1, double u2, double n2, int k) {
    double a[3], b[3];
    Accel(*model, u1, 0.0, 0.0, 0.0, n1, a);
    Accel(*model, u2, 0.0, 0.0, 0.0, n2, b);
    return std::abs(a[k] - b[k]);
  };
  // Scale: the thrust acceleration at n = 8 rps.
  double a8[3], a0[3];
  Accel(*model, 0.0, 0.0, 0.0, 0.0, 8.0, a8);
  Accel(*model, 0.0, 0.0, 0.0, 0.0, 0.0, a0);
  const double scale = std::abs(a8[0] - a0[0]);
  EXPECT_LT(jump(h, 8.0, -h, 8.0, 0), 1e-6 * scale);    // u through 0 ahead (first/second quadrant)
  EXPECT_LT(jump(h, -8.0, -h, -8.0, 0), 1e-6 * scale);  // u through 0 astern (third/fourth quadrant)
  EXPECT_LT(jump(0.3, -h, 0.3, 0.0, 0), 1e-6 * scale);  // n from below to 0 going ahead
  const double dp = 0.084, c3 = -0.233;
  const double n = -8.0, u_c3 = c3 * n * dp;  // J_s = u / (n D) = c3
  // The data meet to their third digit: (c1 + c2 c3 - c0) / c0 = 0.35 %.
  EXPECT_LT(jump(u_c3 * (1 + 1e-9), n, u_c3 * (1 - 1e-9), n, 0), 5e-3 * scale);
  // Lateral force and moment of the reversed propeller at J_s = -0.35 and -0.06 (u > 0, n < 0), relative
  // to their own size there.
  for (double js : {-0.35, -0.06}) {
    const double u = js * n * dp;
    double a[3];
    Accel(*model, u, 0.0, 0.0, 0.0, n, a);
    EXPECT_LT(jump(u * (1 + 1e-9), n, u * (1 - 1e-9), n, 1), 2e-3 * std::abs(a[1])) << js;
    EXPECT_LT(jump(u * (1 + 1e-9), n, u * (1 - 1e-9), n, 2), 2e-3 * std::abs(a[2])) << js;
  }
}

// harbour.md §3: in pure sway at u = 0 the hull force is the beam-on cross-flow drag
// Y_H = -1/2 rho d L CD v |v|, with no surge force and no yaw moment.
TEST(HarbourModel, HullForcesAtNinetyDegreesDriftAreThePureCrossFlowDrag) {
  const Database db = Esso();
  const auto model = EssoModel(db);
  const auto& harbour = dynamic_cast<const HarbourModel&>(*model);
  Coefficients<double> c;
  c.p = model->parameters().data();
  for (double v : {0.2, -0.15}) {
    double f[3];
    harbour.HullForces(c, 0.0, v, 0.0, f);
    const double expected = -0.5 * kRho * kT * kL * 0.9665 * v * std::abs(v);
    EXPECT_NEAR(f[1], expected, 1e-12 * std::abs(expected));
    EXPECT_NEAR(f[0], 0.0, 1e-15);
    EXPECT_NEAR(f[2], 0.0, 1e-12);
    EXPECT_GT(-v * f[1], 0.0);  // a drag: against the motion
  }
  // Astern (beta = 180 deg) the resistance coefficient is X0A, ahead X0F; the force resists both ways.
  double ahead[3], astern[3];
  harbour.HullForces(c, 0.3, 0.0, 0.0, ahead);
  harbour.HullForces(c, -0.3, 0.0, 0.0, astern);
  const double q = 0.5 * kRho * kL * kT * 0.09;
  EXPECT_NEAR(ahead[0], q * -0.02139, 1e-12);
  EXPECT_NEAR(astern[0], -q * -0.03189, 1e-12);
}

// The closed-form (piecewise Gauss-Legendre) cross-flow integrals agree with a 10 000-point composite
// Simpson quadrature to 1e-9 of the integral's scale, with the zero of w inside, outside, at small C r and
// in pure sway or pure yaw.
TEST(HarbourModel, CrossFlowIntegralsAreExact) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> vd(-0.5, 0.5), ad(-0.5, 0.5), ex(-8.0, 0.0);
  auto simpson = [&](double v, double a, bool moment) {
    const int n = 10000;
    const double h = kL / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double xi = -0.5 * kL + i * h;
      const double w = v + a * xi;
      const double f = w * std::abs(w) * (moment ? xi : 1.0);
      sum += f * (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
    }
    return sum * h / 3.0;
  };
  for (int k = 0; k < 400; ++k) {
    double v = vd(rng), a = ad(rng);
    if (k % 4 == 1) a *= std::pow(10.0, ex(rng));  // small C r
    if (k == 2) v = 0.0;
    if (k == 3) a = 0.0;
    double iy = 0.0, in = 0.0;
    CrossFlowIntegrals(v, a, a, kL, &iy, &in);
    const double scale = (std::abs(v) + std::abs(a) * kL) * (std::abs(v) + std::abs(a) * kL) * kL * kL;
    EXPECT_NEAR(iy, simpson(v, a, false), 1e-9 * scale) << v << " " << a;
    EXPECT_NEAR(in, simpson(v, a, true), 1e-9 * scale) << v << " " << a;
  }
}

// harbour.md §6: C_X(0) = -0.728 (a head wind pushes astern), C_Y(90 deg) = -1.041 (a wind from starboard
// pushes to port); a 2 m/s beam wind moves the ship at rest 0.1345 m to port in 10 s (independent
// implementation).
TEST(HarbourModel, WindFromStarboardPushesToPortAndHeadWindAstern) {
  const Database db = Esso();
  const auto model = EssoModel(db);
  const auto calm = EssoWithoutWind(db);
  const MassMatrix mm = EssoMass(*model);
  const double q_air = 0.5 * 1.225 * 4.0;  // 2 m/s
  double a[3], b[3];
  Accel(*model, 0.0, 0.0, 0.0, 0.0, 0.0, a, 2.0, 0.0);  // head wind on a ship at rest, heading north
  Accel(*calm, 0.0, 0.0, 0.0, 0.0, 0.0, b, 2.0, 0.0);
  EXPECT_NEAR((a[0] - b[0]) * mm.a11 / (q_air * 0.13544), -0.727626, 1e-6);
  Accel(*model, 0.0, 0.0, 0.0, 0.0, 0.0, a, 2.0, 90.0);  // wind from starboard
  Accel(*calm, 0.0, 0.0, 0.0, 0.0, 0.0, b, 2.0, 90.0);
  const double y_force = mm.a22 * (a[1] - b[1]) + mm.mxg * (a[2] - b[2]);
  EXPECT_NEAR(y_force / (q_air * 0.52038), -1.040557, 1e-6);
  // The drift in 10 s.
  const std::string path = testing::TempDir("harbour_beam_wind") + "/rudder.csv";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("t_s,delta_deg\n0,0\n10,0\n", f);
  std::fclose(f);
  SimulationConfig config;
  config.inputs.n = InputChannel::Constant(0.0);
  config.inputs.SetWind(2.0, 90.0, "wind");
  config.initial_state = ModelState<double>::Zero();
  config.integrator.tolerance = 1e-9;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("rudder:" + path), config, &run).ok());
  EXPECT_NEAR(run[Channel::kY].back(), -0.1345, 5e-4);
}

// The Jet evaluation (what the fit differentiates) against central differences of the double one, for
// every parameter and the velocities, in the four quadrants, near their boundaries, at beta = 0 and u = 0
// (parameters only where a state derivative is not defined: |u| at u = 0).
TEST(HarbourModel, ExactDerivativesForEveryParameterInEveryQuadrant) {
  const Database db = Esso();
  const auto model = EssoModel(db);
  const int np = model->NumParameters();
  struct Case {
    double u, v, r, delta_deg, n, wind, wind_from;
    bool states;
  };
  const double dp = 0.084;
  const Case cases[] = {
      {0.3, 0.02, 0.01, 10, 8, 1.5, 30, true},      // ahead, propeller ahead
      {0.3, 0.0, 0.0, 0, 8, 0, 0, false},           // beta = 0
      {-0.1, 0.03, -0.02, -20, 6, 0.5, 200, true},  // astern, propeller ahead (second quadrant)
      {0.2, -0.05, 0.02, 25, -8, 1, 120, true},     // ahead, propeller astern (fourth quadrant)
      {-0.15, 0.04, 0.01, 5, -7, 2, 300, true},     // astern, propeller astern (third quadrant)
      {0.0, 0.1, 0.02, 15, 5, 1, 60, false},        // u = 0 (pure sway with yaw)
      {0.0, 0.0, 0.0, 0, 4, 0, 0, false},           // at rest
      {-0.233 * -8 * dp * 1.001, 0.01, 0.005, 10, -8, 0, 0, true},  // just past J_s = c3
      {0.05, 0.25, 0.0, 0, 0, 1, 90, true},         // large drift, propeller stopped
      {0.3, 0.05, -0.03, 30, 0.5, 3, 10, true},     // K* < 0: overdriven propeller, inflow (b)
  };
  for (const Case& k : cases) {
    InputSample in;
    in.n = k.n;
    in.wind_speed = k.wind;
    in.wind_from = DegToRad(k.wind_from);
    const double delta = DegToRad(k.delta_deg);
    // Double evaluation as a function of (p, u, v, r).
    auto eval = [&](const std::vector<double>& p, double u, double v, double r, double out[3]) {
      model->Accelerations<double>(p.data(), u, v, r, 0.3, delta, in, 0.3163, out, nullptr);
    };
    const std::vector<double> p0 = model->parameters();
    // Jets: one derivative direction per variable (parameters, then u, v, r).
    const int nvar = np + 3;
    for (int first = 0; first < nvar; first += 16) {
      std::vector<FitJet> pj(static_cast<std::size_t>(np));
      for (int i = 0; i < np; ++i) {
        pj[static_cast<std::size_t>(i)] = FitJet(p0[static_cast<std::size_t>(i)]);
        if (i >= first && i < first + 16) pj[static_cast<std::size_t>(i)].v[i - first] = 1.0;
      }
      FitJet uj(k.u), vj(k.v), rj(k.r);
      if (np >= first && np < first + 16) uj.v[np - first] = 1.0;
      if (np + 1 >= first && np + 1 < first + 16) vj.v[np + 1 - first] = 1.0;
      if (np + 2 >= first && np + 2 < first + 16) rj.v[np + 2 - first] = 1.0;
      FitJet aj[3];
      model->Accelerations<FitJet>(pj.data(), uj, vj, rj, FitJet(0.3), FitJet(delta), in, FitJet(0.3163), aj, nullptr);
      for (int var = first; var < std::min(nvar, first + 16); ++var) {
        if (var >= np && !k.states) continue;
        std::vector<double> pp = p0, pm = p0;
        double up = k.u, um = k.u, vp = k.v, vm = k.v, rp = k.r, rm = k.r;
        double h = 1e-6;
        if (var < np) {
          h = 1e-6 * std::max(1e-3, std::abs(p0[static_cast<std::size_t>(var)]));
          pp[static_cast<std::size_t>(var)] += h;
          pm[static_cast<std::size_t>(var)] -= h;
        } else if (var == np) {
          up += h, um -= h;
        } else if (var == np + 1) {
          vp += h, vm -= h;
        } else {
          rp += h, rm -= h;
        }
        double ap[3], am[3];
        eval(pp, up, vp, rp, ap);
        eval(pm, um, vm, rm, am);
        for (int e = 0; e < 3; ++e) {
          const double numeric = (ap[e] - am[e]) / (2 * h);
          const double exact = aj[e].v[var - first];
          EXPECT_NEAR(exact, numeric, 1e-5 * std::abs(numeric) + 1e-9)
              << "u=" << k.u << " v=" << k.v << " n=" << k.n << " variable "
              << (var < np ? model->names()[static_cast<std::size_t>(var)] : std::string("state ") + std::to_string(var - np))
              << " equation " << e;
        }
      }
    }
  }
}

// The independent implementation's runs (bench/esso_osaka_scipy.py generate): shipfit predict from the first
// sample with the recorded rudder, revolutions and wind reproduces each track to 2 cm and 0.2 deg.
TEST(HarbourModel, PredictsTheRunsOfAnIndependentImplementation) {
  const Database db = Esso();
  const auto model = EssoModel(db);
  PredictionOptions options;
  options.closed_loop = ClosedLoop::kOff;
  options.initial_window = 0.0;
  for (const char* name : {"turn35", "zigzag20", "crashstop", "lowspeed_reversing", "drift", "berthing"}) {
    const std::string file = testing::SourcePath(std::string("tests/models/data/esso/") + name + ".csv");
    const Trajectory trial = ReadTrajectoryCsv(file);
    PredictionSummary summary;
    Predict(*model, {{file, trial}}, options, &summary);
    const TrialPrediction& p = summary.trials.front();
    ASSERT_FALSE(p.diverged) << name << ": " << p.divergence_reason;
    ASSERT_EQ(p.predicted.size(), trial.size()) << name;
    EXPECT_DOUBLE_EQ(p.start_time, trial.t.front()) << name;
    double max_pos = 0.0, max_psi = 0.0;
    for (std::size_t i = 0; i < trial.size(); ++i) {
      max_pos = std::max(max_pos, std::hypot(p.predicted[Channel::kX][i] - trial[Channel::kX][i],
                                             p.predicted[Channel::kY][i] - trial[Channel::kY][i]));
      max_psi = std::max(max_psi, std::abs(RadToDeg(p.predicted[Channel::kPsi][i] - trial[Channel::kPsi][i])));
    }
    EXPECT_LT(max_pos, 0.02) << name;
    EXPECT_LT(max_psi, 0.2) << name;
    std::printf("%-20s %6zu samples: max position error %.2e m, max heading error %.2e deg\n", name, trial.size(),
                max_pos, max_psi);
  }
}

// Every input path takes revolutions of any sign for this family, and the other families say what they take.
TEST(HarbourModel, RevolutionsOfAnySignAndTheOtherFamiliesRefusals) {
  const Database db = Esso();
  const auto model = EssoModel(db);
  InputSchedule inputs;
  inputs.SetRevolutions("-8", "--rpm");
  EXPECT_NO_THROW(inputs.Prepare(*model, model->design_speed(), nullptr));
  inputs.SetRevolutions(0.0, "--rpm");
  EXPECT_NO_THROW(inputs.Prepare(*model, model->design_speed(), nullptr));
  EXPECT_THROW(inputs.SetRevolutions(-1001.0, "--rpm"), InputError);

  const Database mariner = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  const Ship& ship = mariner.ships.front();
  const auto abkowitz = BuildModel(ship, ship.FindSet(""), ModelOptions());
  Trajectory record;
  record.t = {0.0, 1.0, 2.0};
  record.extra.push_back({"n_rps", {1.5, 0.0, -1.0}});
  InputSchedule recorded;
  recorded.AddRecorded(record, "trial.csv");
  try {
    recorded.Prepare(*abkowitz, abkowitz->design_speed(), nullptr);
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("n_rps of trial.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("t = 1 s"), std::string::npos) << what;
    EXPECT_NE(what.find("shipfit import --to"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace shipfit
