// The harbour (mmg-harbour) family's row (coefficients/schema.h); its model: src/models/harbour/.
#include "families.h"

namespace shipfit {

// docs/harbour.md, section 9 (the Esso Osaka 3 m EFD set of Miyauchi et al. 2022 uses these names).
FamilyTraits HarbourFamily() {
  FamilyTraits f;
  f.name = "mmg-harbour";
  f.models = {{"mmg-harbour", false}};
  f.noun = "harbour";
  f.description = "mmg-harbour (four-quadrant propeller, cross-flow hull, Yoshimura 2009 / Miyauchi 2022)";
  f.docs = "docs/harbour.md";
  f.named = {
      {"mx", "-", "surge added mass m'x (by 1/2 rho L^2 d)"},
      {"my", "-", "sway added mass m'y (by 1/2 rho L^2 d)"},
      {"IzJz", "-", "yaw inertia about G plus added inertia (I_zG + J_z) / (1/2 rho L^4 d)"},
      {"X0F", "-", "hull resistance coefficient ahead: X_H = 1/2 rho L d X0(beta) u U, X0 = X0F at beta = 0"},
      {"X0A", "-", "hull resistance coefficient astern (|beta| = 180 deg); X0 blends linearly in |beta|/pi"},
      {"Xvr", "-", "X_H term 1/2 rho L d Xvr v_m r L", 2},
      {"Yv", "-", "Y_H term 1/2 rho L d Yv v_m |u|", 1},
      {"Yr", "-", "Y_H term 1/2 rho L d Yr r L u", 1},
      {"Nv", "-", "N_H term 1/2 rho L^2 d Nv v_m u", 1},
      {"Nr", "-", "N_H term 1/2 rho L^2 d Nr r L |u|", 1},
      {"CD", "-", "cross-flow drag coefficient of the hull sections (beam-on drag)", 2},
      {"CrY", "-", "yaw-rate factor of the local cross-flow velocity in the sway integral: v_m + CrY r x", 2},
      {"CrN", "-", "yaw-rate factor of the local cross-flow velocity in the yaw integral: v_m + CrN r x", 2},
      {"k0", "-", "open-water K_T(J) = k0 + k1 J + k2 J^2 (n >= 0): constant"},
      {"k1", "-", "open-water K_T(J): linear coefficient"},
      {"k2", "-", "open-water K_T(J): quadratic coefficient"},
      {"tP", "-", "thrust deduction factor t_P (n >= 0)"},
      {"wP0", "-", "propeller wake fraction in straight motion w_P0"},
      {"tauP", "-", "wake reduction with |q|: w_P = wP0 - tauP |q| - CP q^2, q = v' + xP r'"},
      {"CP", "-", "wake change with q^2"},
      {"xP", "-", "longitudinal propeller position x_P / L (wake formula)"},
      {"a0", "-", "Y_P for n < 0, -0.35 <= J_s <= -0.06: a0 + a1 J_s"},
      {"a1", "-", "Y_P for n < 0, -0.35 <= J_s <= -0.06: a0 + a1 J_s"},
      {"a2", "-", "Y_P for n < 0, J_s < -0.35: a2 + a3 J_s"},
      {"a3", "-", "Y_P for n < 0, J_s < -0.35: a2 + a3 J_s"},
      {"a4", "-", "Y_P for n < 0, J_s > -0.06"},
      {"a5", "-", "Y_P for n >= 0, u < 0: (n P)^2 (a5 J_s^2 + a6 J_s + a7)"},
      {"a6", "-", "Y_P for n >= 0, u < 0"},
      {"a7", "-", "Y_P for n >= 0, u < 0"},
      {"b0", "-", "N_P for n < 0, -0.35 <= J_s <= -0.06: b0 + b1 J_s"},
      {"b1", "-", "N_P for n < 0, -0.35 <= J_s <= -0.06: b0 + b1 J_s"},
      {"b2", "-", "N_P for n < 0, J_s < -0.35: b2 + b3 J_s"},
      {"b3", "-", "N_P for n < 0, J_s < -0.35: b2 + b3 J_s"},
      {"b4", "-", "N_P for n < 0, J_s > -0.06"},
      {"b5", "-", "N_P for n >= 0, u < 0: (n P)^2 (b5 J_s^2 + b6 J_s + b7)"},
      {"b6", "-", "N_P for n >= 0, u < 0"},
      {"b7", "-", "N_P for n >= 0, u < 0"},
      {"c0", "-", "astern thrust for n < 0, J_s < c3: X_P = rho n^2 D^4 c0"},
      {"c1", "-", "astern thrust for n < 0, J_s >= c3: X_P = rho n^2 D^4 (c1 + c2 J_s)"},
      {"c2", "-", "astern thrust slope (see c1)"},
      {"c3", "-", "break point in J_s = u / (n D) of the astern thrust"},
      {"tR", "-", "rudder drag deduction t_R: X_R = -(1 - tR) F_N sin(delta)"},
      {"aH", "-", "rudder-hull interaction a_H: Y_R = -(1 + aH) F_N cos(delta)"},
      {"xH", "-", "position of the hull's induced lateral force x_H / L"},
      {"lR", "-", "effective longitudinal lever of the rudder inflow l_R / L: v_R = -gamma (v_m + lR L r)"},
      {"kx", "-", "propeller slipstream acceleration at the rudder, ahead: kappa = kx / epsilon"},
      {"kx_rev", "-", "slipstream factor of the reversed propeller (Kitagawa-type inflow, n < 0)"},
      {"epsilon", "-", "wake ratio rudder/propeller: 1 - w_R = epsilon (1 - w_P)"},
      {"cpr", "-", "correction of the squared rudder inflow by u^2 (reversed or stopped propeller)"},
      {"gammaN", "-", "flow-straightening coefficient when v_m + x_R r < 0"},
      {"gammaP", "-", "flow-straightening coefficient when v_m + x_R r >= 0"},
      {"wind_X0", "-", "Fujiwara wind series C_X = X0 + X1 cos g + X3 cos 3g + X5 cos 5g: X0"},
      {"wind_X1", "-", "Fujiwara C_X: X1"},
      {"wind_X3", "-", "Fujiwara C_X: X3"},
      {"wind_X5", "-", "Fujiwara C_X: X5"},
      {"wind_Y1", "-", "Fujiwara C_Y = -(Y1 sin g + Y3 sin 3g + Y5 sin 5g): Y1"},
      {"wind_Y3", "-", "Fujiwara C_Y: Y3"},
      {"wind_Y5", "-", "Fujiwara C_Y: Y5"},
      {"wind_N1", "-", "Fujiwara C_N = -(N1 sin g + N2 sin 2g + N3 sin 3g): N1"},
      {"wind_N2", "-", "Fujiwara C_N: N2"},
      {"wind_N3", "-", "Fujiwara C_N: N3"},
  };
  f.ranges = {
      {"mx", {0.0, kInf, kAddedMass}},
      {"my", {0.0, kInf, kAddedMass}},
      {"IzJz", {0.0, kInf, "the yaw inertia with its added part is positive"}},
      {"X0F", {-kInf, 0.0, "the hull resists going ahead (negative)"}},
      {"X0A", {-kInf, 0.0, "the hull resists going astern (negative coefficient of u U)"}},
      {"Yv", {-kInf, 0.0, kDamping}},
      {"Nr", {-kInf, 0.0, kDamping}},
      {"CD", {0.0, kInf, "a drag coefficient is positive"}},
      {"CrY", {0.0, kInf, "the yaw part of the cross-flow velocity has the sign of r x"}},
      {"CrN", {0.0, kInf, "the yaw part of the cross-flow velocity has the sign of r x"}},
      {"k0", {0.0, kInf, "the open-water thrust at J = 0 is positive"}},
      {"tP", {0.0, 1.0, kFraction}},
      {"wP0", {0.0, 1.0, kFraction}},
      {"tR", {0.0, 1.0, kFraction}},
      {"aH", {0.0, 1.0, kFraction}},
      {"xH", {-1.0, 0.0, "the rudder-induced hull force acts aft of midship: x_H / L in [-1, 0]"}},
      {"lR", {-kInf, 0.0, "the effective rudder lever lies aft (negative)"}},
      {"kx", {0.0, kInf, "the slipstream accelerates the rudder inflow (positive)"}},
      {"kx_rev", {0.0, kInf, "the reversed slipstream factor is positive"}},
      {"epsilon", {0.0, kInf, "a wake ratio is positive"}},
      {"gammaN", {0.0, 1.0, "the hull straightens the flow to the rudder: gamma in (0, 1)"}},
      {"gammaP", {0.0, 1.0, "the hull straightens the flow to the rudder: gamma in (0, 1)"}},
  };
  f.needs_revolutions = true;
  f.wind = "wind_cx, wind_cy, wind_cn, or the Fujiwara series wind_X0 ... wind_N3 (docs/harbour.md)";
  f.no_fill = "no method of shipfit fill estimates its four-quadrant coefficients; take them from tank tests "
              "(docs/harbour.md) or fit them to trials";
  return f;
}

}  // namespace shipfit
