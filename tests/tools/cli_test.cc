// End-to-end tests of the command-line contract: options, files, JSON keys, exit codes, and
// "bad input gets a clear error and nothing is written".
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/trials/trajectory.h"
#include "test_utilities/run_shipfit.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

namespace fs = std::filesystem;

using Result = testing::ShipfitResult;
// The built tool from the source folder (so coefficients/ and trials/ resolve).
Result Shipfit(const std::string& args, const std::string& dir) { return testing::RunShipfit(args, dir); }

TEST(Cli, VersionAndHelpWithExamples) {
  const std::string dir = testing::TempDir("cli_help");
  EXPECT_EQ(Shipfit("--version", dir).code, 0);
  for (const char* cmd : {"simulate", "fit", "characteristics", "check", "gci"}) {
    const Result r = Shipfit(std::string(cmd) + " --help", dir);
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << cmd;
  }
  // No command: the command list, as --help (issue 20; tests/tools/newcomer_cli_test.cc).
  EXPECT_EQ(Shipfit("", dir).code, 0);
}

TEST(Cli, SimulateTurnWritesRunAndSummaryContract) {
  const std::string dir = testing::TempDir("cli_turn");
  const Result r = Shipfit("simulate --ship coefficients/mariner.xml --manoeuvre turn:35 --out " + dir +
                           "/run.csv --summary " + dir + "/run.json",
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("tactical diameter"), std::string::npos);
  const Trajectory run = ReadTrajectoryCsv(dir + "/run.csv");
  EXPECT_EQ(run.Comment("ship"), "mariner");
  EXPECT_EQ(run.Comment("manoeuvre"), "turn:35");
  EXPECT_FALSE(run.Comment("integrator").empty());
  EXPECT_NEAR(run.t[1] - run.t[0], 1.0, 1e-12);
  std::ifstream csv(dir + "/run.csv");
  std::string line;
  while (std::getline(csv, line) && line[0] == '#') {
  }
  EXPECT_EQ(line.rfind("t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,delta_deg", 0), 0u) << line;
  for (const char* extra : {"delta_c_deg", "delta_eff_deg", "beta_deg", "beta_rudder_deg", "U_mps"}) {
    EXPECT_NE(line.find(extra), std::string::npos) << extra;
  }
  const Json j = Json::Parse(ReadFile(dir + "/run.json"), "run.json");
  for (const char* key : {"advance_m", "transfer_m", "tactical_diameter_m", "t90_s", "t180_s",
                          "steady_turning_diameter_m", "steady_speed_ratio", "steady_drift_deg", "max_advance_m",
                          "max_transfer_m", "advance_L", "transfer_L", "tactical_diameter_L"}) {
    EXPECT_EQ(j[key].type(), Json::Type::kNumber) << key;
  }
  EXPECT_TRUE(j["imo"]["advance"].Has("pass"));
  EXPECT_TRUE(j["imo"]["tactical_diameter"].Has("limit"));
  // Heading continuous past 360 deg (the default run completes 540 deg).
  EXPECT_GT(run[Channel::kPsi].back(), 3 * 3.14159);
}

