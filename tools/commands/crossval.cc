#include "commands/crossval.h"

#include <cstdio>
#include <cstdlib>

#include "commands/output_guard.h"
#include "commands/predict.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/workflows/crossval.h"

namespace shipfit::tools {

void RegisterCrossval(CLI::App* cmd, CrossvalArgs* args) {
  RegisterFitSetupOptions(cmd, args);
  // The fold settings of CrossValidationOptions: its IsValid() is their check.
  using Cv = CrossValidationOptions;
  Cv defaults;
  defaults.prediction.horizons = {10.0, 30.0, 60.0};
  OptionBinder<Cv> crossval(cmd, defaults);
  crossval.Bind("--folds", &args->folds, "folds", "loto (leave one trial out, default) | K: trial i in fold i mod K",
                [](const std::string& folds, Cv* o) { o->folds = folds; });
  cmd->add_option("--horizon", args->horizon,
                  "Held-out prediction windows in s (default 10,30,60): each held-out trial cut into non-overlapping "
                  "windows, each predicted from its measured first state");
  crossval.Bind("--prediction-window", &args->prediction_window, "initial_window",
                "Seconds of each window's first samples its measured state is estimated from, in [0, 600] (default "
                "1; 0 = the first sample)",
                [](double v, Cv* o) { o->prediction.initial_window = v; });
  cmd->add_option("--report", args->cv_report, "CV.json to write")->required();
  cmd->footer(
      "Example:\n  shipfit crossval --ship start.xml --free auto --trial a.csv --trial b.csv --trial c.csv "
      "--initial-state prior --horizon 10,30,60 --report CV.json");
}

int RunCrossval(const CrossvalArgs& args) {
  std::vector<std::string> inputs = {args.ship};
  inputs.insert(inputs.end(), args.trials.begin(), args.trials.end());
  CheckOutputs(inputs, {{"--report", args.cv_report}});
  const ShipReference ref = ParseShipReference(args.ship);
  const Database db = ReadDatabase(ref.file);
  const Ship& ship = db.FindShip(ref.id);
  const CoefficientSet& set = ship.FindSet(args.set);

  CrossValidationOptions options;
  options.fit.setup = MakeSetup(args, ship.id, ref.file);
  options.fit.identification = MakeIdentificationOptions(args);
  options.fit.command = CommandLine();
  options.folds = args.folds;
  options.threads = args.threads;
  options.prediction.horizons = ParseHorizons(args.horizon, "--horizon");
  options.prediction.initial_window = args.prediction_window;
  options.prediction.inputs = options.fit.identification.inputs;

  std::vector<PredictionTrial> trials;
  for (const std::string& f : args.trials) trials.push_back({f, ReadTrajectoryCsv(f)});
  CrossValidationResult result;
  RunCrossValidation(db, ship.id, set.name, trials, options, &result);
  WriteFileAtomically(args.cv_report, ToJson(result).Dump());
  std::printf("%s", result.Table().c_str());
  std::printf("-> %s\n", args.cv_report.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
