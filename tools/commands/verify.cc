#include "commands/verify.h"

#include <array>
#include <cstdio>
#include <cstdlib>

#include "commands/common.h"
#include "commands/metric_names.h"
#include "commands/output_guard.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/workflows/verification.h"

namespace shipfit::tools {

void RegisterVerify(CLI::App* cmd, VerifyArgs* args) {
  RegisterInputOptions(cmd, &args->inputs);
  RegisterShipOptions(cmd, args);
  cmd->add_option("--manoeuvre", args->manoeuvre, "turn:35 | zigzag:10/10 | pullout:35 | ...")->required();
  cmd->add_option("--steps", args->steps, "Three RK4 steps in s, fine to coarse: H1,H2,H3 with H1 < H2 < H3")
      ->required();
  cmd->add_option("--metrics", args->metrics,
                  "Comma-separated characteristics, e.g. advance_m,tactical_diameter_m (default: every "
                  "characteristic that changes with the step)");
  cmd->add_option("--speed", args->speed, "Approach speed U0 in m/s, in (0, 100] (default: the ship's U0)")
      ->check(NumberRange(0.0, 100.0, /*open_low=*/true, "m/s"));
  cmd->add_option("--sample", args->sample, "Output sample interval of each run in s, in [1e-3, 60]")
      ->check(NumberRange(1e-3, 60.0, false, "s"))
      ->capture_default_str();
  RegisterSummaryOption(cmd, args, "JSON to write (steps, and per metric the convergence study)");
  cmd->footer(
      "Example:\n  shipfit verify --ship coefficients/mariner.xml --manoeuvre turn:35 --steps 0.4,0.8,1.6 "
      "--metrics advance_m,tactical_diameter_m --summary verify.json\nDefinitions: docs/verification.md.");
}

int RunVerify(const VerifyArgs& args) {
  // Everything that can be checked without simulating first.
  CheckOutputs({args.ship, RudderTableOf(args.manoeuvre)}, {{"--summary", args.summary}});
  StepConvergenceOptions options;
  options.steps = ParseConvergenceSteps(args.steps);
  options.metrics = ParseNameList(args.metrics, "--metrics");
  options.approach_speed = args.speed;
  options.sample = args.sample;
  const LoadedShip loaded = LoadShip(args.ship, args.set, args.drift_correction);
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse(args.manoeuvre);
  CheckRudderLimit(spec, loaded);
  options.inputs = ParseInputOptions(args.inputs);

  StepConvergenceResult result;
  RunStepConvergence(*loaded.ship, *loaded.set, *loaded.model, spec, options, &result);
  if (!args.summary.empty()) WriteFileAtomically(args.summary, result.document.Dump() + "\n");
  std::printf("%s", result.report.c_str());
  if (!args.summary.empty()) std::printf("wrote %s\n", args.summary.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
