// End-to-end tests of the reliability contract of the commands (issue 12, docs/reliability.md):
// no output over an input, every output checked before the first is written, ranges of the
// numeric options, decimal numbers only, the rudder limit, and concurrent in-place fits. Each
// rejection: non-zero exit, a message naming the option or file, nothing written, inputs unchanged.
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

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
// The built tool from the source folder; `tag` keeps the stdout/stderr files of concurrent runs apart.
Result Shipfit(const std::string& args, const std::string& dir, const std::string& tag = "run") {
  return testing::RunShipfit(args, dir, tag);
}

// A private copy of a file of the repository.
std::string Copy(const std::string& relative, const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << ReadFile(testing::SourcePath(relative));
  return path;
}

// The files of `dir` (names), but the tool's own stdout/stderr captures.
std::vector<std::string> Files(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 7 && (name.substr(name.size() - 7) == ".stdout" || name.substr(name.size() - 7) == ".stderr")) {
      continue;
    }
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Runs `args`, expects a refusal whose message holds every one of `expected`, and checks that the
// folder holds the same files as before with the inputs unchanged.
void ExpectRefused(const std::string& args, const std::string& dir, const std::vector<std::string>& expected,
                   const std::vector<std::string>& inputs = {}) {
  std::vector<std::string> before_text;
  for (const std::string& in : inputs) before_text.push_back(ReadFile(in));
  const std::vector<std::string> before = Files(dir);
  const Result r = Shipfit(args, dir);
  EXPECT_NE(r.code, 0) << args;
  for (const std::string& e : expected) EXPECT_NE(r.err.find(e), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_EQ(Files(dir), before) << args << ": something was written";
  for (std::size_t k = 0; k < inputs.size(); ++k) EXPECT_EQ(ReadFile(inputs[k]), before_text[k]) << inputs[k];
}

// ---- 1. outputs ------------------------------------------------------------------------------

TEST(ReliabilityCli, NoOutputOverAnInput) {
  const std::string dir = testing::TempDir("rel_cli_outputs");
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  const std::string trial = Copy("trials/mariner/zigzag20.csv", dir, "zz.csv");
  {
    std::ofstream table(dir + "/rudder.csv");
    table << "t_s,delta_deg\n0,0\n10,15\n100,15\n";
  }
  const std::string table = dir + "/rudder.csv";
  fs::create_symlink(db, dir + "/link.xml");

  ExpectRefused("simulate --ship " + db + " --manoeuvre turn:35 --out " + db, dir, {"--out", db, "overwrite"}, {db});
  ExpectRefused("simulate --ship " + db + " --manoeuvre turn:35 --out " + dir + "/link.xml", dir, {"--out"}, {db});
  ExpectRefused("simulate --ship " + db + "#mariner --manoeuvre turn:35 --out " + dir + "/run.csv --summary " + db,
                dir, {"--summary"}, {db});
  ExpectRefused("simulate --ship " + db + " --manoeuvre rudder:" + table + " --out " + table, dir, {"--out"},
                {db, table});
  // The second output's folder is missing: the first is not written either.
  ExpectRefused("simulate --ship " + db + " --manoeuvre turn:35 --out " + dir + "/run.csv --summary " + dir +
                    "/missing/run.json",
                dir, {"--summary", "missing"}, {db});
  ExpectRefused("fit --ship " + db + " --trial " + trial + " --free Yd --quiet --out " + db, dir, {"--out"}, {db});
  ExpectRefused("fit --ship " + db + " --trial " + trial + " --free Yd --quiet --out " + dir + "/t.xml --report " +
                    trial,
                dir, {"--report"}, {db, trial});
  ExpectRefused("fit --ship " + db + " --trial " + trial + " --free Yd --quiet --in-place --report " + db, dir,
                {"--report"}, {db});
  ExpectRefused("fit --ship " + db + " --trial " + trial + " --free Yd --quiet --out " + dir + "/t.xml --report " +
                    dir + "/missing/fit.json",
                dir, {"--report", "missing"}, {db});
  ExpectRefused("fill --ship " + db + " --out " + dir + "/link.xml", dir, {"--out"}, {db});
  ExpectRefused("sensitivity --ship " + db + " --manoeuvre turn:35 --coefficients Yd --summary " + db, dir,
                {"--summary"}, {db});
  ExpectRefused("uncertainty --ship " + db + " --manoeuvre turn:35 --sigma 0.05 --samples 4 --summary " + db, dir,
                {"--summary"}, {db});
  ExpectRefused("validate --ship " + db + " --trial " + trial + " --manoeuvre zigzag:20/20 --summary " + trial, dir,
                {"--summary"}, {db, trial});
  ExpectRefused("verify --ship " + db + " --manoeuvre turn:35 --steps 0.4,0.8,1.6 --summary " + db, dir,
                {"--summary"}, {db});
  ExpectRefused("characteristics --trial " + trial + " --manoeuvre zigzag:20/20 --ship " + db + " --summary " + trial,
                dir, {"--summary"}, {db, trial});
  ExpectRefused("import --in " + trial + " --out " + trial, dir, {"--out"}, {trial});
}

TEST(ReliabilityCli, UncertaintySummaryNotOverTheFit) {
  const std::string dir = testing::TempDir("rel_cli_uq");
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  std::ofstream(dir + "/fit.json") << "{}";
  ExpectRefused("uncertainty --ship " + db + " --manoeuvre turn:35 --from-fit " + dir + "/fit.json --samples 4 "
                "--summary " + dir + "/fit.json",
                dir, {"--summary", "fit.json"}, {db, dir + "/fit.json"});
}

// ---- 2. concurrent in-place fits -------------------------------------------------------------

TEST(ReliabilityCli, ConcurrentInPlaceFitsLoseNoUpdate) {
  const std::string dir = testing::TempDir("rel_cli_concurrent");
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  const std::string original = ReadFile(db);
  const std::string base = "cd " + testing::SourcePath("") + " && " + testing::ShipfitExecutable() + " fit --ship " +
                           db + " --quiet --in-place ";
  // A fits Yd,Nd to zigzag20, B fits Yv to zigzag10, started together: the final file must hold
  // both when both succeed.
  const std::string a = base + "--trial trials/mariner/zigzag20.csv --free Nd,Yd > " + dir + "/a.stdout 2> " + dir +
                        "/a.stderr; echo $? > " + dir + "/a.code";
  const std::string b = base + "--trial trials/mariner/zigzag10.csv --free Yv > " + dir + "/b.stdout 2> " + dir +
                        "/b.stderr; echo $? > " + dir + "/b.code";
  {
    // Hold the lock while both start, so that they really overlap: both must wait for it.
    FileLock hold(db);
    ASSERT_EQ(std::system(("(" + a + ") > /dev/null 2>&1 & (" + b + ") > /dev/null 2>&1 &").c_str()), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    EXPECT_FALSE(fs::exists(dir + "/a.code")) << "fit A did not wait for the lock";
    EXPECT_FALSE(fs::exists(dir + "/b.code")) << "fit B did not wait for the lock";
    EXPECT_EQ(ReadFile(db), original);
  }
  for (int i = 0; i < 1200; ++i) {  // up to 120 s
    if (fs::exists(dir + "/a.code") && fs::exists(dir + "/b.code") && fs::file_size(dir + "/a.code") > 0 &&
        fs::file_size(dir + "/b.code") > 0) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(dir + "/a.code") && fs::exists(dir + "/b.code")) << "the fits did not finish";
  const int code_a = std::stoi(ReadFile(dir + "/a.code"));
  const int code_b = std::stoi(ReadFile(dir + "/b.code"));
  const std::string err_a = ReadFile(dir + "/a.stderr"), err_b = ReadFile(dir + "/b.stderr");
  ASSERT_TRUE(code_a == 0 || code_b == 0) << err_a << err_b;
  auto fitted_by = [](const Database& d, const char* name, const char* trial) {
    const Coefficient* c = d.ships[0].sets[0].Find(name);
    return c->provenance == Provenance::kFitted && c->source.find(trial) != std::string::npos;
  };
  const Database final_db = ReadDatabase(db);
  const Database backup = ReadDatabase(db + ".bak");
  if (code_a == 0 && code_b == 0) {
    // The second read the first's result: both fits are in the file, the backup is the first's output.
    EXPECT_TRUE(fitted_by(final_db, "Nd", "zigzag20")) << "lost update of fit A";
    EXPECT_TRUE(fitted_by(final_db, "Yv", "zigzag10")) << "lost update of fit B";
    EXPECT_NE(fitted_by(backup, "Nd", "zigzag20"), fitted_by(backup, "Yv", "zigzag10"))
        << "the backup must be the first fit's output";
  } else {
    // The second was refused clearly; the file is the first's output, the backup the original.
    const std::string& refused = code_a == 0 ? err_b : err_a;
    EXPECT_NE(refused.find("another process"), std::string::npos) << refused;
    EXPECT_EQ(ReadFile(db + ".bak"), original);
    EXPECT_TRUE(code_a == 0 ? fitted_by(final_db, "Nd", "zigzag20") : fitted_by(final_db, "Yv", "zigzag10"));
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "stray " << e.path();
  }
}

// ---- 3. ranges -------------------------------------------------------------------------------

TEST(ReliabilityCli, SimulateRanges) {
  const std::string dir = testing::TempDir("rel_cli_sim_ranges");
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  const std::string run = "simulate --ship " + db + " --manoeuvre turn:35 --out " + dir + "/run.csv ";
  ExpectRefused(run + "--duration 1e12", dir, {"--duration: duration must be in [0, 100000] s"}, {db});
  ExpectRefused(run + "--duration -1", dir, {"--duration"}, {db});
  ExpectRefused(run + "--sample 1e-9", dir, {"--sample"}, {db});
  ExpectRefused(run + "--sample 100", dir, {"--sample"}, {db});
  ExpectRefused(run + "--duration 1e5 --sample 0.001", dir, {"--duration", "1e7 samples"}, {db});
  ExpectRefused(run + "--integrator rk4 --step 1e-9", dir, {"--step"}, {db});
  ExpectRefused(run + "--speed -3", dir, {"shipfit simulate: error: --speed: approach_speed must be in [0, 100] m/s"},
                {db});
  ExpectRefused(run + "--speed 1000", dir, {"--speed"}, {db});
  ExpectRefused(run + "--tolerance 1", dir, {"--tolerance"}, {db});
  ExpectRefused(run + "--tolerance 1e-20", dir, {"--tolerance"}, {db});
  // In range still works; --duration 0 keeps "until complete".
  const Result ok = Shipfit(run + "--duration 0 --speed 7 --sample 0.5", dir);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir + "/run.csv"));
}

