#include "commands/simulate.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/workflows/simulation.h"

namespace shipfit::tools {

void RegisterSimulate(CLI::App* cmd, SimulateArgs* args) {
  RegisterShipOptions(cmd, args);
  cmd->add_option("--manoeuvre", args->manoeuvre,
                  "turn:35 | turn:-35 | zigzag:10/10 | zigzag:-20/20 | pullout:35 | spiral | stop:-8/5 | "
                  "rudder:FILE.csv")
      ->required();
  OptionBinder<SimulationConfig> simulation(cmd);
  simulation.Bind("--speed", &args->speed, "approach_speed", "Approach speed U0 in m/s, in [0, 100] (default 0: the ship's U0)",
                  [](double v, SimulationConfig* c) { c->approach_speed = v; });
  simulation.Bind("--duration", &args->duration, "duration",
                  "Duration in s, at most 1e5; 0 = until the manoeuvre is complete (the default; a rudder "
                  "table's last time)",
                  [](double v, SimulationConfig* c) { c->duration = v; });
  IntegratorFlags integrator;
  integrator.integrator = true;
  integrator.tolerance_help = "Relative tolerance of the adaptive integrators (cashkarp, dopri)";
  RegisterIntegratorOptions(cmd, args, integrator);
  simulation.Bind("--sample", &args->sample, "sample",
                  "Output sample interval in s, in [1e-3, 60]; at most 1e7 samples (duration / sample)",
                  [](double v, SimulationConfig* c) { c->sample = v; });
  cmd->add_flag("--neutral-rudder", args->neutral_rudder,
                "Start from the neutral rudder angle that keeps the approach straight (sets with Y0, N0); "
                "rudder orders are then relative to it");
  cmd->add_option("--initial", args->initial,
                  "Start from this state instead of the steady approach: u=M/S,v=M/S,r=DEG/S[,psi=DEG,delta=DEG] "
                  "(body velocities of midship; omitted: u = the approach speed, the rest 0; u may be 0 or negative "
                  "with mmg-harbour sets)");
  RegisterOutOption(cmd, args, "Run CSV to write (t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,delta_deg,...)",
                    /*required=*/true);
  RegisterSummaryOption(cmd, args, "Characteristics JSON to write");
  RegisterInputOptions(cmd, &args->inputs);
  cmd->add_option("--noise", args->noise,
                  "Write a synthetic trial: Gaussian noise of these sigmas, e.g. x=1,y=1,psi=0.1,u=0.02,v=0.02,r=0.01,"
                  "delta=0.1 (m, deg, m/s, deg/s); the extra columns are left out");
  cmd->add_option("--seed", args->seed, "Random seed of --noise");
  cmd->footer(
      "Example:\n  shipfit simulate --ship coefficients/mariner.xml --manoeuvre turn:35 --out turn35.csv "
      "--summary turn35.json\n  shipfit simulate --ship coefficients/mariner.xml#mariner --set chislett1965-linear "
      "--manoeuvre zigzag:10/10 --integrator rk4 --step 0.05 --out zz.csv");
}

namespace {

// "u=0.2,v=0,r=1.5[,psi=10,delta=0]" (m/s, m/s, deg/s, deg, deg) -> the state (u, v, r, x0, y0, psi, delta).
ModelState<double> ParseInitialState(const std::string& text, double approach_speed) {
  ModelState<double> x = ModelState<double>::Zero();
  x[kU] = approach_speed;
  for (const std::string& item : Split(text, ',')) {
    const auto eq = item.find('=');
    double value = 0.0;
    const std::string key = eq == std::string::npos ? "" : Trim(item.substr(0, eq));
    if (eq == std::string::npos || !ParseDecimal(Trim(item.substr(eq + 1)), &value)) {
      throw InputError("--initial '" + text + "': expected KEY=NUMBER items, e.g. u=0.2,v=0,r=1.5");
    }
    if (key == "u" || key == "v") {
      if (!(std::abs(value) <= 100.0)) throw InputError("--initial " + key + "=" + FormatDouble(value) + ": |" + key + "| must be at most 100 m/s");
      x[key == "u" ? kU : kV] = value;
    } else if (key == "r") {
      if (!(std::abs(value) <= 360.0)) throw InputError("--initial r=" + FormatDouble(value) + ": |r| must be at most 360 deg/s");
      x[kR] = DegToRad(value);
    } else if (key == "psi") {
      if (!(std::abs(value) <= 3600.0)) throw InputError("--initial psi=" + FormatDouble(value) + ": |psi| must be at most 3600 deg");
      x[kPsi] = DegToRad(value);
    } else if (key == "delta") {
      if (!(std::abs(value) <= 90.0)) throw InputError("--initial delta=" + FormatDouble(value) + ": |delta| must be at most 90 deg");
      x[kDelta] = DegToRad(value);
    } else {
      throw InputError("--initial: unknown key '" + key + "' (expected u, v, r, psi, delta)");
    }
  }
  return x;
}

}  // namespace

int RunSimulate(const SimulateArgs& args) {
  // Before any work: no output over an input (the database, a rudder table), every folder writable.
  CheckOutputs({args.ship, RudderTableOf(args.manoeuvre)}, {{"--out", args.out}, {"--summary", args.summary}});
  const LoadedShip loaded = LoadShip(args.ship, args.set, args.drift_correction);
  const Ship& ship = *loaded.ship;
  const CoefficientSet& set = *loaded.set;
  const ManoeuvreSpec manoeuvre = ManoeuvreSpec::Parse(args.manoeuvre);
  CheckRudderLimit(manoeuvre, loaded);

  ManoeuvreRunOptions options;
  SimulationConfig& config = options.simulation;
  EnumFromString(kIntegratorTypeTable, args.integrator, &config.integrator.type);
  config.integrator.tolerance = args.tolerance;
  config.integrator.step = args.step;
  config.approach_speed = args.speed;
  config.duration = args.duration;
  config.sample = args.sample;
  config.neutral_rudder = args.neutral_rudder;
  config.inputs = ParseInputOptions(args.inputs);
  if (!args.initial.empty()) {
    if (args.neutral_rudder) throw InputError("--initial and --neutral-rudder exclude each other");
    config.initial_state = ParseInitialState(args.initial, args.speed > 0 ? args.speed : loaded.model->design_speed());
  }
  options.source = loaded.file;
  options.command = CommandLine();
  options.noise = args.noise;
  options.seed = args.seed;
  ManoeuvreRunResult result;
  RunManoeuvre(ship, set, *loaded.model, manoeuvre, options, &result);
  const SimulationStatus& status = result.status;

  // All outputs are prepared before anything is written; each file is written atomically.
  WriteFileAtomically(args.out, TrajectoryToCsv(result.run));
  if (!args.summary.empty()) WriteFileAtomically(args.summary, result.summary.Dump());
  std::printf("%s: %s, %s\n", ship.name.empty() ? ship.id.c_str() : ship.name.c_str(), set.name.c_str(),
              manoeuvre.Describe().c_str());
  std::printf("U0 = %.4f m/s, L = %.2f m, %ld steps (%s), %zu samples -> %s\n", status.approach_speed,
              loaded.model->length(), status.statistics.steps, args.integrator.c_str(), result.run.size(),
              args.out.c_str());
  if (status.revolutions != 0.0) std::printf("revolutions: %s\n", result.revolutions.c_str());
  if (!status.message.empty()) std::printf("note: %s\n", status.message.c_str());
  for (const std::string& n : status.notes) std::printf("note: %s\n", n.c_str());
  std::printf("%s", result.characteristics_text.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
