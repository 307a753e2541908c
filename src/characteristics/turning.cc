#include "shipfit/characteristics/turning.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "report_helpers.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {

namespace {

using internal::FormatNumber;
using internal::RequirePositive;
using internal::RequireSide;

constexpr char kContext[] = "turning circle";
// Gauss-Newton iterations of the geometric circle fit (it converges in a few from the algebraic
// start on any arc longer than a few degrees).
constexpr int kCircleFitIterations = 20;

// Least-squares circle through the points: the algebraic (Kasa) fit on centred coordinates as a
// start, then Gauss-Newton on the geometric distances |p - c| - R. Returns the diameter, or
// nullopt with fewer than three points or a degenerate (collinear) set.
std::optional<double> FitCircleDiameter(const std::vector<double>& x, const std::vector<double>& y) {
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  if (n < 3) return std::nullopt;
  double mx = 0.0, my = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double xi = x[i] - mx, yi = y[i] - my;
    a(i, 0) = xi;
    a(i, 1) = yi;
    a(i, 2) = 1.0;
    b(i) = -(xi * xi + yi * yi);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 3) return std::nullopt;
  const Eigen::Vector3d def = qr.solve(b);
  Eigen::Vector3d p(-0.5 * def(0), -0.5 * def(1), 0.0);  // centre (a, b) and radius R
  const double r2 = p(0) * p(0) + p(1) * p(1) - def(2);
  if (!(r2 > 0.0)) return std::nullopt;
  p(2) = std::sqrt(r2);
  for (int iteration = 0; iteration < kCircleFitIterations; ++iteration) {
    Eigen::MatrixXd jac(n, 3);
    Eigen::VectorXd res(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double dx = x[i] - mx - p(0), dy = y[i] - my - p(1);
      const double rho = std::hypot(dx, dy);
      if (rho == 0.0) return std::nullopt;
      res(i) = rho - p(2);
      jac(i, 0) = -dx / rho;
      jac(i, 1) = -dy / rho;
      jac(i, 2) = -1.0;
    }
    const Eigen::Vector3d step = jac.colPivHouseholderQr().solve(-res);
    p += step;
    if (!p.allFinite()) return std::nullopt;
    if (step.norm() <= 1e-13 * std::abs(p(2))) break;
  }
  if (!(p(2) > 0.0)) return std::nullopt;
  return 2.0 * p(2);
}

void ValidateInput(const TurningInput& input) {
  RequireSide(input.side, kContext);
  RequirePositive(input.length, "length L", kContext);
  RequirePositive(input.approach_speed, "approach speed U0", kContext);
  RequirePositive(input.rudder_deg, "rudder angle", kContext);
}

// The steady window in record time, see TurningOptions.
struct SteadyWindow {
  bool found = false;
  bool fallback = false;       // the last (end - start) degrees of a shorter record
  double start = 0.0;          // [s] record clock
  double end = 0.0;            // [s]
  double start_heading = 0.0;  // [rad] s*dpsi
  double end_heading = 0.0;    // [rad]
};

SteadyWindow FindSteadyWindow(const PiecewiseSignal& g, double t_e, const TurningOptions& options,
                              std::vector<std::string>* notes) {
  SteadyWindow w;
  const double width_deg = options.steady_window_end_deg - options.steady_window_start_deg;
  const double g_end_deg = RadToDeg(g.values().back());
  const std::optional<double> start = g.FindUpCrossing(DegToRad(options.steady_window_start_deg), t_e);
  const std::optional<double> end =
      start ? g.FindUpCrossing(DegToRad(options.steady_window_end_deg), *start) : std::nullopt;
  if (start && end) {
    w.found = true;
    w.start = *start;
    w.end = *end;
    w.start_heading = DegToRad(options.steady_window_start_deg);
    w.end_heading = DegToRad(options.steady_window_end_deg);
    return w;
  }
  const double fallback_start_deg = g_end_deg - width_deg;
  if (fallback_start_deg >= options.steady_window_min_start_deg) {
    const std::optional<double> fallback_start = g.FindUpCrossing(DegToRad(fallback_start_deg), t_e);
    if (fallback_start && *fallback_start < g.end_time()) {
      w.found = true;
      w.fallback = true;
      w.start = *fallback_start;
      w.end = g.end_time();
      w.start_heading = DegToRad(fallback_start_deg);
      w.end_heading = g.values().back();
      notes->push_back("record ends at " + FormatNumber(g_end_deg) + " deg: steady values over its last " +
                       FormatNumber(width_deg) + " deg [" + FormatNumber(fallback_start_deg) + ", " +
                       FormatNumber(g_end_deg) + "] deg instead of [" +
                       FormatNumber(options.steady_window_start_deg) + ", " +
                       FormatNumber(options.steady_window_end_deg) + "] deg");
      return w;
    }
  }
  notes->push_back("steady turn not reached: the record ends at " + FormatNumber(g_end_deg) +
                   " deg, a steady window needs " + FormatNumber(width_deg) +
                   " deg starting at >= " + FormatNumber(options.steady_window_min_start_deg) + " deg");
  return w;
}

