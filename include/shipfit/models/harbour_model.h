// The harbour MMG family (model="mmg-harbour", docs/harbour.md): a single-screw, single-rudder ship
// over its whole envelope, ahead and astern, at any drift angle, with the propeller stopped or
// reversed: the cross-flow hull model of Yoshimura et al. (2009), the four-quadrant propeller
// (Hachii's thrust astern, polynomial lateral force and moment), the rudder's inflow for every
// propeller state (the MMG slipstream ahead, Kitagawa's model reversed or stopped) and Fujiwara's
// (1998) wind series, assembled as Miyauchi et al. (2022) did for the Esso Osaka 3 m model
// (coefficients/esso-osaka.xml).
//
//   std::shared_ptr<const Model> m = BuildModel(ship, ship.FindSet("miyauchi2022-efd"), ModelOptions());
//   InputSample in;
//   in.n = -8.0;                        // astern: any sign, 0 = stopped (exactly no thrust)
//
// Frames and state as every family: u, v of the midship point (x forward, y to starboard), r > 0 to
// starboard, psi clockwise from north; u may have any sign. Every coefficient is an entry of p and
// can be fitted by name; the cross-flow integrals are exact (closed form, CrossFlowIntegrals), so the
// fit differentiates the model exactly.
#ifndef SHIPFIT_MODELS_HARBOUR_MODEL_H_
#define SHIPFIT_MODELS_HARBOUR_MODEL_H_

#include <cmath>
#include <limits>

#include "shipfit/coefficients/database.h"
#include "shipfit/models/model.h"

namespace shipfit {

// The cross-flow integrals of docs/harbour.md §3 over xi in [-L/2, L/2], w = v + a xi:
//   I_Y = int w |w| dxi,  I_N = int w |w| xi dxi.
// Exact, in closed form: when w keeps its sign over the hull (|a| L/2 <= |v|) the integrands are
// polynomials, I_Y = sign(v) (v^2 L + a^2 L^3 / 12), I_N = sign(v) v a L^3 / 6; when w changes sign
// (then |a| > 2 |v| / L, no cancellation) with F(s) = s^2 |s| / 3, G(s) = s^3 |s| / 4, s+- = v +- a L/2:
// I_Y = (F(s+) - F(s-)) / a, I_N = (G(s+) - G(s-) - v (F(s+) - F(s-))) / a^2.
template <typename T>
void CrossFlowIntegrals(const T& v, const T& a_y, const T& a_n, double length, T* i_y, T* i_n) {
  using std::abs;
  const double half = 0.5 * length, l3 = length * length * length;
  const T abs_v = abs(v);
  if (abs(a_y) * half <= abs_v) {
    const T sign = v >= T(0.0) ? T(1.0) : T(-1.0);
    *i_y = sign * (v * v * length + a_y * a_y * (l3 / 12.0));
  } else {
    const T sp = v + a_y * half, sm = v - a_y * half;
    *i_y = (sp * sp * abs(sp) - sm * sm * abs(sm)) / (3.0 * a_y);
  }
  if (abs(a_n) * half <= abs_v) {
    const T sign = v >= T(0.0) ? T(1.0) : T(-1.0);
    *i_n = sign * (v * a_n * (l3 / 6.0));
  } else {
    const T sp = v + a_n * half, sm = v - a_n * half;
    const T f = (sp * sp * abs(sp) - sm * sm * abs(sm)) / 3.0;
    const T g = (sp * sp * sp * abs(sp) - sm * sm * sm * abs(sm)) / 4.0;
    *i_n = (g - v * f) / (a_n * a_n);
  }
}

class HarbourModel : public ModelFamily<HarbourModel> {
 public:
  // @throws InputError naming ship, set and what is missing: a particular (T, displacement, D_P,
  // A_R, rudder_aspect_ratio, pitch_ratio, x_rudder; A_T, A_L with wind coefficients) or a coefficient.
  static HarbourModel Build(const Ship& ship, const CoefficientSet& set, const ModelOptions& options);

  std::string RevolutionsProblem(double n) const override;
  double draught() const { return draught_; }
  double mass() const { return mass_; }  // [kg]

  template <typename T, typename S>
  void AccelerationsT(const Coefficients<T>& c, const T& u, const T& v, const T& r, const T& psi, const T& delta,
                      const InputSample& in, const S& approach_speed, T accel[3], ModelOutputs<T>* outputs) const;

  // The hull forces X_H, Y_H [N] and N_H [N m] about midship at velocities through the water (§3).
  template <typename T>
  void HullForces(const Coefficients<T>& c, const T& u, const T& v, const T& r, T f[3]) const;

