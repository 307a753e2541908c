// The manoeuvre frame: how a trajectory is seen by the characteristics (standards.md §1, project
// rule; docs/characteristics.md §2).
//
//   - Time origin: the first execute t_e (the instant the rudder order is given), taken from the
//     manoeuvre description, not detected from the rudder channel. Reported times are t - t_e.
//   - Earth frame for characteristics: origin at the midship position at t_e, xi along the approach
//     heading psi0, eta to starboard of it:
//         xi  =  cos(psi0) (x - x_e) + sin(psi0) (y - y_e)
//         eta = -sin(psi0) (x - x_e) + cos(psi0) (y - y_e)        (x north, y east)
//   - psi0 is the heading at t_e (simulations) or, with ManoeuvreFrameOptions::approach_window > 0,
//     the mean heading over [t_e - window, t_e] (measured trials).
//   - Turn side s = +1 starboard, -1 port, from the manoeuvre description. All searches work with
//     s * (psi - psi0), which increases in the first turn, so port and starboard share the code.
//
// A ManoeuvreTrack holds the interpolants of s * dpsi and of (xi, eta):
//   - heading: cubic Hermite with slope s * r when r is recorded, else linear;
//   - position: cubic Hermite with the earth-frame velocities x' = u cos psi - v sin psi,
//     y' = u sin psi + v cos psi (rotated into xi, eta) when u and v are recorded, else linear.
//     (psi' = r is not needed for the position interpolant.)
//
//   ManoeuvreTrack track(trajectory, /*side=*/+1, /*execute_time=*/0.0, ManoeuvreFrameOptions{});
//   std::optional<double> t90 = track.heading_change().FindUpCrossing(kPi / 2, 0.0);
//   double advance = track.xi().Value(*t90);
//
// Common mistakes: a rudder channel in the SNAME convention (positive to port) fails the side
// check (CheckRudderSide); convert it on load. Positions of an antenna or the centre of gravity
// must be transformed to midship first (trials module).
#ifndef SHIPFIT_CHARACTERISTICS_MANOEUVRE_FRAME_H_
#define SHIPFIT_CHARACTERISTICS_MANOEUVRE_FRAME_H_

#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/crossings.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

struct ManoeuvreFrameOptions {
  // [s] 0: psi0 = heading at the execute (simulations). > 0: psi0 = mean heading over
  // [t_e - approach_window, t_e], clipped to the record (measured trials; the clipped length is
  // logged in the notes).
  double approach_window = 0.0;
  // The rudder side check (CheckRudderSide) looks at the first sample at or after the execute with
  // |delta| >= rudder_check_fraction * rudder angle, so a neutral-rudder offset on the approach
  // does not trigger it. In (0, 1].
  double rudder_check_fraction = 0.5;

  bool IsValid(std::string* why) const;
};

struct ManoeuvreFrame {
  int side = 1;                       // +1 starboard, -1 port
  double execute_time = 0.0;          // [s] first execute, in the record's clock
  double x_origin = 0.0;              // [m] midship north at the execute
  double y_origin = 0.0;              // [m] midship east at the execute
  double psi0 = 0.0;                  // [rad] approach heading (unwrapped, as in the record)
  double approach_window_used = 0.0;  // [s] 0 when psi0 is the heading at the execute

  // Earth (x north, y east) to the manoeuvre frame (xi along psi0, eta to starboard).
  void EarthToManoeuvre(double x, double y, double* xi, double* eta) const;
};

// The execute time to use: `execute_time` when given, else t = 0 when the record contains it,
// else the first sample. @throws InputError when a given execute time is outside
// [first sample, last sample) of the record. `context` prefixes the message.
double ResolveExecuteTime(const Trajectory& trajectory, const std::optional<double>& execute_time,
                          const std::string& context);

// Checks that the trajectory can be analysed: at least two samples, t strictly increasing and
// finite, psi present (when require_heading), every present channel as long as t and finite.
// @throws InputError prefixed by `context`.
void ValidateTrajectory(const Trajectory& trajectory, const std::string& context, bool require_heading = true);

// Cross-checks the turn side against the recorded rudder (shipfit convention, delta > 0 to
// starboard): the first sample at or after `execute_time` with |delta| >= fraction * rudder must
// have the sign of `side`. Returns false (nothing checked) when delta is absent or never reaches
// that size. @throws InputError on a mismatch.
bool CheckRudderSide(const Trajectory& trajectory, int side, double execute_time, double rudder,
                     double fraction, const std::string& context);

class ManoeuvreTrack {
 public:
  // @pre ValidateTrajectory passed; side is +1 or -1; execute_time inside the record;
  // options.IsValid().
  ManoeuvreTrack(const Trajectory& trajectory, int side, double execute_time,
                 const ManoeuvreFrameOptions& options);

  const ManoeuvreFrame& frame() const { return frame_; }
  // s * (psi - psi0) [rad]; Hermite with slope s * r when r is recorded.
  const PiecewiseSignal& heading_change() const { return heading_change_; }
  bool HasPosition() const { return has_position_; }
  bool PositionIsHermite() const { return has_position_ && xi_.IsHermite(); }
  // Midship position in the manoeuvre frame [m]. @pre HasPosition().
  const PiecewiseSignal& xi() const { return xi_; }
  const PiecewiseSignal& eta() const { return eta_; }
  // Path length of the midship point between two record times [m]. @pre HasPosition().
  double PathLength(double t_from, double t_to) const;
  double end_time() const { return heading_change_.end_time(); }
  // What was assumed while building the frame (approach window clipped, linear fallbacks, ...).
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  ManoeuvreFrame frame_;
  PiecewiseSignal heading_change_;
  bool has_position_ = false;
  PiecewiseSignal xi_;
  PiecewiseSignal eta_;
  std::vector<std::string> notes_;
};

}  // namespace shipfit

#endif  // SHIPFIT_CHARACTERISTICS_MANOEUVRE_FRAME_H_
