// `shipfit gci`: the convergence study of three solutions given on the command line (ITTC
// 7.5-03-01-01, Roache GCI, Celik et al. 2008; docs/verification.md).
//
//   shipfit gci --fine 0.970500 --medium 0.968540 --coarse 0.961780 --r21 2 --r32 2
//               [--fs 1.25] [--formal-order 4] [--summary GCI.json]
//
// Prints a table to stdout and, with --summary, writes ToJson() atomically.
// Divergent or not-assessable solutions are a result, not an error: the exit code is
// EXIT_SUCCESS and the JSON says so. Bad input (a ratio <= 1, a non-finite value, Fs < 1) prints
// "shipfit gci: error: <message>" to stderr, writes nothing and returns EXIT_FAILURE.
#ifndef SHIPFIT_TOOLS_COMMANDS_GCI_H_
#define SHIPFIT_TOOLS_COMMANDS_GCI_H_

#include <CLI/CLI.hpp>

#include "commands/options.h"
#include <string>

namespace shipfit::tools {

// summary: GCI.json path; empty: no file.
struct GciArgs : OutputArgs {
  double fine = 0.0;          // S1, the solution with the smallest step or cell size
  double medium = 0.0;        // S2
  double coarse = 0.0;        // S3
  double r21 = 0.0;           // h2/h1 > 1
  double r32 = 0.0;           // h3/h2 > 1
  double fs = 1.25;           // GCI safety factor Fs
  double formal_order = 4.0;  // p_th for the ITTC correction factor and factor of safety
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterGci(CLI::App* cmd, GciArgs* args);

// Runs the study; EXIT_SUCCESS or EXIT_FAILURE (after a one-line message on stderr).
int RunGci(const GciArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_GCI_H_
