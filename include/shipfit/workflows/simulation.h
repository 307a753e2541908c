// The simulation workflow: what `shipfit simulate`, the study report's runs and shipfit.simulate()
// in Python do beyond Simulate(): the rudder-limit check, the run file's comments (provenance), the
// characteristics and the RUN.json document, and an optional synthetic trial (measurement noise).
//
//   ManoeuvreRunOptions options;
//   options.simulation.integrator.type = IntegratorType::kDopri;
//   options.source = "coefficients/mariner.xml";      // names the database in messages
//   options.command = "shipfit simulate ...";          // the run file's "command:" comment
//   ManoeuvreRunResult result;
//   RunManoeuvre(ship, set, *model, ManoeuvreSpec::Parse("turn:35"), options, &result);
//   WriteFileAtomically("turn35.csv", TrajectoryToCsv(result.run));
//   WriteFileAtomically("turn35.json", result.summary.Dump());   // RUN.json
#ifndef SHIPFIT_WORKFLOWS_SIMULATION_H_
#define SHIPFIT_WORKFLOWS_SIMULATION_H_

#include <string>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

struct ManoeuvreRunOptions {
  SimulationConfig simulation;  // integrator, approach speed, duration, sample, inputs, neutral rudder
  // The database file the ship comes from: messages say "FILE: ship 'ID', set 'NAME': ..." and the
  // rudder-limit error "(FILE, ship 'ID')". "" leaves the file out.
  std::string source;
  // First comment "<tool> <version> simulate"; `command` is the last one ("command: ..."; "" = none).
  std::string tool = "shipfit";
  std::string command;
  // Synthetic trial: Gaussian noise of these sigmas in the CSV's units ("x=1,y=1,psi=0.1,u=0.02,
  // v=0.02,r=0.01,delta=0.1"), added after the characteristics are computed; the extra columns
  // are dropped and a "SYNTHETIC TRIAL" comment is added. "" = none.
  std::string noise;
  unsigned seed = 1;
  // A run that diverges or whose integrator fails: false throws InputError (shipfit simulate);
  // true returns with result->status set and no characteristics (a study reports it).
  bool allow_failure = false;
};

struct ManoeuvreRunResult {
  SimulationStatus status;
  Trajectory run;                    // the samples, with the run file's comments
  ManoeuvreCharacteristics characteristics;  // of the run (before any measurement noise)
  Json summary;                      // RUN.json: characteristics + ship, set, manoeuvre, U0_mps, integrator,
                                     // integrator_steps, status, model_family, rpm_rps
  std::string characteristics_text;  // the readable characteristics block `shipfit simulate` prints
  std::string integrator;            // "dopri" | "cashkarp" | "rk4"
  std::string revolutions;           // the "revolutions:" comment: "n = 11.85 rps (self-propelled)" | "none"
};

// Simulates `spec` with `model` (built from `ship` and `set`) and prepares the run file and RUN.json.
// Nothing is written to disk. @throws InputError for a rudder order beyond the ship's limit, invalid
// settings, inputs the model needs and nobody gives, a failed run (unless allow_failure), a bad
// noise spec, or a trajectory the characteristics cannot read.
void RunManoeuvre(const Ship& ship, const CoefficientSet& set, const Model& model, const ManoeuvreSpec& spec,
                  const ManoeuvreRunOptions& options, ManoeuvreRunResult* result);

// Adds Gaussian measurement noise (spec as ManoeuvreRunOptions::noise) to a run and drops its extra
// columns: a synthetic trial. @throws InputError "--noise: 'x' is not CHANNEL=SIGMA" or an unknown channel.
void AddMeasurementNoise(const std::string& spec, unsigned seed, Trajectory* run);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_SIMULATION_H_
