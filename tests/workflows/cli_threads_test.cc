// `--threads` of the parallel commands defaults to all cores (0 = std::thread::hardware_concurrency,
// 1 = serial): observable in UQ.json's "threads", the workers `shipfit uncertainty` used.
#include <algorithm>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "shipfit/core/json.h"
#include "test_utilities/run_shipfit.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

int UncertaintyThreads(const std::string& extra, const std::string& dir, const std::string& tag) {
  const std::string summary = dir + "/" + tag + ".json";
  const testing::ShipfitResult r = testing::RunShipfit(
      "uncertainty --ship coefficients/mariner.xml --manoeuvre turn:35 --sigma 0.05 --samples 8 --summary " + summary +
          extra,
      dir, tag);
  EXPECT_EQ(r.code, 0) << r.err;
  return static_cast<int>(Json::Read(summary)["threads"].AsNumber());
}

TEST(CliThreads, UncertaintyUsesAllCoresByDefault) {
  const std::string dir = testing::TempDir("cli_threads_uq");
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  EXPECT_EQ(UncertaintyThreads("", dir, "default"), std::min(cores, 8));  // at most one worker per sample
  EXPECT_EQ(UncertaintyThreads(" --threads 0", dir, "zero"), std::min(cores, 8));
  EXPECT_EQ(UncertaintyThreads(" --threads 1", dir, "serial"), 1);
}

TEST(CliThreads, HelpSaysAllCoresIsTheDefault) {
  const std::string dir = testing::TempDir("cli_threads_help");
  for (const char* cmd : {"sensitivity", "uncertainty"}) {
    const testing::ShipfitResult r = testing::RunShipfit(std::string(cmd) + " --help", dir, cmd);
    EXPECT_NE(r.out.find("0 = all cores (the default), 1 = serial"), std::string::npos) << cmd << r.out;
  }
  const testing::ShipfitResult fit = testing::RunShipfit("fit --help", dir, "fit");
  EXPECT_NE(fit.out.find("in [1, 256] (default: all cores)"), std::string::npos) << fit.out;
}

}  // namespace
}  // namespace shipfit
