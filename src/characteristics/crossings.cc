#include "shipfit/characteristics/crossings.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "shipfit/core/error.h"

namespace shipfit {

namespace {

// Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGauss3Nodes[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr double kGauss3Weights[3] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};
constexpr double kGauss5Nodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                    0.9061798459386640};
constexpr double kGauss5Weights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                      0.4786286704993665, 0.2369268850561891};

// Sub-steps scanned inside a Hermite interval before bisecting, so that the first root is taken
// when the cubic crosses the threshold more than once.
constexpr int kRootScanSteps = 8;
// Bisection stops when the bracket no longer shrinks in double precision; this bounds it anyway.
constexpr int kMaxBisections = 200;

}  // namespace

PiecewiseSignal::PiecewiseSignal(std::vector<double> t, std::vector<double> values)
    : t_(std::move(t)), values_(std::move(values)) {
  SHIPFIT_CHECK(t_.size() >= 2);
  SHIPFIT_CHECK(values_.size() == t_.size());
  for (std::size_t k = 0; k + 1 < t_.size(); ++k) SHIPFIT_CHECK(t_[k] < t_[k + 1]);
}

PiecewiseSignal::PiecewiseSignal(std::vector<double> t, std::vector<double> values, std::vector<double> slopes)
    : PiecewiseSignal(std::move(t), std::move(values)) {
  SHIPFIT_CHECK(slopes.size() == t_.size());
  slopes_ = std::move(slopes);
}

PiecewiseSignal PiecewiseSignal::Scaled(double factor) const {
  PiecewiseSignal out = *this;
  for (double& v : out.values_) v *= factor;
  for (double& s : out.slopes_) s *= factor;
  return out;
}

std::size_t PiecewiseSignal::IntervalOf(double time) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), time);
  const std::size_t k = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
  return std::min(k, t_.size() - 2);
}

double PiecewiseSignal::ValueIn(std::size_t k, double time) const {
  const double ta = t_[k];
  const double tb = t_[k + 1];
  // Sample values are returned exactly, so the crossing bracket g_k < theta <= g_{k+1} holds on
  // the interpolant too.
  if (time == ta) return values_[k];
  if (time == tb) return values_[k + 1];
  const double h = tb - ta;
  const double tau = (time - ta) / h;
  const double d = values_[k + 1] - values_[k];
  if (!IsHermite()) return values_[k] + tau * d;
  // Hermite in increment form: exact (to rounding) for linear data, where c2 = c3 = 0.
  const double ma = h * slopes_[k];
  const double mb = h * slopes_[k + 1];
  const double c2 = 3.0 * d - 2.0 * ma - mb;
  const double c3 = ma + mb - 2.0 * d;
  return values_[k] + tau * (ma + tau * (c2 + tau * c3));
}

double PiecewiseSignal::DerivativeIn(std::size_t k, double time) const {
  const double h = t_[k + 1] - t_[k];
  const double d = values_[k + 1] - values_[k];
  if (!IsHermite()) return d / h;
  const double tau = (time - t_[k]) / h;
  const double ma = h * slopes_[k];
  const double mb = h * slopes_[k + 1];
  const double c2 = 3.0 * d - 2.0 * ma - mb;
  const double c3 = ma + mb - 2.0 * d;
  return (ma + tau * (2.0 * c2 + 3.0 * tau * c3)) / h;
}

double PiecewiseSignal::Value(double time) const {
  SHIPFIT_CHECK(time >= t_.front() && time <= t_.back());
  return ValueIn(IntervalOf(time), time);
}

double PiecewiseSignal::Derivative(double time) const {
  SHIPFIT_CHECK(time >= t_.front() && time <= t_.back());
  return DerivativeIn(IntervalOf(time), time);
}

std::optional<double> PiecewiseSignal::FindUpCrossing(double threshold, double t_from) const {
  SHIPFIT_CHECK(t_from >= t_.front() && t_from <= t_.back());
  if (t_from >= t_.back()) return std::nullopt;
  std::size_t k = IntervalOf(t_from);
  double lo_t = t_from;
  double lo_v = ValueIn(k, t_from);
  for (; k + 1 < t_.size(); ++k) {
    const double hi_t = t_[k + 1];
    const double hi_v = values_[k + 1];
    if (lo_v < threshold && threshold <= hi_v) {
      if (!IsHermite()) {
        // The linear interpolant through (lo_t, lo_v) and the end sample is the interval's line.
        return lo_t + (threshold - lo_v) / (hi_v - lo_v) * (hi_t - lo_t);
      }
      // Bracket the first root of H(t) - threshold on a coarse scan, then bisect.
      double a = lo_t;
      double b = hi_t;
      for (int i = 1; i <= kRootScanSteps; ++i) {
        const double ti = i == kRootScanSteps ? hi_t : lo_t + (hi_t - lo_t) * i / kRootScanSteps;
        if (ValueIn(k, ti) >= threshold) {
          b = ti;
          break;
        }
        a = ti;
      }
      for (int i = 0; i < kMaxBisections; ++i) {
        const double mid = 0.5 * (a + b);
        if (mid <= a || mid >= b) break;
        if (ValueIn(k, mid) >= threshold) {
          b = mid;
        } else {
          a = mid;
        }
      }
      return 0.5 * (a + b);
    }
    lo_t = hi_t;
    lo_v = hi_v;
  }
  return std::nullopt;
}

