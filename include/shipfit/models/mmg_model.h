// The MMG standard method (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52) as the
// contract docs/mmg.md states it: hull + propeller + rudder, midship
// origin, forces by 1/2 rho L d U^2, moments by 1/2 rho L^2 d U^2; the family of `mmg` sets
// (src/models/mmg/).
//
//   MmgModel model = MmgModel::Build(ship, ship.FindSet("yasukawa2015"), ModelOptions());
//   InputSample in;
//   in.n = *model.SelfPropulsionRevolutions(model.design_speed());   // about 11.85 rps for the KVLCC2 7 m model
//
// Every coefficient of the set (hull monomials, R0, added masses, propeller and rudder
// parameters, wind coefficients) is an entry of p and can be fitted by name. The revolutions are
// an input (InputSample::n >= 0: ahead or at rest; astern revolutions need the mmg-harbour family).
#ifndef SHIPFIT_MODELS_MMG_MODEL_H_
#define SHIPFIT_MODELS_MMG_MODEL_H_

#include <array>
#include <cmath>
#include <vector>

#include "shipfit/coefficients/database.h"
#include "shipfit/models/model.h"

namespace shipfit {

class MmgModel : public ModelFamily<MmgModel> {
 public:
  // @throws InputError naming ship, set and particular when a particular the model needs
  // (T, displacement, xG, D_P, H_R, A_R, ...) or a coefficient (R0, tP, ...) is missing.
  static MmgModel Build(const Ship& ship, const CoefficientSet& set, const ModelOptions& options);

  // n >= 0: the standard method is an ahead-running model; astern revolutions need mmg-harbour.
  std::string RevolutionsProblem(double n) const override;
  double draught() const { return draught_; }
  double mass() const { return mass_; }  // [kg]

  template <typename T, typename S>
  void AccelerationsT(const Coefficients<T>& c, const T& u, const T& v, const T& r, const T& psi, const T& delta,
                      const InputSample& in, const S& approach_speed, T accel[3], ModelOutputs<T>* outputs) const;

