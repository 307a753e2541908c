#include "commands/common.h"

#include "shipfit/manoeuvres/simulate.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit::tools {

namespace {
std::string g_command_line;
}

ShipReference ParseShipReference(const std::string& text) {
  ShipReference ref;
  const auto hash = text.rfind('#');
  if (hash == std::string::npos) {
    ref.file = text;
  } else {
    ref.file = text.substr(0, hash);
    ref.id = text.substr(hash + 1);
  }
  return ref;
}

LoadedShip LoadShip(const std::string& ship_reference, const std::string& set_name, bool drift_correction) {
  const ShipReference ref = ParseShipReference(ship_reference);
  LoadedShip loaded;
  loaded.file = ref.file;
  loaded.db = ReadDatabase(ref.file);
  loaded.ship = &loaded.db.FindShip(ref.id);
  loaded.set = &loaded.ship->FindSet(set_name);
  ModelOptions options;
  options.drift_correction = drift_correction;
  loaded.model = BuildModel(*loaded.ship, *loaded.set, options);
  return loaded;
}

void RegisterInputOptions(CLI::App* command, InputArgs* args) {
  command->add_option("--rpm", args->rpm,
                      "Propeller revolutions in rps (1/s; negative = astern, mmg-harbour sets), or self-propelled (the n "
                      "with X = 0 at the approach speed); default: the n_rps column of a trial or rudder table. MMG "
                      "sets need them");
  command->add_option("--wind", args->wind,
                      "Constant true wind SPEED@FROM_DEG: m/s over ground, direction it comes from, clockwise from "
                      "north (5@90: 5 m/s from the east); default: the recorded wind channels, else calm");
  command->add_option("--current", args->current,
                      "Constant current SPEED@TOWARDS_DEG: m/s, direction it flows towards, clockwise from north");
}

namespace {

// "SPEED@DEG" -> speed [m/s] and angle [rad].
// "SPEED@DEG" -> speed [m/s] and angle [deg].
void ParseSpeedAt(const std::string& option, const std::string& text, double* speed, double* deg) {
  const auto at = text.find('@');
  if (at == std::string::npos || !ParseDecimal(text.substr(0, at), speed) || !ParseDecimal(text.substr(at + 1), deg)) {
    throw InputError(option + " '" + text + "': expected SPEED@DEG, e.g. 5@90");
  }
}

}  // namespace

InputSchedule ParseInputOptions(const InputArgs& args) {
  InputSchedule inputs;
  if (!args.rpm.empty()) inputs.SetRevolutions(args.rpm, "--rpm");
  double speed = 0.0, deg = 0.0;
  if (!args.wind.empty()) {
    ParseSpeedAt("--wind", args.wind, &speed, &deg);
    inputs.SetWind(speed, deg, "--wind");
  }
  if (!args.current.empty()) {
    ParseSpeedAt("--current", args.current, &speed, &deg);
    inputs.SetCurrent(speed, deg, "--current");
  }
  return inputs;
}


std::vector<std::string> NamesOrAll(const std::string& text) {
  return Trim(text) == "all" ? std::vector<std::string>() : SplitNames(text);
}

std::string RudderTableOf(const std::string& manoeuvre) {
  const std::string spec = Trim(manoeuvre);
  return spec.rfind("rudder:", 0) == 0 ? Trim(spec.substr(7)) : std::string();
}

void CheckRudderLimit(const ManoeuvreSpec& spec, const LoadedShip& loaded) {
  CheckRudderOrders(spec, *loaded.model, "(" + loaded.file + ", ship '" + loaded.ship->id + "')");
}

namespace {

// " (hexadecimal is not accepted: write it in decimal)" for text strtod reads but IsDecimalNumber
// refuses; "" otherwise.
std::string HexHint(const std::string& text) {
  double ignored = 0.0;
  return ParseDouble(text, &ignored) ? " (hexadecimal is not accepted: write it in decimal)" : "";
}

std::string NotDecimal(const std::string& text) { return "'" + text + "' is not a decimal number" + HexHint(text); }

}  // namespace

CLI::Validator NumberRange(double lo, double hi, bool open_low, const std::string& unit) {
  const std::string range = std::string(open_low ? "(" : "[") + FormatDouble(lo) + ", " + FormatDouble(hi) + "]" +
                            (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, open_low, range](std::string& text) -> std::string {
        double value = 0.0;
        if (!IsDecimalNumber(text)) return NotDecimal(text);
        if (!ParseDecimal(text, &value)) return Trim(text) + " is out of range: give a value in " + range;
        if (value > hi) {
          return Trim(text) + " is out of range: it must be at most " + FormatDouble(hi) + " (the range is " + range +
                 ")";
        }
        if (value < lo || (open_low && value == lo)) {
          return Trim(text) + " is out of range: it must be " + (open_low ? "greater than " : "at least ") +
                 FormatDouble(lo) + " (the range is " + range + ")";
        }
        return std::string();
      },
      "in " + range);
}

void RequireDecimalNumbers(CLI::App* app) {
  const CLI::Validator decimal(
      [](std::string& text) -> std::string { return IsDecimalNumber(text) ? std::string() : NotDecimal(text); }, "");
  for (CLI::Option* option : app->get_options()) {
    if (option->get_type_size() == 0) continue;  // a flag
    const std::string type = option->get_type_name();
    if (type.rfind("FLOAT", 0) == 0 || type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0) {
      option->check(decimal);
    }
  }
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) RequireDecimalNumbers(sub);
}

std::string ShellQuote(const std::string& argument) {
  const auto plain = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string("_-./=:@%+^#").find(c) != std::string::npos;
  };
  if (!argument.empty() && argument[0] != '#' && std::all_of(argument.begin(), argument.end(), plain)) return argument;
  std::string quoted = "'";
  for (char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string CommandLine() { return g_command_line; }

void SetCommandLine(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) {
    if (i > 0) g_command_line += ' ';
    g_command_line += ShellQuote(argv[i]);
  }
}

}  // namespace shipfit::tools
