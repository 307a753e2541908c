// Held-out prediction of measured trials (docs/prediction.md): each trial is simulated from its
// measured initial state with its recorded inputs, compared with the record (position and heading
// RMS over the samples with weight > 0) and its manoeuvre characteristics measured on both.
//
//   PredictionOptions options;                 // closed-loop zigzags, 1 s initial window, dopri 1e-6
//   std::vector<PredictionTrial> trials = {{"zz.csv", ReadTrajectoryCsv("zz.csv")}};
//   PredictionSummary summary;
//   Predict(*model, trials, options, &summary);   // @throws InputError on bad trials or options
//   WriteFileAtomically("PRED.json", ToJson(summary).Dump());
//   std::printf("%s", summary.Table().c_str());
#ifndef SHIPFIT_PREDICTION_PREDICT_H_
#define SHIPFIT_PREDICTION_PREDICT_H_

#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/json.h"
#include "shipfit/integrators/integrator.h"
#include "shipfit/manoeuvres/inputs.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/models/model.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

enum class ClosedLoop { kAuto, kOff };
constexpr EnumEntry<ClosedLoop> kClosedLoopTable[] = {{ClosedLoop::kAuto, "auto"}, {ClosedLoop::kOff, "off"}};

enum class RudderReplay { kAuto, kServo, kRecord };
constexpr EnumEntry<RudderReplay> kRudderReplayTable[] = {
    {RudderReplay::kAuto, "auto"}, {RudderReplay::kServo, "servo"}, {RudderReplay::kRecord, "record"}};

struct PredictionOptions {
  // The initial state is estimated over the samples in [t0, t0 + initial_window] [s].
  double initial_window = 1.0;
  // auto: zigzags switch the rudder on the simulated heading; off: every trial replays its rudder.
  ClosedLoop closed_loop = ClosedLoop::kAuto;
  // Constant inputs (--rpm, --wind, --current); each trial's recorded channels are added to them
  // (a constant given here wins over a recorded channel).
  InputSchedule inputs;
  IntegratorOptions integrator;  // Dormand-Prince 5(4), tolerance 1e-6
  double reference_speed = 0.0;  // [m/s] Abkowitz reference speed; 0 = the model's (U0, U0 n / n0)
  // Replaying a recorded actual rudder angle (no delta_c_deg column): command delta + T_R d(delta)/dt,
  // the inverse of the servo's first-order lag, so the simulated rudder follows the record.
  bool rudder_lead = true;
  // A recorded actual angle (delta_deg) faster than the ship's servo (over one sample more than 1 deg
  // at more than twice rudder_rate_max_degps: a model-scale record, a simulator's input table) cannot come
  // out of the servo: auto replays it as the rudder itself (SimulationConfig::rudder_as_recorded);
  // record always does, servo never does (the command with the lead above).
  RudderReplay rudder_replay = RudderReplay::kAuto;
  // The envelope of a trial's own record (divergence): speed <= speed_factor x the largest
  // measured, |r| <= yaw_rate_factor x the largest measured (at least r' = 0.1 at that speed),
  // heading change from the start <= the largest measured + spin_margin_deg.
  double speed_factor = 2.0;
  double yaw_rate_factor = 3.0;
  double spin_margin_deg = 180.0;
  // Windowed held-out prediction (--horizon 10,30,60,90) [s]: each trial is cut into non-overlapping
  // windows of each horizon within its stretches of valid samples (weight > 0, finite x, y, psi; a
  // time step over 3 x the median, or an invalid sample, ends a stretch; the last window of a stretch
  // ends at most H from its start and a shorter remainder is dropped), each predicted from its
  // measured state at its first sample with the recorded inputs, the rudder replayed. Empty: none.
  std::vector<double> horizons;
  bool IsValid(std::string* why) const;
};

// One window of a windowed prediction.
struct WindowPrediction {
  std::string file;
  double start = 0.0, horizon = 0.0;  // [s] file time, length
  double end = 0.0;                   // [s] time of the window's last sample
  double endpoint_error_m = 0.0;      // |predicted - measured position| at the last sample; NaN if diverged
  double position_rms_m = 0.0;        // over the window; NaN if diverged
  bool diverged = false;
};
Json ToJson(const WindowPrediction& window);

// Per horizon, over the windows that did not diverge (NaN when none).
struct HorizonSummary {
  double horizon = 0.0;
  int windows = 0, diverged = 0;
  double endpoint_mse_m2 = 0.0, endpoint_rms_m = 0.0, median_position_rms_m = 0.0;
};
Json ToJson(const HorizonSummary& horizon);

struct PredictionTrial {
  std::string file;  // for messages and the report
  Trajectory trajectory;
};

