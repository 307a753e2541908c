#include "commands/import.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/trials/import.h"
#include "shipfit/version.h"

namespace shipfit::tools {

namespace {

double Number(const std::string& option, const std::string& text) {
  double value = 0.0;
  if (!ParseDecimal(text, &value)) throw InputError(option + " '" + text + "' is not a decimal number");
  return value;
}

}  // namespace

void RegisterImport(CLI::App* cmd, ImportArgs* args) {
  cmd->add_option("--in", args->in, "Record to import (CSV/TSV/whitespace text with a header row, or NMEA log)")
      ->required()
      ->check(CLI::ExistingFile);
  RegisterOutOption(cmd, args, "Trial CSV to write", /*required=*/true);
  cmd->add_option("--format", args->format, "auto | delimited | nmea (auto: NMEA when a line starts with '$')");
  cmd->add_option("--map", args->map,
                  "Trial column = source column, e.g. t_s=\"t [s]\",x_m=\"x [m]\",psi_deg=\"psi_hat [rad]\"");
  cmd->add_option("--units", args->units, "Source units overriding the [unit] of the names, e.g. psi_deg=rad,t_s=ms");
  cmd->add_option("--negate", args->negate, "Trial columns whose sign is reversed, e.g. delta_deg (port-positive rudder)");
  cmd->add_option("--execute", args->execute, "auto (first sustained rudder step) or the execute time T in the file's time");
  cmd->add_option("--execute-step", args->execute_step, "--execute auto: rise of |delta| in deg (default 5)");
  cmd->add_option("--execute-window", args->execute_window, "--execute auto: within this many s (default 2)");
  cmd->add_option("--execute-hold", args->execute_hold, "--execute auto: held for this many s (default 2)");
  cmd->add_option("--from", args->from, "Cut start in s relative to the execute (file time without --execute)");
  cmd->add_option("--to", args->to, "Cut end in s relative to the execute (file time without --execute)");
  cmd->add_option("--rate", args->rate,
                  "NMEA: output rate in Hz, in (0, 100] (default: the rate of the position fixes)")
      ->check(NumberRange(0.0, 100.0, /*open_low=*/true, "Hz"));
  cmd->add_option("--origin", args->origin, "Origin LAT,LON in deg of the local north/east frame (default: first fix)");
  cmd->add_option("--smoothing", args->smoothing, "NMEA: half-width in s of the track fit for u, v (default 1)");
  cmd->add_option("--velocity", args->velocity, "NMEA: u, v from auto (VBW, else the track) | track | vtg | vbw");
  cmd->add_option("--freeze-margin", args->freeze_margin, "Samples after each GNSS freeze also masked (default 0)");
  cmd->add_option("--manoeuvre", args->manoeuvre,
                  "The trial's manoeuvre (turn:35 | zigzag:10/10 | pullout:35 | spiral | ...), written as "
                  "'# manoeuvre: SPEC' so that fit, characteristics and report find it; checked like every "
                  "--manoeuvre");
  cmd->footer(
      "Examples:\n"
      "  shipfit import --in run7.csv --map t_s=\"t [s]\",x_m=\"x_position_mid [m]\",y_m=\"y_position_mid [m]\","
      "psi_deg=\"psi_hat [rad]\",delta_deg=\"delta [rad]\" --execute auto --from -10 --to 200 --out turn35.csv\n"
      "  shipfit import --in trial.nmea --rate 10 --execute auto --manoeuvre zigzag:10/10 --out trial.csv");
}

int RunImport(const ImportArgs& args) {
  CheckOutputs({args.in, RudderTableOf(args.manoeuvre)}, {{"--out", args.out}});  // never over the record
  // The manoeuvre is checked before the import's work: a typo fails at once.
  const std::string manoeuvre = args.manoeuvre.empty() ? std::string() : ManoeuvreSpec::Parse(args.manoeuvre).text;
  ImportOptions options;
  if (args.format == "auto") {
    options.format = ImportFormat::kAuto;
  } else if (args.format == "delimited") {
    options.format = ImportFormat::kDelimited;
  } else if (args.format == "nmea") {
    options.format = ImportFormat::kNmea;
  } else {
    throw InputError("--format '" + args.format + "': expected auto, delimited or nmea");
  }
  if (!args.map.empty()) options.map = ParseNamePairs(args.map, "--map");
  if (!args.units.empty()) options.units = ParseNamePairs(args.units, "--units");
  options.negate = SplitNames(args.negate);
  if (args.execute == "auto") {
    options.execute_auto = true;
  } else if (!args.execute.empty()) {
    options.execute_time = Number("--execute", args.execute);
  }
  options.execute_step_deg = args.execute_step;
  options.execute_window_s = args.execute_window;
  options.execute_hold_s = args.execute_hold;
  if (!args.from.empty()) options.from = Number("--from", args.from);
  if (!args.to.empty()) options.to = Number("--to", args.to);
  if (args.rate < 0) throw InputError("--rate must be positive");
  options.rate_hz = args.rate;
  if (!args.origin.empty()) {
    const std::vector<std::string> parts = Split(args.origin, ',');
    if (parts.size() != 2) throw InputError("--origin '" + args.origin + "': expected LAT,LON in deg");
    options.origin = std::make_pair(Number("--origin", parts[0]), Number("--origin", parts[1]));
  }
  if (!(args.smoothing > 0)) throw InputError("--smoothing must be positive");
  options.smoothing_s = args.smoothing;
  options.velocity = args.velocity;
  if (args.freeze_margin < 0) throw InputError("--freeze-margin must be >= 0");
  options.freeze_margin = args.freeze_margin;

  ImportReport report;
  Trajectory trial = ImportTrial(args.in, options, &report);
  trial.comments.insert(trial.comments.begin(), "shipfit " + std::string(SHIPFIT_VERSION_STRING) + " import");
  if (!manoeuvre.empty()) {
    // One manoeuvre comment: the one given replaces any the record carried.
    trial.comments.erase(std::remove_if(trial.comments.begin(), trial.comments.end(),
                                        [](const std::string& c) {
                                          const auto colon = c.find(':');
                                          return colon != std::string::npos && Trim(c.substr(0, colon)) == "manoeuvre";
                                        }),
                         trial.comments.end());
    trial.comments.push_back("manoeuvre: " + Trim(manoeuvre));
  }
  trial.comments.push_back("command: " + CommandLine());
  WriteFileAtomically(args.out, TrajectoryToCsv(trial));
  std::printf("%s  written: %s\n", report.Text().c_str(), args.out.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
