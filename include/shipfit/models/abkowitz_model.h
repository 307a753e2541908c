// The Abkowitz 3-DOF manoeuvring model of docs/model.md: the family of the `linear` and
// `nonlinear` sets (src/models/abkowitz/).
//
// The model is a list of terms (coefficient index + monomial powers) per equation, the
// particulars, and the parameter vector p of the Model interface (models/model.h). Wind loads
// (docs/environment.md) enter the force sums in prime form; with a current the hydrodynamic terms
// are evaluated on the velocity through the water.
//
//   AbkowitzModel model = AbkowitzModel::Build(ship, ship.FindSet(""), ModelOptions());
//   ModelState<double> x = model.ApproachState(7.7175);
//   ModelState<double> xdot;
//   model.Derivative(model.parameters().data(), x, DegToRad(35.0), InputSample(), 7.7175, &xdot);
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
#include "shipfit/models/model.h"

namespace shipfit {

class AbkowitzModel : public ModelFamily<AbkowitzModel> {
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

  double mass_prime() const { return m_; }
  double xg_prime() const { return xg_; }
  double iz_prime() const { return iz_; }
  bool explicit_rigid_body() const { return explicit_rigid_body_; }
  double ReferenceSpeed(double n) const override;
  std::string RevolutionsProblem(double n) const override;

  // The accelerations of the Model interface (models/model.h), for any scalar.
  template <typename T, typename S>
  void AccelerationsT(const Coefficients<T>& c, const T& u, const T& v, const T& r, const T& psi, const T& delta,
                      const InputSample& in, const S& approach_speed, T accel[3], ModelOutputs<T>* outputs) const;

 private:
  std::vector<TermEntry> terms_;
  std::vector<Monomial> monomials_;
  int max_power_ = 1;
  int idx_xudot_ = -1, idx_yvdot_ = -1, idx_yrdot_ = -1, idx_nvdot_ = -1, idx_nrdot_ = -1;
  double m_ = 0, iz_ = 0, xg_ = 0;
  double x_rudder_ = 0, gamma_rudder_ = 1;
  std::optional<double> n0_;
  bool instantaneous_ = true, explicit_rigid_body_ = false;
};

// ---- template implementation ------------------------------------------------------------------

template <typename T, typename S>
void AbkowitzModel::AccelerationsT(const Coefficients<T>& coefficients, const T& u_ground, const T& v_ground,
                                   const T& r, const T& psi, const T& delta, const InputSample& in,
                                   const S& approach_speed, T accel[3], ModelOutputs<T>* outputs) const {
  using std::atan2;
  using std::sqrt;
  const T* p = coefficients.p;
  const double* p_fixed = coefficients.p_fixed;
  const unsigned char* free_mask = coefficients.free_mask;
  const double L = length_;
  // With a current the hydrodynamics act on the velocity through the water (docs/environment.md).
  T uc(0.0), vc(0.0);
  const bool current = in.current_speed != 0.0;
  if (current) CurrentInBody(in, psi, &uc, &vc);
  const T u = current ? u_ground - uc : u_ground;
  const T v = current ? v_ground - vc : v_ground;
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
  if (wind_.used && in.wind_speed != 0.0) {
    // Wind loads in the prime system of the forces: X' = X / (1/2 rho L^2 U^2), N' = N / (1/2 rho L^3 U^2).
    T loads[3];
    WindLoads(wind_, L, coefficients, u_ground, v_ground, psi, in, loads);
    const T q = (0.5 * rho_ * L * L) * (U * U);
    f[0] += loads[0] / q;
    f[1] += loads[1] / q;
    f[2] += loads[2] / (q * L);
  }
  // Back to accelerations over ground: d(u_c)/dt = v_c r, d(v_c)/dt = -u_c r for a uniform current.
  auto finish = [&]() {
    if (current) {
      accel[0] += vc * r;
      accel[1] -= uc * r;
    }
  };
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
    finish();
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
  finish();
}

}  // namespace shipfit

#endif  // SHIPFIT_MODELS_ABKOWITZ_MODEL_H_
