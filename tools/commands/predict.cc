#include "commands/predict.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "commands/output_guard.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/core/text.h"
#include "shipfit/prediction/predict.h"
#include "shipfit/workflows/prediction.h"

namespace shipfit::tools {

void RegisterPredict(CLI::App* cmd, PredictArgs* args) {
  RegisterShipOptions(cmd, args);
  TrialOptions trial;
  trial.help = "Trial CSV(s) to predict";
  RegisterTrialOption(cmd, &args->trials, trial);
  cmd->add_option("--closed-loop", args->closed_loop,
                  "auto: zigzags switch the rudder on the simulated heading; off: replay every recorded rudder")
      ->check(CLI::IsMember(EnumNames(kClosedLoopTable)));
  cmd->add_option("--rudder-replay", args->rudder_replay,
                  "A recorded actual rudder angle (delta_deg): record = the rudder follows it exactly; servo = it is "
                  "the command of the ship's servo (with its lag compensated); auto (default) = record where it "
                  "moves faster than the ship's rudder_rate_max_degps, else servo")
      ->check(CLI::IsMember(EnumNames(kRudderReplayTable)));
  cmd->add_option("--horizon", args->horizon,
                  "Windowed prediction: cut each trial into non-overlapping windows of each horizon (s, e.g. "
                  "10,30,60,90), predict each from its measured first state; PRED.json windows and horizons");
  OptionBinder<PredictionOptions> prediction(cmd);
  prediction.Bind("--initial-window", &args->initial_window, "initial_window",
                  "Seconds of the first samples the measured initial state is estimated from, in [0, 600] (default 1)",
                  [](double v, PredictionOptions* o) { o->initial_window = v; });
  prediction.Bind("--reference-speed", &args->reference_speed, "reference_speed",
                  "Abkowitz reference speed in m/s, in [0, 100] (default 0: the model's U0, or U0 n / n0)",
                  [](double v, PredictionOptions* o) { o->reference_speed = v; });
  RegisterIntegratorOptions(cmd, args);
  RegisterInputOptions(cmd, &args->inputs);
  cmd->add_option("--report", args->report, "PRED.json to write")->required();
  cmd->add_option("--out-dir", args->out_dir, "Existing folder to write each predicted run CSV to (<trial>.pred.csv)");
  cmd->footer(
      "Example:\n  shipfit predict --ship fitted.xml#mariner --trial trials/mariner/zigzag10.csv "
      "--trial trials/mariner/turn35.csv --report PRED.json --out-dir predictions");
}

int RunPredict(const PredictArgs& args) {
  PredictionOptions options;
  EnumFromString(kClosedLoopTable, args.closed_loop, &options.closed_loop);
  EnumFromString(kRudderReplayTable, args.rudder_replay, &options.rudder_replay);
  options.horizons = ParseHorizons(args.horizon, "--horizon");
  options.initial_window = args.initial_window;
  options.reference_speed = args.reference_speed;
  options.integrator.tolerance = args.tolerance;
  options.inputs = ParseInputOptions(args.inputs);

  // Every output is known and checked before any work.
  std::vector<std::string> inputs = {args.ship};
  std::vector<OutputOption> outputs = {{"--report", args.report}};
  std::vector<std::string> csv_paths;
  if (!args.out_dir.empty()) {
    if (!std::filesystem::is_directory(args.out_dir)) {
      throw InputError("--out-dir " + args.out_dir + ": no such folder");
    }
    for (const std::string& t : args.trials) {
      const std::string path =
          (std::filesystem::path(args.out_dir) / (std::filesystem::path(t).stem().string() + ".pred.csv")).string();
      for (const std::string& p : csv_paths) {
        if (p == path) throw InputError("--out-dir: two trials named like " + t + " would write the same " + path);
      }
      csv_paths.push_back(path);
      outputs.push_back({"--out-dir", path});
    }
  }
  for (const std::string& t : args.trials) inputs.push_back(t);
  CheckOutputs(inputs, outputs);

  const LoadedShip loaded = LoadShip(args.ship, args.set, args.drift_correction);
  std::vector<PredictionTrial> trials;
  for (const std::string& t : args.trials) trials.push_back({t, ReadTrajectoryCsv(t)});
  PredictionWorkflowOptions workflow;
  workflow.prediction = options;
  workflow.source = loaded.file;
  workflow.command = CommandLine();
  PredictionWorkflowResult result;
  RunPredictionWorkflow(*loaded.ship, *loaded.set, *loaded.model, trials, workflow, &result);
  const PredictionSummary& summary = result.summary;
  const Json& report = result.report;
  // All outputs prepared; each written atomically.
  std::vector<std::string> csv_texts;
  for (std::size_t k = 0; k < csv_paths.size(); ++k) csv_texts.push_back(TrajectoryToCsv(result.runs[k]));
  WriteFileAtomically(args.report, report.Dump());
  for (std::size_t k = 0; k < csv_paths.size(); ++k) WriteFileAtomically(csv_paths[k], csv_texts[k]);

  std::printf("%s: %s, set %s: %zu trial(s) predicted from their measured initial state\n", loaded.file.c_str(),
              loaded.ship->id.c_str(), loaded.set->name.c_str(), summary.trials.size());
  std::printf("%s", summary.Table().c_str());
  for (const TrialPrediction& t : summary.trials) {
    for (const std::string& n : t.notes) std::printf("note: %s: %s\n", t.file.c_str(), n.c_str());
  }
  std::printf("-> %s\n", args.report.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
