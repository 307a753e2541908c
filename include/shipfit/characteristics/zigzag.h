// Zigzag delta/psi_c characteristics from a trajectory (simulated run or measured trial alike;
// standards.md §4, docs/characteristics.md §4).
//
// Executes come from the heading alone, never from the rudder channel, so measured and simulated
// data give the same bookkeeping. With s the side of the first execute and g = s*dpsi:
//   t1                        the first execute (argument; default t = 0 or the first sample)
//   t_k, k >= 2               interpolated crossing of (-1)^k g = +psi_c (g = +psi_c, -psi_c,
//                             +psi_c, ...), each searched after t_{k-1}
//   alpha_k, k >= 1           max over [t_{k+1}, t_{k+2}] of (-1)^(k+1) g, minus psi_c (measured
//                             from the check heading, not from zero); the last one is also valid
//                             when the record ends before t_{k+2} once r has changed sign
//   overshoot time            the peak: zero of r (linear between samples) with the value from
//                             the Hermite heading interpolant there; without r the vertex of the
//                             parabola through the three samples around the largest one
//   time to check yaw t_s,k   peak time k minus t_{k+1}
//   initial turning time      t_a = t2 - t1, reported under the contract key
//                             `time_to_first_execute_s` (time from the first execute until the
//                             heading is psi_c off, i.e. to the second execute)
//   period                    t4 - t2; `period2_s` = t5 - t3
//   initial turning distance  path length of midship from t1 to g = 10 deg (interpolated); the
//                             advance xi there is reported too
// All times are relative to t1. IMO criteria: 10/10 (first and second overshoot, initial turning
// distance), 20/20 (first overshoot); none for other zigzags.
//
//   ZigzagInput input;
//   input.side = +1; input.rudder_deg = 10.0; input.check_heading_deg = 10.0;
//   input.length = 160.0; input.approach_speed = 8.0;
//   ZigzagCharacteristics result;
//   ComputeZigzag(trajectory, input, ZigzagOptions{}, &result);          // throws InputError
//   Json summary = ToJson(result);
//
// Common mistakes: taking overshoots from zero heading instead of the check heading; using the
// recorded rudder switch times as executes (a rate-limited rudder reaches its angle later; the
// execute is the order, which shipfit places at the heading crossing); a rudder channel in the SNAME
// convention (fails the side check).
#ifndef SHIPFIT_CHARACTERISTICS_ZIGZAG_H_
#define SHIPFIT_CHARACTERISTICS_ZIGZAG_H_

#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/imo.h"
#include "shipfit/characteristics/manoeuvre_frame.h"
#include "shipfit/core/json.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// The manoeuvre description (from the trial metadata or the simulation set-up).
struct ZigzagInput {
  int side = 1;                        // side of the first execute: +1 starboard, -1 port
  double rudder_deg = 10.0;            // ordered rudder angle delta, magnitude
  double check_heading_deg = 10.0;     // psi_c, magnitude
  double length = 0.0;                 // [m] L
  double approach_speed = 0.0;         // [m/s] U0, the test speed (IMO V)
  std::optional<double> execute_time;  // [s] t1; default t = 0 if in the record, else the first sample
};

struct ZigzagOptions {
  // Heading change at which the initial turning distance is taken (IMO: 10 deg).
  double initial_turning_heading_deg = 10.0;
  ManoeuvreFrameOptions frame;  // approach heading window, rudder side check

  bool IsValid(std::string* why) const;
};

struct ZigzagCharacteristics {
  ManoeuvreFrame frame;
  double rudder_deg = 0.0;
  double check_heading_deg = 0.0;
  double length = 0.0;          // [m]
  double approach_speed = 0.0;  // [m/s]
  bool rudder_side_checked = false;

  std::vector<double> execute_times;                   // [s] from t1: {0, t2 - t1, t3 - t1, ...}
  std::vector<double> overshoots;                      // [rad] alpha_1, alpha_2, ... (only those reached)
  std::vector<double> overshoot_times;                 // [s] from t1, the peaks
  std::vector<double> time_to_check_yaw;               // [s] peak k minus t_{k+1}
  std::optional<double> initial_turning_time;          // [s] t2 - t1
  std::optional<double> period;                        // [s] t4 - t2
  std::optional<double> period2;                       // [s] t5 - t3
  std::optional<double> initial_turning_distance;      // [m] path length to g = 10 deg
  std::optional<double> initial_turning_advance;       // [m] xi at g = 10 deg
  std::optional<double> initial_turning_heading_time;  // [s] from t1, g = 10 deg

  std::vector<CriterionCheck> imo;  // per the zigzag type; empty for non-IMO zigzags
  std::vector<std::string> notes;
};

// True for the IMO 10/10 and 20/20 zigzags (rudder and check heading equal to 10 or 20 deg).
bool IsImoZigzag10(const ZigzagInput& input);
bool IsImoZigzag20(const ZigzagInput& input);

// Computes the zigzag characteristics. `result` is overwritten.
// @throws InputError: fewer than 2 samples, no psi channel, non-finite data, side not +-1, rudder,
//   check heading, length or approach speed not > 0, execute time outside the record, invalid
//   options, or a recorded rudder whose first order (CheckRudderSide) is to the other side.
void ComputeZigzag(const Trajectory& trajectory, const ZigzagInput& input, const ZigzagOptions& options,
                   ZigzagCharacteristics* result);

// The JSON summary (keys in docs/characteristics.md §6). Every contract key is always present;
// quantities not reached are null (scalars) or left out of the arrays.
Json ToJson(const ZigzagCharacteristics& result);

}  // namespace shipfit

#endif  // SHIPFIT_CHARACTERISTICS_ZIGZAG_H_