// A range is the library's (the options struct's IsValid()): the message is the library's, naming the
// field, prefixed with the flag (commands/option_binding.h); exit code 1, nothing written.
TEST(ReliabilityCli, RangesCarryTheLibraryMessageWithTheFlag) {
  const std::string dir = testing::TempDir("rel_cli_library_ranges");
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  const std::string trial = Copy("trials/mariner/zigzag20.csv", dir, "zz.csv");
  const std::string run = "simulate --ship " + db + " --manoeuvre turn:35 --out " + dir + "/run.csv ";
  ExpectRefused(run + "--tolerance 1", dir, {"shipfit simulate: error: --tolerance: tolerance must be in [1e-14, 0.1], got 1"},
                {db});
  ExpectRefused(run + "--integrator rk4 --step 20", dir, {"--step: step must be in [0.0001, 10] s"}, {db});
  ExpectRefused(run + "--sample 100", dir, {"--sample: sample must be in [0.001, 60] s"}, {db});
  ExpectRefused(run + "--duration 1e5 --sample 0.001", dir, {"--duration: duration 100000 s with sample 0.001 s"}, {db});
  ExpectRefused("sensitivity --ship " + db + " --manoeuvre turn:35 --relative-step 0.5", dir,
                {"--relative-step: relative_step must be in (0, 0.05]"}, {db});
  ExpectRefused("sensitivity --ship " + db + " --manoeuvre turn:35 --threads 1000", dir,
                {"--threads: threads must be in [0, 256]"}, {db});
  ExpectRefused("uncertainty --ship " + db + " --manoeuvre turn:35 --sigma 0.05 --samples 1", dir,
                {"--samples: samples must be at least 2 and at most 1000000"}, {db});
  ExpectRefused("predict --ship " + db + " --trial " + trial + " --report " + dir + "/p.json --tolerance 0.5", dir,
                {"--tolerance: tolerance must be in [1e-14, 0.1]"}, {db, trial});
  ExpectRefused("predict --ship " + db + " --trial " + trial + " --report " + dir + "/p.json --initial-window -1", dir,
                {"--initial-window: initial_window must be in [0, 600] s"}, {db, trial});
  const std::string fit = "fit --ship " + db + " --trial " + trial + " --free Yd --quiet --out " + dir + "/t.xml ";
  ExpectRefused(fit + "--step 100", dir, {"--step: max_step must be in (0, 60] s"}, {db, trial});
  ExpectRefused(fit + "--threads 0", dir, {"--threads: threads must be in [1, 256]"}, {db, trial});
  ExpectRefused(fit + "--reference-speed -1", dir, {"--reference-speed: reference_speed must be in [0, 100] m/s"},
                {db, trial});
  ExpectRefused(fit + "--clusters -1", dir, {"--clusters: cluster_length must be in [0, 100000] s"}, {db, trial});
  ExpectRefused(fit + "--continuity 1e4", dir, {"--continuity: continuity_factor must be in [0, 1000]"}, {db, trial});
  ExpectRefused(fit + "--initial-window 0", dir, {"--initial-window: initial_window must be in (0, 600] s"}, {db, trial});
  const Result r = Shipfit(fit + "--max-iterations 0", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("shipfit fit: error: --max-iterations: max_iterations must be in [1, 10000], got 0"),
            std::string::npos) << r.err;
  ExpectRefused("crossval --ship " + db + " --trial " + trial + " --free Yd --folds 1 --report " + dir + "/cv.json",
                dir, {"--folds: folds '1' is not loto"}, {db, trial});
}

