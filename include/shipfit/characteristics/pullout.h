// Pull-out characteristics: the yaw-rate decay after the rudder is returned to midship from a
// steady turn (standards.md §5, unverified against ITTC 7.5-04-02-01; docs/characteristics.md §5).
//
// With t_r the release (the instant the order "rudder to midship" is given, an argument):
//   r_0              r(t_r), linear between samples
//   residual r_res   time mean of r over the last `residual_window` seconds of the record; its
//                    sample standard deviation tells whether r has settled
//   time constant T  log-linear least-squares fit of ln((r - r_res) / (r_0 - r_res)) against t over
//                    the samples after t_r from the first one with a normalised excess <=
//                    fit_upper_fraction (the rudder is still moving before that) to the last one
//                    before it falls below fit_lower_fraction (noise floor); T = -1 / slope
// Interpretation (one run per side): r -> 0 on both sides: stable; residual r of the same size on
// both sides (opposite signs): unstable; unequal residuals: asymmetry.
//
//   PullOutInput input;  input.release_time = 900.0;
//   PullOutCharacteristics result;
//   ComputePullOut(trajectory, input, PullOutOptions{}, &result);     // throws InputError
//
// Common mistakes: a record too short after the release (the residual window then still contains
// the decay, and the residual is biased towards r_0); taking t_r when the rudder reaches zero
// rather than when it is ordered.
#ifndef SHIPFIT_CHARACTERISTICS_PULLOUT_H_
#define SHIPFIT_CHARACTERISTICS_PULLOUT_H_

#include <optional>
#include <string>
#include <vector>

#include "shipfit/core/json.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

struct PullOutInput {
  double release_time = 0.0;  // [s] rudder-to-midship order, in the record's clock
};

struct PullOutOptions {
  double residual_window = 60.0;    // [s] at the end of the record, for r_res
  double fit_upper_fraction = 0.9;  // fit starts once (r - r_res)/(r_0 - r_res) <= this
  double fit_lower_fraction = 0.1;  // fit stops before it falls below this
  int min_fit_points = 3;           // fewer points: no time constant

  bool IsValid(std::string* why) const;
};

struct PullOutCharacteristics {
  double release_time = 0.0;                    // [s] record clock
  double initial_yaw_rate = 0.0;                // [rad/s] r_0
  bool yaw_rate_from_heading = false;           // no r channel: r from central differences of psi
  std::optional<double> residual_yaw_rate;      // [rad/s] r_res
  std::optional<double> residual_yaw_rate_std;  // [rad/s] over the residual window
  std::optional<double> residual_ratio;         // r_res / r_0
  std::optional<double> time_constant;          // [s] T
  std::optional<double> fit_start;              // [s] from the release
  std::optional<double> fit_end;                // [s] from the release
  int fit_points = 0;
  std::optional<double> fit_r_squared;  // of the log-linear fit
  std::vector<std::string> notes;
};

// @throws InputError: fewer than 2 samples, non-finite data, neither r nor psi, release time
// outside [first sample, last sample), invalid options.
void ComputePullOut(const Trajectory& trajectory, const PullOutInput& input, const PullOutOptions& options,
                    PullOutCharacteristics* result);

// {"release_time_s", "initial_yaw_rate_degps", "residual_yaw_rate_degps", ...}; docs §6.
Json ToJson(const PullOutCharacteristics& result);

}  // namespace shipfit

#endif  // SHIPFIT_CHARACTERISTICS_PULLOUT_H_
