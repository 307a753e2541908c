// Helpers shared by the subcommands: the ship reference "FILE[#ID]" and error reporting.
#ifndef SHIPFIT_TOOLS_COMMANDS_COMMON_H_
#define SHIPFIT_TOOLS_COMMANDS_COMMON_H_

#include <string>

namespace shipfit::tools {

// "coefficients/mariner.xml#mariner" -> file and id ("" when no '#').
struct ShipReference {
  std::string file;
  std::string id;
};
ShipReference ParseShipReference(const std::string& text);

// Joins argv into the command line that produced an output (for reports and comments).
std::string CommandLine();
void SetCommandLine(int argc, char** argv);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_COMMON_H_
