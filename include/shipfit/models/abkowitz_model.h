// The Abkowitz 3-DOF manoeuvring model of docs/model.md, built from a coefficient set.
//
// A model is data: a list of terms (coefficient index + monomial powers) per equation, the
// particulars, and the parameter vector p (one entry per coefficient of the set, in set order,
// converted to shipfit's rudder convention: delta > 0 = starboard). The derivative functions are
// const and templated on the scalar, so one model serves many threads and runs with double and
// with ceres::Jet (identification differentiates through it).
//
//   AbkowitzModel model = AbkowitzModel::Build(ship, ship.FindSet(""), ModelOptions());
//   ModelState<double> x = model.ApproachState(7.7175);
//   ModelState<double> xdot;
//   model.Derivative(model.parameters().data(), x, DegToRad(35.0), 7.7175, &xdot, nullptr);
//
// Common mistakes: passing the stored (published) values as p for a port-positive set (use
// parameters(), or StoredToInternal()); passing degrees.
#ifndef SHIPFIT_MODELS_ABKOWITZ_MODEL_H_
#define SHIPFIT_MODELS_ABKOWITZ_MODEL_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "shipfit/coefficients/database.h"

namespace shipfit {

// Simulation state: u, v [m/s] (body, midship), r [rad/s], x0, y0 [m] (north, east), psi [rad],
// delta [rad] (actual rudder angle, starboard positive).
template <typename T>
using ModelState = Eigen::Matrix<T, 7, 1>;
enum StateIndex { kU = 0, kV = 1, kR = 2, kX0 = 3, kY0 = 4, kPsi = 5, kDelta = 6 };

struct ModelOptions {
  bool drift_correction = false;         // evaluate delta terms at delta_e = delta - beta_R (model.md §3.1)
  std::optional<double> x_rudder;        // [m]; default: particular x_rudder, else -L/2
  std::optional<double> gamma_rudder;    // [-]; default: particular gamma_rudder, else 1
};

// Quantities evaluated alongside the derivative, for output and plots.
template <typename T>
struct ModelOutputs {
  T speed;            // U = sqrt(u^2 + v^2) [m/s]
  T drift;            // beta = atan2(-v, u) at midship [rad]
  T drift_rudder;     // beta_R = atan2(-gamma_R (v + x_R r), u) [rad]
  T effective_rudder; // delta_e (= delta when the correction is off) [rad]
};

class AbkowitzModel {
 public:
  static constexpr int kMaxPower = 8;
  static constexpr int kMaxMonomials = 96;
  // A distinct monomial of (u', v', r', delta), shared by every term that multiplies it (Yv and
  // Nv share v'): a product of num_factors entries of the power table
  // (variable * (kMaxPower + 1) + power), zero powers skipped (v'^2 r' = pw[v,2] * pw[r,1]).
  struct Monomial {
    int pu, pv, pr, pd;
    int num_factors;
    int factor[4];
  };
  struct TermEntry {
    int parameter;  // index into p
    int equation;   // 0: X, 1: Y, 2: N
    int monomial;   // index into monomials_, -1 for a constant term
  };

  // @throws InputError naming the ship, set and particular when something required is missing
  // (mass, inertia, centre of gravity, rudder limits) or inconsistent.
  static AbkowitzModel Build(const Ship& ship, const CoefficientSet& set, const ModelOptions& options);

