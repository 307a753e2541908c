#include "shipfit/characteristics/stopping.h"

#include <algorithm>
#include <cmath>

#include "report_helpers.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {

namespace {

// The surge speed at every sample: the u channel, else from the positions' slope and the heading.
std::vector<double> SurgeSpeed(const Trajectory& t) {
  if (t.Has(Channel::kU)) return t[Channel::kU];
  std::vector<double> u(t.size(), 0.0);
  const auto& x = t[Channel::kX];
  const auto& y = t[Channel::kY];
  const auto& psi = t[Channel::kPsi];
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < t.size() ? i + 1 : i;
    const double dt = t.t[b] - t.t[a];
    u[i] = ((x[b] - x[a]) * std::cos(psi[i]) + (y[b] - y[a]) * std::sin(psi[i])) / dt;
  }
  return u;
}

}  // namespace

void ComputeStopping(const Trajectory& trajectory, const StoppingInput& input, StoppingCharacteristics* result) {
  const Trajectory& t = trajectory;
  if (t.size() < 2) throw InputError("stopping: the record has fewer than two samples");
  if (!t.Has(Channel::kX) || !t.Has(Channel::kY) || !t.Has(Channel::kPsi)) {
    throw InputError("stopping: the record needs x_m, y_m and psi_deg");
  }
  if (!(input.length > 0) || !std::isfinite(input.length)) throw InputError("stopping: the length must be positive");
  if (!(input.stop_fraction > 0 && input.stop_fraction < 1)) throw InputError("stopping: stop_fraction in (0, 1)");
  if (!(input.order_time >= t.t.front() && input.order_time < t.t.back())) {
    throw InputError("stopping: the astern order at t = " + internal::FormatNumber(input.order_time) +
                     " s lies outside the record [" + internal::FormatNumber(t.t.front()) + ", " +
                     internal::FormatNumber(t.t.back()) + "] s");
  }
  for (Channel c : {Channel::kX, Channel::kY, Channel::kPsi}) {
    for (double v : t[c]) {
      if (!std::isfinite(v)) throw InputError("stopping: the record has missing or non-finite positions or headings");
    }
  }
  StoppingCharacteristics out;
  out.order_time = input.order_time;
  out.length = input.length;
  const std::vector<double> u = SurgeSpeed(t);
  const double x0 = InterpolateLinear(t.t, t[Channel::kX], input.order_time);
  const double y0 = InterpolateLinear(t.t, t[Channel::kY], input.order_time);
  out.psi0 = InterpolateLinear(t.t, t[Channel::kPsi], input.order_time);
  const double u_order = InterpolateLinear(t.t, u, input.order_time);
  out.approach_speed = input.approach_speed > 0 ? input.approach_speed : u_order;
  if (!(out.approach_speed > 0)) throw InputError("stopping: the ship is not moving ahead at the astern order");
  const double threshold = input.stop_fraction * out.approach_speed;

  // The first sample after the order, then the stop: u down to the threshold, else the first minimum of u.
  std::size_t i = 0;
  while (i < t.size() && t.t[i] <= input.order_time) ++i;
  std::optional<double> t_stop;
  double prev_t = input.order_time, prev_u = u_order;
  for (; i < t.size(); ++i) {
    if (!std::isfinite(u[i])) continue;
    // (A simulation that ends at the stop records u there to the event location's accuracy.)
    if (u[i] <= threshold + 1e-6 * out.approach_speed) {
      const double w = prev_u > u[i] ? (prev_u - threshold) / (prev_u - u[i]) : 1.0;
      t_stop = prev_t + std::clamp(w, 0.0, 1.0) * (t.t[i] - prev_t);
      out.stop_criterion = "speed below " + internal::FormatNumber(100.0 * input.stop_fraction) +
                           " % of the approach speed";
      break;
    }
    prev_t = t.t[i];
    prev_u = u[i];
  }
  if (!t_stop) {
    // No stop to 1 %: the first minimum of u after the order (u increasing again over two samples).
    std::size_t j = 0;
    while (j < t.size() && t.t[j] <= input.order_time) ++j;
    for (; j + 2 < t.size(); ++j) {
      if (u[j + 1] > u[j] && u[j + 2] > u[j + 1] && u[j] < 0.5 * out.approach_speed) {
        t_stop = t.t[j];
        out.stop_criterion = "first speed minimum";
        out.notes.push_back("the speed never falls below " + internal::FormatNumber(100.0 * input.stop_fraction) +
                            " % of the approach speed: the stop is the first minimum of u");
        break;
      }
    }
  }
  if (t_stop) {
    out.time_to_stop = *t_stop - input.order_time;
    const double xs = InterpolateLinear(t.t, t[Channel::kX], *t_stop);
    const double ys = InterpolateLinear(t.t, t[Channel::kY], *t_stop);
    const double c = std::cos(out.psi0), s = std::sin(out.psi0);
    out.head_reach = c * (xs - x0) + s * (ys - y0);
    const double eta = -s * (xs - x0) + c * (ys - y0);
    out.lateral_deviation = std::abs(eta);
    out.lateral_side = eta > 0 ? 1 : (eta < 0 ? -1 : 0);
    out.heading_change = InterpolateLinear(t.t, t[Channel::kPsi], *t_stop) - out.psi0;
    // Path length: the samples between, with the order and the stop as end points.
    double length = 0.0, px = x0, py = y0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t.t[k] <= input.order_time) continue;
      if (t.t[k] >= *t_stop) break;
      length += std::hypot(t[Channel::kX][k] - px, t[Channel::kY][k] - py);
      px = t[Channel::kX][k];
      py = t[Channel::kY][k];
    }
    length += std::hypot(xs - px, ys - py);
    out.track_reach = length;
  } else {
    out.notes.push_back("the ship is not dead in the water by the end of the record: no stopping distances");
  }
  out.imo.push_back(CheckImoTrackReach(out.track_reach, input.length, input.track_reach_limit_L));
  *result = out;
}

Json ToJson(const StoppingCharacteristics& r) {
  using internal::NumberOrNull;
  using internal::RatioOrNull;
  const double l = r.length;
  Json j = Json::Object();
  j.Set("manoeuvre", "stopping");
  j.Set("length_m", l);
  j.Set("approach_speed_mps", r.approach_speed);
  j.Set("order_time_s", r.order_time);
  j.Set("psi0_deg", RadToDeg(r.psi0));
  j.Set("time_to_stop_s", NumberOrNull(r.time_to_stop));
  j.Set("head_reach_m", NumberOrNull(r.head_reach));
  j.Set("track_reach_m", NumberOrNull(r.track_reach));
  j.Set("lateral_deviation_m", NumberOrNull(r.lateral_deviation));
  j.Set("lateral_deviation_side", r.lateral_side == 0 ? Json() : Json(internal::SideName(r.lateral_side)));
  j.Set("heading_change_deg", NumberOrNull(r.heading_change, kRadToDeg));
  j.Set("head_reach_L", RatioOrNull(r.head_reach, l));
  j.Set("track_reach_L", RatioOrNull(r.track_reach, l));
  j.Set("lateral_deviation_L", RatioOrNull(r.lateral_deviation, l));
  j.Set("stop_criterion", r.stop_criterion);
  const bool evaluated = !r.imo.empty() && r.imo.front().evaluated;
  j.Set("imo_stopping_pass", evaluated ? Json(r.imo.front().pass) : Json());
  j.Set("imo", ToJson(r.imo));
  j.Set("notes", internal::ToJson(r.notes));
  return j;
}

}  // namespace shipfit
