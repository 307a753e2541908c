// `shipfit fill`, `shipfit verify` and `shipfit validate` end to end: the built tool is run with
// std::system, and its exit code, messages and output files are checked.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "test_utilities/run_shipfit.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// `shipfit <arguments>` from the current folder, stdout and stderr captured in `dir`.
struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};
CommandResult RunShipfit(const std::string& arguments, const std::string& dir) {
  const testing::ShipfitResult r = testing::RunShipfit(arguments, dir, "run", false);
  return {r.code, r.out, r.err};
}

bool Exists(const std::string& path) { return std::filesystem::exists(path); }

std::string Quote(const std::string& path) { return "\"" + path + "\""; }

const std::string kExample = testing::SourcePath("coefficients/partial-example.xml");
const std::string kMariner = testing::SourcePath("coefficients/mariner.xml");

// ---- fill ---------------------------------------------------------------------------------------

TEST(FillCommand, BareShipGetsAnEstimatedSetAndTheFileIsUsable) {
  const std::string dir = testing::TempDir("fill_bare");
  const std::string out = dir + "/filled.xml";
  const CommandResult r =
      RunShipfit("fill --ship " + Quote(kExample + "#example-bare") + " --method clarke1983 --out " + Quote(out), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("filled 12"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("still missing: Xudot, Xu"), std::string::npos) << r.out;

  const Database db = ReadDatabase(out);
  const Ship& ship = db.FindShip("example-bare");
  const CoefficientSet& set = ship.FindSet("clarke1983-estimated");
  EXPECT_EQ(set.rigid_body, RigidBodyTerms::kFolded);
  EXPECT_EQ(set.normalisation, SpeedNormalisation::kApproach);
  EXPECT_EQ(set.coefficients.size(), 10u);
  for (const Coefficient& c : set.coefficients) EXPECT_EQ(c.provenance, Provenance::kEstimated) << c.name;
  EXPECT_TRUE(ship.Get("m_prime") && ship.Get("Iz_prime"));
  // The other ship of the file is written unchanged.
  const Database original = ReadDatabase(kExample);
  EXPECT_EQ(db.FindShip("example-partial").sets.front().Names(),
            original.FindShip("example-partial").sets.front().Names());

  // The estimated-only (folded, constant-speed) set runs the standard manoeuvres.
  for (const char* spec : {"zigzag:10/10", "turn:35"}) {
    const CommandResult sim = RunShipfit("simulate --ship " + Quote(out + "#example-bare") + " --manoeuvre " + spec +
                                             " --out " + Quote(dir + "/run.csv"),
                                         dir);
    EXPECT_EQ(sim.exit_code, 0) << spec << ": " << sim.err;
  }
}

TEST(FillCommand, PartialSetIsCompletedAndSimulates) {
  const std::string dir = testing::TempDir("fill_partial");
  const std::string out = dir + "/filled.xml";
  const CommandResult r =
      RunShipfit("fill --ship " + Quote(kExample + "#example-partial") + " --out " + Quote(out), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Yv (published)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("still missing: none"), std::string::npos) << r.out;
  const Database db = ReadDatabase(out);
  const CoefficientSet& set = db.FindShip("example-partial").FindSet("");
  EXPECT_EQ(set.Find("Yv")->quantity.text, "-0.0165");
  EXPECT_EQ(set.Find("Yr")->provenance, Provenance::kEstimated);
  const CommandResult sim = RunShipfit("simulate --ship " + Quote(out + "#example-partial") +
                                           " --manoeuvre turn:35 --out " + Quote(dir + "/turn.csv"),
                                       dir);
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
}

TEST(FillCommand, OnlyRestrictsTheFill) {
  const std::string dir = testing::TempDir("fill_only");
  const std::string out = dir + "/filled.xml";
  const CommandResult r =
      RunShipfit("fill --ship " + Quote(kExample + "#example-bare") + " --only Yd,Nd --out " + Quote(out), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Database db = ReadDatabase(out);
  const Ship& ship = db.FindShip("example-bare");
  EXPECT_EQ(ship.FindSet("").Names(), (std::vector<std::string>{"Yd", "Nd"}));
  EXPECT_FALSE(ship.Get("m_prime").has_value());
}

TEST(FillCommand, MissingParticularFailsAndWritesNothing) {
  const std::string dir = testing::TempDir("fill_missing");
  // The example without the breadth of the bare ship.
  std::string xml = ReadFile(kExample);
  const std::string b_line = "<particular name=\"B\" value=\"23\" unit=\"m\"/>";
  const auto at = xml.find(b_line);
  ASSERT_NE(at, std::string::npos);
  xml.erase(at, b_line.size());
  const std::string in = dir + "/partial.xml";
  WriteFileAtomically(in, xml);
  const std::string out = dir + "/filled.xml";
  const CommandResult r = RunShipfit("fill --ship " + Quote(in + "#example-bare") + " --out " + Quote(out), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("shipfit fill: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particular B"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("example-bare"), std::string::npos) << r.err;
  EXPECT_FALSE(Exists(out));
}

TEST(FillCommand, UnknownNameInOnlyFailsAndWritesNothing) {
  const std::string dir = testing::TempDir("fill_only_bad");
  const std::string out = dir + "/filled.xml";
  const CommandResult r =
      RunShipfit("fill --ship " + Quote(kExample + "#example-bare") + " --only Yv,Xuuu --out " + Quote(out), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("Xuuu"), std::string::npos) << r.err;
  EXPECT_FALSE(Exists(out));
}

const std::string kKvlcc2Bare = testing::SourcePath("coefficients/kvlcc2-bare.xml");
const std::string kKvlcc2 = testing::SourcePath("coefficients/kvlcc2.xml");

// An MMG set (model="mmg") is filled by method mmg without --method: every coefficient estimated
// with its formula as source, one warning line per regression outside its range, and the result
// simulates (the revolutions self-propelled).
TEST(FillCommand, MmgSetIsFilledByItsFamilyAndSimulates) {
  const std::string dir = testing::TempDir("fill_mmg");
  const std::string out = dir + "/kvlcc2-filled.xml";
  const CommandResult r = RunShipfit("fill --ship " + Quote(kKvlcc2Bare) + " --out " + Quote(out), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("filled 36"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("still missing: none"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warning: outside the regression's range: yoshimura2012: C_B = 0.810"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("[kijima1990:Yvvv]"), std::string::npos) << r.out;
  const Database db = ReadDatabase(out);
  const CoefficientSet& set = db.FindShip("kvlcc2-7m-bare").FindSet("estimated");
  EXPECT_EQ(set.model, "mmg");
  EXPECT_EQ(set.coefficients.size(), 36u);
  for (const Coefficient& c : set.coefficients) {
    EXPECT_EQ(c.provenance, Provenance::kEstimated) << c.name;
    EXPECT_FALSE(c.source.empty()) << c.name;
  }
  for (const char* spec : {"turn:35", "turn:-35", "zigzag:20/20"}) {
    const CommandResult sim = RunShipfit("simulate --ship " + Quote(out) + " --manoeuvre " + spec +
                                             " --rpm self-propelled --integrator dopri --tolerance 1e-6 --out " +
                                             Quote(dir + "/run.csv") + " --summary " + Quote(dir + "/run.json"),
                                         dir);
    EXPECT_EQ(sim.exit_code, 0) << spec << ": " << sim.err;
  }
  // Filling the filled file again adds nothing.
  const CommandResult again = RunShipfit("fill --ship " + Quote(out) + " --out " + Quote(dir + "/again.xml"), dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("filled 0"), std::string::npos) << again.out;
  EXPECT_EQ(ReadFile(dir + "/again.xml"), ReadFile(out));
}

TEST(FillCommand, MmgErrorsNameTheParticularOrTheFamilyAndWriteNothing) {
  const std::string dir = testing::TempDir("fill_mmg_errors");
  std::string xml = ReadFile(kKvlcc2Bare);
  const std::string d_p = "<particular name=\"D_P\" value=\"0.216\" unit=\"m\"/>";
  const auto at = xml.find(d_p);
  ASSERT_NE(at, std::string::npos);
  xml.erase(at, d_p.size());
  const std::string in = dir + "/no-propeller.xml";
  WriteFileAtomically(in, xml);
  const std::string out = dir + "/filled.xml";
  const CommandResult r = RunShipfit("fill --ship " + Quote(in) + " --out " + Quote(out), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("method mmg needs particular D_P (propeller diameter, m) to estimate tP, k0, k1, k2"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(Exists(out));
  // --only what needs no propeller works on the same ship.
  const CommandResult only = RunShipfit("fill --ship " + Quote(in) + " --only Yv,Yr,Nv,Nr --out " + Quote(out), dir);
  EXPECT_EQ(only.exit_code, 0) << only.err;
  // The method of the other family.
  const CommandResult clarke =
      RunShipfit("fill --ship " + Quote(kKvlcc2Bare) + " --method clarke1983 --out " + Quote(dir + "/c.xml"), dir);
  EXPECT_EQ(clarke.exit_code, 1);
  EXPECT_NE(clarke.err.find("is an MMG set"), std::string::npos) << clarke.err;
  EXPECT_FALSE(Exists(dir + "/c.xml"));
  const CommandResult mmg =
      RunShipfit("fill --ship " + Quote(kExample + "#example-partial") + " --method mmg --out " + Quote(dir + "/m.xml"),
                 dir);
  EXPECT_EQ(mmg.exit_code, 1);
  EXPECT_NE(mmg.err.find("is an Abkowitz set"), std::string::npos) << mmg.err;
}

// `shipfit fit --free missing` on an MMG set: the published KVLCC2 set with Yv, Yr, Nv, Nr filled
// by estimates is fitted to synthetic trials of the published model; only the estimated values
// are free, each with a 30 % prior, and the fit returns to the published values within 3 %.
TEST(FitCommand, FreeMissingFitsTheEstimatesOfAnMmgSetWithPriors) {
  const std::string dir = testing::TempDir("fit_mmg_missing");
  Database db = ReadDatabase(kKvlcc2);
  db.ships.pop_back();  // the 7 m model only
  CoefficientSet& set = db.FindShip("kvlcc2-7m").FindSet("");
  for (const char* name : {"Yv", "Yr", "Nv", "Nr"}) {
    set.coefficients.erase(std::remove_if(set.coefficients.begin(), set.coefficients.end(),
                                          [&](const Coefficient& c) { return c.name == name; }),
                           set.coefficients.end());
  }
  const std::string partial = dir + "/partial.xml";
  WriteDatabase(db, partial);
  const std::string filled = dir + "/filled.xml";
  const CommandResult fill =
      RunShipfit("fill --ship " + Quote(partial) + " --only Yv,Yr,Nv,Nr --out " + Quote(filled), dir);
  ASSERT_EQ(fill.exit_code, 0) << fill.err;
  const std::string noise = " --noise x=0.02,y=0.02,psi=0.1,u=0.003,v=0.003,r=0.03";
  std::string trials;
  for (const char* spec : {"turn:35", "zigzag:20/20"}) {
    const std::string trial = dir + "/trial_" + std::to_string(trials.size()) + ".csv";
    const CommandResult sim = RunShipfit("simulate --ship " + Quote(kKvlcc2 + "#kvlcc2-7m") + " --manoeuvre " + spec +
                                             " --rpm self-propelled --sample 1" + noise + " --seed 3 --out " +
                                             Quote(trial),
                                         dir);
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    trials += " --trial " + Quote(trial);
  }
  const std::string report = dir + "/fit.json";
  const CommandResult fit = RunShipfit("fit --ship " + Quote(filled) + trials +
                                           " --free missing --rpm self-propelled --sigma "
                                           "x=0.02,y=0.02,psi=0.1,u=0.003,v=0.003,r=0.03 --quiet --out " +
                                           Quote(dir + "/fitted.xml") + " --report " + Quote(report),
                                       dir);
  ASSERT_EQ(fit.exit_code, 0) << fit.err << fit.out;
  const Json json = Json::Parse(ReadFile(report), report);
  ASSERT_EQ(json["coefficients"].size(), 4u);
  const Database fitted = ReadDatabase(dir + "/fitted.xml");
  const CoefficientSet& result = fitted.FindShip("kvlcc2-7m").FindSet("");
  const Database published_db = ReadDatabase(kKvlcc2), start_db = ReadDatabase(filled);
  const CoefficientSet& published = published_db.FindShip("kvlcc2-7m").FindSet("");
  const CoefficientSet& start = start_db.FindShip("kvlcc2-7m").FindSet("");
  for (std::size_t i = 0; i < json["coefficients"].size(); ++i) {
    const Json& c = json["coefficients"][i];
    const std::string name = c["name"].AsString();
    EXPECT_NEAR(c["prior_sigma"].AsNumber(), 0.3 * std::abs(start.Find(name)->value()), 1e-6) << name;
    EXPECT_EQ(result.Find(name)->provenance, Provenance::kFitted) << name;
    const double truth = published.Find(name)->value();
    EXPECT_LT(std::abs(result.Find(name)->value() - truth), 0.03 * std::abs(truth)) << name;
  }
  EXPECT_EQ(result.Find("tP")->provenance, Provenance::kPublished);  // published values are not free
}

// ---- verify -------------------------------------------------------------------------------------

// Mariner turn:35 with RK4 at 0.3, 0.6 and 1.2 s. These steps divide t = 6 s, where the rudder
// leaves its rate limit (35 deg at 5 deg/s with T_R = 1 s: |delta_c - delta| = 5 deg at 6 s), so
// no step straddles that kink of the right-hand side. Observed: monotonic convergence with
// p = 4.72 (advance), slightly above the formal 4 because the coarse step is not yet in the
// asymptotic range; the Richardson-extrapolated advance agrees with a Dormand-Prince 1e-10 run to
// 2e-6 m, inside the GCI band of 6e-6 m. The fine solution's own error (6.8e-6 m) is slightly
// larger than GCI_fine: with p above the formal order, Fs = 1.25 under-covers, which is what the
// ITTC factor of safety (P = p/p_th > 1 penalised) is for, so the fine solution is checked against
// U_factor_of_safety. (With 0.4, 0.8, 1.6 s the 0.8 and 1.6 s steps straddle the kink and the
// triplet is oscillatory; verify prints a note, docs/verification.md §10.)
TEST(VerifyCommand, MarinerTurnConvergesAtFourthOrderToTheReference) {
  const std::string dir = testing::TempDir("verify_mariner");
  const std::string summary = dir + "/verify.json";
  const CommandResult r = RunShipfit("verify --ship " + Quote(kMariner) +
                                         " --manoeuvre turn:35 --steps 0.3,0.6,1.2 "
                                         "--metrics advance_m,tactical_diameter_m --summary " + Quote(summary),
                                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CommandResult ref = RunShipfit("simulate --ship " + Quote(kMariner) +
                                           " --manoeuvre turn:35 --integrator dopri --tolerance 1e-10 --out " +
                                           Quote(dir + "/ref.csv") + " --summary " + Quote(dir + "/ref.json"),
                                       dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const Json j = Json::Parse(ReadFile(summary), summary);
  const Json reference = Json::Parse(ReadFile(dir + "/ref.json"), "ref.json");
  ASSERT_EQ(j["steps"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["steps"][0].AsNumber(), 0.3);
  EXPECT_DOUBLE_EQ(j["formal_order"].AsNumber(), 4.0);
  EXPECT_EQ(j["notes"].size(), 0u);
  for (const char* name : {"advance_m", "tactical_diameter_m"}) {
    const Json& m = j["metrics"][name];
    ASSERT_EQ(m["convergence"].AsString(), "monotonic") << name;
    EXPECT_GT(m["p"].AsNumber(), 3.5) << name;
    EXPECT_LT(m["p"].AsNumber(), 5.5) << name;
    ASSERT_EQ(m["values"].size(), 3u);
    const double fine = m["values"][0].AsNumber();
    EXPECT_DOUBLE_EQ(m["fine"].AsNumber(), fine);
    // GCI_fine as an absolute band around S1 (U_gci = Fs |delta*_RE| = GCI_fine |S1|).
    const double band = m["gci_fine_percent"].AsNumber() / 100.0 * std::abs(fine);
    EXPECT_NEAR(m["U_gci"].AsNumber(), band, 1e-9 * std::abs(fine));
    EXPECT_LE(std::abs(m["extrapolated"].AsNumber() - reference[name].AsNumber()), band) << name;
    EXPECT_GT(m["order_ratio"].AsNumber(), 1.0) << name;
    EXPECT_LE(std::abs(fine - reference[name].AsNumber()), m["U_factor_of_safety"].AsNumber()) << name;
  }
}

TEST(VerifyCommand, StepsStraddlingTheRudderKinkAreNoted) {
  const std::string dir = testing::TempDir("verify_kink");
  const std::string summary = dir + "/verify.json";
  const CommandResult r = RunShipfit("verify --ship " + Quote(kMariner) +
                                         " --manoeuvre turn:35 --steps 0.4,0.8,1.6 --metrics advance_m --summary " +
                                         Quote(summary),
                                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rate limit at t = 6 s"), std::string::npos) << r.out;
  const Json j = Json::Parse(ReadFile(summary), summary);
  ASSERT_EQ(j["notes"].size(), 1u);
}

TEST(VerifyCommand, DefaultMetricsLeaveOutInputs) {
  const std::string dir = testing::TempDir("verify_default");
  const std::string summary = dir + "/verify.json";
  const CommandResult r = RunShipfit("verify --ship " + Quote(kMariner) +
                                         " --manoeuvre turn:35 --steps 0.3,0.6,1.2 --summary " + Quote(summary),
                                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json metrics = Json::Parse(ReadFile(summary), summary)["metrics"];
  EXPECT_TRUE(metrics.Has("advance_m"));
  EXPECT_TRUE(metrics.Has("t90_s"));
  EXPECT_FALSE(metrics.Has("length_m"));
  EXPECT_FALSE(metrics.Has("rudder_deg"));
}

TEST(VerifyCommand, StepsThatDoNotRefineFailAndWriteNothing) {
  const std::string dir = testing::TempDir("verify_steps");
  const std::string summary = dir + "/verify.json";
  for (const char* steps : {"0.8,0.4,1.6", "0.4,0.4,1.6", "0.4,0.8", "0.4,-0.8,1.6", "a,b,c"}) {
    const CommandResult r = RunShipfit("verify --ship " + Quote(kMariner) + " --manoeuvre turn:35 --steps " + steps +
                                           " --summary " + Quote(summary),
                                       dir);
    EXPECT_EQ(r.exit_code, 1) << steps;
    EXPECT_NE(r.err.find("shipfit verify: error: --steps"), std::string::npos) << r.err;
    EXPECT_FALSE(Exists(summary)) << steps;
  }
}

TEST(VerifyCommand, UndefinedMetricFailsListingTheAvailableOnes) {
  const std::string dir = testing::TempDir("verify_metric");
  const std::string summary = dir + "/verify.json";
  const CommandResult r = RunShipfit("verify --ship " + Quote(kMariner) +
                                         " --manoeuvre turn:35 --steps 0.3,0.6,1.2 --metrics advance_m,overshoots_deg_1"
                                         " --summary " + Quote(summary),
                                     dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("metric 'overshoots_deg_1' is not defined for manoeuvre 'turn:35'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("tactical_diameter_m"), std::string::npos) << r.err;
  EXPECT_FALSE(Exists(summary));
}

// ---- validate -----------------------------------------------------------------------------------

// A "measured" turn: the nonlinear Mariner set simulated by shipfit (a synthetic trial).
std::string SyntheticTrial(const std::string& dir) {
  const std::string trial = dir + "/trial.csv";
  const CommandResult r =
      RunShipfit("simulate --ship " + Quote(kMariner) + " --manoeuvre turn:35 --out " + Quote(trial), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return trial;
}

TEST(ValidateCommand, LinearSetAgainstNonlinearTrial) {
  const std::string dir = testing::TempDir("validate_linear");
  const std::string trial = SyntheticTrial(dir);
  const std::string uq = dir + "/uq.json";
  // advance: U_SN = 200 m covers |E| (about 182 m); tactical diameter: U_SN = 10 m does not.
  WriteFileAtomically(uq,
                      "{\"metrics\": {\"advance_m\": {\"mean\": 390, \"std\": 100, \"q025\": 200, \"q975\": 590},"
                      " \"tactical_diameter_m\": {\"mean\": 352, \"std\": 5, \"q025\": 342, \"q975\": 362}}}");
  const std::string summary = dir + "/validate.json";
  const CommandResult r = RunShipfit("validate --ship " + Quote(kMariner) + " --set chislett1965-linear --trial " +
                                         Quote(trial) + " --manoeuvre turn:35 --uncertainty " + Quote(uq) +
                                         " --data-uncertainty-percent 1 --summary " + Quote(summary),
                                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("error % = (S - D)/D * 100"), std::string::npos) << r.out;
  const Json j = Json::Parse(ReadFile(summary), summary);
  EXPECT_EQ(j["U0_source"].AsString(), "trial comment U0_mps");
  const Json& rows = j["rows"];
  ASSERT_EQ(rows.size(), 5u);  // Table 4 of the second source paper: A, Tr, T90, T180, D_T
  const char* order[] = {"advance_m", "transfer_m", "t90_s", "t180_s", "tactical_diameter_m"};
  for (std::size_t i = 0; i < 5; ++i) {
    const Json& row = rows[i];
    EXPECT_EQ(row["metric"].AsString(), order[i]);
    const double s = row["predicted"].AsNumber(), d = row["measured"].AsNumber();
    EXPECT_NEAR(row["error_percent"].AsNumber(), (s - d) / d * 100.0, 1e-9);
    EXPECT_NEAR(row["E"].AsNumber(), d - s, 1e-9 * std::abs(d));
    EXPECT_LT(row["error_percent"].AsNumber(), 0.0);  // the linear model turns much tighter
  }
  const Json& advance = rows[0];
  const double u_d = 0.01 * advance["measured"].AsNumber();
  EXPECT_NEAR(advance["U_SN"].AsNumber(), 200.0, 1e-12);
  EXPECT_NEAR(advance["U_D"].AsNumber(), u_d, 1e-9);
  EXPECT_NEAR(advance["U_V"].AsNumber(), std::hypot(200.0, u_d), 1e-9);
  EXPECT_TRUE(advance["validated"].AsBool());
  EXPECT_FALSE(rows[4]["validated"].AsBool());
  EXPECT_TRUE(rows[1]["U_V"].IsNull());  // no uncertainty given for the transfer
  EXPECT_TRUE(rows[1]["validated"].IsNull());
}

TEST(ValidateCommand, SameSetReproducesItsOwnTrial) {
  const std::string dir = testing::TempDir("validate_self");
  std::string csv = ReadFile(SyntheticTrial(dir));
  // Without the U0 comment the first u sample gives the approach speed.
  const auto at = csv.find("# U0_mps:");
  ASSERT_NE(at, std::string::npos);
  csv.erase(at, csv.find('\n', at) + 1 - at);
  const std::string trial = dir + "/trial_no_u0.csv";
  WriteFileAtomically(trial, csv);
  const std::string summary = dir + "/validate.json";
  const CommandResult r = RunShipfit("validate --ship " + Quote(kMariner) + " --trial " + Quote(trial) +
                                         " --manoeuvre turn:35 --metrics advance_m,steady_turning_diameter_m"
                                         " --summary " + Quote(summary),
                                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::Parse(ReadFile(summary), summary);
  EXPECT_EQ(j["U0_source"].AsString(), "trial's first u sample");
  ASSERT_EQ(j["rows"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    // Trial at tolerance 1e-6, prediction at 1e-8: the same model, so the error is integration only.
    EXPECT_LT(std::abs(j["rows"][i]["error_percent"].AsNumber()), 1e-3);
    EXPECT_TRUE(j["rows"][i]["validated"].IsNull());
  }
}

TEST(ValidateCommand, BadInputFailsAndWritesNothing) {
  const std::string dir = testing::TempDir("validate_bad");
  const std::string trial = SyntheticTrial(dir);
  const std::string summary = dir + "/validate.json";
  const CommandResult metric = RunShipfit("validate --ship " + Quote(kMariner) + " --trial " + Quote(trial) +
                                              " --manoeuvre turn:35 --metrics period_s --summary " + Quote(summary),
                                          dir);
  EXPECT_EQ(metric.exit_code, 1);
  EXPECT_NE(metric.err.find("metric 'period_s' is not defined"), std::string::npos) << metric.err;
  EXPECT_FALSE(Exists(summary));

  const std::string uq = dir + "/uq.json";
  WriteFileAtomically(uq, "{\"metrics\": {\"advance_m\": {\"mean\": 1, \"std\": -2}}}");
  const CommandResult bad_uq = RunShipfit("validate --ship " + Quote(kMariner) + " --trial " + Quote(trial) +
                                              " --manoeuvre turn:35 --uncertainty " + Quote(uq) + " --summary " +
                                              Quote(summary),
                                          dir);
  EXPECT_EQ(bad_uq.exit_code, 1);
  EXPECT_NE(bad_uq.err.find("metrics.advance_m.std"), std::string::npos) << bad_uq.err;
  EXPECT_FALSE(Exists(summary));

  // An uncertainty file made for another manoeuvre.
  WriteFileAtomically(uq, "{\"manoeuvre\": \"zigzag:10/10\", \"metrics\": {\"advance_m\": {\"std\": 2}}}");
  const CommandResult other = RunShipfit("validate --ship " + Quote(kMariner) + " --trial " + Quote(trial) +
                                             " --manoeuvre turn:35 --uncertainty " + Quote(uq) + " --summary " +
                                             Quote(summary),
                                         dir);
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("manoeuvre 'zigzag:10/10'"), std::string::npos) << other.err;
  EXPECT_FALSE(Exists(summary));
}

}  // namespace
}  // namespace shipfit