TEST(ReliabilityCli, FitRanges) {
  const std::string dir = testing::TempDir("rel_cli_fit_ranges");
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  const std::string fit = "fit --ship " + db + " --trial trials/mariner/zigzag20.csv --free Yd --quiet --out " + dir +
                          "/t.xml --report " + dir + "/fit.json ";
  ExpectRefused(fit + "--threads 100000", dir, {"--threads"}, {db});
  ExpectRefused(fit + "--threads 0", dir, {"--threads"}, {db});
  ExpectRefused(fit + "--max-iterations 0", dir, {"--max-iterations"}, {db});
  ExpectRefused(fit + "--max-iterations 100000", dir, {"--max-iterations"}, {db});
  ExpectRefused(fit + "--shooting multiple:1e-9", dir, {"--shooting", "segment"}, {db});
  ExpectRefused(fit + "--shooting multiple:1e5", dir, {"--shooting"}, {db});
  ExpectRefused(fit + "--shooting multiple:0x10", dir, {"--shooting"}, {db});
  ExpectRefused(fit + "--prior-sigma 0", dir, {"--prior-sigma"}, {db});
  ExpectRefused(fit + "--prior-sigma -1", dir, {"--prior-sigma"}, {db});
}

TEST(ReliabilityCli, OtherCommandRanges) {
  const std::string dir = testing::TempDir("rel_cli_ranges");
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  const std::string trial = Copy("trials/mariner/turn35.csv", dir, "turn.csv");
  ExpectRefused("sensitivity --ship " + db + " --manoeuvre turn:35 --threads 1000 --out " + dir + "/s.csv", dir,
                {"--threads"}, {db});
  ExpectRefused("sensitivity --ship " + db + " --manoeuvre turn:35 --threads -1 --out " + dir + "/s.csv", dir,
                {"--threads"}, {db});
  const std::string uq = "uncertainty --ship " + db + " --manoeuvre turn:35 --sigma 0.05 --summary " + dir + "/u.json ";
  ExpectRefused(uq + "--samples 1", dir, {"--samples"}, {db});
  ExpectRefused(uq + "--samples 2000000", dir, {"--samples"}, {db});
  ExpectRefused(uq + "--samples 4 --threads 257", dir, {"--threads"}, {db});
  ExpectRefused("verify --ship " + db + " --manoeuvre turn:35 --steps 1e-9,1e-8,1e-7 --summary " + dir + "/v.json",
                dir, {"--steps", "1e-9", "out of range"}, {db});
  ExpectRefused("verify --ship " + db + " --manoeuvre turn:35 --steps 0.4,0.8,1.6 --speed -1 --summary " + dir +
                    "/v.json",
                dir, {"--speed"}, {db});
  const std::string ch = "characteristics --trial " + trial + " --manoeuvre turn:35 --summary " + dir + "/c.json ";
  ExpectRefused(ch + "--length 0", dir, {"--length"}, {trial});
  ExpectRefused(ch + "--length -5", dir, {"--length"}, {trial});
  ExpectRefused(ch + "--speed 0", dir, {"--speed"}, {trial});
  ExpectRefused("import --in " + trial + " --out " + dir + "/i.csv --rate 0", dir, {"--rate"}, {trial});
  ExpectRefused("import --in " + trial + " --out " + dir + "/i.csv --rate 1000", dir, {"--rate"}, {trial});
  // The help states the default thread count of the parallel commands.
  for (const char* cmd : {"sensitivity", "uncertainty"}) {
    const Result r = Shipfit(std::string(cmd) + " --help", dir);
    EXPECT_NE(r.out.find("0 = all cores (the default)"), std::string::npos) << cmd << r.out;
  }
}

