// `shipfit sensitivity`: elasticities of a manoeuvre's characteristics with respect to the
// coefficients, by central differences, with the +-10 % one-at-a-time (tornado) values
// (docs/sensitivity_uncertainty.md §1).
//
//   shipfit sensitivity --ship FILE[#ID] --manoeuvre SPEC [--coefficients NAMES|all] [--metrics NAMES]
//                       [--set NAME] [--out SENS.csv] [--summary SENS.json]
//
// Prints the ranked table per metric to stdout. SENS.csv has one row per (coefficient, metric):
// coefficient,metric,value,elasticity,minus10,plus10,rank (empty field = not available). SENS.json
// holds `elasticities` (objects with coefficient, metric, value, elasticity, minus10, plus10, rank,
// derivative, note), the base characteristics and the method. Bad input (unknown coefficient or
// metric, a metric the manoeuvre does not define, a base run that fails) prints
// "shipfit sensitivity: error: <message>", writes nothing and returns EXIT_FAILURE.
#ifndef SHIPFIT_TOOLS_COMMANDS_SENSITIVITY_H_
#define SHIPFIT_TOOLS_COMMANDS_SENSITIVITY_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

#include "commands/common.h"

namespace shipfit::tools {

// ship, set, drift_correction; tolerance (Dormand-Prince, default 1e-9); threads (0 = all cores);
// out (SENS.csv), summary (SENS.json).
struct SensitivityArgs : ShipArgs, IntegratorArgs, ThreadsArgs, OutputArgs {
  SensitivityArgs() { tolerance = kSensitivityTolerance; }
  std::string manoeuvre;
  std::string coefficients = "all";  // NAME,NAME,... | all
  std::string metrics;               // NAME,NAME,...; empty = every characteristic
  double relative_step = 1e-3;
  int top = 10;                      // rows per metric on stdout (0 = all)
  InputArgs inputs;
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterSensitivity(CLI::App* cmd, SensitivityArgs* args);
int RunSensitivity(const SensitivityArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_SENSITIVITY_H_
