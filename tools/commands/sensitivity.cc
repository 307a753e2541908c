#include "commands/sensitivity.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/analysis/sensitivity.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/workflows/analysis.h"

namespace shipfit::tools {

void RegisterSensitivity(CLI::App* cmd, SensitivityArgs* args) {
  RegisterInputOptions(cmd, &args->inputs);
  RegisterShipOptions(cmd, args);
  cmd->add_option("--manoeuvre", args->manoeuvre, "turn:35 | zigzag:10/10 | pullout:35 | ... (run until complete)")
      ->required();
  cmd->add_option("--coefficients", args->coefficients, "NAME,NAME,... or all (default: all)");
  cmd->add_option("--metrics", args->metrics,
                  "NAME,NAME,... of the characteristics JSON, arrays as key_N (e.g. tactical_diameter_m,t90_s,"
                  "overshoots_deg_1; default: every characteristic)");
  OptionBinder<SensitivityOptions> sensitivity(cmd);
  sensitivity.Bind("--relative-step", &args->relative_step, "relative_step",
                   "Central-difference step as a fraction of each coefficient, in (0, 0.05] (default 1e-3)",
                   [](double v, SensitivityOptions* o) { o->relative_step = v; });
  RegisterIntegratorOptions(cmd, args);
  RegisterThreadsOption(&sensitivity, args);
  cmd->add_option("--top", args->top, "Coefficients shown per metric on stdout, 0 = all (default 10)");
  RegisterOutOption(cmd, args, "SENS.csv: coefficient,metric,value,elasticity,minus10,plus10,rank", false);
  RegisterSummaryOption(cmd, args, "SENS.json: elasticities, tornado values, base characteristics");
  cmd->footer(
      "Example:\n  shipfit sensitivity --ship coefficients/mariner.xml --manoeuvre turn:35 "
      "--coefficients Yv,Yr,Nv,Nr,Yd,Nd --metrics advance_m,tactical_diameter_m,t90_s --out sens.csv "
      "--summary sens.json\n  shipfit sensitivity --ship coefficients/mariner.xml --manoeuvre zigzag:10/10 "
      "--threads 2 --top 5");
}

int RunSensitivity(const SensitivityArgs& args) {
  CheckOutputs({args.ship, RudderTableOf(args.manoeuvre)}, {{"--out", args.out}, {"--summary", args.summary}});
  const LoadedShip loaded = LoadShip(args.ship, args.set, args.drift_correction);
  const Ship& ship = *loaded.ship;
  const CoefficientSet& set = *loaded.set;
  const Model& model = *loaded.model;
  const ManoeuvreSpec manoeuvre = ManoeuvreSpec::Parse(args.manoeuvre);
  CheckRudderLimit(manoeuvre, loaded);
  if (args.top < 0) throw InputError("--top must not be negative");

  SensitivityOptions options;
  options.coefficients = NamesOrAll(args.coefficients);
  for (const std::string& name : options.coefficients) {
    if (set.Find(name) == nullptr) {
      throw InputError("--coefficients: '" + name + "' is not in set '" + set.name + "' of ship '" + ship.id + "' (" +
                       loaded.file + ")" + UnknownNameHint(name, set.Names(), "the set has"));
    }
  }
  options.metrics = NamesOrAll(args.metrics);
  options.relative_step = args.relative_step;
  options.simulation.integrator.tolerance = args.tolerance;
  options.simulation.inputs = ParseInputOptions(args.inputs);
  options.threads = args.threads;
  SensitivitySummary summary;
  ComputeSensitivity(model, manoeuvre, options, &summary);

  // ---- outputs, all prepared before anything is written --------------------------------------
  const std::string csv = SensitivityCsv(summary);
  const Json report = SensitivityDocument(ship, set, manoeuvre, options, summary, CommandLine());

  if (!args.out.empty()) WriteFileAtomically(args.out, csv);
  if (!args.summary.empty()) WriteFileAtomically(args.summary, report.Dump());

  std::printf("%s: %s, %s\n", ship.name.empty() ? ship.id.c_str() : ship.name.c_str(), set.name.c_str(),
              manoeuvre.Describe().c_str());
  std::printf("%s", summary.BriefReport().c_str());
  std::printf("elasticity = (d metric / d coefficient) * coefficient / metric; tornado = metric at -10 %% / +10 %% "
              "of the coefficient\n");
  std::printf("%s", summary.Table(args.top).c_str());
  if (!args.out.empty()) std::printf("wrote %s\n", args.out.c_str());
  if (!args.summary.empty()) std::printf("wrote %s\n", args.summary.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
