#include "commands/uncertainty.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/analysis/uncertainty.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/workflows/analysis.h"

namespace shipfit::tools {

void RegisterUncertainty(CLI::App* cmd, UncertaintyArgs* args) {
  RegisterInputOptions(cmd, &args->inputs);
  RegisterShipOptions(cmd, args);
  cmd->add_option("--manoeuvre", args->manoeuvre, "turn:35 | zigzag:10/10 | pullout:35 | ... (run until complete)")
      ->required();
  cmd->add_option("--from-fit", args->from_fit,
                  "FIT.json of 'shipfit fit --report': fitted values and their covariance (std_error, correlation)");
  cmd->add_option("--sigma", args->sigma, "Independent relative sigma REL: sigma = REL * |value| (e.g. 0.05)");
  cmd->add_option("--coefficients", args->coefficients, "With --sigma: NAME,NAME,... or all (default: all)");
  cmd->add_option("--metrics", args->metrics,
                  "NAME,NAME,... of the characteristics JSON, arrays as key_N (default: every characteristic)");
  OptionBinder<UncertaintyOptions> uncertainty(cmd);
  uncertainty.Bind("--samples", &args->samples, "samples", "Number of Monte-Carlo samples N in [2, 1e6]",
                   [](int n, UncertaintyOptions* o) { o->samples = n; })
      ->required();
  cmd->add_option("--seed", args->seed, "Seed of the std::mt19937_64 generator (default 1)");
  RegisterThreadsOption(&uncertainty, args);
  RegisterIntegratorOptions(cmd, args);
  RegisterSummaryOption(cmd, args, "UQ.json: per-characteristic mean, std, 2.5 % and 97.5 % quantiles");
  cmd->footer(
      "Example:\n  shipfit uncertainty --ship coefficients/mariner.xml --manoeuvre turn:35 --sigma 0.05 "
      "--samples 1000 --seed 7 --threads 2 --summary uq.json\n  shipfit uncertainty --ship tuned.xml "
      "--manoeuvre zigzag:10/10 --from-fit fit.json --samples 500 --summary uq_fit.json");
}

int RunUncertainty(const UncertaintyArgs& args) {
  CheckOutputs({args.ship, args.from_fit, RudderTableOf(args.manoeuvre)}, {{"--summary", args.summary}});
  // Cheap checks first.
  const bool from_fit = !args.from_fit.empty();
  const bool from_sigma = !Trim(args.sigma).empty();
  if (from_fit && from_sigma) throw InputError("give either --from-fit FIT.json or --sigma REL, not both");
  if (!from_fit && !from_sigma) throw InputError("give --from-fit FIT.json or --sigma REL");
  double relative_sigma = 0.0;
  if (from_sigma && (!ParseDouble(args.sigma, &relative_sigma) || !(relative_sigma > 0 && relative_sigma <= 1))) {
    throw InputError("--sigma: '" + args.sigma + "' is not a relative sigma in (0, 1]");
  }
  if (from_fit && !NamesOrAll(args.coefficients).empty()) {
    throw InputError("--coefficients applies to --sigma only: with --from-fit the fitted coefficients vary");
  }
  UncertaintyOptions options;
  options.samples = args.samples;
  options.seed = args.seed;
  options.threads = args.threads;
  options.metrics = NamesOrAll(args.metrics);
  options.simulation.integrator.tolerance = args.tolerance;
  options.simulation.inputs = ParseInputOptions(args.inputs);

  const LoadedShip loaded = LoadShip(args.ship, args.set, args.drift_correction);
  const Ship& ship = *loaded.ship;
  const CoefficientSet& set = *loaded.set;
  const Model& model = *loaded.model;
  const ManoeuvreSpec manoeuvre = ManoeuvreSpec::Parse(args.manoeuvre);
  CheckRudderLimit(manoeuvre, loaded);

  CoefficientDistribution distribution;
  if (from_fit) {
    distribution = DistributionFromFit(model, ship, set, Json::Parse(ReadFile(args.from_fit), args.from_fit), args.from_fit);
  } else {
    const std::vector<std::string> names = NamesOrAll(args.coefficients);
    for (const std::string& name : names) {
      if (set.Find(name) == nullptr) {
        throw InputError("--coefficients: '" + name + "' is not in set '" + set.name + "' of ship '" + ship.id +
                         "' (" + loaded.file + ")" + UnknownNameHint(name, set.Names(), "the set has"));
      }
    }
    distribution = RelativeSigmaDistribution(model, relative_sigma, names);
  }

  UncertaintySummary summary;
  PropagateUncertainty(model, manoeuvre, distribution, options, &summary);

  // ---- UQ.json ------------------------------------------------------------------------------
  UncertaintyDocumentOptions document;
  document.command = CommandLine();
  if (from_fit) document.from_fit = args.from_fit;
  else document.sigma = relative_sigma;
  const Json report = UncertaintyDocument(model, ship, set, manoeuvre, distribution, options, summary, document);
  if (!args.summary.empty()) WriteFileAtomically(args.summary, report.Dump());

  std::printf("%s: %s, %s\n", ship.name.empty() ? ship.id.c_str() : ship.name.c_str(), set.name.c_str(),
              manoeuvre.Describe().c_str());
  std::printf("%s", summary.BriefReport().c_str());
  std::printf("%s", summary.Table().c_str());
  if (!args.summary.empty()) std::printf("wrote %s\n", args.summary.c_str());
  if (!summary.IsUsable()) {
    std::fprintf(stderr, "shipfit uncertainty: fewer than 2 of %d samples succeeded: no statistics\n", summary.samples);
    return 3;
  }
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
