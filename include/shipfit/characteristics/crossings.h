// Crossings and extrema of a sampled signal: the interpolation layer under every manoeuvre
// characteristic (docs/characteristics.md §1, standards.md §1).
//
// A PiecewiseSignal is a scalar signal known at sample times t_0 < t_1 < ... < t_{n-1}. Between
// samples it is
//   - a cubic Hermite polynomial when the derivative is sampled too (heading with the yaw rate r,
//     positions with the earth-frame velocities), or
//   - linear otherwise (measured data without velocities).
// The same interpolant is used for crossing times, values at those times, extrema and path length,
// so measured and simulated runs go through one code path.
//
// Crossings are interpolated, never "first sample past": for a threshold theta the first interval
// with g_k < theta <= g_{k+1} is located on the samples, then the root of interpolant - theta is
// found inside it (closed form when linear, bracketed bisection on the cubic when Hermite).
//
// Extrema (overshoot peaks, maximum advance): the largest sample m in the window is refined
//   - when slopes are sampled: the time is the linearly interpolated zero of the sampled slope in an
//     interval adjacent to m (the "zero crossing of r"), the value is the Hermite interpolant at that
//     time (ExtremumMethod::kSlopeZero);
//   - otherwise: the vertex of the parabola through samples m-1, m, m+1 gives time and value
//     (ExtremumMethod::kParabola). Both are exact on a locally quadratic signal.
//
//   PiecewiseSignal heading(t, s_dpsi, s_r);                  // Hermite
//   std::optional<double> t90 = heading.FindUpCrossing(kPi / 2, t_execute);
//   std::optional<Extremum> peak = heading.FindMaximum(t2, t3);
//
// Common mistakes: passing an unwrapped-vs-wrapped heading (the heading must be unwrapped, or the
// crossing search sees 2 pi jumps); passing slopes in deg/s with values in rad; expecting
// FindUpCrossing to report a threshold the signal starts above (it needs g < theta first).
#ifndef SHIPFIT_CHARACTERISTICS_CROSSINGS_H_
#define SHIPFIT_CHARACTERISTICS_CROSSINGS_H_

#include <cstddef>
#include <optional>
#include <vector>

namespace shipfit {

// How an extremum was refined between samples.
enum class ExtremumMethod {
  kSlopeZero,  // time: linear zero of the sampled slope; value: Hermite interpolant there
  kParabola,   // vertex of the parabola through the three samples around the largest one
};

struct Extremum {
  double time = 0.0;   // [s]
  double value = 0.0;  // in the signal's unit
  ExtremumMethod method = ExtremumMethod::kParabola;
};

class PiecewiseSignal {
 public:
  PiecewiseSignal() = default;
  // Linear interpolation between samples.
  // @pre t strictly increasing, values.size() == t.size() >= 2 (checked: aborts otherwise).
  PiecewiseSignal(std::vector<double> t, std::vector<double> values);
  // Cubic Hermite interpolation with sampled derivatives `slopes` (unit of values per second).
  PiecewiseSignal(std::vector<double> t, std::vector<double> values, std::vector<double> slopes);

  bool IsHermite() const { return !slopes_.empty(); }
  std::size_t size() const { return t_.size(); }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& values() const { return values_; }
  // Empty for a linear signal.
  const std::vector<double>& slopes() const { return slopes_; }
  double start_time() const { return t_.front(); }
  double end_time() const { return t_.back(); }

  // The signal multiplied by `factor` (values and slopes).
  PiecewiseSignal Scaled(double factor) const;

  // The interpolant and its time derivative at `time`. @pre start_time() <= time <= end_time().
  double Value(double time) const;
  double Derivative(double time) const;

  // The first time >= t_from at which the signal rises through `threshold`: the first sample
  // interval (the one containing t_from counting from t_from) with value < threshold at its start
  // and >= threshold at its end, refined on the interpolant. nullopt when the record ends first.
  std::optional<double> FindUpCrossing(double threshold, double t_from) const;

  // The maximum of the signal over the samples in [t_from, t_to], refined between samples (see the
  // file comment). nullopt when no sample lies in the window, or when the maximum is not a peak
  // inside the record (the signal still rises at the end of the record, or the largest sample is at
  // the edge of the window with a larger neighbour outside it).
  std::optional<Extremum> FindMaximum(double t_from, double t_to) const;

  // The mean of the interpolant over [t_from, t_to] (exact integral / duration).
  // @pre start_time() <= t_from < t_to <= end_time().
  double Mean(double t_from, double t_to) const;

 private:
  // Index k of the interval [t_k, t_{k+1}] that contains `time` (the last one at the end time).
  std::size_t IntervalOf(double time) const;
  double ValueIn(std::size_t k, double time) const;
  double DerivativeIn(std::size_t k, double time) const;

  std::vector<double> t_;
  std::vector<double> values_;
  std::vector<double> slopes_;
};

// The length of the planar curve (x(t), y(t)) between t_from and t_to, integrating the speed of the
// interpolants (5-point Gauss-Legendre per sample interval; a sum of chords for linear signals).
// @pre x and y share their sample times; start_time() <= t_from <= t_to <= end_time().
double ArcLength(const PiecewiseSignal& x, const PiecewiseSignal& y, double t_from, double t_to);

}  // namespace shipfit

#endif  // SHIPFIT_CHARACTERISTICS_CROSSINGS_H_
