#ifndef SHIPFIT_TOOLS_COMMANDS_FIT_H_
#define SHIPFIT_TOOLS_COMMANDS_FIT_H_

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/options.h"

#include "commands/common.h"
#include "shipfit/identification/identify.h"
#include "shipfit/workflows/fit.h"

namespace shipfit::tools {

// ship, set (FitArgs has no --drift-correction: drift_correction stays false); threads: 0 = all cores.
struct FitArgs : ShipArgs, ThreadsArgs {
  std::vector<std::string> trials;
  std::string free;
  std::string fixed;
  std::vector<std::string> bounds;
  bool no_default_bounds = false;
  double collinearity = 15.0;
  bool explain = false;
  double prior_sigma = 0.0;
  std::vector<std::string> priors;
  std::string loss = "none";
  std::string shooting = "auto";
  std::string sigma;
  std::string start = "database";
  int max_iterations = 100;
  std::string out;
  bool in_place = false;
  bool write_anyway = false;
  std::string report;
  bool quiet = false;
  InputArgs inputs;
  std::string initial_state = "estimated";
  double initial_window = 1.0;
  std::string initial_sigma;
  double step = 1.0;
  double reference_speed = 0.0;  // Abkowitz approach speed for every trial; 0 = the set's U0 (or U0 n / n0)
  double clusters = 10.0;        // [s] robust covariance time blocks; 0 = classic only
  double continuity = 0.0;       // continuity sigma / measurement sigma; 0 = the shooting's default
};

// The fit's setup and identification options (everything but the outputs), shared with `crossval`.
void RegisterFitSetupOptions(CLI::App* cmd, FitArgs* args);
IdentificationOptions MakeIdentificationOptions(const FitArgs& args);
FitSetupOptions MakeSetup(const FitArgs& args, const std::string& ship_id, const std::string& file);

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterFit(CLI::App* cmd, FitArgs* args);
int RunFit(const FitArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_FIT_H_
