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

#include <string>
#include <vector>

#include "shipfit/integrators/integrator.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/models/abkowitz_model.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

struct SimulationConfig {
  IntegratorOptions integrator;
  double approach_speed = 0.0;  // [m/s]; 0 = the ship's U0
  double duration = 0.0;        // [s]; 0 = until the manoeuvre is complete
  double sample = 1.0;          // [s] output interval
  double max_duration = 20000.0;// [s] cap when the manoeuvre never completes
  bool extra_channels = true;   // delta_c, delta_eff, beta, beta_rudder, U columns
  bool store = true;            // false: only the status and event times (benchmarks)
  bool IsValid(std::string* why) const;
};

struct SimulationStatus {
  enum Reason { kManoeuvreComplete, kReachedEndTime, kDiverged, kIntegratorFailed };
  Reason reason = kReachedEndTime;
  double time = 0.0;
  std::string message;
  std::vector<double> execute_times;  // rudder orders given (s)
  IntegratorStatistics statistics;
  bool ok() const { return reason == kManoeuvreComplete || reason == kReachedEndTime; }
};

// The model's parameters are used unless `parameters` is given (same length, shipfit convention).
SimulationStatus Simulate(const AbkowitzModel& model, const ManoeuvreSpec& manoeuvre,
                          const SimulationConfig& config, Trajectory* out,
                          const std::vector<double>* parameters = nullptr);

}  // namespace shipfit

#endif  // SHIPFIT_MANOEUVRES_SIMULATE_H_
