// `shipfit validate`: predicted against measured manoeuvre characteristics, with the validation
// comparison of ITTC 7.5-03-01-01 / 7.5-02-06-03 (docs/standards.md §7.4, docs/verification.md §11).
//
//   shipfit validate --ship FILE[#ID] --trial T.csv --manoeuvre SPEC [--uncertainty UQ.json]
//                    [--set NAME] [--metrics NAMES] [--data-uncertainty-percent P]
//                    [--tolerance TOL] [--drift-correction] [--summary VALIDATE.json]
//
// Simulates the manoeuvre at the trial's approach speed (its "# U0_mps:" comment, else its first
// u sample, else the ship's U0), computes the characteristics of the simulation (S) and of the
// trial (D) with the same code, and prints the table of Table 4 of the second source paper
// (characteristic, predicted, measured, error %) with error % = (S - D)/D * 100 (signed: positive
// when the prediction is larger). Where UQ.json (written by `shipfit uncertainty`:
// {"metrics": {"advance_m": {"mean", "std", "q025", "q975"}}}) gives a metric's spread,
// U_SN = 2 std, U_D = P % of |D|, U_V = sqrt(U_D^2 + U_SN^2), E = D - S and the metric is
// validated at the level U_V when |E| <= U_V. JSON: {"rows": [{"metric", "predicted",
// "measured", "error_percent", "E", "U_SN", "U_D", "U_V", "validated"}], ...}.
// Bad input prints "shipfit validate: error: <message>", writes nothing and returns EXIT_FAILURE.
#ifndef SHIPFIT_TOOLS_COMMANDS_VALIDATE_H_
#define SHIPFIT_TOOLS_COMMANDS_VALIDATE_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

#include "commands/common.h"

namespace shipfit::tools {

// ship, set, drift_correction; tolerance (Dormand-Prince, default 1e-8); summary (VALIDATE.json).
struct ValidateArgs : ShipArgs, IntegratorArgs, OutputArgs {
  ValidateArgs() { tolerance = kReferenceTolerance; }
  std::string trial;        // measured trial CSV
  std::string manoeuvre;    // the trial's manoeuvre, e.g. turn:35
  std::string uncertainty;  // UQ.json; empty: no validation comparison, only the table
  std::string metrics;      // comma-separated; empty: the manoeuvre's default characteristics
  double data_uncertainty_percent = 0.0;  // U_D as a percentage of |D|; 0 = not known
  InputArgs inputs;
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterValidate(CLI::App* cmd, ValidateArgs* args);

// EXIT_SUCCESS, or throws InputError (reported by main as one line, exit code EXIT_FAILURE).
int RunValidate(const ValidateArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_VALIDATE_H_