// The relative error 100 (predicted - measured) / |measured| of one metric (the metric table's name;
// a list's own name, overshoots_deg, with one error per entry both reach). An error is nullopt when
// the measured value is 0 or either is not finite.
struct CharacteristicError {
  std::string metric;
  bool list = false;
  std::vector<std::optional<double>> percent;  // one entry for a scalar
};
// PRED.json's "errors_percent": {"advance_m": 1.2, "overshoots_deg": [3.4, null]}.
Json ToJson(const std::vector<CharacteristicError>& errors);

struct TrialPrediction {
  std::string file;
  std::string manoeuvre;      // spec the characteristics use ("" when unknown)
  std::string manoeuvre_source;  // "comment", "recognised from the rudder" or "none"
  std::string mode;           // "replay" or "closed_loop"
  std::string rudder_source;  // "delta_c_deg" or "delta_deg" (replayed channel)
  double start_time = 0.0;    // [s] t0 of the simulation (file time)
  double execute_time = 0.0;  // [s] first execute (file time)
  ModelState<double> initial_state = ModelState<double>::Zero();
  Trajectory predicted;       // at the trial's times from t0 (up to the divergence)
  // t0 is the first sample with weight > 0 and finite x, y, psi (and u >= 0.05 U_ref when the
  // record has u: a record that starts at rest is predicted from when the ship is under way).
  bool diverged = false;
  double divergence_time = 0.0;  // [s] file time; NaN when not diverged
  std::string divergence_reason;
  // NaN when diverged (see position_rms_before_divergence_m).
  double position_rms_m = 0.0, position_rms_L = 0.0, heading_rms_deg = 0.0;
  double position_rms_before_divergence_m = 0.0;
  int samples_compared = 0;
  ManoeuvreCharacteristics characteristics_measured, characteristics_predicted;  // empty when not available
  // Of every metric both reach, in the metric table's order (settings left out); nullopt when either
  // characteristics are not available.
  std::optional<std::vector<CharacteristicError>> errors_percent;
  std::vector<std::string> notes;
};
Json ToJson(const TrialPrediction& trial);

struct PredictionSummary {
  std::vector<TrialPrediction> trials;
  std::vector<WindowPrediction> windows;    // with PredictionOptions::horizons
  std::vector<HorizonSummary> horizons;
  // Medians over the trials that did not diverge (NaN when none).
  double median_position_rms_m = 0.0, median_position_rms_L = 0.0, median_heading_rms_deg = 0.0;
  int diverged = 0;
  std::string Table() const;
};
// PRED.json: {"trials": [...], "summary": {...}}
Json ToJson(const PredictionSummary& summary);

// @throws InputError naming the file when there is no trial, a trial has no sample with weight > 0
// and finite position and heading, no rudder channel, or the model needs an input nobody gives.
void Predict(const Model& model, const std::vector<PredictionTrial>& trials, const PredictionOptions& options,
             PredictionSummary* summary);

// The windows of PredictionOptions::horizons alone (Predict() adds them to its summary): every window
// of every trial, and the per-horizon summaries. @throws InputError as Predict().
void PredictWindows(const Model& model, const std::vector<PredictionTrial>& trials, const PredictionOptions& options,
                    std::vector<WindowPrediction>* windows, std::vector<HorizonSummary>* horizons);

// "10,30,60" -> {10, 30, 60} [s] (PredictionOptions::horizons); "" -> none. @throws InputError naming
// `option` (a command-line option, a study attribute) unless each is a number in (0, 1e5].
std::vector<double> ParseHorizons(const std::string& text, const std::string& option);

// The window starts of horizon H in a trial (file times of the first samples), and each window's last
// sample index: see PredictionOptions::horizons.
std::vector<std::pair<std::size_t, std::size_t>> CutWindows(const Trajectory& trial, double horizon);

// The measured state at time t0 from the samples in [t0, t0 + window] with weight > 0 (at least
// the first two valid ones; window 0 = the first sample): each channel by a straight-line
// least-squares fit evaluated at t0;
// u, v from the positions' slope and the heading when absent; r from the heading's slope when
// absent; delta the rudder sample at t0. @throws InputError when positions or heading are missing.
ModelState<double> MeasuredState(const Trajectory& trial, double t0, double window, const std::string& file);

// A zigzag or turn recognised from a record's rudder (delta_c_deg, else delta): alternating
// +-A plateaus (at least three) = zigzag:A/C with C the median heading change at the switches
// (rounded to a whole degree, A to 0.5 deg; within 1.5 deg of A it is A, the standard zigzag);
// one plateau of |A| >= 5 deg held over 90 % of the rest of the record = turn:A. *execute_time is
// the first time the rudder passes half the angle.
std::optional<ManoeuvreSpec> RecogniseManoeuvre(const Trajectory& trial, double* execute_time);

}  // namespace shipfit

#endif  // SHIPFIT_PREDICTION_PREDICT_H_