  // p in shipfit's convention, one per coefficient of the set, in set order.
  const std::vector<double>& parameters() const { return parameters_; }
  int NumParameters() const { return static_cast<int>(parameters_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  int IndexOf(const std::string& name) const;  // -1 when absent
  // +1, or -1 for a term odd in delta of a port-positive set: internal = sign * stored.
  double ConventionSign(int index) const { return signs_[static_cast<std::size_t>(index)]; }

  double length() const { return length_; }
  double design_speed() const { return design_speed_; }
  double mass_prime() const { return m_; }
  double xg_prime() const { return xg_; }
  double iz_prime() const { return iz_; }
  bool explicit_rigid_body() const { return explicit_rigid_body_; }
  double rudder_max() const { return rudder_max_; }          // [rad]
  double rudder_rate_max() const { return rudder_rate_; }    // [rad/s]
  double rudder_time_constant() const { return rudder_tc_; } // [s] (> 0)
  const ModelOptions& options() const { return options_; }
  const std::string& description() const { return description_; }

  ModelState<double> ApproachState(double approach_speed) const;

  // Hydrodynamic accelerations du/dt, dv/dt [m/s^2], dr/dt [rad/s^2] at body velocities (u, v, r)
  // and actual rudder angle delta, for approach speed U0 (the origin of u' = (u - U0)/U).
  // approach_speed is a scalar T so that identification can tie it to the estimated initial state.
  template <typename T, typename S>
  void Accelerations(const T* p, const T& u, const T& v, const T& r, const T& delta, const S& approach_speed,
                     T accel[3], ModelOutputs<T>* outputs) const {
    AccelerationsMasked(p, static_cast<const double*>(nullptr), static_cast<const unsigned char*>(nullptr), u, v, r,
                        delta, approach_speed, accel, outputs);
  }

  // The same, with the coefficients split: where free_mask[i] is 0 the plain value p_fixed[i] is
  // used (a scalar times a Jet is much cheaper than a Jet times a Jet), elsewhere p[i].
  template <typename T, typename S>
  void AccelerationsMasked(const T* p, const double* p_fixed, const unsigned char* free_mask, const T& u, const T& v,
                           const T& r, const T& delta, const S& approach_speed, T accel[3],
                           ModelOutputs<T>* outputs) const;

  // Full simulation right-hand side with the rudder actuator driven by the commanded angle
  // delta_c [rad] (clipped to +-delta_max, first-order servo with rate limit).
  template <typename T>
  void Derivative(const T* p, const ModelState<T>& x, double delta_command, double approach_speed,
                  ModelState<T>* x_dot, ModelOutputs<T>* outputs) const;

  // Rudder servo rate [rad/s] for actual angle delta and command delta_c.
  template <typename T>
  T RudderRate(const T& delta, double delta_command) const;

 private:
  std::vector<double> parameters_;
  std::vector<double> signs_;
  std::vector<std::string> names_;
  std::vector<TermEntry> terms_;
  std::vector<Monomial> monomials_;
  int max_power_ = 1;
  int idx_xudot_ = -1, idx_yvdot_ = -1, idx_yrdot_ = -1, idx_nvdot_ = -1, idx_nrdot_ = -1;
  double length_ = 0, design_speed_ = 0, m_ = 0, iz_ = 0, xg_ = 0;
  double rudder_max_ = 0, rudder_rate_ = 0, rudder_tc_ = 1;
  double x_rudder_ = 0, gamma_rudder_ = 1;
  bool instantaneous_ = true, explicit_rigid_body_ = false;
  ModelOptions options_;
  std::string description_;
};

// ---- template implementation ------------------------------------------------------------------

template <typename T, typename S>
void AbkowitzModel::AccelerationsMasked(const T* p, const double* p_fixed, const unsigned char* free_mask, const T& u,
                                        const T& v, const T& r, const T& delta, const S& approach_speed, T accel[3],
                                        ModelOutputs<T>* outputs) const {
  using std::atan2;
  using std::sqrt;
  const double L = length_;
  const T speed = sqrt(u * u + v * v);
  const T U = instantaneous_ ? speed : T(approach_speed);  // S = double or T
  const T inv_U = T(1.0) / U;
  const T up = (u - approach_speed) * inv_U;
  const T vp = v * inv_U;
  const T rp = r * L * inv_U;
  // The drift angle at the rudder is only evaluated when it is used (atan2 of a Jet is costly).
  const bool need_beta_r = options_.drift_correction || outputs != nullptr;
  const T beta_r = need_beta_r ? atan2(-gamma_rudder_ * (v + x_rudder_ * r), u) : T(0.0);
  const T delta_e = options_.drift_correction ? delta - beta_r : delta;
  if (outputs != nullptr) {
    outputs->speed = speed;
    outputs->drift = atan2(-v, u);
    outputs->drift_rudder = beta_r;
    outputs->effective_rudder = delta_e;
  }
  constexpr int kStride = kMaxPower + 1;
  std::array<T, 4 * kStride> pw;
  const T base[4] = {up, vp, rp, delta_e};
  for (int var = 0; var < 4; ++var) {
    pw[static_cast<std::size_t>(var * kStride)] = T(1.0);
    pw[static_cast<std::size_t>(var * kStride + 1)] = base[var];
    for (int k = 2; k <= max_power_; ++k) {
      pw[static_cast<std::size_t>(var * kStride + k)] = pw[static_cast<std::size_t>(var * kStride + k - 1)] * base[var];
    }
  }
  std::array<T, kMaxMonomials> mono;
  for (std::size_t k = 0; k < monomials_.size(); ++k) {
    const Monomial& m = monomials_[k];
    mono[k] = pw[static_cast<std::size_t>(m.factor[0])];
    for (int j = 1; j < m.num_factors; ++j) mono[k] *= pw[static_cast<std::size_t>(m.factor[j])];
  }
  T f[3] = {T(0.0), T(0.0), T(0.0)};
  for (const TermEntry& t : terms_) {
    const bool fixed = free_mask != nullptr && free_mask[t.parameter] == 0;
    if (t.monomial < 0) {
      if (fixed) f[t.equation] += p_fixed[t.parameter];
      else f[t.equation] += p[t.parameter];
    } else if (fixed) {
      f[t.equation] += p_fixed[t.parameter] * mono[static_cast<std::size_t>(t.monomial)];
    } else {
      f[t.equation] += p[t.parameter] * mono[static_cast<std::size_t>(t.monomial)];
    }
  }
  if (explicit_rigid_body_) {
    const T ut = u * inv_U;  // total surge speed in prime form
    f[0] += m_ * (vp * rp + xg_ * rp * rp);
    f[1] -= m_ * ut * rp;
    f[2] -= m_ * xg_ * ut * rp;
  }
  const T zero(0.0);
  const double scale_u = 1.0 / L;  // times U^2: u'dot U^2 / L = du/dt
  const T u2 = U * U;
  const int mass_index[5] = {idx_xudot_, idx_yvdot_, idx_yrdot_, idx_nvdot_, idx_nrdot_};
  bool mass_fixed = free_mask != nullptr;
  for (int i : mass_index) mass_fixed = mass_fixed && (i < 0 || free_mask[i] == 0);
  if (mass_fixed) {
    // Added masses held fixed (the usual fit): invert the mass matrix in plain doubles, so the
    // Jets only meet scalar products.
    auto c = [&](int i) { return i >= 0 ? p_fixed[i] : 0.0; };
    const double m11 = m_ - c(idx_xudot_), m22 = m_ - c(idx_yvdot_), m23 = m_ * xg_ - c(idx_yrdot_);
    const double m32 = m_ * xg_ - c(idx_nvdot_), m33 = iz_ - c(idx_nrdot_);
    const double inv_det = 1.0 / (m22 * m33 - m23 * m32);
    accel[0] = f[0] * (scale_u / m11) * u2;
    accel[1] = (f[1] * (m33 * inv_det) - f[2] * (m23 * inv_det)) * scale_u * u2;
    accel[2] = (f[2] * (m22 * inv_det) - f[1] * (m32 * inv_det)) * (scale_u / L) * u2;
    return;
  }
  auto coefficient = [&](int i) {
    if (i < 0) return zero;
    if (free_mask != nullptr && free_mask[i] == 0) return T(p_fixed[i]);
    return p[i];
  };
  const T xudot = coefficient(idx_xudot_);
  const T yvdot = coefficient(idx_yvdot_);
  const T yrdot = coefficient(idx_yrdot_);
  const T nvdot = coefficient(idx_nvdot_);
  const T nrdot = coefficient(idx_nrdot_);
  const T m11 = m_ - xudot;
  const T m22 = m_ - yvdot;
  const T m23 = m_ * xg_ - yrdot;
  const T m32 = m_ * xg_ - nvdot;
  const T m33 = iz_ - nrdot;
  const T det = m22 * m33 - m23 * m32;
  const T scale = u2 * scale_u;  // u'dot * U^2/L = du/dt
  accel[0] = f[0] / m11 * scale;
  accel[1] = (m33 * f[1] - m23 * f[2]) / det * scale;
  accel[2] = (m22 * f[2] - m32 * f[1]) / det * (scale / L);
}

template <typename T>
T AbkowitzModel::RudderRate(const T& delta, double delta_command) const {
  const double dc = std::clamp(delta_command, -rudder_max_, rudder_max_);
  T rate = (T(dc) - delta) / rudder_tc_;
  if (rate > T(rudder_rate_)) rate = T(rudder_rate_);
  if (rate < T(-rudder_rate_)) rate = T(-rudder_rate_);
  return rate;
}

template <typename T>
void AbkowitzModel::Derivative(const T* p, const ModelState<T>& x, double delta_command, double approach_speed,
                               ModelState<T>* x_dot, ModelOutputs<T>* outputs) const {
  using std::cos;
  using std::sin;
  T accel[3];
  Accelerations(p, x[kU], x[kV], x[kR], x[kDelta], approach_speed, accel, outputs);
  const T c = cos(x[kPsi]);
  const T s = sin(x[kPsi]);
  (*x_dot)[kU] = accel[0];
  (*x_dot)[kV] = accel[1];
  (*x_dot)[kR] = accel[2];
  (*x_dot)[kX0] = x[kU] * c - x[kV] * s;
  (*x_dot)[kY0] = x[kU] * s + x[kV] * c;
  (*x_dot)[kPsi] = x[kR];
  (*x_dot)[kDelta] = RudderRate(x[kDelta], delta_command);
}

}  // namespace shipfit

#endif  // SHIPFIT_MODELS_ABKOWITZ_MODEL_H_
