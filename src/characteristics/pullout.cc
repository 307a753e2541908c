#include "shipfit/characteristics/pullout.h"

#include <cmath>

#include "report_helpers.h"
#include "shipfit/characteristics/crossings.h"
#include "shipfit/characteristics/manoeuvre_frame.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {

namespace {

using internal::FormatNumber;

constexpr char kContext[] = "pull-out";

// r from the heading by central differences (one-sided at the ends), for records without r.
std::vector<double> YawRateFromHeading(const std::vector<double>& t, const std::vector<double>& psi) {
  const std::size_t n = t.size();
  std::vector<double> r(n);
  r[0] = (psi[1] - psi[0]) / (t[1] - t[0]);
  r[n - 1] = (psi[n - 1] - psi[n - 2]) / (t[n - 1] - t[n - 2]);
  for (std::size_t k = 1; k + 1 < n; ++k) r[k] = (psi[k + 1] - psi[k - 1]) / (t[k + 1] - t[k - 1]);
  return r;
}

}  // namespace

bool PullOutOptions::IsValid(std::string* why) const {
  const auto fail = [why](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (!(residual_window > 0.0) || !std::isfinite(residual_window)) {
    return fail("residual_window must be > 0 s, got " + FormatNumber(residual_window));
  }
  if (!(fit_lower_fraction > 0.0 && fit_lower_fraction < fit_upper_fraction && fit_upper_fraction <= 1.0)) {
    return fail("need 0 < fit_lower_fraction < fit_upper_fraction <= 1, got " +
                FormatNumber(fit_lower_fraction) + ", " + FormatNumber(fit_upper_fraction));
  }
  if (min_fit_points < 2) return fail("min_fit_points must be >= 2, got " + std::to_string(min_fit_points));
  return true;
}

void ComputePullOut(const Trajectory& trajectory, const PullOutInput& input, const PullOutOptions& options,
                    PullOutCharacteristics* result) {
  SHIPFIT_CHECK(result != nullptr);
  ValidateTrajectory(trajectory, kContext, /*require_heading=*/false);
  if (!trajectory.Has(Channel::kR) && !trajectory.Has(Channel::kPsi)) {
    throw InputError(std::string(kContext) +
                     ": the record has neither a yaw-rate (r) nor a heading (psi) channel");
  }
  std::string why;
  if (!options.IsValid(&why)) throw InputError(std::string(kContext) + ": invalid options: " + why);
  const std::vector<double>& t = trajectory.t;
  const double t_r = input.release_time;
  if (!std::isfinite(t_r) || t_r < t.front() || t_r >= t.back()) {
    throw InputError(std::string(kContext) + ": release time " + FormatNumber(t_r) +
                     " s is outside the record [" + FormatNumber(t.front()) + ", " + FormatNumber(t.back()) +
                     ") s");
  }

  PullOutCharacteristics out;
  out.release_time = t_r;
  out.yaw_rate_from_heading = !trajectory.Has(Channel::kR);
  const std::vector<double> r =
      out.yaw_rate_from_heading ? YawRateFromHeading(t, trajectory[Channel::kPsi]) : trajectory[Channel::kR];
  if (out.yaw_rate_from_heading) out.notes.push_back("no r channel: yaw rate from central differences of psi");
  const PiecewiseSignal r_signal(t, r);
  out.initial_yaw_rate = r_signal.Value(t_r);

  // Residual: mean (and scatter) over the last residual_window seconds, all after the release.
  const double t_end = t.back();
  double reference = 0.0;
  if (t_end - t_r >= options.residual_window) {
    const double wa = t_end - options.residual_window;
    out.residual_yaw_rate = r_signal.Mean(wa, t_end);
    reference = *out.residual_yaw_rate;
    double sum2 = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < wa) continue;
      sum2 += (r[k] - reference) * (r[k] - reference);
      ++count;
    }
    if (count >= 2) out.residual_yaw_rate_std = std::sqrt(sum2 / (count - 1));
    if (out.initial_yaw_rate != 0.0) out.residual_ratio = reference / out.initial_yaw_rate;
  } else {
    out.notes.push_back("record ends " + FormatNumber(t_end - t_r) + " s after the release, shorter than the " +
                        FormatNumber(options.residual_window) +
                        " s residual window: residual not determined, the decay fit assumes r -> 0");
  }

  // Log-linear fit of the normalised excess d = (r - r_ref) / (r_0 - r_ref).
  const double excess0 = out.initial_yaw_rate - reference;
  if (excess0 == 0.0) {
    out.notes.push_back("r at the release equals the residual: no decay to fit");
  } else {
    double s_t = 0.0, s_y = 0.0, s_tt = 0.0, s_ty = 0.0, s_yy = 0.0;
    int n = 0;
    bool started = false;
    double first = 0.0, last = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] <= t_r) continue;
      const double d = (r[k] - reference) / excess0;
      if (!started) {
        if (d > options.fit_upper_fraction) continue;
        started = true;
      }
      if (d < options.fit_lower_fraction) break;
      const double tk = t[k] - t_r;
      const double y = std::log(d);
      if (n == 0) first = tk;
      last = tk;
      s_t += tk;
      s_y += y;
      s_tt += tk * tk;
      s_ty += tk * y;
      s_yy += y * y;
      ++n;
    }
    out.fit_points = n;
    const double det = n * s_tt - s_t * s_t;
    if (n >= options.min_fit_points && det > 0.0) {
      const double slope = (n * s_ty - s_t * s_y) / det;
      out.fit_start = first;
      out.fit_end = last;
      const double syy = n * s_yy - s_y * s_y;
      if (syy > 0.0) out.fit_r_squared = (n * s_ty - s_t * s_y) * (n * s_ty - s_t * s_y) / (det * syy);
      if (slope < 0.0) {
        out.time_constant = -1.0 / slope;
      } else {
        out.notes.push_back("the yaw-rate excess does not decay: no time constant");
      }
    } else {
      out.notes.push_back(
          "only " + std::to_string(n) + " samples between " + FormatNumber(options.fit_upper_fraction) +
          " and " + FormatNumber(options.fit_lower_fraction) + " of the initial excess: no time constant");
    }
  }
  *result = std::move(out);
}

Json ToJson(const PullOutCharacteristics& r) {
  using internal::NumberOrNull;
  Json j = Json::Object();
  j.Set("manoeuvre", "pull_out");
  j.Set("release_time_s", r.release_time);
  j.Set("initial_yaw_rate_degps", RadToDeg(r.initial_yaw_rate));
  j.Set("residual_yaw_rate_degps", NumberOrNull(r.residual_yaw_rate, kRadToDeg));
  j.Set("residual_yaw_rate_std_degps", NumberOrNull(r.residual_yaw_rate_std, kRadToDeg));
  j.Set("residual_ratio", NumberOrNull(r.residual_ratio));
  j.Set("time_constant_s", NumberOrNull(r.time_constant));
  j.Set("fit_window_s", r.fit_start ? Json(std::vector<double>{*r.fit_start, *r.fit_end}) : Json());
  j.Set("fit_points", r.fit_points);
  j.Set("fit_r_squared", NumberOrNull(r.fit_r_squared));
  j.Set("yaw_rate_from_heading", r.yaw_rate_from_heading);
  j.Set("notes", internal::ToJson(r.notes));
  return j;
}

}  // namespace shipfit
