// Helpers shared by the subcommands: the ship reference "FILE[#ID]" and error reporting.
#ifndef SHIPFIT_TOOLS_COMMANDS_COMMON_H_
#define SHIPFIT_TOOLS_COMMANDS_COMMON_H_

#include <string>
#include <vector>

#include <memory>

#include <CLI/CLI.hpp>

#include "shipfit/coefficients/database.h"
#include "shipfit/manoeuvres/inputs.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/models/model.h"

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
  std::shared_ptr<const Model> model;

  LoadedShip() = default;
  LoadedShip(LoadedShip&&) = default;
  LoadedShip(const LoadedShip&) = delete;
  LoadedShip& operator=(const LoadedShip&) = delete;
};
// @throws InputError naming the file, ship, set or missing particular.
LoadedShip LoadShip(const std::string& ship_reference, const std::string& set_name, bool drift_correction);

// The input options of every command that simulates (docs/environment.md): --rpm N|self-propelled,
// --wind SPEED@FROM_DEG, --current SPEED@TOWARDS_DEG.
struct InputArgs {
  std::string rpm;
  std::string wind;
  std::string current;
};
void RegisterInputOptions(CLI::App* command, InputArgs* args);
// @throws InputError naming the option on text that does not parse or is out of range.
InputSchedule ParseInputOptions(const InputArgs& args);

// "A, B ,C" -> {"A", "B", "C"}; "all" or "" -> {} (everything): --coefficients, --metrics.
std::vector<std::string> NamesOrAll(const std::string& text);

// The rudder table FILE of a manoeuvre spec "rudder:FILE" (an input of the command), else "".
std::string RudderTableOf(const std::string& manoeuvre);

// The ship's rudder limit bounds every rudder order of a manoeuvre (turn, zigzag, pull-out, spiral,
// rudder table). Call it after LoadShip in every command that simulates a manoeuvre.
// @throws InputError "zigzag:50/50: rudder 50 deg exceeds the ship's rudder_max_deg 40 (FILE, ship 'ID')".
void CheckRudderLimit(const ManoeuvreSpec& spec, const LoadedShip& loaded);

// A CLI11 check that a numeric option, when given, is a decimal number in [lo, hi] ((lo, hi] with
// open_low): "--speed: -1 is out of range: give a value in (0, 100] m/s". Options left at their
// default are not checked, so a default outside the range (0 = "not given") stays possible.
CLI::Validator NumberRange(double lo, double hi, bool open_low = false, const std::string& unit = "");

// Attaches a decimal-notation check to every numeric option (FLOAT, INT, UINT) of `app` and its
// subcommands: CLI11 itself reads "0x10" as 16 and "-0x1.8p-7" as a number; shipfit refuses them
// as the data readers do (core/text.h IsDecimalNumber): "--fine: '0x10' is not a decimal number
// (hexadecimal is not accepted: write it in decimal)". Call it once all options are registered.
void RequireDecimalNumbers(CLI::App* app);

// `argument` as one word of a POSIX shell (sh, bash): unchanged when it is only letters, digits and
// _ - . / = : @ % + ^ (and # not first); else in single quotes, an embedded ' written '\'' :
// "t_s=t [s]" -> 't_s=t [s]', "it's" -> 'it'\''s', "" -> ''.
std::string ShellQuote(const std::string& argument);

// Joins argv into the command line that produced an output (for reports and comments), each
// argument ShellQuote()d: pasted into a shell, it runs the same command.
std::string CommandLine();
void SetCommandLine(int argc, char** argv);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_COMMON_H_