TEST(Cli, ZigzagSummaryHasOvershootsAndExecutes) {
  const std::string dir = testing::TempDir("cli_zigzag");
  const Result r = Shipfit("simulate --ship coefficients/mariner.xml --manoeuvre zigzag:-20/20 --integrator cashkarp "
                       "--tolerance 1e-8 --out " + dir + "/zz.csv --summary " + dir + "/zz.json",
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::Parse(ReadFile(dir + "/zz.json"), "zz.json");
  EXPECT_GE(j["overshoots_deg"].size(), 3u);
  EXPECT_GE(j["execute_times_s"].size(), 4u);
  EXPECT_EQ(j["overshoot_times_s"].size(), j["overshoots_deg"].size());
  EXPECT_EQ(j["time_to_first_execute_s"].type(), Json::Type::kNumber);
  EXPECT_EQ(j["period_s"].type(), Json::Type::kNumber);
  EXPECT_TRUE(j["imo"].Has("first_overshoot"));
  // First execute to port: heading goes negative first.
  const Trajectory run = ReadTrajectoryCsv(dir + "/zz.csv");
  EXPECT_LT(run[Channel::kPsi][20], 0.0);
}

TEST(Cli, RudderTableAndRk4) {
  const std::string dir = testing::TempDir("cli_table");
  {
    std::ofstream table(dir + "/rudder.csv");
    table << "t_s,delta_deg\n0,0\n10,15\n100,15\n110,-15\n200,-15\n";
  }
  const Result r = Shipfit("simulate --ship coefficients/mariner.xml --manoeuvre rudder:" + dir +
                           "/rudder.csv --integrator rk4 --step 0.1 --sample 0.5 --out " + dir + "/run.csv",
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const Trajectory run = ReadTrajectoryCsv(dir + "/run.csv");
  EXPECT_NEAR(run.t.back(), 200.0, 1e-9);
  EXPECT_NEAR(run.t[1], 0.5, 1e-12);
}

// Bad input: one-line error naming the problem, non-zero exit, no output file.
void ExpectRejected(const std::string& args, const std::string& dir, const std::string& expected) {
  const Result r = Shipfit(args + " --out " + dir + "/never.csv", dir);
  EXPECT_NE(r.code, 0) << args;
  EXPECT_NE(r.err.find(expected), std::string::npos) << "stderr: " << r.err;
  EXPECT_FALSE(fs::exists(dir + "/never.csv")) << args;
}

TEST(Cli, BadInputIsRejectedAndNothingIsWritten) {
  const std::string dir = testing::TempDir("cli_bad");
  ExpectRejected("simulate --ship coefficients/mariner.xml --manoeuvre circle:35", dir, "unknown manoeuvre");
  ExpectRejected("simulate --ship coefficients/mariner.xml --manoeuvre zigzag:10", dir, "ANGLE/CHECK");
  ExpectRejected("simulate --ship coefficients/nope.xml --manoeuvre turn:35", dir, "nope.xml");
  ExpectRejected("simulate --ship coefficients/mariner.xml#esso --manoeuvre turn:35", dir, "esso");
  ExpectRejected("simulate --ship coefficients/mariner.xml --set nope --manoeuvre turn:35", dir, "nope");
  {
    std::ofstream bad(dir + "/bad.xml");
    bad << ReadFile(testing::SourcePath("coefficients/mariner.xml"));
  }
  std::string text = ReadFile(dir + "/bad.xml");
  text.replace(text.find("value=\"-1160e-5\""), 16, "value=\"NaN\"");
  WriteFileAtomically(dir + "/bad.xml", text);
  ExpectRejected("simulate --ship " + dir + "/bad.xml --manoeuvre turn:35", dir, "bad.xml:");
  {
    std::ofstream table(dir + "/back.csv");
    table << "t_s,delta_deg\n0,0\n10,15\n5,15\n";
  }
  ExpectRejected("simulate --ship coefficients/mariner.xml --manoeuvre rudder:" + dir + "/back.csv", dir,
                 "back.csv:4");
  ExpectRejected("simulate --ship coefficients/mariner.xml --manoeuvre turn:35 --integrator rk4 --step -1", dir,
                 "step");
}

TEST(Cli, DivergingSimulationIsAnErrorWithTimeAndReason) {
  const std::string dir = testing::TempDir("cli_diverge");
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  // Destroy the surge damping: the ship accelerates without bound... or a violent instability.
  db.ships[0].sets[0].Find("Nr")->quantity = Quantity::FromValue(0.05);
  db.ships[0].sets[0].Find("Nv")->quantity = Quantity::FromValue(-0.2);
  WriteDatabase(db, dir + "/wild.xml");
  const Result r = Shipfit("simulate --ship " + dir + "/wild.xml --manoeuvre turn:35 --out " + dir + "/never.csv", dir);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("diverged at t ="), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/never.csv"));
}

TEST(Cli, CheckPrintsTheDatabase) {
  const std::string dir = testing::TempDir("cli_check");
  const Result r = Shipfit("check --ship coefficients/mariner.xml", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("valid shipfit database"), std::string::npos);
  EXPECT_NE(r.out.find("T1 ="), std::string::npos);
  EXPECT_NE(r.out.find("-1160e-5"), std::string::npos);
}

TEST(Cli, FitWritesTunedDatabaseAndReportContract) {
  const std::string dir = testing::TempDir("cli_fit");
  const Result r = Shipfit("fit --ship coefficients/mariner.xml --trial trials/mariner/turn35.csv --trial "
                       "trials/mariner/zigzag20.csv --free Yv,Yr,Nv,Nr,Yd,Nd --quiet --out " +
                           dir + "/tuned.xml --report " + dir + "/fit.json",
                       dir);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const Json j = Json::Parse(ReadFile(dir + "/fit.json"), "fit.json");
  for (const char* key : {"initial_cost", "final_cost", "iterations", "condition_number"}) {
    EXPECT_EQ(j[key].type(), Json::Type::kNumber) << key;
  }
  EXPECT_EQ(j["termination"].type(), Json::Type::kString);
  EXPECT_TRUE(j["converged"].AsBool());
  ASSERT_EQ(j["coefficients"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    for (const char* key : {"name", "start", "value", "std_error"}) EXPECT_TRUE(j["coefficients"][i].Has(key)) << key;
  }
  // Values in the set's own (port-positive) convention: N'delta stays negative.
  for (std::size_t i = 0; i < 6; ++i) {
    if (j["coefficients"][i]["name"].AsString() == "Nd") EXPECT_LT(j["coefficients"][i]["value"].AsNumber(), 0.0);
  }
  EXPECT_EQ(j["correlation"]["names"].size(), 6u);
  EXPECT_EQ(j["correlation"]["matrix"].size(), 6u);
  ASSERT_EQ(j["trials"].size(), 2u);
  EXPECT_TRUE(j["trials"][0].Has("initial_state"));
  EXPECT_TRUE(j["trials"][0]["rms"].Has("psi_deg"));

  const Database tuned = ReadDatabase(dir + "/tuned.xml");
  const Database original = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  const auto& fitted = tuned.ships[0].sets[0];
  const Coefficient* yv = fitted.Find("Yv");
  EXPECT_EQ(yv->provenance, Provenance::kFitted);
  EXPECT_TRUE(yv->std_error.has_value());
  EXPECT_FALSE(yv->date.empty());
  EXPECT_NE(yv->source.find("turn35.csv"), std::string::npos);
  // Every other value keeps its text.
  for (const Coefficient& c : original.ships[0].sets[0].coefficients) {
    if (c.name == "Yv" || c.name == "Yr" || c.name == "Nv" || c.name == "Nr" || c.name == "Yd" || c.name == "Nd") continue;
    EXPECT_EQ(fitted.Find(c.name)->quantity.text, c.quantity.text) << c.name;
  }
  EXPECT_EQ(tuned.ships[0].sets[1].coefficients[0].quantity.text, original.ships[0].sets[1].coefficients[0].quantity.text);
}

TEST(Cli, FitInPlaceKeepsBackup) {
  const std::string dir = testing::TempDir("cli_fit_inplace");
  WriteFileAtomically(dir + "/db.xml", ReadFile(testing::SourcePath("coefficients/mariner.xml")));
  const Result r = Shipfit("fit --ship " + dir + "/db.xml --trial trials/mariner/zigzag20.csv --free Nd,Yd --quiet --in-place",
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/db.xml.bak"));
  EXPECT_EQ(ReadDatabase(dir + "/db.xml").ships[0].sets[0].Find("Nd")->provenance, Provenance::kFitted);
  EXPECT_EQ(ReadDatabase(dir + "/db.xml.bak").ships[0].sets[0].Find("Nd")->provenance, Provenance::kPublished);
}

TEST(Cli, FitBadInputWritesNothing) {
  const std::string dir = testing::TempDir("cli_fit_bad");
  auto rejected = [&](const std::string& extra, const std::string& expected) {
    const Result r = Shipfit("fit --ship coefficients/mariner.xml --trial trials/mariner/zigzag20.csv --quiet --out " + dir +
                             "/tuned.xml --report " + dir + "/fit.json " + extra,
                         dir);
    EXPECT_NE(r.code, 0) << extra;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/tuned.xml"));
    EXPECT_FALSE(fs::exists(dir + "/fit.json"));
  };
  rejected("--free Yv,Nfoo", "Nfoo");
  rejected("--free Yv --bound Yv=0:-1", "contradictory bounds");
  rejected("--free Yv --sigma psi=-1", "--sigma");
  rejected("--free Yv --shooting double", "--shooting");
  {
    std::ofstream bad(dir + "/nan.csv");
    bad << "t_s,psi_deg,delta_deg\n0,0,0\n1,nan,1\n2,0.2,2\n";
  }
  const Result r = Shipfit("fit --ship coefficients/mariner.xml --trial " + dir + "/nan.csv --free Yv --quiet --out " + dir +
                           "/tuned.xml",
                       dir);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("nan.csv:3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/tuned.xml"));
}

}  // namespace
}  // namespace shipfit

namespace shipfit {
namespace {

// The designer's path for an incomplete set: fill the gaps from the particulars, then fit only
// what was not published, with the estimates as priors.
TEST(Cli, FillThenFitMissingUsesEstimatesAsPriors) {
  const std::string dir = testing::TempDir("cli_fill_fit");
  ASSERT_EQ(Shipfit("fill --ship coefficients/partial-example.xml#example-partial --method clarke1983 --out " + dir +
                        "/filled.xml",
                    dir)
                .code,
            0);
  // Truth: the filled ship with two estimated derivatives 15 % off their estimates.
  Database truth = ReadDatabase(dir + "/filled.xml");
  CoefficientSet& set = truth.FindShip("example-partial").FindSet("");
  int estimated = 0;
  for (Coefficient& c : set.coefficients) {
    if (c.provenance != Provenance::kEstimated) continue;
    ++estimated;
    if (c.name == "Nr" || c.name == "Yr") c.quantity = Quantity::FromValue(1.15 * c.value());
  }
  ASSERT_GT(estimated, 2);
  WriteDatabase(truth, dir + "/truth.xml");
  ASSERT_EQ(Shipfit("simulate --ship " + dir + "/truth.xml#example-partial --manoeuvre zigzag:20/20 --duration 500 "
                    "--noise x=1,y=1,psi=0.1,u=0.02,v=0.02,r=0.01 --out " + dir + "/zz.csv",
                    dir)
                .code,
            0);
  const Result r = Shipfit("fit --ship " + dir + "/filled.xml#example-partial --trial " + dir +
                               "/zz.csv --free missing --quiet --out " + dir + "/tuned.xml --report " + dir + "/fit.json",
                           dir);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const Json j = Json::Parse(ReadFile(dir + "/fit.json"), "fit.json");
  ASSERT_EQ(static_cast<int>(j["coefficients"].size()), estimated);
  for (std::size_t i = 0; i < j["coefficients"].size(); ++i) {
    EXPECT_TRUE(j["coefficients"][i].Has("prior_sigma")) << j["coefficients"][i]["name"].AsString();
    EXPECT_TRUE(j["coefficients"][i].Has("posterior_prior_ratio"));
  }
  const Database tuned = ReadDatabase(dir + "/tuned.xml");
  const Database filled = ReadDatabase(dir + "/filled.xml");
  for (const Coefficient& c : filled.FindShip("example-partial").FindSet("").coefficients) {
    const Coefficient* t = tuned.FindShip("example-partial").FindSet("").Find(c.name);
    if (c.provenance == Provenance::kPublished) {
      EXPECT_EQ(t->quantity.text, c.quantity.text) << c.name;  // published values are never touched
    } else {
      EXPECT_EQ(t->provenance, Provenance::kFitted) << c.name;
    }
  }
  // The data pull the strongly excited yaw damping towards the truth.
  const double nr_truth = truth.FindShip("example-partial").FindSet("").Find("Nr")->value();
  const double nr_est = filled.FindShip("example-partial").FindSet("").Find("Nr")->value();
  const double nr_fit = tuned.FindShip("example-partial").FindSet("").Find("Nr")->value();
  EXPECT_LT(std::abs(nr_fit - nr_truth), std::abs(nr_est - nr_truth));
}

}  // namespace
}  // namespace shipfit

namespace shipfit {
namespace {

// Direct spiral: no hysteresis for the course-stable Mariner, a loop for a course-unstable variant.
TEST(Cli, SpiralHysteresisLoopShowsCourseInstability) {
  const std::string dir = testing::TempDir("cli_spiral");
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  CoefficientSet& set = db.ships[0].sets[0];
  set.Find("Nv")->quantity = Quantity::FromValue(2.0 * set.Find("Nv")->value());  // C < 0
  set.Find("Nr")->quantity = Quantity::FromValue(0.7 * set.Find("Nr")->value());
  WriteDatabase(db, dir + "/unstable.xml");
  for (const auto& [ship, unstable] : {std::pair<std::string, bool>{"coefficients/mariner.xml", false},
                                       {dir + "/unstable.xml", true}}) {
    const Result r = Shipfit("simulate --ship " + ship + " --manoeuvre spiral:15/400 --out " + dir +
                                 "/sp.csv --summary " + dir + "/sp.json",
                             dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const Json j = Json::Parse(ReadFile(dir + "/sp.json"), "sp.json");
    EXPECT_EQ(j["steps"].size(), 29u);
    if (unstable) {
      EXPECT_GT(j["loop_width_deg"].AsNumber(), 0.0);
      EXPECT_GT(j["loop_height_r_prime"].AsNumber(), 0.1);
    } else {
      EXPECT_EQ(j["loop_width_deg"].AsNumber(), 0.0);
    }
  }
}

}  // namespace
}  // namespace shipfit