  // The break points of the n < 0 lateral-force polynomials in J_s (constants of the model).
  static constexpr double kJsyn = -0.35, kJsyn0 = -0.06;

 private:
  struct Index {
    int mx = -1, my = -1, izjz = -1, x0f = -1, x0a = -1, xvr = -1, yv = -1, yr = -1, nv = -1, nr = -1;
    int cd = -1, cry = -1, crn = -1, k0 = -1, k1 = -1, k2 = -1, tp = -1, wp0 = -1, taup = -1, cp = -1, xp = -1;
    int a[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    int b[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    int cc[4] = {-1, -1, -1, -1};
    int tr = -1, ah = -1, xh = -1, lr = -1, kx = -1, kx_rev = -1, eps = -1, cpr = -1, gn = -1, gp = -1;
    int wind[10] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1};  // X0 X1 X3 X5 Y1 Y3 Y5 N1 N2 N3
  };
  Index idx_;
  bool fujiwara_ = false;
  double draught_ = 0, mass_ = 0, xg_ = 0;
  double dp_ = 0, pitch_ = 0, eta_ = 0, area_rudder_ = 0, falpha_ = 0, x_rudder_ = 0;
};

// ---- template implementation ------------------------------------------------------------------

template <typename T>
void HarbourModel::HullForces(const Coefficients<T>& c, const T& u, const T& v, const T& r, T f[3]) const {
  using std::abs;
  using std::atan2;
  using std::sqrt;
  const double L = length_, d = draught_, q = 0.5 * rho_;
  const T big_u2 = u * u + v * v;
  const bool at_rest = !(big_u2 >= T(1e-10));
  const T big_u = at_rest ? T(0.0) : sqrt(big_u2);
  const T beta_hat = at_rest ? T(0.0) : atan2(v, u);
  const T abs_u = abs(u);
  // X_H = 1/2 rho L d [X0(beta) u U + Xvr v r L], X0 blended linearly in |beta| from ahead to astern.
  const T x0 = c[idx_.x0f] + (c[idx_.x0a] - c[idx_.x0f]) * (abs(beta_hat) / M_PI);
  f[0] = (q * L * d) * (x0 * u * big_u + c[idx_.xvr] * v * r * L);
  // The linear terms with their |u| factors, and the sectional cross-flow drag.
  T i_y, i_n;
  CrossFlowIntegrals(v, T(c[idx_.cry] * r), T(c[idx_.crn] * r), L, &i_y, &i_n);
  f[1] = (q * L * d) * (c[idx_.yv] * v * abs_u + c[idx_.yr] * r * L * u) - (q * d) * c[idx_.cd] * i_y;
  f[2] = (q * L * L * d) * (c[idx_.nv] * v * u + c[idx_.nr] * r * L * abs_u) - (q * d) * c[idx_.cd] * i_n;
}

template <typename T, typename S>
void HarbourModel::AccelerationsT(const Coefficients<T>& c, const T& u_ground, const T& v_ground, const T& r,
                                  const T& psi, const T& delta, const InputSample& in, const S& /*approach_speed*/,
                                  T accel[3], ModelOutputs<T>* outputs) const {
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const double L = length_, d = draught_, rho = rho_;
  const double q = 0.5 * rho;
  T uc(0.0), vc(0.0);
  const bool current = in.current_speed != 0.0;
  if (current) CurrentInBody(in, psi, &uc, &vc);
  const T u = current ? u_ground - uc : u_ground;
  const T v = current ? v_ground - vc : v_ground;

  // Speed, drift and the non-dimensional velocities (guarded below 1e-5 m/s, docs/harbour.md §1).
  const T big_u2 = u * u + v * v;
  const bool at_rest = !(big_u2 >= T(1e-10));
  const T big_u = at_rest ? T(1e-7) : sqrt(big_u2);
  const T inv_u = T(1.0) / big_u;
  const T vp = at_rest ? T(1e-7) : T(v * inv_u);
  const T rp = at_rest ? T(1e-7) : T(r * L * inv_u);

  // Hull (§3).
  T hull[3];
  HullForces(c, u, v, r, hull);
  T force_x = hull[0], force_y = hull[1], moment_n = hull[2];

  // Propeller in four quadrants (§4).
  const double n = in.n;
  const T q_w = vp + c[idx_.xp] * rp;
  const T w_p = c[idx_.wp0] - c[idx_.taup] * abs(q_w) - c[idx_.cp] * q_w * q_w;
  T one_minus_w = u > T(0.0) ? T(1.0) - w_p : T(1.0);
  if (one_minus_w < T(kEps)) one_minus_w = T(kEps);
  if (one_minus_w > T(1.0)) one_minus_w = T(1.0);
  T js;
  if (std::abs(n) < kEps) {
    js = T(u > T(0.0) ? 1e4 : (u < T(0.0) ? -1e4 : 0.0));
  } else if (abs(u) < T(kEps)) {
    js = T(kEps);
  } else {
    js = u / (n * dp_);
  }
  const T j = u >= T(0.0) ? T(js * one_minus_w) : js;
  const double n2d4 = n * n * dp_ * dp_ * dp_ * dp_;
  T thrust(0.0), k_star(0.0);
  if (n > 0.0) {
    k_star = c[idx_.k0] + c[idx_.k1] * j + c[idx_.k2] * j * j;  // K_T(J)
    thrust = (T(1.0) - c[idx_.tp]) * (rho * n2d4) * k_star;
  } else if (n < 0.0) {
    k_star = js >= c[idx_.cc[3]] ? T(c[idx_.cc[1]] + c[idx_.cc[2]] * js) : T(c[idx_.cc[0]]);
    thrust = (rho * n2d4) * k_star;
  }
  if (std::abs(n) <= kEps) k_star = T(0.0);
  force_x += thrust;
  if (n >= 0.0) {
    if (u < T(0.0)) {
      const double np2 = (n * pitch_) * (n * pitch_);
      force_y += (q * L * d * np2) * (c[idx_.a[5]] * js * js + c[idx_.a[6]] * js + c[idx_.a[7]]);
      moment_n += (q * L * L * d * np2) * (c[idx_.b[5]] * js * js + c[idx_.b[6]] * js + c[idx_.b[7]]);
    }
  } else {
    T fy, fn;
    if (js < T(kJsyn)) {
      fy = c[idx_.a[2]] + c[idx_.a[3]] * js;
      fn = c[idx_.b[2]] + c[idx_.b[3]] * js;
    } else if (js <= T(kJsyn0)) {
      fy = c[idx_.a[0]] + c[idx_.a[1]] * js;
      fn = c[idx_.b[0]] + c[idx_.b[1]] * js;
    } else {
      fy = T(c[idx_.a[4]]);
      fn = T(c[idx_.b[4]]);
    }
    const double nd2 = (n * dp_) * (n * dp_);
    force_y += (q * L * d * nd2) * fy;
    moment_n += (q * L * L * d * nd2) * fn;
  }

  // Rudder inflow for every propeller state (§5).
  const T u_p = u * one_minus_w;
  const T eps_r = c[idx_.eps];
  T u_r;
  if (n >= 0.0 && k_star > T(0.0)) {
    // (a) the MMG slipstream, multiplied through by u_P (finite at u = 0).
    const T kappa = c[idx_.kx] / eps_r;
    const T slip = sqrt(u_p * u_p + (8.0 / M_PI) * k_star * (n * n * dp_ * dp_));
    const T accel_inflow = u_p + kappa * (slip - u_p);
    u_r = eps_r * sqrt(eta_ * accel_inflow * accel_inflow + (1.0 - eta_) * u_p * u_p + T(1e-30));
  } else if (u >= T(0.0)) {
    // (b) reversed, stopped or overdriven propeller (Kitagawa).
    const T w2 = eps_r * u * one_minus_w;
    const T w1 = w2 + (n * dp_) * c[idx_.kx_rev] * sqrt((8.0 / M_PI) * abs(k_star) + T(1e-30));
    const T s = eta_ * (w1 >= T(0.0) ? T(1.0) : T(-1.0)) * w1 * w1 + (1.0 - eta_) * w2 * w2 + c[idx_.cpr] * u * u;
    if (abs(s) < T(1e-30)) {
      u_r = T(0.0);
    } else {
      u_r = s > T(0.0) ? T(sqrt(s)) : T(-sqrt(-s));
    }
  } else {
    u_r = u;  // (c)
  }
  const T gamma = v + x_rudder_ * r >= T(0.0) ? c[idx_.gp] : c[idx_.gn];
  const T v_r = -gamma * (v + c[idx_.lr] * L * r);
  const T cd = cos(delta), sd = sin(delta);
  // F_N = 1/2 rho A_R U_R^2 f_alpha sin(alpha_R), alpha_R = delta - atan2(v_R, u_R):
  // U_R^2 sin(alpha_R) = U_R (sin(delta) u_R - cos(delta) v_R).
  const T big_ur = sqrt(u_r * u_r + v_r * v_r + T(1e-30));
  const T f_n = (q * area_rudder_ * falpha_) * big_ur * (sd * u_r - cd * v_r);
  force_x -= (T(1.0) - c[idx_.tr]) * f_n * sd;
  force_y -= (T(1.0) + c[idx_.ah]) * f_n * cd;
  moment_n -= (x_rudder_ + c[idx_.ah] * c[idx_.xh] * L) * f_n * cd;

  // Wind (§6): Fujiwara's series, evaluated whenever the set has them (also in calm air, the ship
  // feels the air of its own motion); the relative wind from the velocity over ground.
  if (fujiwara_) {
    // The air's velocity relative to the ship in body axes: the true wind turned into the body frame
    // (no rotation needed in calm air) less the velocity over ground.
    T ua = -u_ground, va = -v_ground;
    if (in.wind_speed != 0.0) {
      const double wx = -in.wind_speed * std::cos(in.wind_from);
      const double wy = -in.wind_speed * std::sin(in.wind_from);
      const T cp = cos(psi), sp = sin(psi);
      ua += cp * wx + sp * wy;
      va += -sp * wx + cp * wy;
    }
    const T ua2 = ua * ua + va * va;
    if (ua2 > T(1e-18)) {
      const T big_ua = sqrt(ua2);
      // gamma_A = atan2(-v_A, -u_A): cos and sin from the components, multiple angles by Chebyshev.
      const T inv_ua = T(-1.0) / big_ua;
      const T cg = ua * inv_ua, sg = va * inv_ua;
      const T c2 = cg * cg, s2 = sg * sg;
      const T cos3 = cg * (4.0 * c2 - 3.0), sin3 = sg * (3.0 - 4.0 * s2);
      const T cos5 = cg * (16.0 * c2 * c2 - 20.0 * c2 + 5.0), sin5 = sg * (16.0 * s2 * s2 - 20.0 * s2 + 5.0);
      const T sin2 = 2.0 * sg * cg;
      const int* w = idx_.wind;
      const T cx = c[w[0]] + c[w[1]] * cg + c[w[2]] * cos3 + c[w[3]] * cos5;
      const T cy = -(c[w[4]] * sg + c[w[5]] * sin3 + c[w[6]] * sin5);
      const T cn = -(c[w[7]] * sg + c[w[8]] * sin2 + c[w[9]] * sin3);
      const double qa = 0.5 * wind_.rho_air;
      force_x += (qa * wind_.area_frontal) * ua2 * cx;
      force_y += (qa * wind_.area_lateral) * ua2 * cy;
      moment_n += (qa * wind_.area_lateral * L) * ua2 * cn;
    }
  }
  if (wind_.cx >= 0 || wind_.cy >= 0 || wind_.cn >= 0) {
    T loads[3];
    WindLoads(wind_, L, c, u_ground, v_ground, psi, in, loads);
    force_x += loads[0];
    force_y += loads[1];
    moment_n += loads[2];
  }
  if (outputs != nullptr) {
    outputs->speed = at_rest ? T(0.0) : big_u;
    outputs->drift = at_rest ? T(0.0) : T(atan2(-v, u));  // shipfit's beta (minus the course angle beta_hat)
    const T vr_geo = v + x_rudder_ * r;
    outputs->drift_rudder = (abs(u) + abs(vr_geo) > T(0.0)) ? T(atan2(-vr_geo, u)) : T(0.0);
    outputs->effective_rudder = (abs(u_r) + abs(v_r) > T(0.0)) ? T(delta - atan2(v_r, u_r)) : delta;
  }

  // Equations of motion at midship (§2): I_J = IzJz (1/2 rho L^4 d) holds I_zG + J_z.
  const double q_mass = q * L * L * d;
  const T mx = c[idx_.mx] * q_mass, my = c[idx_.my] * q_mass;
  const T i_j = c[idx_.izjz] * (q_mass * L * L);
  const double m = mass_, mxg = mass_ * xg_;
  const T a11 = m + mx;
  const T a22 = m + my;
  const T a33 = i_j + xg_ * xg_ * m;
  const T rhs_x = force_x + a22 * v * r + mxg * r * r;
  const T rhs_y = force_y - a11 * u * r;
  const T rhs_n = moment_n - mxg * u * r;
  const T inv_det = T(1.0) / (a22 * a33 - mxg * mxg);
  accel[0] = rhs_x / a11;
  accel[1] = (a33 * rhs_y - mxg * rhs_n) * inv_det;
  accel[2] = (a22 * rhs_n - mxg * rhs_y) * inv_det;
  if (current) {
    accel[0] += vc * r;
    accel[1] -= uc * r;
  }
}

}  // namespace shipfit

#endif  // SHIPFIT_MODELS_HARBOUR_MODEL_H_