// ---- 4. rudder limit, zigzag criteria of a turn -----------------------------------------------

TEST(ReliabilityCli, RudderBeyondTheLimitIsAnError) {
  const std::string dir = testing::TempDir("rel_cli_rudder");
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  const std::string expected = "zigzag:50/50: rudder 50 deg exceeds the ship's rudder_max_deg 40";
  ExpectRefused("simulate --ship " + db + " --manoeuvre zigzag:50/50 --out " + dir + "/run.csv", dir, {expected}, {db});
  ExpectRefused("verify --ship " + db + " --manoeuvre zigzag:50/50 --steps 0.4,0.8,1.6 --summary " + dir + "/v.json",
                dir, {expected}, {db});
  ExpectRefused("sensitivity --ship " + db + " --manoeuvre zigzag:50/50 --out " + dir + "/s.csv", dir, {expected},
                {db});
  ExpectRefused("uncertainty --ship " + db + " --manoeuvre zigzag:50/50 --sigma 0.05 --samples 4 --summary " + dir +
                    "/u.json",
                dir, {expected}, {db});
  ExpectRefused("validate --ship " + db + " --trial trials/mariner/zigzag20.csv --manoeuvre zigzag:50/50 --summary " +
                    dir + "/val.json",
                dir, {expected}, {db});
  ExpectRefused("simulate --ship " + db + " --manoeuvre turn:-45 --out " + dir + "/run.csv", dir,
                {"turn:-45: rudder 45 deg exceeds"}, {db});
  ExpectRefused("simulate --ship " + db + " --manoeuvre spiral:41/100 --out " + dir + "/run.csv", dir,
                {"rudder 41 deg exceeds"}, {db});
  // At the limit is fine.
  EXPECT_EQ(Shipfit("simulate --ship " + db + " --manoeuvre zigzag:40/10 --out " + dir + "/run.csv", dir).code, 0);
}