std::vector<double> Speed(const Trajectory& trajectory) {
  const std::vector<double>& u = trajectory[Channel::kU];
  const std::vector<double>& v = trajectory[Channel::kV];
  std::vector<double> speed(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) speed[k] = std::hypot(u[k], v[k]);
  return speed;
}

}  // namespace

bool TurningOptions::IsValid(std::string* why) const {
  const auto fail = [why](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (!std::isfinite(steady_window_start_deg) || !std::isfinite(steady_window_end_deg) ||
      !(steady_window_start_deg > 0.0 && steady_window_end_deg > steady_window_start_deg)) {
    return fail("steady window must satisfy 0 < start < end, got [" + FormatNumber(steady_window_start_deg) +
                ", " + FormatNumber(steady_window_end_deg) + "] deg");
  }
  if (!std::isfinite(steady_window_min_start_deg) || !(steady_window_min_start_deg > 0.0) ||
      steady_window_min_start_deg > steady_window_start_deg) {
    return fail("steady_window_min_start_deg must be in (0, steady_window_start_deg], got " +
                FormatNumber(steady_window_min_start_deg));
  }
  if (!std::isfinite(max_search_end_deg) || !(max_search_end_deg > 180.0)) {
    return fail("max_search_end_deg must be > 180 deg, got " + FormatNumber(max_search_end_deg));
  }
  if (!(steady_yaw_rate_tolerance > 0.0) || !std::isfinite(steady_yaw_rate_tolerance)) {
    return fail("steady_yaw_rate_tolerance must be > 0, got " + FormatNumber(steady_yaw_rate_tolerance));
  }
  return frame.IsValid(why);
}

namespace {

// t90, t180 and the advance, transfer and tactical diameter at them; the maximum advance and transfer up to
// max_search_end_deg of heading change (or the end of the record).
void MeasureCrossings(const ManoeuvreTrack& track, int s, double t_e, const TurningOptions& options,
                      TurningCharacteristics* out) {
  const PiecewiseSignal& g = track.heading_change();
  const double t_end = track.end_time();
  const double g_end_deg = RadToDeg(g.values().back());

  // Heading crossings.
  const std::optional<double> t90 = g.FindUpCrossing(DegToRad(90.0), t_e);
  const std::optional<double> t180 = t90 ? g.FindUpCrossing(DegToRad(180.0), *t90) : std::nullopt;
  if (t90) out->t90 = *t90 - t_e;
  if (t180) out->t180 = *t180 - t_e;
  if (!t90)
    out->notes.push_back("90 deg heading change not reached (record ends at " + FormatNumber(g_end_deg) +
                         " deg)");
  if (t90 && !t180) {
    out->notes.push_back("180 deg heading change not reached (record ends at " + FormatNumber(g_end_deg) +
                         " deg)");
  }

  // Positions at the crossings, and the maxima.
  if (!track.HasPosition()) return;
  const PiecewiseSignal& xi = track.xi();
  const PiecewiseSignal& eta = track.eta();
  if (t90) {
    out->advance = xi.Value(*t90);
    out->transfer = s * eta.Value(*t90);
  }
  if (t180) out->tactical_diameter = s * eta.Value(*t180);
  const std::optional<double> t_search = g.FindUpCrossing(DegToRad(options.max_search_end_deg), t_e);
  const double search_end = t_search ? *t_search : t_end;
  const std::optional<Extremum> max_xi = xi.FindMaximum(t_e, search_end);
  const std::optional<Extremum> max_eta = eta.Scaled(s).FindMaximum(t_e, search_end);
  if (max_xi) out->max_advance = max_xi->value;
  if (max_eta) out->max_transfer = max_eta->value;
  if (!max_xi) out->notes.push_back("maximum advance not reached: xi still grows at the end of the record");
  if (!max_eta)
    out->notes.push_back("maximum transfer not reached: s*eta still grows at the end of the record");
}

// r_s over the steady window [wa, wb]: the time mean of r, or the heading change over the window (the same thing
// when r = psi'). With r recorded, also the spread of |r| over the window, noted when the turn is not steady.
void MeasureSteadyYawRate(const Trajectory& trajectory, const PiecewiseSignal& g, int s, double wa, double wb,
                          const TurningOptions& options, TurningCharacteristics* out) {
  const std::vector<double>& t = trajectory.t;
  if (!trajectory.Has(Channel::kR)) {
    out->steady_yaw_rate = s * (g.Value(wb) - g.Value(wa)) / (wb - wa);
    return;
  }
  const std::vector<double>& r = trajectory[Channel::kR];
  out->steady_yaw_rate = PiecewiseSignal(t, r).Mean(wa, wb);
  // Spread of |r| over the samples in the window.
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < wa || t[k] > wb) continue;
    r_min = std::min(r_min, std::abs(r[k]));
    r_max = std::max(r_max, std::abs(r[k]));
  }
  if (r_max >= r_min && *out->steady_yaw_rate != 0.0) {
    out->steady_yaw_rate_variation = (r_max - r_min) / std::abs(*out->steady_yaw_rate);
    if (*out->steady_yaw_rate_variation > options.steady_yaw_rate_tolerance) {
      out->notes.push_back("|r| varies by " + FormatNumber(100.0 * *out->steady_yaw_rate_variation) +
                           " % over the steady window: turn not steady (current, or window too early)");
    }
  }
}

