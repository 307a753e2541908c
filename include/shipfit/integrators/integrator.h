// Explicit Runge-Kutta integration, one driver fed by the tableaus of tableau.h (one table per scheme):
// fixed-step RK4, adaptive Cash-Karp 4(5) and Dormand-Prince 5(4). It is the one stepper of
// simulation (double, adaptive) and identification (ceres::Jet, fixed-step RK4 with a step set
// per sample interval by set_step()).
//
//   Integrator<7, MySystem> integ(options, system, scale);  // scale: a nominal size per component
//   integ.Reset(0.0, x0);
//   while (integ.t() < t_end) {
//     if (!integ.Step(t_end)) break;                 // one accepted step, never past t_end
//     x_mid = integ.Interpolate(0.5 * (integ.t_prev() + integ.t()));   // dense output
//   }
//
// The system is any callable `void(double t, const Vector& x, Vector* x_dot)`. Discontinuities
// (a rudder command switch) are step boundaries: step to the switch time with Step(t_switch) or
// StepFromPreviousTo(t_event), change the system's input, then Reset() there.
//
// Error control (adaptive methods): the weighted RMS norm of the embedded error estimate with
// weights 1 / (atol_i + rtol max(|x_i|, |x_new_i|)), rtol = tolerance, atol_i = tolerance * scale_i;
// the step factor follows IntegratorOptions::step_control (StepControl: 0.9 err^(-1/5), bounded to
// [0.2, 5], no growth right after a rejection).
// Adaptive steps are for double only: under Jets use fixed steps (identification.md §3); the
// error norm looks at the scalar part only.
#ifndef SHIPFIT_INTEGRATORS_INTEGRATOR_H_
#define SHIPFIT_INTEGRATORS_INTEGRATOR_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "shipfit/core/options.h"
#include "shipfit/core/scalar.h"
#include "shipfit/integrators/tableau.h"

namespace shipfit {

// Integrator tolerances by role: the one place of each default.
constexpr double kDefaultTolerance = 1e-6;      // a simulation: simulate, predict, uncertainty, the GUI
constexpr double kReferenceTolerance = 1e-8;    // reference runs: validation and the report's simulations
constexpr double kSensitivityTolerance = 1e-9;  // finite-difference sensitivities: the metric noise stays
                                                // ~1e-8 of the change a relative step makes

// The step-size policy of the adaptive methods (Hairer, Norsett & Wanner I, II.4): after an
// accepted step with error norm err <= 1 the next step is h * clamp(safety err^(-exponent),
// min_factor, max_factor) (max_factor for err = 0), at most 1 right after a rejection; a rejected
// step is retried with h * max(min_factor, safety err^(-exponent)).
struct StepControl {
  double safety = 0.9;
  double min_factor = 0.2;   // the strongest shrink per step
  double max_factor = 5.0;   // the strongest growth per step
  double exponent = 0.2;     // 1 / (q + 1) for an error estimate of order q (4 for both embedded pairs)
  bool no_growth_after_rejection = true;
  // A step below min_relative_step max(1, |t|) [s] is an underflow: Step() fails.
  double min_relative_step = 1e-12;

  // Each field's range; the message names the field ("step_control.safety must be in (0, 1], got 1.5").
  bool IsValid(std::string* why) const {
    if (!CheckRange("step_control.safety", safety, 0.0, 1.0, why, "", /*open_low=*/true)) return false;
    if (!CheckRange("step_control.min_factor", min_factor, 0.0, 1.0, why, "", /*open_low=*/true)) return false;
    if (!(max_factor >= 1) || !std::isfinite(max_factor)) {
      *why = "step_control.max_factor must be a finite number >= 1, got " + FormatDouble(max_factor);
      return false;
    }
    if (!(exponent > 0) || !std::isfinite(exponent)) {
      *why = "step_control.exponent must be a positive number, got " + FormatDouble(exponent);
      return false;
    }
    if (!(min_relative_step > 0 && min_relative_step < 1)) {
      *why = "step_control.min_relative_step must be in (0, 1), got " + FormatDouble(min_relative_step);
      return false;
    }
    return true;
  }
};

struct IntegratorOptions {
  IntegratorType type = IntegratorType::kDormandPrince;
  double tolerance = kDefaultTolerance;  // adaptive: relative tolerance (absolute = tolerance * scale)
  double step = 0.05;        // RK4: fixed step [s]
  double max_step = 0.0;     // adaptive: largest step [s], 0 = unlimited
  double initial_step = 0.0; // adaptive: first step [s], 0 = automatic (Hairer-Wanner estimate)
  long max_steps = 50000000; // safety net against runaway integrations
  StepControl step_control;  // adaptive: the step-size policy

