// `shipfit verify`: time-step convergence (U_T) of simulated manoeuvre characteristics
// (docs/standards.md §7, docs/verification.md §10).
//
//   shipfit verify --ship FILE[#ID] --manoeuvre SPEC --steps H1,H2,H3 [--metrics NAMES]
//                  [--set NAME] [--speed U0] [--sample S] [--drift-correction] [--summary VERIFY.json]
//
// Runs the manoeuvre with fixed-step RK4 at the three steps (H1 < H2 < H3: fine, medium, coarse),
// each to the manoeuvre's event-based completion, computes the characteristics of every run and
// assesses each metric with AssessSteps() (formal order 4). JSON:
//   {"steps": [H1, H2, H3], ..., "metrics": {"advance_m": {<ConvergenceStudyToJson keys>,
//    "values": [S1, S2, S3]}, ...}}
// Bad input (steps that do not refine, a metric not defined for the manoeuvre, a run that
// diverges) prints "shipfit verify: error: <message>", writes nothing and returns EXIT_FAILURE.
#ifndef SHIPFIT_TOOLS_COMMANDS_VERIFY_H_
#define SHIPFIT_TOOLS_COMMANDS_VERIFY_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

#include "commands/common.h"

namespace shipfit::tools {

// ship, set, drift_correction; summary (VERIFY.json; empty: none).
struct VerifyArgs : ShipArgs, OutputArgs {
  std::string manoeuvre;  // turn:35, zigzag:10/10, ...
  std::string steps;      // "H1,H2,H3" in s, fine to coarse
  std::string metrics;    // comma-separated; empty: every metric that changes with the step
  double speed = 0.0;     // [m/s] approach speed; 0 = the ship's U0
  double sample = 1.0;    // [s] output sample interval of each run
  InputArgs inputs;
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterVerify(CLI::App* cmd, VerifyArgs* args);

// EXIT_SUCCESS, or throws InputError (reported by main as one line, exit code EXIT_FAILURE).
int RunVerify(const VerifyArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_VERIFY_H_
