// Turning-circle characteristics from a trajectory (simulated run or measured trial alike;
// standards.md §3, docs/characteristics.md §3).
//
// With s the turn side (+1 starboard, -1 port), t_e the execute and the manoeuvre frame of
// manoeuvre_frame.h (xi along the approach heading, eta to starboard, origin at midship at t_e):
//   t90, t180                 interpolated times of s*dpsi = 90 deg, 180 deg, minus t_e
//   advance                   xi(t90)
//   transfer                  s * eta(t90)
//   tactical diameter         s * eta(t180)
//   max advance, max transfer max of xi and of s*eta over s*dpsi in [0, 360 deg] (or to the end
//                             of the record), refined between samples; not reached if the record
//                             ends while they still grow
//   steady window             s*dpsi in [steady_window_start_deg, steady_window_end_deg]
//                             (default [360, 540]); if the record ends earlier, the last
//                             (end - start) degrees of it, provided they start at or after
//                             steady_window_min_start_deg (default 180) (flagged as a fallback)
//   steady turning diameter   2 V_s / |r_s|, time means over the steady window
//   ... fit                   least-squares circle through the midship track over the window
//   steady speed ratio        V_s / V_0, V = sqrt(u^2 + v^2); V_0 at the execute (or the mean over
//                             the approach window), the argument approach_speed without u, v
//   steady drift              beta = atan2(-v, u), time mean over the window; positive when v < 0,
//                             i.e. positive in a starboard turn, negative in a port turn
// Lengths also come divided by L. A quantity the record does not reach is std::nullopt (JSON null)
// and the reason is in `notes`; it is never reported as zero.
//
//   TurningInput input;
//   input.side = +1; input.length = 160.0; input.approach_speed = 7.7; input.rudder_deg = 35.0;
//   TurningCharacteristics result;
//   ComputeTurning(trajectory, input, TurningOptions{}, &result);      // throws InputError
//   std::string json = ToJson(result).Dump();
//
// Common mistakes: forgetting that times are relative to the execute; reading steady values from
// a fallback window without checking steady_window_fallback; a rudder channel in the SNAME
// convention (fails the side check with InputError).
#ifndef SHIPFIT_CHARACTERISTICS_TURNING_H_
#define SHIPFIT_CHARACTERISTICS_TURNING_H_

#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/imo.h"
#include "shipfit/characteristics/manoeuvre_frame.h"
#include "shipfit/core/json.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// The manoeuvre description (from the trial metadata or the simulation set-up).
struct TurningInput {
  int side = 1;                        // +1 starboard, -1 port
  double length = 0.0;                 // [m] L, length between perpendiculars
  double approach_speed = 0.0;         // [m/s] U0, the test speed (IMO V)
  double rudder_deg = 35.0;            // ordered rudder angle, magnitude
  std::optional<double> execute_time;  // [s] default: t = 0 if in the record, else the first sample
};

struct TurningOptions {
  double steady_window_start_deg = 360.0;  // steady window, in s*dpsi
  double steady_window_end_deg = 540.0;
  // A fallback window (record shorter than steady_window_end_deg) may not start before this.
  double steady_window_min_start_deg = 180.0;
  // Max advance / max transfer are searched up to this heading change.
  double max_search_end_deg = 360.0;
  // |r| may vary by this fraction over the steady window before a "not steady" note is written.
  double steady_yaw_rate_tolerance = 0.01;
  ManoeuvreFrameOptions frame;  // approach heading window, rudder side check

  bool IsValid(std::string* why) const;
};

struct TurningCharacteristics {
  ManoeuvreFrame frame;
  double length = 0.0;          // [m] L
  double approach_speed = 0.0;  // [m/s] U0 (argument)
  double rudder_deg = 0.0;
  double initial_speed = 0.0;  // [m/s] V_0 used for the speed ratio
  bool rudder_side_checked = false;

  // Times from the execute [s].
  std::optional<double> t90;
  std::optional<double> t180;
  // [m]
  std::optional<double> advance;
  std::optional<double> transfer;
  std::optional<double> tactical_diameter;
  std::optional<double> max_advance;
  std::optional<double> max_transfer;
  std::optional<double> steady_turning_diameter;      // 2 V_s / |r_s|
  std::optional<double> steady_turning_diameter_fit;  // least-squares circle fit
  // Steady turn.
  bool steady_window_fallback = false;
  std::optional<double> steady_window_start;          // [s] from the execute
  std::optional<double> steady_window_end;            // [s] from the execute
  std::optional<double> steady_window_start_heading;  // [rad] s*dpsi at the window start
  std::optional<double> steady_window_end_heading;    // [rad] s*dpsi at the window end
  std::optional<double> steady_speed;                 // [m/s] V_s
  std::optional<double> steady_yaw_rate;              // [rad/s] r_s, signed as recorded
  std::optional<double> steady_yaw_rate_variation;    // (max - min) |r| / |r_s| over the window
  std::optional<double> steady_speed_ratio;           // V_s / V_0
  std::optional<double> steady_drift;                 // [rad] beta = atan2(-v, u), time mean

  std::vector<CriterionCheck> imo;  // "advance", "tactical_diameter"
  std::vector<std::string> notes;   // why a quantity is missing, what was assumed
};

// Computes the turning-circle characteristics. `result` is overwritten.
// @throws InputError: fewer than 2 samples, no psi channel, non-finite data, side not +-1,
//   length, approach speed or rudder not > 0, execute time outside the record, invalid options,
//   or a recorded rudder whose first order (see CheckRudderSide) is to the other side.
void ComputeTurning(const Trajectory& trajectory, const TurningInput& input, const TurningOptions& options,
                    TurningCharacteristics* result);

// The JSON summary (keys in docs/characteristics.md §6). Every contract key is always present;
// quantities not reached are null.
Json ToJson(const TurningCharacteristics& result);

}  // namespace shipfit

#endif  // SHIPFIT_CHARACTERISTICS_TURNING_H_