  // Each field's range, whatever the type (the one check of the command line's --tolerance and
  // --step and of Python's tolerance= and step=); the step control only for the adaptive methods.
  bool IsValid(std::string* why) const {
    if (!CheckRange("tolerance", tolerance, 1e-14, 0.1, why)) return false;
    if (!CheckRange("step", step, 1e-4, 10.0, why, "s")) return false;
    for (const auto& [field, value] : {std::pair<const char*, double>{"max_step", max_step}, {"initial_step", initial_step}}) {
      if (!(value >= 0) || !std::isfinite(value)) {
        *why = std::string(field) + " must be a non-negative number of seconds (0 = automatic), got " +
               FormatDouble(value);
        return false;
      }
    }
    if (max_steps < 1) {
      *why = "max_steps must be at least 1, got " + std::to_string(max_steps);
      return false;
    }
    return type == IntegratorType::kRk4 || step_control.IsValid(why);
  }
};

struct IntegratorStatistics {
  long steps = 0;
  long rejected = 0;
  long evaluations = 0;
};

template <int N, typename System, typename Scalar = double>
class Integrator {
 public:
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  using Scale = Eigen::Matrix<double, N, 1>;

  Integrator(const IntegratorOptions& options, const System& system, const Scale& scale)
      : options_(options), system_(system), tableau_(TableauFor(options.type)), scale_(scale) {}

  // Starts (or restarts after a discontinuity) at (t, x).
  void Reset(double t, const Vector& x) {
    t_ = t_prev_ = t;
    x_ = x_prev_ = x;
    Evaluate(t_, x_, &f_);
    f_prev_ = f_;
    h_last_ = 0.0;
    if (Adaptive() && h_ <= 0.0) h_ = options_.initial_step > 0 ? options_.initial_step : InitialStep();
  }

  // One accepted step, ending at or before t_limit. False when the step size underflows or the
  // step budget is spent (the state is then left at the last accepted point).
  bool Step(double t_limit) {
    const double remaining = t_limit - t_;
    if (!(remaining > 0)) return false;
    if (stats_.steps >= options_.max_steps) return false;
    if (!Adaptive()) {
      double h = options_.step;
      if (h >= remaining * (1.0 - kEndSnap)) h = remaining;
      Trial(h, &x_new_);
      Accept(h);
      return true;
    }
    const StepControl& control = options_.step_control;
    bool rejected_before = false;
    while (true) {
      double h = h_;
      if (options_.max_step > 0) h = std::min(h, options_.max_step);
      const bool clipped = h >= remaining * (1.0 - kEndSnap);
      if (clipped) h = remaining;
      if (h < control.min_relative_step * std::max(1.0, std::abs(t_))) return false;
      const double err = Trial(h, &x_new_);
      if (err <= 1.0) {
        double factor = err > 0 ? control.safety * std::pow(err, -control.exponent) : control.max_factor;
        factor = std::min(control.max_factor, std::max(control.min_factor, factor));
        if (rejected_before && control.no_growth_after_rejection) factor = std::min(1.0, factor);
        const double proposal = h * factor;
        // A step shortened to hit t_limit does not shrink the proposal for the next one.
        h_ = clipped ? std::max(h_, proposal) : proposal;
        Accept(h);
        return true;
      }
      ++stats_.rejected;
      rejected_before = true;
      h_ = h * std::max(control.min_factor, control.safety * std::pow(err, -control.exponent));
    }
  }

  // The state at t in (t_prev, t] computed by one step of the method from the previous point, as
  // accurate as a step of the method (used to stop exactly at an event).
  Vector StepFromPreviousTo(double t) {
    const double h = t - t_prev_;
    if (h <= 0) return x_prev_;
    Vector out;
    TrialFrom(t_prev_, x_prev_, f_prev_, h, &out);
    return out;
  }

  // Dense output on [t_prev, t]: Dormand-Prince's continuous extension, cubic Hermite otherwise.
  Vector Interpolate(double t) const {
    const double h = t_ - t_prev_;
    if (h <= 0) return x_;
    const double theta = (t - t_prev_) / h;
    if (!tableau_.dense.empty()) {
      Vector out = x_prev_;
      const double t2 = theta * theta, t3 = t2 * theta, t4 = t3 * theta;
      for (int i = 0; i < tableau_.stages; ++i) {
        const auto& d = tableau_.dense[static_cast<std::size_t>(i)];
        const double w = d[0] * theta + d[1] * t2 + d[2] * t3 + d[3] * t4;
        if (w != 0.0) out += (h * w) * k_dense_[static_cast<std::size_t>(i)];
      }
      return out;
    }
    const double t2 = theta * theta, t3 = t2 * theta;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + theta, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    return h00 * x_prev_ + (h10 * h) * f_prev_ + h01 * x_ + (h11 * h) * f_;
  }

