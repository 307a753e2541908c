// Stopping (crash-stop) characteristics: from the order "full astern" given at t_o on a straight
// approach at speed V, until the ship is dead in the water (ITTC 7.5-04-02-01 full-astern stopping
// test; IMO MSC.137(76) track-reach criterion; docs/harbour.md "Stopping").
//
//   dead in the water   the first time after t_o at which u falls to 1 % of V (|u| <= 0.01 V,
//                       linear between samples), or, when it never does, the first minimum of the
//                       surge speed (u stops decreasing)
//   time to stop        t_stop - t_o
//   head reach          distance along the approach course from the position at t_o to the
//                       position at t_stop (xi of the manoeuvre frame)
//   track reach         path length travelled from t_o to t_stop
//   lateral deviation   distance perpendicular to the approach course at t_stop, |eta|; the side
//                       (starboard or port) is reported beside it
//   IMO                 track reach <= 15 L (an Administration may relax it, never beyond 20 L)
//
//   StoppingInput in;  in.order_time = 5.0;  in.length = 3.0;  in.approach_speed = 0.3163;
//   StoppingCharacteristics c;
//   ComputeStopping(trajectory, in, &c);              // throws InputError
//   Json j = ToJson(c);                       // head_reach_m, track_reach_m, ...
#ifndef SHIPFIT_CHARACTERISTICS_STOPPING_H_
#define SHIPFIT_CHARACTERISTICS_STOPPING_H_

#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/imo.h"
#include "shipfit/core/json.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

struct StoppingInput {
  double order_time = 0.0;        // [s] the astern order, in the record's clock
  double length = 0.0;            // [m] L
  double approach_speed = 0.0;    // [m/s] V; 0: the measured speed at the order
  double stop_fraction = 0.01;    // dead in the water: |u| <= stop_fraction V
  double track_reach_limit_L = kImoTrackReachLimitL;
};

struct StoppingCharacteristics {
  double order_time = 0.0;
  double length = 0.0;
  double approach_speed = 0.0;
  double psi0 = 0.0;  // [rad] approach heading (at the order)
  std::optional<double> time_to_stop;       // [s] from the order
  std::optional<double> head_reach;         // [m]
  std::optional<double> track_reach;        // [m]
  std::optional<double> lateral_deviation;  // [m] |eta| at the stop
  int lateral_side = 0;                     // +1 starboard, -1 port, 0 none
  std::optional<double> heading_change;     // [rad] psi(t_stop) - psi0
  std::string stop_criterion;               // "speed below 1 % of the approach speed", "first speed minimum", ""
  std::vector<CriterionCheck> imo;          // track reach
  std::vector<std::string> notes;
};

// @throws InputError: fewer than 2 samples, no position or heading, the order outside the record,
// no surge speed and no way to derive it, invalid input.
void ComputeStopping(const Trajectory& trajectory, const StoppingInput& input, StoppingCharacteristics* result);

// {"manoeuvre": "stopping", "head_reach_m", "track_reach_m", "lateral_deviation_m", "time_to_stop_s",
//  "imo_stopping_pass", ..., "imo": [...]}; values not reached are null.
Json ToJson(const StoppingCharacteristics& result);

}  // namespace shipfit

#endif  // SHIPFIT_CHARACTERISTICS_STOPPING_H_
