// `shipfit characteristics`: the characteristics and IMO criteria of a measured trial.
#ifndef SHIPFIT_TOOLS_COMMANDS_CHARACTERISTICS_H_
#define SHIPFIT_TOOLS_COMMANDS_CHARACTERISTICS_H_

#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"


namespace shipfit::tools {

// ship (optional: L and U0; no --set); summary.
struct CharacteristicsArgs : ShipArgs, OutputArgs {
  std::string trial;
  std::string manoeuvre;
  double length = 0.0;
  double speed = 0.0;
  double execute_time = std::numeric_limits<double>::quiet_NaN();  // --execute-time
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterCharacteristics(CLI::App* cmd, CharacteristicsArgs* args);
int RunCharacteristics(const CharacteristicsArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_CHARACTERISTICS_H_