  double t() const { return t_; }
  const Vector& x() const { return x_; }
  const Vector& f() const { return f_; }
  double t_prev() const { return t_prev_; }
  const Vector& x_prev() const { return x_prev_; }
  double last_step() const { return h_last_; }
  const IntegratorStatistics& statistics() const { return stats_; }
  bool Adaptive() const { return options_.type != IntegratorType::kRk4; }
  // The fixed step of RK4 from now on (identification: the sub-step of each sample interval).
  void set_step(double h) { options_.step = h; }

 private:
  // A step within this relative distance of t_limit ends exactly at t_limit (no sliver step).
  static constexpr double kEndSnap = 1e-12;

  void Evaluate(double t, const Vector& x, Vector* f) {
    system_(t, x, f);
    ++stats_.evaluations;
  }

  double ErrorNorm(const Vector& x0, const Vector& x1, const Vector& err) const {
    double sum = 0.0;
    for (int i = 0; i < N; ++i) {
      const double sc = options_.tolerance * scale_[i] +
                        options_.tolerance * std::max(std::abs(Value(x0[i])), std::abs(Value(x1[i])));
      const double e = Value(err[i]) / sc;
      sum += e * e;
    }
    const double norm = std::sqrt(sum / N);
    return std::isfinite(norm) ? norm : std::numeric_limits<double>::infinity();
  }

  // One step of size h from (t0, x0) with derivative f0; stages kept in k_. Returns the error norm
  // (0 for methods without an estimate).
  double TrialFrom(double t0, const Vector& x0, const Vector& f0, double h, Vector* out) {
    const int s = tableau_.stages;
    k_[0] = f0;
    for (int i = 1; i < s; ++i) {
      Vector xi = x0;
      const auto& ai = tableau_.a[static_cast<std::size_t>(i)];
      for (int j = 0; j < i; ++j) {
        if (ai[static_cast<std::size_t>(j)] != 0.0) xi += (h * ai[static_cast<std::size_t>(j)]) * k_[j];
      }
      if (tableau_.fsal && i == s - 1) {
        // The last stage of an FSAL method is evaluated at the new solution itself.
        *out = xi;
        Evaluate(t0 + h, xi, &k_[i]);
        break;
      }
      Evaluate(t0 + tableau_.c[static_cast<std::size_t>(i)] * h, xi, &k_[i]);
    }
    if (!tableau_.fsal) {
      *out = x0;
      for (int i = 0; i < s; ++i) {
        if (tableau_.b[static_cast<std::size_t>(i)] != 0.0) *out += (h * tableau_.b[static_cast<std::size_t>(i)]) * k_[i];
      }
    }
    if (tableau_.b_error.empty()) return 0.0;
    Vector err = Vector::Zero();
    for (int i = 0; i < s; ++i) {
      if (tableau_.b_error[static_cast<std::size_t>(i)] != 0.0) err += (h * tableau_.b_error[static_cast<std::size_t>(i)]) * k_[i];
    }
    return ErrorNorm(x0, *out, err);
  }

  double Trial(double h, Vector* out) { return TrialFrom(t_, x_, f_, h, out); }

  void Accept(double h) {
    t_prev_ = t_;
    x_prev_ = x_;
    f_prev_ = f_;
    t_ = t_ + h;
    x_ = x_new_;
    h_last_ = h;
    if (tableau_.fsal) {
      f_ = k_[static_cast<std::size_t>(tableau_.stages - 1)];
    } else {
      Evaluate(t_, x_, &f_);
    }
    if (!tableau_.dense.empty()) k_dense_ = k_;
    ++stats_.steps;
  }

  double InitialStep() {
    auto norm = [&](const Vector& v) {
      double sum = 0.0;
      for (int i = 0; i < N; ++i) {
        const double sc = options_.tolerance * (scale_[i] + std::abs(Value(x_[i])));
        sum += (Value(v[i]) / sc) * (Value(v[i]) / sc);
      }
      return std::sqrt(sum / N);
    };
    const double d0 = norm(x_), d1 = norm(f_);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    Vector x1 = x_ + h0 * f_;
    Vector f1;
    Evaluate(t_ + h0, x1, &f1);
    const double d2 = norm(f1 - f_) / h0;
    const double dm = std::max(d1, d2);
    const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 1.0 / 5.0);
    return std::min(100.0 * h0, h1);
  }

  IntegratorOptions options_;
  const System& system_;
  const ButcherTableau& tableau_;
  Scale scale_;
  double t_ = 0, t_prev_ = 0, h_ = 0, h_last_ = 0;
  Vector x_, x_prev_, f_, f_prev_, x_new_;
  std::array<Vector, 7> k_;
  std::array<Vector, 7> k_dense_;
  IntegratorStatistics stats_;
};

}  // namespace shipfit

#endif  // SHIPFIT_INTEGRATORS_INTEGRATOR_H_
