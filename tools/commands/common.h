// Helpers shared by the subcommands: the ship reference "FILE[#ID]" and error reporting.
#ifndef SHIPFIT_TOOLS_COMMANDS_COMMON_H_
#define SHIPFIT_TOOLS_COMMANDS_COMMON_H_

#include <string>

#include "shipfit/coefficients/database.h"
#include "shipfit/models/abkowitz_model.h"

namespace shipfit::tools {

// "coefficients/mariner.xml#mariner" -> file and id ("" when no '#').
struct ShipReference {
  std::string file;
  std::string id;
};
ShipReference ParseShipReference(const std::string& text);

// The ship, set and model a command works on, loaded from --ship FILE[#ID] and --set NAME. The
// pointers point into `db`, so a LoadedShip is moved, never copied.
struct LoadedShip {
  std::string file;
  Database db;
  const Ship* ship = nullptr;
  const CoefficientSet* set = nullptr;
  AbkowitzModel model;

  LoadedShip() = default;
  LoadedShip(LoadedShip&&) = default;
  LoadedShip(const LoadedShip&) = delete;
  LoadedShip& operator=(const LoadedShip&) = delete;
};
// @throws InputError naming the file, ship, set or missing particular.
LoadedShip LoadShip(const std::string& ship_reference, const std::string& set_name, bool drift_correction);

// Joins argv into the command line that produced an output (for reports and comments).
std::string CommandLine();
void SetCommandLine(int argc, char** argv);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_COMMON_H_