// The steady-turn values over a found steady window: r_s, V_s, the drift angle, the steady diameter from
// 2 V_s / r_s and from a circle fitted to the track.
void MeasureSteadyTurn(const Trajectory& trajectory, const ManoeuvreTrack& track, const SteadyWindow& window, int s,
                       double t_e, bool has_uv, const TurningOptions& options, TurningCharacteristics* out) {
  const std::vector<double>& t = trajectory.t;
  const double wa = window.start, wb = window.end;
  out->steady_window_start = wa - t_e;
  out->steady_window_end = wb - t_e;
  out->steady_window_start_heading = window.start_heading;
  out->steady_window_end_heading = window.end_heading;
  MeasureSteadyYawRate(trajectory, track.heading_change(), s, wa, wb, options, out);
  // V_s: time mean of sqrt(u^2 + v^2), or the track length over the window.
  if (has_uv) {
    out->steady_speed = PiecewiseSignal(t, Speed(trajectory)).Mean(wa, wb);
    std::vector<double> beta(t.size());
    const std::vector<double>& u = trajectory[Channel::kU];
    const std::vector<double>& v = trajectory[Channel::kV];
    for (std::size_t k = 0; k < t.size(); ++k) beta[k] = std::atan2(-v[k], u[k]);
    out->steady_drift = PiecewiseSignal(t, beta).Mean(wa, wb);
  } else if (track.HasPosition()) {
    out->steady_speed = track.PathLength(wa, wb) / (wb - wa);
  }
  if (out->steady_speed && *out->steady_yaw_rate != 0.0) {
    out->steady_turning_diameter = 2.0 * *out->steady_speed / std::abs(*out->steady_yaw_rate);
  }
  if (out->steady_speed && out->initial_speed > 0.0)
    out->steady_speed_ratio = *out->steady_speed / out->initial_speed;
  if (track.HasPosition()) {
    std::vector<double> xs, ys;
    xs.push_back(track.xi().Value(wa));
    ys.push_back(track.eta().Value(wa));
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] <= wa || t[k] >= wb) continue;
      xs.push_back(track.xi().values()[k]);
      ys.push_back(track.eta().values()[k]);
    }
    xs.push_back(track.xi().Value(wb));
    ys.push_back(track.eta().Value(wb));
    out->steady_turning_diameter_fit = FitCircleDiameter(xs, ys);
    if (!out->steady_turning_diameter_fit) out->notes.push_back("circle fit over the steady window failed");
  }
}

}  // namespace

