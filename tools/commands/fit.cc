#include "commands/fit.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/coefficients/schema.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/identification/identify.h"
#include "shipfit/workflows/fit.h"

namespace shipfit::tools {

void RegisterFitSetupOptions(CLI::App* cmd, FitArgs* args) {
  ShipOptions ship;
  ship.set_help = "Coefficient set to start from (default: the ship's first set)";
  ship.drift_correction = false;
  RegisterShipOptions(cmd, args, ship);
  TrialOptions trial;
  trial.help = "Trial CSV (repeat for several trials)";
  trial.must_exist = false;  // a missing trial is the reader's InputError, naming the file
  RegisterTrialOption(cmd, &args->trials, trial);
  cmd->add_option("--free", args->free,
                  "Coefficients to fit: NAME,NAME,... | linear | nonlinear | missing (not published; their "
                  "estimates become priors: sigma = std_error, else --prior-sigma, else 30 %) | auto[:NAME,...] "
                  "(the identifiable subset of the candidates, default every non-zero coefficient: ranked by "
                  "scaled sensitivity, ordered by pivoted QR, kept while the collinearity index <= --collinearity)")
      ->required();
  cmd->add_option("--collinearity", args->collinearity,
                  "--free auto: the largest collinearity index of the chosen subset (default 15)")
      ->check(NumberRange(1.0, 1e6, false, ""));
  cmd->add_flag("--explain", args->explain, "--free auto: print the sensitivity ranking, the index per subset size "
                                             "and the chosen set");
  cmd->add_option("--fixed", args->fixed, "Coefficients to keep fixed (removed from --free)");
  cmd->add_option("--bound", args->bounds,
                  "NAME=LO:HI in the set's own convention (repeatable); narrows the coefficient's physical range");
  cmd->add_flag("--no-default-bounds", args->no_default_bounds,
                "Do not bound the free coefficients by their physical ranges (Yv <= 0, 0 <= wP0 < 1, ...; "
                "docs/identification.md, \"Fitting real records\")");
  auto* ps = cmd->add_option("--prior-sigma", args->prior_sigma,
                             "Gaussian prior on every free coefficient: sigma = REL * |start value| (REL > 0)");
  ps->check(NumberRange(0.0, 1e6, /*open_low=*/true));
  cmd->add_option("--prior", args->priors, "NAME=SIGMA: Gaussian prior around the start value (repeatable)")
      ->excludes(ps);
  cmd->add_option("--loss", args->loss, "none | huber:S | cauchy:S (per residual block)");
  cmd->add_option("--shooting", args->shooting,
                  "single | multiple:SEGMENT_S (1 <= SEGMENT_S <= 1e4) | auto (default: multiple shooting with 60 s "
                  "segments for runs longer than 90 s, then a single-shooting polish)");
  cmd->add_option("--sigma", args->sigma,
                  "Measurement sigmas, e.g. psi=0.1,x=1,y=1,u=0.02,v=0.02,r=0.01 (deg, m, m/s, deg/s)");
  cmd->add_option("--start", args->start, "database | regression (equation-error start from the trials)")
      ->check(CLI::IsMember({"database", "regression"}));
  // The numbers of IdentificationOptions: its IsValid() is their check (commands/option_binding.h).
  OptionBinder<IdentificationOptions> identification(cmd);
  using Id = IdentificationOptions;
  identification.Bind("--max-iterations", &args->max_iterations, "max_iterations",
                      "Solver iterations per stage, in [1, 10000]", [](int n, Id* o) { o->max_iterations = n; })
      ->capture_default_str();
  ThreadsOptions threads;
  threads.what = "Threads for the Jacobian evaluation";
  threads.range = "[1, 256] (default: all cores)";
  threads.note = "1 gives the same last digits on every machine";
  RegisterThreadsOption(&identification, args, threads);
  cmd->add_flag("--quiet", args->quiet, "No per-iteration progress on stderr");
  RegisterInputOptions(cmd, &args->inputs);
  cmd->add_option("--initial-state", args->initial_state,
                  "estimated (free, anchored to the first sample: clean synthetic trials) | measured (the first "
                  "samples averaged over --initial-window, held fixed: real trials) | prior (estimated with the "
                  "tight prior --initial-sigma around that average)")
      ->check(CLI::IsMember(EnumNames(kInitialStateModeTable)));
  identification.Bind("--initial-window", &args->initial_window, "initial_window",
                      "Averaging window of the measured initial state in s, in (0, 600]",
                      [](double v, Id* o) { o->initial_window = v; });
  cmd->add_option("--initial-sigma", args->initial_sigma,
                  "Prior sigmas of --initial-state prior, e.g. u=0.01,v=0.01,r=0.05,psi=0.5,x=0.1,y=0.1 (m/s, deg/s, "
                  "deg, m)");
  identification.Bind("--step", &args->step, "max_step",
                      "Largest integration step inside the fit in s, in (0, 60] (RK4 sub-steps between samples; for "
                      "1 Hz or uneven samples of a small model)",
                      [](double v, Id* o) { o->max_step = v; });
  identification.Bind("--reference-speed", &args->reference_speed, "reference_speed",
                      "Approach speed U0 of an Abkowitz expansion for every trial in m/s (default: the particular U0, "
                      "scaled by n / n0 when the ship states n0)",
                      [](double v, Id* o) { SetReferenceSpeed(v, o); });
  identification.Bind("--clusters", &args->clusters, "cluster_length",
                      "Standard errors: the cluster-robust covariance with time blocks of S seconds of each trial as "
                      "clusters (default 10; 0 = only the classic covariance, which takes the residuals as "
                      "independent)",
                      [](double v, Id* o) { o->cluster_length = v; });
  identification.Bind("--continuity", &args->continuity, "continuity_factor",
                      "Multiple shooting: continuity-gap sigma / measurement sigma (default 0 = 0.02 with multiple:S, "
                      "whose result is the answer; 1 under auto, before the polish)",
                      [](double v, Id* o) { o->continuity_factor = v; });
}

void RegisterFit(CLI::App* cmd, FitArgs* args) {
  RegisterFitSetupOptions(cmd, args);
  cmd->add_option("--out", args->out, "Tuned database to write (the whole database, fitted values marked)");
  cmd->add_flag("--in-place", args->in_place, "Rewrite the input database atomically (keeps FILE.bak)");
  cmd->add_flag("--write-anyway", args->write_anyway, "Write the database even if the fit did not converge");
  cmd->add_option("--report", args->report, "FIT.json report to write");
  cmd->footer(
      "Example:\n  shipfit fit --ship coefficients/mariner.xml --trial trials/mariner/turn35.csv "
      "--trial trials/mariner/zigzag20.csv --free Yv,Yr,Nv,Nr,Yd,Nd --out tuned.xml --report fit.json");
}

namespace {

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

}  // namespace

// The identification settings of the command line (their ranges are IsValid()'s, checked once parsed).
IdentificationOptions MakeIdentificationOptions(const FitArgs& args) {
  IdentificationOptions options;
  options.max_iterations = args.max_iterations;
  options.threads = args.threads;
  options.verbose = !args.quiet;
  options.inputs = ParseInputOptions(args.inputs);
  EnumFromString(kInitialStateModeTable, args.initial_state, &options.initial_state);
  options.initial_window = args.initial_window;
  std::string why;
  if (!options.initial_sigma.Parse(args.initial_sigma, &why)) throw InputError("--initial-sigma: " + why);
  options.max_step = args.step;
  SetReferenceSpeed(args.reference_speed, &options);
  options.cluster_length = args.clusters;
  options.continuity_factor = args.continuity;
  return options;
}

FitSetupOptions MakeSetup(const FitArgs& args, const std::string& ship_id, const std::string& file) {
  FitSetupOptions setup;
  setup.free = args.free;
  setup.fixed = args.fixed;
  setup.bounds = args.bounds;
  setup.default_bounds = !args.no_default_bounds;
  setup.collinearity = args.collinearity;
  setup.prior_sigma = args.prior_sigma;
  setup.priors = args.priors;
  setup.loss = args.loss;
  setup.shooting = args.shooting;
  setup.sigma = args.sigma;
  setup.start = args.start;
  setup.where = " of ship '" + ship_id + "' (" + file + ")";
  return setup;
}

namespace {

void PrintSummary(const FitWorkflowResult& result) {
  const IdentificationSummary& summary = result.summary;
  std::printf("%s", summary.BriefReport().c_str());
  const FamilyTraits* family = FindFamily(result.report["model_family"].AsString());
  if (family != nullptr && family->reference_speed) {
    std::printf("approach speed: %s\n", summary.reference_speed.c_str());
  }
  for (const std::string& n : summary.notes) std::printf("note: %s\n", n.c_str());
  std::printf("%-8s %14s %14s %12s %9s\n", "coeff", "start", "fitted", "std_error", "change");
  for (const FittedCoefficient& f : result.fitted) {
    std::printf("%-8s %14.6g %14.6g %12s %8.2f%%%s\n", f.name.c_str(), f.start, f.value,
                f.std_error >= 0 ? Format("%.3g", f.std_error).c_str() : "n/a",
                f.start != 0 ? 100.0 * (f.value - f.start) / f.start : 0.0, f.at_bound ? "  at bound" : "");
  }
  std::printf("condition number of the scaled Jacobian: %.3g\n", summary.condition_number);
  const Json& flagged = result.report["correlation"]["flagged_pairs"];
  for (std::size_t i = 0; i < flagged.size(); ++i) {
    std::printf("warning: |correlation| > 0.95 between %s and %s (%.3f)\n", flagged[i]["a"].AsString().c_str(),
                flagged[i]["b"].AsString().c_str(), flagged[i]["rho"].AsNumber());
  }
  for (const auto& tr : summary.trials) {
    if (tr.diverged) std::printf("%s: the re-simulation DIVERGED: %s\n", tr.file.c_str(), tr.divergence_reason.c_str());
    std::printf("%s: RMS after fit:", tr.file.c_str());
    for (const auto& info : ChannelTable()) {
      const int c = static_cast<int>(info.channel);
      if (tr.rms_after[c] >= 0) std::printf(" %s %.4g", info.column, tr.rms_after[c] / info.to_si);
    }
    std::printf("\n");
  }
}

}  // namespace

int RunFit(const FitArgs& args) {
  if (args.out.empty() && !args.in_place) throw InputError("give --out TUNED.xml or --in-place");
  if (!args.out.empty() && args.in_place) throw InputError("--out and --in-place exclude each other");
  // Before any work: no output over an input (the database, a trial), every folder writable. With
  // --in-place the database is an input only: it is rewritten under the lock below.
  std::vector<std::string> inputs = {args.ship};
  inputs.insert(inputs.end(), args.trials.begin(), args.trials.end());
  CheckOutputs(inputs, {{"--out", args.out}, {"--report", args.report}});
  const ShipReference ref = ParseShipReference(args.ship);
  // --in-place is a read-modify-write: hold the lock from before the read until WriteDatabase has
  // returned, so that a second `fit --in-place` on the file waits and then reads this fit's result
  // (or is refused after the timeout) instead of losing an update.
  std::optional<FileLock> lock;
  if (args.in_place) lock.emplace(ref.file);
  const Database db = ReadDatabase(ref.file);
  const Ship& ship = db.FindShip(ref.id);
  const CoefficientSet& set = ship.FindSet(args.set);

  FitWorkflowOptions options;
  options.setup = MakeSetup(args, ship.id, ref.file);
  // The free set's errors before the trials are read.
  if (IsAutoFree(options.setup.free)) {
    AutoCandidates(set, options.setup.free, options.setup.fixed);
  } else {
    MakeFitConfig(*BuildModel(ship, set, ModelOptions()), set, options.setup);
  }
  options.identification = MakeIdentificationOptions(args);
  ApplyFitSetup(options.setup, &options.identification);
  options.command = CommandLine();
  if (!args.quiet) options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };

  std::vector<Trial> trials;
  for (const std::string& file : args.trials) trials.push_back(PrepareTrial(file, ReadTrajectoryCsv(file)));
  FitWorkflowResult result;
  RunFitWorkflow(db, ship.id, set.name, trials, options, &result);
  if (result.automatic && args.explain) std::printf("%s", result.selection.Explain().c_str());
  PrintSummary(result);

  if (!args.report.empty()) WriteFileAtomically(args.report, result.report.Dump());
  const IdentificationSummary& summary = result.summary;
  if (!summary.converged && !args.write_anyway) {
    std::fprintf(stderr, "shipfit fit: the fit did not converge (%s: %s); the database was not written "
                 "(use --write-anyway to write it)\n",
                 EnumToString(kIdentificationTerminationTable, summary.termination).c_str(), summary.message.c_str());
    return 3;
  }
  const std::string target = args.in_place ? ref.file : args.out;
  WriteDatabase(result.database, target, args.in_place);
  std::printf("wrote %s (%zu fitted coefficients)\n", target.c_str(), summary.coefficients.size());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
