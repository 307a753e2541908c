#include "shipfit/characteristics/zigzag.h"

#include <cmath>

#include "report_helpers.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {

namespace {

using internal::FormatNumber;
using internal::RequirePositive;
using internal::RequireSide;

constexpr char kContext[] = "zigzag";

void ValidateInput(const ZigzagInput& input) {
  RequireSide(input.side, kContext);
  RequirePositive(input.rudder_deg, "rudder angle", kContext);
  RequirePositive(input.check_heading_deg, "check heading psi_c", kContext);
  RequirePositive(input.length, "length L", kContext);
  RequirePositive(input.approach_speed, "approach speed U0", kContext);
}

std::string ZigzagName(const ZigzagInput& input) {
  return FormatNumber(input.rudder_deg) + "/" + FormatNumber(input.check_heading_deg);
}

}  // namespace

bool ZigzagOptions::IsValid(std::string* why) const {
  if (!(initial_turning_heading_deg > 0.0) || !std::isfinite(initial_turning_heading_deg)) {
    if (why) *why = "initial_turning_heading_deg must be > 0, got " + FormatNumber(initial_turning_heading_deg);
    return false;
  }
  return frame.IsValid(why);
}

bool IsImoZigzag10(const ZigzagInput& input) {
  return input.rudder_deg == 10.0 && input.check_heading_deg == 10.0;
}

bool IsImoZigzag20(const ZigzagInput& input) {
  return input.rudder_deg == 20.0 && input.check_heading_deg == 20.0;
}

void ComputeZigzag(const Trajectory& trajectory, const ZigzagInput& input, const ZigzagOptions& options,
                   ZigzagCharacteristics* result) {
  SHIPFIT_CHECK(result != nullptr);
  ValidateTrajectory(trajectory, kContext);
  ValidateInput(input);
  std::string why;
  if (!options.IsValid(&why)) throw InputError(std::string(kContext) + ": invalid options: " + why);

  ZigzagCharacteristics out;
  out.rudder_deg = input.rudder_deg;
  out.check_heading_deg = input.check_heading_deg;
  out.length = input.length;
  out.approach_speed = input.approach_speed;
  const double t1 = ResolveExecuteTime(trajectory, input.execute_time, kContext);
  out.rudder_side_checked = CheckRudderSide(trajectory, input.side, t1, DegToRad(input.rudder_deg),
                                            options.frame.rudder_check_fraction, kContext);
  if (!out.rudder_side_checked) {
    out.notes.push_back(trajectory.Has(Channel::kDelta)
                            ? "rudder never reached the check size after the execute: side not cross-checked"
                            : "no rudder channel: side taken from the input, not cross-checked");
  }

  const ManoeuvreTrack track(trajectory, input.side, t1, options.frame);
  out.frame = track.frame();
  out.notes.insert(out.notes.end(), track.notes().begin(), track.notes().end());
  const PiecewiseSignal& g = track.heading_change();  // s * dpsi
  const PiecewiseSignal g_reversed = g.Scaled(-1.0);
  // sigma = +1: g itself (2nd, 4th, ... execute; 1st, 3rd, ... overshoot), -1: -g.
  const auto leg_signal = [&](int sigma) -> const PiecewiseSignal& { return sigma > 0 ? g : g_reversed; };
  const double psi_c = DegToRad(input.check_heading_deg);

  // Executes: t_k (k >= 2) is the crossing of (-1)^k g = +psi_c after t_{k-1}.
  std::vector<double> executes = {t1};
  while (true) {
    const int k = static_cast<int>(executes.size()) + 1;
    const int sigma = k % 2 == 0 ? 1 : -1;
    const std::optional<double> t_k = leg_signal(sigma).FindUpCrossing(psi_c, executes.back());
    if (!t_k) break;
    executes.push_back(*t_k);
  }
  for (double t_k : executes) out.execute_times.push_back(t_k - t1);
  if (executes.size() < 2) {
    out.notes.push_back("second execute not reached: s*dpsi never reaches +" +
                        FormatNumber(input.check_heading_deg) + " deg");
  }

  // Overshoots: alpha_k over [t_{k+1}, t_{k+2}] of (-1)^(k+1) g, minus psi_c; executes[k] is t_{k+1}.
  for (std::size_t k = 1; k < executes.size(); ++k) {
    const int sigma = k % 2 == 1 ? 1 : -1;
    const double leg_start = executes[k];
    const bool last_leg = k + 1 >= executes.size();
    const double leg_end = last_leg ? track.end_time() : executes[k + 1];
    const std::optional<Extremum> peak = leg_signal(sigma).FindMaximum(leg_start, leg_end);
    if (!peak) {
      out.notes.push_back("overshoot " + std::to_string(k) +
                          " not reached: the record ends before r changes sign");
      break;
    }
    out.overshoots.push_back(peak->value - psi_c);
    out.overshoot_times.push_back(peak->time - t1);
    out.time_to_check_yaw.push_back(peak->time - leg_start);
  }

  if (executes.size() >= 2) out.initial_turning_time = executes[1] - executes[0];
  if (executes.size() >= 4) out.period = executes[3] - executes[1];
  if (executes.size() >= 5) out.period2 = executes[4] - executes[2];

  // Initial turning distance: path length to g = initial_turning_heading_deg.
  const std::optional<double> t_turn = g.FindUpCrossing(DegToRad(options.initial_turning_heading_deg), t1);
  if (t_turn) {
    out.initial_turning_heading_time = *t_turn - t1;
    if (track.HasPosition()) {
      out.initial_turning_distance = track.PathLength(t1, *t_turn);
      out.initial_turning_advance = track.xi().Value(*t_turn);
    }
  } else {
    out.notes.push_back("heading change of " + FormatNumber(options.initial_turning_heading_deg) +
                        " deg not reached: no initial turning distance");
  }

  const auto deg_at = [&](std::size_t i) -> std::optional<double> {
    if (i < out.overshoots.size()) return RadToDeg(out.overshoots[i]);
    return std::nullopt;
  };
  if (IsImoZigzag10(input)) {
    out.imo.push_back(CheckImoFirstOvershoot10(deg_at(0), input.length, input.approach_speed));
    out.imo.push_back(CheckImoSecondOvershoot10(deg_at(1), input.length, input.approach_speed));
    out.imo.push_back(CheckImoInitialTurningDistance(out.initial_turning_distance, input.length));
    if (options.initial_turning_heading_deg != 10.0) {
      out.notes.push_back("initial turning distance taken at " +
                          FormatNumber(options.initial_turning_heading_deg) +
                          " deg, the IMO criterion is defined at 10 deg");
    }
  } else if (IsImoZigzag20(input)) {
    out.imo.push_back(CheckImoFirstOvershoot20(deg_at(0)));
  } else {
    out.notes.push_back("no IMO MSC.137(76) criterion applies to a " + ZigzagName(input) + " zigzag");
  }
  *result = std::move(out);
}

