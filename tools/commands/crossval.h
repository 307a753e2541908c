// shipfit crossval: the fit's options, folds over the trials, held-out windows (workflows/crossval.h).
#ifndef SHIPFIT_TOOLS_COMMANDS_CROSSVAL_H_
#define SHIPFIT_TOOLS_COMMANDS_CROSSVAL_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/fit.h"

namespace shipfit::tools {

struct CrossvalArgs : FitArgs {
  std::string folds = "loto";
  std::string horizon = "10,30,60";
  double prediction_window = 1.0;  // [s] measured-state window at each window start
  std::string cv_report;           // CV.json
};

void RegisterCrossval(CLI::App* cmd, CrossvalArgs* args);
int RunCrossval(const CrossvalArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_CROSSVAL_H_