 private:
  struct HullTerm {
    int parameter;
    int equation;  // 0 X, 1 Y, 2 N
    int pv, pr;
  };
  // Indices of the named coefficients (-1 when absent and optional).
  struct Index {
    int r0 = -1, mx = -1, my = -1, jz = -1;
    int tp = -1, wp0 = -1, k0 = -1, k1 = -1, k2 = -1, xp = -1, c1 = -1, c2pos = -1, c2neg = -1;
    int tr = -1, ah = -1, xh = -1, xr = -1, lr = -1, gneg = -1, gpos = -1, eps = -1, kappa = -1, falpha = -1;
  };
  std::vector<HullTerm> hull_;
  Index idx_;
  double draught_ = 0, mass_ = 0, xg_ = 0, izg_ = 0;
  double dp_ = 0, eta_ = 0, area_rudder_ = 0;
  double falpha_particular_ = 0;  // Fujii's estimate when falpha is not a coefficient
};

// ---- template implementation ------------------------------------------------------------------

template <typename T, typename S>
void MmgModel::AccelerationsT(const Coefficients<T>& c, const T& u_ground, const T& v_ground, const T& r,
                              const T& psi, const T& delta, const InputSample& in, const S& /*approach_speed*/,
                              T accel[3], ModelOutputs<T>* outputs) const {
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const double L = length_, d = draught_;
  T uc(0.0), vc(0.0);
  const bool current = in.current_speed != 0.0;
  if (current) CurrentInBody(in, psi, &uc, &vc);
  const T u = current ? u_ground - uc : u_ground;
  const T v = current ? v_ground - vc : v_ground;
  const T big_u2 = u * u + v * v;
  const T big_u = sqrt(big_u2);
  const T inv_u = T(1.0) / big_u;
  const T vp = v * inv_u;
  const T rp = r * (L * inv_u);
  const T beta = atan2(-v, u);

  // Hull (named monomials of v', r'; R0 enters X_H' with a minus sign).
  T fh[3] = {T(0.0), T(0.0), T(0.0)};
  if (idx_.r0 >= 0) fh[0] -= c[idx_.r0];
  // Powers of v' and r' up to the hull terms' degree (at most 4), shared by every term.
  T pv[5], pr[5];
  pv[0] = pr[0] = T(1.0);
  for (int k = 1; k <= 4; ++k) {
    pv[k] = pv[k - 1] * vp;
    pr[k] = pr[k - 1] * rp;
  }
  for (const HullTerm& t : hull_) fh[t.equation] += c[t.parameter] * (pv[t.pv] * pr[t.pr]);
  const T q_force = (0.5 * rho_ * L * d) * big_u2;
  T force_x = q_force * fh[0];
  T force_y = q_force * fh[1];
  T moment_n = (q_force * L) * fh[2];

  // Propeller (single screw, ahead).
  const double n = in.n;
  const T beta_p = beta - c[idx_.xp] * rp;
  T one_minus_wp;
  if (idx_.c1 >= 0) {
    const T c2 = beta_p > T(0.0) ? c[idx_.c2pos] : c[idx_.c2neg];
    one_minus_wp = (T(1.0) - c[idx_.wp0]) * (T(1.0) + (T(1.0) - exp(-c[idx_.c1] * abs(beta_p))) * (c2 - T(1.0)));
  } else {
    one_minus_wp = T(1.0) - c[idx_.wp0] * exp(-4.0 * beta_p * beta_p);
  }
  const T u_p = u * one_minus_wp;
  // X_P = (1 - t_P) rho n^2 D_P^4 K_T(J), J = u_P / (n D_P); at n = 0 its limit n^2 K_T -> k2 u_P^2 / D_P^2
  // (a propeller at rest is a finite drag). The expressions for n != 0 are those of the propelled model.
  T slip_term;  // 8 K_T n^2 D_P^2 / pi of the rudder inflow below
  if (n != 0.0) {
    const T jp = u_p / (n * dp_);
    const T kt = c[idx_.k0] + c[idx_.k1] * jp + c[idx_.k2] * jp * jp;
    force_x += (T(1.0) - c[idx_.tp]) * (rho_ * n * n * dp_ * dp_ * dp_ * dp_) * kt;
    slip_term = (8.0 / M_PI) * kt * (n * n * dp_ * dp_);
  } else {
    const T n2kt = c[idx_.k2] * u_p * u_p / (dp_ * dp_);
    force_x += (T(1.0) - c[idx_.tp]) * (rho_ * dp_ * dp_ * dp_ * dp_) * n2kt;
    slip_term = (8.0 / M_PI) * n2kt * (dp_ * dp_);
  }

  // Rudder. u_R = epsilon u_P sqrt(eta {1 + kappa (sqrt(1 + 8 K_T / (pi J^2)) - 1)}^2 + 1 - eta), written
  // with u_P sqrt(1 + 8 K_T / (pi J^2)) = sqrt(u_P^2 + 8 K_T n^2 D_P^2 / pi), which stays finite at J -> 0.
  T slip2 = u_p * u_p + slip_term;
  if (slip2 < T(0.0)) slip2 = T(0.0);
  const T slipstream = u_p + c[idx_.kappa] * (sqrt(slip2) - u_p);
  T ur2 = eta_ * slipstream * slipstream + (1.0 - eta_) * u_p * u_p;
  const T u_r = c[idx_.eps] * sqrt(ur2 + T(1e-30));
  const T beta_r = beta - c[idx_.lr] * rp;
  const T gamma_r = beta_r < T(0.0) ? c[idx_.gneg] : c[idx_.gpos];
  const T v_r = big_u * gamma_r * beta_r;
  // alpha_R = delta - atan2(v_R, u_R); U_R^2 sin(alpha_R) = U_R (sin(delta) u_R - cos(delta) v_R),
  // which saves an atan2 and a sine per evaluation.
  const T cd = cos(delta), sd = sin(delta);
  const T ur2_total = u_r * u_r + v_r * v_r;
  const T falpha = idx_.falpha >= 0 ? c[idx_.falpha] : T(falpha_particular_);
  const T fn = (0.5 * rho_ * area_rudder_) * falpha * sqrt(ur2_total) * (sd * u_r - cd * v_r);
  force_x -= (T(1.0) - c[idx_.tr]) * fn * sd;
  force_y -= (T(1.0) + c[idx_.ah]) * fn * cd;
  moment_n -= (c[idx_.xr] + c[idx_.ah] * c[idx_.xh]) * L * fn * cd;

  // Wind.
  if (wind_.used && in.wind_speed != 0.0) {
    T loads[3];
    WindLoads(wind_, L, c, u_ground, v_ground, psi, in, loads);
    force_x += loads[0];
    force_y += loads[1];
    moment_n += loads[2];
  }
  if (outputs != nullptr) {
    outputs->speed = big_u;
    outputs->drift = beta;
    outputs->drift_rudder = beta_r;
    outputs->effective_rudder = delta - atan2(v_r, u_r);  // alpha_R
  }

  // Equations of motion at midship (mmg.md): added masses by 1/2 rho L^2 d, J_z by 1/2 rho L^4 d.
  const double q_mass = 0.5 * rho_ * L * L * d;
  const T mx = idx_.mx >= 0 ? c[idx_.mx] * q_mass : T(0.0);
  const T my = idx_.my >= 0 ? c[idx_.my] * q_mass : T(0.0);
  const T jz = idx_.jz >= 0 ? c[idx_.jz] * (q_mass * L * L) : T(0.0);
  const double m = mass_, mxg = mass_ * xg_;
  const T a11 = m + mx;
  const T a22 = m + my;
  const T a33 = izg_ + xg_ * xg_ * m + jz;
  const T rhs_x = force_x + a22 * v * r + mxg * r * r;
  const T rhs_y = force_y - a11 * u * r;
  const T rhs_n = moment_n - mxg * u * r;
  const T det = a22 * a33 - mxg * mxg;
  accel[0] = rhs_x / a11;
  accel[1] = (a33 * rhs_y - mxg * rhs_n) / det;
  accel[2] = (a22 * rhs_n - mxg * rhs_y) / det;
  if (current) {
    accel[0] += vc * r;
    accel[1] -= uc * r;
  }
}

}  // namespace shipfit

#endif  // SHIPFIT_MODELS_MMG_MODEL_H_
