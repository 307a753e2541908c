// `shipfit uncertainty`: Monte-Carlo propagation of coefficient uncertainty to a manoeuvre's
// characteristics (docs/sensitivity_uncertainty.md §2).
//
//   shipfit uncertainty --ship FILE[#ID] --manoeuvre SPEC (--from-fit FIT.json | --sigma REL)
//                       --samples N [--seed S] [--threads N] [--set NAME] [--summary UQ.json]
//
// The coefficients are drawn either from a `shipfit fit` report (fitted values, covariance from
// std_error and the correlation matrix) or independently with sigma = REL |value| on every
// coefficient of the set (or on --coefficients). Prints the statistics table to stdout; UQ.json
// holds samples, failed, seed, source, threads and `metrics` (per characteristic: nominal, mean,
// std, q025, q975, min, max). The results depend on the seed only, not on --threads. Bad input
// (samples outside [2, 1e6], both or neither of --from-fit/--sigma, a fit for another set, unknown names)
// prints "shipfit uncertainty: error: <message>", writes nothing and returns EXIT_FAILURE; fewer
// than two successful samples write the summary and return 3.
#ifndef SHIPFIT_TOOLS_COMMANDS_UNCERTAINTY_H_
#define SHIPFIT_TOOLS_COMMANDS_UNCERTAINTY_H_

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

#include "commands/common.h"

namespace shipfit::tools {

// ship, set, drift_correction; tolerance (Dormand-Prince, default 1e-6); threads (0 = all cores);
// summary (UQ.json).
struct UncertaintyArgs : ShipArgs, IntegratorArgs, ThreadsArgs, OutputArgs {
  std::string manoeuvre;
  std::string from_fit;              // FIT.json
  std::string sigma;                 // REL as text; empty = not given
  std::string coefficients = "all";  // with --sigma: NAME,NAME,... | all
  std::string metrics;               // NAME,NAME,...; empty = every characteristic
  int samples = 0;
  std::uint64_t seed = 1;
  InputArgs inputs;
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterUncertainty(CLI::App* cmd, UncertaintyArgs* args);
int RunUncertainty(const UncertaintyArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_UNCERTAINTY_H_
