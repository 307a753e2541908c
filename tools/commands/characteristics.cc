#include "commands/characteristics.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/workflows/trial_analysis.h"

namespace shipfit::tools {

void RegisterCharacteristics(CLI::App* cmd, CharacteristicsArgs* args) {
  TrialOptions trial;
  trial.help = "Trial or run CSV";
  RegisterTrialOption(cmd, &args->trial, trial);
  cmd->add_option("--manoeuvre", args->manoeuvre, "turn:35 | zigzag:10/10 | pullout:35 | spiral ...")->required();
  ShipOptions ship;
  ship.required = false;
  ship.ship_help = "Database (FILE[#ID]) for L and U0";
  ship.set_help = "";
  ship.drift_correction = false;
  RegisterShipOptions(cmd, args, ship);
  cmd->add_option("--length", args->length, "Length between perpendiculars L in m, in (0, 1000] (instead of --ship)")
      ->check(NumberRange(0.0, 1000.0, /*open_low=*/true, "m"));
  cmd->add_option("--speed", args->speed,
                  "Approach speed U0 in m/s, in (0, 100] (default: the ship's, or the first sample's u)")
      ->check(NumberRange(0.0, 100.0, /*open_low=*/true, "m/s"));
  RegisterSummaryOption(cmd, args, "JSON to write");
  cmd->add_option("--execute-time", args->execute_time,
                  "Time of the execute in the file's time in s (default: the file's '# execute_time_s:', else t = 0 "
                  "when in the record, else the first sample)");
  cmd->footer(
      "Example:\n  shipfit characteristics --trial trials/mariner/turn35.csv --manoeuvre turn:35 "
      "--ship coefficients/mariner.xml --summary turn35_measured.json");
}

int RunCharacteristics(const CharacteristicsArgs& args) {
  CheckOutputs({args.trial, args.ship}, {{"--summary", args.summary}});
  Trajectory trial = ReadTrajectoryCsv(args.trial);
  if (std::isfinite(args.execute_time)) trial.execute_time = args.execute_time;
  const std::string warning = ExecuteTimeWarning(args.trial, trial);
  if (!warning.empty()) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse(args.manoeuvre);
  std::optional<Database> db;
  TrialAnalysisOptions options;
  options.file = args.trial;
  options.length = args.length;
  options.speed = args.speed;
  if (!args.ship.empty()) {
    const ShipReference ref = ParseShipReference(args.ship);
    db = ReadDatabase(ref.file);
    options.ship = &db->FindShip(ref.id);
  }
  TrialAnalysis analysis;
  AnalyseTrial(trial, spec, options, &analysis);
  if (!args.summary.empty()) WriteFileAtomically(args.summary, analysis.summary.Dump());
  std::printf("%s: %s (L = %.2f m, U0 = %.4f m/s)\n%s", args.trial.c_str(), spec.Describe().c_str(), analysis.length,
              analysis.speed, analysis.text.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