TEST(ReliabilityCli, TurnAnalysedAsZigzagIsNotAPass) {
  const std::string dir = testing::TempDir("rel_cli_turn_zigzag");
  const Result r = Shipfit("characteristics --trial trials/mariner/turn35.csv --manoeuvre zigzag:10/10 --ship "
                           "coefficients/mariner.xml --summary " + dir + "/c.json",
                           dir);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("never reverses"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not applicable"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("pass"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/c.json"));
  // A real zigzag trial still gets its criteria.
  const Result zz = Shipfit("characteristics --trial trials/mariner/zigzag10.csv --manoeuvre zigzag:10/10 --ship "
                            "coefficients/mariner.xml",
                            dir);
  EXPECT_EQ(zz.code, 0) << zz.err;
}

// ---- 5, 6. decimal numbers only ----------------------------------------------------------------

TEST(ReliabilityCli, HexadecimalIsRefused) {
  const std::string dir = testing::TempDir("rel_cli_hex");
  ExpectRefused("gci --fine 0x10 --medium 0.96854 --coarse 0.96178 --r21 2 --r32 2 --summary " + dir + "/g.json", dir,
                {"--fine", "0x10", "hexadecimal"});
  // A bad option value is the one-line error of any bad input, exit code 1.
  const Result gci = Shipfit("gci --fine 0x10 --medium 0.96854 --coarse 0.96178 --r21 2 --r32 2", dir);
  EXPECT_EQ(gci.code, 1);
  EXPECT_NE(gci.err.find("shipfit gci: error: --fine: '0x10' is not a decimal number"), std::string::npos) << gci.err;
  ExpectRefused("gci --fine 0.9705 --medium -0x1.8p-7 --coarse 0.96178 --r21 2 --r32 2", dir, {"--medium"});
  const std::string db = Copy("coefficients/mariner.xml", dir, "db.xml");
  ExpectRefused("simulate --ship " + db + " --manoeuvre turn:35 --duration 0x100 --out " + dir + "/run.csv", dir,
                {"--duration", "hexadecimal"}, {db});
  ExpectRefused("fit --ship " + db + " --trial trials/mariner/zigzag20.csv --free Yd --threads 0x2 --out " + dir +
                    "/t.xml",
                dir, {"--threads"}, {db});
  ExpectRefused("simulate --ship " + db + " --manoeuvre turn:0x10 --out " + dir + "/run.csv", dir, {"0x10"}, {db});
  // A trial CSV with a hexadecimal cell, read by the trial reader and by import.
  {
    std::ofstream csv(dir + "/hex.csv");
    csv << "t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,delta_deg\n0,0,0,0,7,0,0,0\n1,0x10,0,0,7,0,0,0\n";
  }
  ExpectRefused("characteristics --trial " + dir + "/hex.csv --manoeuvre turn:35 --speed 7 --summary " + dir +
                    "/c.json",
                dir, {"hex.csv:3", "0x10", "hexadecimal"}, {dir + "/hex.csv"});
  ExpectRefused("import --in " + dir + "/hex.csv --out " + dir + "/i.csv", dir, {"hex.csv:3", "0x10"},
                {dir + "/hex.csv"});
}

// ---- 7. import --manoeuvre ---------------------------------------------------------------------

TEST(ReliabilityCli, ImportWritesTheManoeuvre) {
  const std::string dir = testing::TempDir("rel_cli_import_manoeuvre");
  const Result r = Shipfit("import --in trials/mariner/zigzag10.csv --manoeuvre zigzag:10/10 --out " + dir + "/t.csv",
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(ReadTrajectoryCsv(dir + "/t.csv").Comment("manoeuvre"), "zigzag:10/10");
  std::size_t count = 0;
  const std::string text = ReadFile(dir + "/t.csv");
  for (std::size_t p = text.find("# manoeuvre:"); p != std::string::npos; p = text.find("# manoeuvre:", p + 1)) ++count;
  EXPECT_EQ(count, 1u);
  ExpectRefused("import --in trials/mariner/zigzag10.csv --manoeuvre zigzag:10 --out " + dir + "/u.csv", dir,
                {"zigzag:10"});
  const Result help = Shipfit("import --help", dir);
  EXPECT_NE(help.out.find("--manoeuvre"), std::string::npos);
}

}  // namespace
}  // namespace shipfit
