#include "commands/validate.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "commands/metric_names.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/trials/trajectory.h"
#include "shipfit/workflows/validation.h"

namespace shipfit::tools {

namespace {

// A table cell; "-" for an absent (NaN) value.
std::string Cell(double v, const char* format) {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();

// The requested characteristics, else the manoeuvre's defaults, else every metric both records
// define. @throws InputError naming a metric the manoeuvre does not define.
// The table of Table 4 of the second source paper, with E, U_SN, U_V and the comparison.
std::string Table(const ValidationSummary& summary) {
  std::string table;
  char line[400];
  std::snprintf(line, sizeof(line), "  %-28s %14s %14s %9s %12s %12s %12s %10s\n", "characteristic", "predicted S",
                "measured D", "error %", "E = D - S", "U_SN", "U_V", "validated");
  table += line;
  for (const ValidationRow& r : summary.rows) {
    std::snprintf(line, sizeof(line), "  %-28s %14s %14s %9s %12s %12s %12s %10s\n", r.metric.c_str(),
                  Cell(r.predicted.value_or(kAbsent), "%.6g").c_str(),
                  Cell(r.measured.value_or(kAbsent), "%.6g").c_str(),
                  Cell(r.error_percent.value_or(kAbsent), "%+.2f").c_str(),
                  Cell(r.e.value_or(kAbsent), "%+.5g").c_str(),
                  Cell(r.u_sn.value_or(kAbsent), "%.5g").c_str(), Cell(r.u_v.value_or(kAbsent), "%.5g").c_str(),
                  r.validated ? (*r.validated ? "yes" : "no") : "-");
    table += line;
  }
  return table;
}

}  // namespace

void RegisterValidate(CLI::App* cmd, ValidateArgs* args) {
  RegisterInputOptions(cmd, &args->inputs);
  RegisterShipOptions(cmd, args);
  RegisterTrialOption(cmd, &args->trial);
  cmd->add_option("--manoeuvre", args->manoeuvre, "The trial's manoeuvre: turn:35 | zigzag:10/10 | ...")
      ->required();
  cmd->add_option("--uncertainty", args->uncertainty,
                  "UQ.json of `shipfit uncertainty` ({\"metrics\": {name: {mean, std, q025, q975}}}); "
                  "U_SN = 2 std")
      ->check(CLI::ExistingFile);
  cmd->add_option("--metrics", args->metrics,
                  "Comma-separated characteristics (default: advance, transfer, T90, T180, tactical "
                  "diameter for a turn; overshoots, initial turning time, period for a zigzag)");
  cmd->add_option("--data-uncertainty-percent", args->data_uncertainty_percent,
                  "U_D, the trial data's uncertainty, as a percentage of |D| (default 0: not known)")
      ->capture_default_str();
  RegisterIntegratorOptions(cmd, args);
  RegisterSummaryOption(cmd, args, "JSON to write ({\"rows\": [...]})");
  cmd->footer(
      "Example:\n  shipfit validate --ship coefficients/mariner.xml --trial trials/mariner/turn35.csv "
      "--manoeuvre turn:35 --uncertainty uq.json --summary validate.json\n"
      "error % = (S - D)/D * 100, E = D - S, validated when |E| <= U_V. Definitions: docs/verification.md.");
}

int RunValidate(const ValidateArgs& args) {
  CheckOutputs({args.ship, args.trial, args.uncertainty, RudderTableOf(args.manoeuvre)},
               {{"--summary", args.summary}});
  if (!(args.data_uncertainty_percent >= 0) || !std::isfinite(args.data_uncertainty_percent)) {
    throw InputError("--data-uncertainty-percent must be a non-negative number");
  }
  const std::vector<std::string> requested = ParseNameList(args.metrics, "--metrics");
  const Trajectory trial = ReadTrajectoryCsv(args.trial);
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse(args.manoeuvre);
  const LoadedShip loaded = LoadShip(args.ship, args.set, args.drift_correction);
  const Ship& ship = *loaded.ship;
  const CoefficientSet& set = *loaded.set;
  const Model& model = *loaded.model;
  CheckRudderLimit(spec, loaded);
  TrialValidationOptions options;
  options.simulation.inputs = ParseInputOptions(args.inputs);
  options.simulation.integrator.type = IntegratorType::kDormandPrince;
  options.simulation.integrator.tolerance = args.tolerance;
  options.metrics = requested;
  if (!args.uncertainty.empty()) {
    options.uncertainty_std = ReadUncertaintyStd(args.uncertainty, ship.id, set.name, spec.text);
  }
  options.data_uncertainty_percent = args.data_uncertainty_percent;
  options.trial = args.trial;
  options.uncertainty_file = args.uncertainty;
  options.source = loaded.file;
  ValidationSummary summary;
  RunValidation(ship, set, model, trial, spec, options, &summary);
  if (!args.summary.empty()) WriteFileAtomically(args.summary, summary.document.Dump() + "\n");

  std::printf("%s: %s, %s against %s\n", ship.name.empty() ? ship.id.c_str() : ship.name.c_str(), set.name.c_str(),
              spec.Describe().c_str(), args.trial.c_str());
  std::printf("U0 = %.4f m/s (%s), L = %.2f m; error %% = (S - D)/D * 100, E = D - S\n", summary.u0,
              summary.u0_source.c_str(), summary.length);
  std::printf("%s", Table(summary).c_str());
  if (args.uncertainty.empty()) {
    std::printf("  no --uncertainty: E is given, U_V and the validation comparison are not\n");
  } else {
    std::printf("  U_SN = %.0f std from %s, U_D = %s %% of |D|: %d of %d compared characteristics validated "
                "(|E| <= U_V)\n",
                ValidationOptions().coverage_factor, args.uncertainty.c_str(),
                FormatDouble(args.data_uncertainty_percent).c_str(), summary.validated, summary.compared);
  }
  if (!args.summary.empty()) std::printf("wrote %s\n", args.summary.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