std::optional<Extremum> PiecewiseSignal::FindMaximum(double t_from, double t_to) const {
  SHIPFIT_CHECK(t_from <= t_to);
  const std::size_t n = t_.size();
  const std::size_t first =
      static_cast<std::size_t>(std::lower_bound(t_.begin(), t_.end(), t_from) - t_.begin());
  const std::size_t end = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t_to) - t_.begin());
  if (first >= end) return std::nullopt;
  std::size_t m = first;
  for (std::size_t j = first + 1; j < end; ++j) {
    if (values_[j] > values_[m]) m = j;
  }

  if (IsHermite()) {
    // The zero of the sampled slope next to the largest sample, interpolated linearly.
    std::optional<std::size_t> k;
    if (m >= 1 && slopes_[m - 1] > 0.0 && slopes_[m] <= 0.0) {
      k = m - 1;
    } else if (m + 1 < n && slopes_[m] > 0.0 && slopes_[m + 1] <= 0.0) {
      k = m;
    }
    if (k) {
      const double sa = slopes_[*k];
      const double sb = slopes_[*k + 1];
      double time = t_[*k] + sa / (sa - sb) * (t_[*k + 1] - t_[*k]);
      time = std::clamp(time, std::max(t_from, t_[*k]), std::min(t_to, t_[*k + 1]));
      return Extremum{time, ValueIn(*k, time), ExtremumMethod::kSlopeZero};
    }
    // Slopes inconsistent with the samples (noise): fall back to the parabola.
  }

  if (m < 1 || m + 1 >= n) return std::nullopt;  // the record ends at the maximum
  const double a = t_[m - 1], b = t_[m], c = t_[m + 1];
  const double ga = values_[m - 1], gb = values_[m], gc = values_[m + 1];
  if (ga > gb || gc > gb) return std::nullopt;  // a larger neighbour outside the window
  // Newton divided differences; the parabola is p(t) = ga + f_ab (t - a) + f_abc (t - a)(t - b).
  const double f_ab = (gb - ga) / (b - a);
  const double f_bc = (gc - gb) / (c - b);
  const double f_abc = (f_bc - f_ab) / (c - a);
  if (!(f_abc < 0.0)) return Extremum{b, gb, ExtremumMethod::kParabola};  // flat top
  const double time = std::clamp(0.5 * (a + b) - f_ab / (2.0 * f_abc), a, c);
  return Extremum{time, ga + f_ab * (time - a) + f_abc * (time - a) * (time - b), ExtremumMethod::kParabola};
}

double PiecewiseSignal::Mean(double t_from, double t_to) const {
  SHIPFIT_CHECK(t_from >= t_.front() && t_to <= t_.back() && t_from < t_to);
  double integral = 0.0;
  for (std::size_t k = IntervalOf(t_from); k + 1 < t_.size() && t_[k] < t_to; ++k) {
    const double lo = std::max(t_from, t_[k]);
    const double hi = std::min(t_to, t_[k + 1]);
    if (hi <= lo) continue;
    const double half = 0.5 * (hi - lo);
    const double mid = 0.5 * (hi + lo);
    // Three Gauss points integrate the cubic (and the line) exactly.
    for (int i = 0; i < 3; ++i) integral += half * kGauss3Weights[i] * ValueIn(k, mid + half * kGauss3Nodes[i]);
  }
  return integral / (t_to - t_from);
}

double ArcLength(const PiecewiseSignal& x, const PiecewiseSignal& y, double t_from, double t_to) {
  SHIPFIT_CHECK(x.times() == y.times());
  SHIPFIT_CHECK(t_from >= x.start_time() && t_to <= x.end_time() && t_from <= t_to);
  const std::vector<double>& t = x.times();
  double length = 0.0;
  std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t_from) - t.begin());
  k = k == 0 ? 0 : k - 1;
  for (; k + 1 < t.size() && t[k] < t_to; ++k) {
    const double lo = std::max(t_from, t[k]);
    const double hi = std::min(t_to, t[k + 1]);
    if (hi <= lo) continue;
    const double half = 0.5 * (hi - lo);
    const double mid = 0.5 * (hi + lo);
    for (int i = 0; i < 5; ++i) {
      const double ti = mid + half * kGauss5Nodes[i];
      length += half * kGauss5Weights[i] * std::hypot(x.Derivative(ti), y.Derivative(ti));
    }
  }
  return length;
}

}  // namespace shipfit
