// The characteristics of a measured trial, as `shipfit characteristics`, the GUI's trial overlay
// and Trial.characteristics() in Python compute them: the ship length and approach speed it is
// scaled with, the checks that the record is the manoeuvre it is analysed as, and the summary.
//
//   TrialAnalysisOptions options;
//   options.ship = &db.FindShip("");            // L and U0 (else the trial's comments)
//   TrialAnalysis analysis;
//   AnalyseTrial(trial, ManoeuvreSpec::Parse("turn:35"), options, &analysis);
//   analysis.summary;                           // the --summary document
#ifndef SHIPFIT_WORKFLOWS_TRIAL_ANALYSIS_H_
#define SHIPFIT_WORKFLOWS_TRIAL_ANALYSIS_H_

#include <optional>
#include <string>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// The length and approach speed a measured trial's characteristics are computed with: the given
// values when > 0, else the ship's L and U0 (when a ship is given), else the trial's "# L_m:" and
// "# U0_mps:" comments, else (U0) its first u sample, else its speed over ground between the first
// and third position samples. 0 = unknown.
struct TrialScale {
  double length = 0.0;  // [m]
  double speed = 0.0;   // [m/s]
};
TrialScale TrialCharacteristicsScale(const Trajectory& trial, const Ship* ship, double length, double speed);

// A zigzag's criteria (overshoots, IMO limits) only mean something when the rudder was reversed: a
// turn analysed as zigzag:10/10 would otherwise "pass". The recorded rudder must reach half the
// order to both sides. @throws InputError naming `file` when it does not.
void CheckZigzagRudder(const std::string& file, const Trajectory& trial, const ManoeuvreSpec& spec);

// A record without "# execute_time_s:" whose rudder steps well away from the default execute
// (t = 0 when in the record, else the first sample) probably has an approach in it: the warning
// that says so and what to give, or "" when there is none.
std::string ExecuteTimeWarning(const std::string& file, const Trajectory& trial);

struct TrialAnalysisOptions {
  std::string file;                     // the trial's name in messages and the summary's "trial"
  const Ship* ship = nullptr;           // L and U0 when not given
  double length = 0.0;                  // [m], 0 = the ship's, else the trial's comment
  double speed = 0.0;                   // [m/s], 0 = the ship's, else the trial's comment or samples
  std::optional<double> execute_time;   // [s] overrides the trial's
};

struct TrialAnalysis {
  double length = 0.0;       // [m] as used (1 when unknown)
  double speed = 0.0;        // [m/s]
  bool length_known = false; // false: no quantities relative to L and no IMO criteria
  // Computed with `length`: when it is not known (1), the values relative to L and the IMO criteria
  // mean nothing (the summary leaves them out).
  ManoeuvreCharacteristics characteristics;
  Json summary;              // the characteristics with "trial", "manoeuvre", "U0_mps" (and "L_m")
  std::string text;          // the characteristics as text
};

// Computes the characteristics of `trial` as the manoeuvre `spec` (show ExecuteTimeWarning() of the
// same record first: it explains a failure to find the manoeuvre in it). @throws InputError naming the
// trial when U0 is unknown, the record does not fit the manoeuvre or a zigzag never reverses.
void AnalyseTrial(Trajectory trial, const ManoeuvreSpec& spec, const TrialAnalysisOptions& options,
                  TrialAnalysis* analysis);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_TRIAL_ANALYSIS_H_
