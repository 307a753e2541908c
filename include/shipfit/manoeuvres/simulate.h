// Simulate(): runs a manoeuvre of a model from a steady straight run at U0 and samples the
// trajectory at exact times from dense output. Rudder command switches are step boundaries;
// heading-triggered switches (zigzag) and completion events are located by root finding on the
// integrator's dense output, then the step is redone to end exactly at the event.
//
//   SimulationConfig config;               // Dormand-Prince, tol 1e-6, sample 1 s
//   Trajectory run;
//   SimulationStatus status = Simulate(model, ManoeuvreSpec::Parse("turn:35"), config, &run);
//   if (status.reason == SimulationStatus::kDiverged) ... status.message, status.time
#ifndef SHIPFIT_MANOEUVRES_SIMULATE_H_
#define SHIPFIT_MANOEUVRES_SIMULATE_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/integrators/integrator.h"
#include "shipfit/manoeuvres/inputs.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/models/model.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// An envelope a run must stay in (prediction of a measured trial, docs/prediction.md): beyond it
// the run stops as diverged, like a breach of the model's DivergenceLimits. 0 = not checked.
struct SimulationEnvelope {
  double max_speed = 0.0;           // [m/s] speed over ground sqrt(u^2 + v^2)
  double max_yaw_rate = 0.0;        // [rad/s] |r|
  double max_heading_change = 0.0;  // [rad] |psi - psi(start)|: beyond it the run is a spin
  std::string basis;                // what the limits come from, for messages ("the record's envelope")
  // Why the state is outside, or "" when inside.
  std::string Check(const ModelState<double>& x, double psi_start) const;
};

struct SimulationConfig {
  IntegratorOptions integrator;
  double approach_speed = 0.0;  // [m/s]; 0 = the model's reference speed (U0, or U0 n / n0)
  // Revolutions, wind, current (docs/environment.md). A rudder table's recorded channels are
  // added to these unless given here.
  InputSchedule inputs;
  double duration = 0.0;        // [s]; 0 = until the manoeuvre is complete
  double sample = 1.0;          // [s] output interval
  double max_duration = 20000.0;// [s] cap when the manoeuvre never completes
  bool extra_channels = true;   // delta_c, delta_eff, beta, beta_rudder, U columns
  bool store = true;            // false: only the status and event times (benchmarks)
  // Start from the neutral rudder angle and sway that keep the approach straight (r = 0) for sets
  // with asymmetry terms (Y0, N0); every rudder order is then given relative to that angle.
  bool neutral_rudder = false;
  // Start from this state (u, v, r, x0, y0, psi, delta) at start_time instead of the approach;
  // the manoeuvre's first order is given at start_time, heading-triggered events (zigzag checks,
  // the end of a turn) count the heading change from this psi, the samples are start_time + k
  // sample and `duration` counts from start_time. Not with neutral_rudder.
  std::optional<ModelState<double>> initial_state;
  double start_time = 0.0;  // [s]
  // Optional envelope checked at every step besides the model's DivergenceLimits.
  std::optional<SimulationEnvelope> envelope;
  // Optional commanded rudder angle [rad] from the time [s] and the state (u, v, r, x0, y0, psi,
  // delta in SI; an autopilot, Python's delta_c(t, state)) in place of the manoeuvre's orders. The
  // manoeuvre still ends the run (its heading events: a turn's 540 deg) unless `duration` is given.
  // The servo acts on it as on any order: clipped to the rudder limit, rate limit and lag through
  // the servo ODE (the closed-form servo needs a piecewise-constant command). Called at every
  // right-hand-side evaluation and sample, on the thread that runs Simulate(); the neutral rudder
  // offset is not added (it returns the absolute angle). An exception it throws ends Simulate().
  std::function<double(double t, const ModelState<double>& x)> rudder_command;
  // A rudder table (rudder:FILE) holds the ACTUAL rudder angle of a record being replayed: the rudder
  // follows it exactly (linear between its samples, clipped to the rudder limit), without the servo's
  // lag and rate limit. Used by prediction when a recorded actual angle moves faster than the ship's
  // servo could (a model-scale record, a simulator's input table; docs/prediction.md).
  bool rudder_as_recorded = false;
  bool IsValid(std::string* why) const;
};

struct SimulationStatus {
  enum Reason { kManoeuvreComplete, kReachedEndTime, kDiverged, kIntegratorFailed };
  Reason reason = kReachedEndTime;
  double time = 0.0;
  std::string message;
  std::vector<double> execute_times;  // rudder orders given (s)
  double neutral_rudder = 0.0;        // [rad] the neutral angle used (config.neutral_rudder)
  double approach_speed = 0.0;        // [m/s] the approach (reference) speed used
  double revolutions = 0.0;           // [1/s] the propeller revolutions at t = 0 (0: none given)
  std::vector<std::string> notes;     // inputs given but not used by the model (reported once)
  IntegratorStatistics statistics;
  bool ok() const { return reason == kManoeuvreComplete || reason == kReachedEndTime; }
};

// The rudder angle delta0 and sway speed v0 for which the straight run at U0 is an equilibrium of
// sway and yaw (dv/dt = dr/dt = 0 at r = 0). False when no angle within the rudder limit does it.
bool FindNeutralRudder(const Model& model, const double* parameters, double approach_speed, double* v0,
                       double* delta0, const InputSample& inputs = InputSample());

// Every rudder order of the manoeuvre within the model's rudder limit. @throws InputError
// "zigzag:50/50: rudder 50 deg exceeds the ship's rudder_max_deg 40 WHERE".
void CheckRudderOrders(const ManoeuvreSpec& manoeuvre, const Model& model, const std::string& where);

// The model's parameters are used unless `parameters` is given (same length, shipfit convention).
// @throws InputError for invalid settings or inputs the model needs and nobody gives.
SimulationStatus Simulate(const Model& model, const ManoeuvreSpec& manoeuvre,
                          const SimulationConfig& config, Trajectory* out,
                          const std::vector<double>* parameters = nullptr);

}  // namespace shipfit

#endif  // SHIPFIT_MANOEUVRES_SIMULATE_H_