void ComputeTurning(const Trajectory& trajectory, const TurningInput& input, const TurningOptions& options,
                    TurningCharacteristics* result) {
  SHIPFIT_CHECK(result != nullptr);
  ValidateTrajectory(trajectory, kContext);
  ValidateInput(input);
  std::string why;
  if (!options.IsValid(&why)) throw InputError(std::string(kContext) + ": invalid options: " + why);

  TurningCharacteristics out;
  const int s = input.side;
  out.length = input.length;
  out.approach_speed = input.approach_speed;
  out.rudder_deg = input.rudder_deg;
  const double t_e = ResolveExecuteTime(trajectory, input.execute_time, kContext);
  out.rudder_side_checked = CheckRudderSide(trajectory, s, t_e, DegToRad(input.rudder_deg),
                                            options.frame.rudder_check_fraction, kContext);
  if (!out.rudder_side_checked) {
    out.notes.push_back(
        trajectory.Has(Channel::kDelta)
            ? "rudder never reached the check size after the execute: turn side not cross-checked"
            : "no rudder channel: turn side taken from the input, not cross-checked");
  }

  const ManoeuvreTrack track(trajectory, s, t_e, options.frame);
  out.frame = track.frame();
  out.notes.insert(out.notes.end(), track.notes().begin(), track.notes().end());
  MeasureCrossings(track, s, t_e, options, &out);

  // Steady window.
  const SteadyWindow window = FindSteadyWindow(track.heading_change(), t_e, options, &out.notes);
  out.steady_window_fallback = window.fallback;

  const bool has_uv = trajectory.Has(Channel::kU) && trajectory.Has(Channel::kV);
  // V_0: at the execute, or the mean over the approach window psi0 was taken from.
  if (has_uv) {
    const PiecewiseSignal speed(trajectory.t, Speed(trajectory));
    const double used = out.frame.approach_window_used;
    out.initial_speed = used > 0.0 ? speed.Mean(t_e - used, t_e) : speed.Value(t_e);
  } else {
    out.initial_speed = input.approach_speed;
    out.notes.push_back("no u, v channels: V_0 is the approach speed argument, drift angle not available");
  }
  if (window.found) MeasureSteadyTurn(trajectory, track, window, s, t_e, has_uv, options, &out);

  out.imo.push_back(CheckImoAdvance(out.advance, input.length));
  out.imo.push_back(CheckImoTacticalDiameter(out.tactical_diameter, input.length));
  if (input.rudder_deg != 35.0) {
    out.notes.push_back(
        "IMO turning criteria are defined for 35 deg rudder (or the maximum permissible at the "
        "test speed); this run used " +
        FormatNumber(input.rudder_deg) + " deg");
  }
  *result = std::move(out);
}

Json ToJson(const TurningCharacteristics& r) {
  using internal::NumberOrNull;
  using internal::RatioOrNull;
  const double l = r.length;
  Json j = Json::Object();
  j.Set("manoeuvre", "turning_circle");
  j.Set("side", internal::SideName(r.frame.side));
  j.Set("rudder_deg", r.rudder_deg);
  j.Set("length_m", l);
  j.Set("approach_speed_mps", r.approach_speed);
  j.Set("execute_time_s", r.frame.execute_time);
  j.Set("psi0_deg", RadToDeg(r.frame.psi0));
  j.Set("approach_window_s", r.frame.approach_window_used);
  j.Set("advance_m", NumberOrNull(r.advance));
  j.Set("transfer_m", NumberOrNull(r.transfer));
  j.Set("tactical_diameter_m", NumberOrNull(r.tactical_diameter));
  j.Set("t90_s", NumberOrNull(r.t90));
  j.Set("t180_s", NumberOrNull(r.t180));
  j.Set("steady_turning_diameter_m", NumberOrNull(r.steady_turning_diameter));
  j.Set("steady_turning_diameter_fit_m", NumberOrNull(r.steady_turning_diameter_fit));
  j.Set("steady_speed_ratio", NumberOrNull(r.steady_speed_ratio));
  j.Set("steady_drift_deg", NumberOrNull(r.steady_drift, kRadToDeg));
  j.Set("max_advance_m", NumberOrNull(r.max_advance));
  j.Set("max_transfer_m", NumberOrNull(r.max_transfer));
  j.Set("advance_L", RatioOrNull(r.advance, l));
  j.Set("transfer_L", RatioOrNull(r.transfer, l));
  j.Set("tactical_diameter_L", RatioOrNull(r.tactical_diameter, l));
  j.Set("steady_turning_diameter_L", RatioOrNull(r.steady_turning_diameter, l));
  j.Set("steady_turning_diameter_fit_L", RatioOrNull(r.steady_turning_diameter_fit, l));
  j.Set("max_advance_L", RatioOrNull(r.max_advance, l));
  j.Set("max_transfer_L", RatioOrNull(r.max_transfer, l));
  j.Set("speed_loss_percent", r.steady_speed_ratio ? Json(100.0 * (1.0 - *r.steady_speed_ratio)) : Json());
  j.Set("initial_speed_mps", r.initial_speed);
  j.Set("steady_speed_mps", NumberOrNull(r.steady_speed));
  j.Set("steady_yaw_rate_degps", NumberOrNull(r.steady_yaw_rate, kRadToDeg));
  j.Set("steady_yaw_rate_variation", NumberOrNull(r.steady_yaw_rate_variation));
  j.Set("steady_window_s", r.steady_window_start
                               ? Json(std::vector<double>{*r.steady_window_start, *r.steady_window_end})
                               : Json());
  j.Set("steady_window_deg", r.steady_window_start_heading
                                 ? Json(std::vector<double>{RadToDeg(*r.steady_window_start_heading),
                                                            RadToDeg(*r.steady_window_end_heading)})
                                 : Json());
  j.Set("steady_window_fallback", r.steady_window_fallback);
  j.Set("rudder_side_checked", r.rudder_side_checked);
  j.Set("imo", ToJson(r.imo));
  j.Set("notes", internal::ToJson(r.notes));
  return j;
}

}  // namespace shipfit
