// `shipfit predict`: held-out prediction of measured trials from their measured initial state
// (docs/prediction.md), with PRED.json and a table.
#ifndef SHIPFIT_TOOLS_COMMANDS_PREDICT_H_
#define SHIPFIT_TOOLS_COMMANDS_PREDICT_H_

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/options.h"

#include "commands/common.h"

namespace shipfit::tools {

// ship, set, drift_correction; tolerance (Dormand-Prince, default 1e-6).
struct PredictArgs : ShipArgs, IntegratorArgs {
  std::vector<std::string> trials;
  std::string closed_loop = "auto";
  std::string rudder_replay = "auto";
  std::string horizon;  // "10,30,60,90" [s]: windowed held-out prediction
  double initial_window = 1.0;
  double reference_speed = 0.0;
  InputArgs inputs;
  std::string report;
  std::string out_dir;
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterPredict(CLI::App* cmd, PredictArgs* args);
int RunPredict(const PredictArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_PREDICT_H_
