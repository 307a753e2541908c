#ifndef SHIPFIT_TOOLS_COMMANDS_SIMULATE_H_
#define SHIPFIT_TOOLS_COMMANDS_SIMULATE_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

#include "commands/common.h"

namespace shipfit::tools {

// ship, set, drift_correction; integrator, tolerance, step; out (RUN.csv), summary (RUN.json).
struct SimulateArgs : ShipArgs, IntegratorArgs, OutputArgs {
  std::string manoeuvre;
  double speed = 0.0;
  double duration = 0.0;
  double sample = 1.0;
  bool neutral_rudder = false;
  std::string initial;     // "u=0,v=0.1,r=0": start from this state (m/s, deg/s) instead of the approach
  std::string noise;       // "x=1,y=1,psi=0.1,u=0.02,v=0.02,r=0.01,delta=0.1": synthetic trial
  unsigned seed = 1;
  InputArgs inputs;
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterSimulate(CLI::App* cmd, SimulateArgs* args);
int RunSimulate(const SimulateArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_SIMULATE_H_
