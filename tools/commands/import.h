// `shipfit import`: a measured record (delimited text or an NMEA 0183 log) to a trial CSV.
#ifndef SHIPFIT_TOOLS_COMMANDS_IMPORT_H_
#define SHIPFIT_TOOLS_COMMANDS_IMPORT_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

namespace shipfit::tools {

// out: the trial CSV to write.
struct ImportArgs : OutputArgs {
  std::string in;
  std::string format = "auto";
  std::string map;
  std::string units;
  std::string negate;
  std::string execute;
  double execute_step = 5.0;
  double execute_window = 2.0;
  double execute_hold = 2.0;
  std::string from;
  std::string to;
  double rate = 0.0;
  std::string origin;
  double smoothing = 1.0;
  std::string velocity = "auto";
  int freeze_margin = 0;
  std::string manoeuvre;  // SPEC written as "# manoeuvre: SPEC" (checked by ManoeuvreSpec::Parse); "" = none
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterImport(CLI::App* cmd, ImportArgs* args);
int RunImport(const ImportArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_IMPORT_H_