Json ToJson(const ZigzagCharacteristics& r) {
  using internal::NumberOrNull;
  std::vector<double> overshoots_deg;
  for (double a : r.overshoots) overshoots_deg.push_back(RadToDeg(a));
  Json j = Json::Object();
  j.Set("manoeuvre", "zigzag");
  j.Set("zigzag", FormatNumber(r.rudder_deg) + "/" + FormatNumber(r.check_heading_deg));
  j.Set("side", internal::SideName(r.frame.side));
  j.Set("rudder_deg", r.rudder_deg);
  j.Set("check_heading_deg", r.check_heading_deg);
  j.Set("length_m", r.length);
  j.Set("approach_speed_mps", r.approach_speed);
  j.Set("execute_time_s", r.frame.execute_time);
  j.Set("psi0_deg", RadToDeg(r.frame.psi0));
  j.Set("approach_window_s", r.frame.approach_window_used);
  j.Set("overshoots_deg", Json(overshoots_deg));
  j.Set("overshoot_times_s", Json(r.overshoot_times));
  j.Set("execute_times_s", Json(r.execute_times));
  j.Set("time_to_first_execute_s", NumberOrNull(r.initial_turning_time));
  j.Set("period_s", NumberOrNull(r.period));
  j.Set("period2_s", NumberOrNull(r.period2));
  j.Set("time_to_check_yaw_s", Json(r.time_to_check_yaw));
  j.Set("initial_turning_time_s", NumberOrNull(r.initial_turning_time));
  j.Set("initial_turning_distance_m", NumberOrNull(r.initial_turning_distance));
  j.Set("initial_turning_distance_L", internal::RatioOrNull(r.initial_turning_distance, r.length));
  j.Set("initial_turning_advance_m", NumberOrNull(r.initial_turning_advance));
  j.Set("initial_turning_heading_time_s", NumberOrNull(r.initial_turning_heading_time));
  j.Set("rudder_side_checked", r.rudder_side_checked);
  j.Set("imo", ToJson(r.imo));
  j.Set("notes", internal::ToJson(r.notes));
  return j;
}

}  // namespace shipfit
