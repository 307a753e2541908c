#include "shipfit/workflows/simulation.h"

#include <array>
#include <random>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/integrators/tableau.h"
#include "shipfit/version.h"

namespace shipfit {

void AddMeasurementNoise(const std::string& spec, unsigned seed, Trajectory* run) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::array<double, kNumChannels> sigma{};
  for (const std::string& item : Split(spec, ',')) {
    const auto eq = item.find('=');
    double value = 0.0;
    if (eq == std::string::npos || !ParseDouble(item.substr(eq + 1), &value) || value < 0) {
      throw InputError("--noise: '" + item + "' is not CHANNEL=SIGMA");
    }
    const std::string name = Trim(item.substr(0, eq));
    bool known = false;
    for (const auto& info : ChannelTable()) {
      const std::string column = info.column;
      if (column.substr(0, column.find('_')) == name) {
        sigma[static_cast<int>(info.channel)] = value * info.to_si;
        known = true;
      }
    }
    if (!known) throw InputError("--noise: unknown channel '" + name + "' (x, y, psi, u, v, r or delta)");
  }
  for (const auto& info : ChannelTable()) {
    const int c = static_cast<int>(info.channel);
    for (double& v : run->data[c]) v += sigma[c] * normal(rng);
  }
  run->extra.clear();
}

namespace {

std::string Prefixed(const std::string& source, const std::string& message) {
  return source.empty() ? message : source + ": " + message;
}

// The run file's provenance comments, in the order `shipfit simulate` has always written them.
std::vector<std::string> RunComments(const Ship& ship, const CoefficientSet& set, const Model& model,
                                     const ManoeuvreSpec& spec, const ManoeuvreRunOptions& options,
                                     const ManoeuvreRunResult& result) {
  const SimulationConfig& config = options.simulation;
  const SimulationStatus& status = result.status;
  std::string execute_times;
  for (double t : status.execute_times) execute_times += (execute_times.empty() ? "" : " ") + FormatDouble(t);
  std::vector<std::string> comments = {
      options.tool + " " + std::string(SHIPFIT_VERSION_STRING) + " simulate",
      "ship: " + ship.id,
      "set: " + set.name,
      "model: " + model.description(),
      "manoeuvre: " + spec.text,
      "U0_mps: " + FormatDouble(status.approach_speed),
      "L_m: " + FormatDouble(model.length()),
      "integrator: " + result.integrator +
          (config.integrator.type == IntegratorType::kRk4 ? " step " + FormatDouble(config.integrator.step) + " s"
                                                          : " tolerance " + FormatDouble(config.integrator.tolerance)),
      "drift_correction: " + std::string(model.options().drift_correction ? "on" : "off"),
      "neutral_rudder_deg: " + FormatDouble(RadToDeg(status.neutral_rudder)),
      "revolutions: " + result.revolutions,
      "execute_times_s: " + execute_times,
      "rudder: delta_deg positive = starboard",
  };
  if (!options.command.empty()) comments.push_back("command: " + options.command);
  if (!status.message.empty()) comments.push_back("note: " + status.message);
  return comments;
}

}  // namespace

void RunManoeuvre(const Ship& ship, const CoefficientSet& set, const Model& model, const ManoeuvreSpec& spec,
                  const ManoeuvreRunOptions& options, ManoeuvreRunResult* result) {
  *result = ManoeuvreRunResult();
  const std::string where = options.source.empty() ? "(ship '" + ship.id + "')"
                                                   : "(" + options.source + ", ship '" + ship.id + "')";
  CheckRudderOrders(spec, model, where);
  const SimulationConfig& config = options.simulation;
  std::string why;
  if (!config.IsValid(&why)) throw InputError(why);
  result->integrator = EnumToString(kIntegratorTypeTable, config.integrator.type);

  try {
    result->status = Simulate(model, spec, config, &result->run);
  } catch (const InputError& e) {
    throw InputError(Prefixed(options.source, e.what()));
  }
  const SimulationStatus& status = result->status;
  if (!status.ok()) {
    if (options.allow_failure) return;
    throw InputError(Prefixed(options.source, "ship '" + ship.id + "', set '" + set.name + "': " + status.message));
  }
  const double u0 = status.approach_speed;
  if (spec.type == ManoeuvreType::kStop) {
    // The stopping order drives the revolutions: from the approach's (given, or self-propelled) to the order.
    InputSchedule approach = config.inputs;
    if (!approach.n.given) approach.SetSelfPropelled();
    result->revolutions = approach.DescribeRevolutions(status.revolutions) + ", then ordered to " +
                          FormatDouble(spec.stop_revolutions) + " rps in " + FormatDouble(spec.stop_ramp_s) + " s";
  } else {
    result->revolutions = config.inputs.DescribeRevolutions(status.revolutions);
  }
  result->run.comments = RunComments(ship, set, model, spec, options, *result);
  result->characteristics =
      ComputeCharacteristics(result->run, spec, model.length(), u0, &result->characteristics_text);
  if (!options.noise.empty()) {
    AddMeasurementNoise(options.noise, options.seed, &result->run);
    result->run.comments.push_back("SYNTHETIC TRIAL: simulated by shipfit, noise " + options.noise + ", seed " +
                                   std::to_string(options.seed));
  }

  Json& summary = result->summary;
  summary = ToJson(result->characteristics);
  summary.Set("ship", ship.id).Set("set", set.name).Set("manoeuvre", spec.text).Set("U0_mps", u0);
  summary.Set("integrator", result->integrator)
      .Set("integrator_steps", static_cast<double>(status.statistics.steps));
  summary.Set("status", status.reason == SimulationStatus::kManoeuvreComplete ? "complete" : "end_time");
  summary.Set("model_family", model.family().name);
  summary.Set("rpm_rps", status.revolutions != 0.0 ? Json(status.revolutions) : Json());
}

}  // namespace shipfit
