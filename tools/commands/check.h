#ifndef SHIPFIT_TOOLS_COMMANDS_CHECK_H_
#define SHIPFIT_TOOLS_COMMANDS_CHECK_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

namespace shipfit::tools {

// ship: the database file, optionally #ship-id to show one ship.
struct CheckArgs : ShipArgs {};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterCheck(CLI::App* cmd, CheckArgs* args);
int RunCheck(const CheckArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_CHECK_H_
