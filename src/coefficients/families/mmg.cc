// The MMG family's row (coefficients/schema.h); its model: src/models/mmg/.
#include "families.h"

namespace shipfit {

// Yasukawa & Yoshimura (2015) notation (docs/mmg.md); lengths non-dimensional by L.
FamilyTraits MmgFamily() {
  FamilyTraits f;
  f.name = "mmg";
  f.models = {{"mmg", false}};
  f.noun = "MMG";
  f.coefficient_noun = "an MMG coefficient";
  f.description = "mmg (Yasukawa & Yoshimura 2015)";
  f.docs = "docs/mmg.md";
  f.hull_monomials = true;
  f.named = {
      {"R0", "-", "straight-running resistance R'0 (by 1/2 rho L d U^2)"},
      {"mx", "-", "surge added mass m'x (by 1/2 rho L^2 d)"},
      {"my", "-", "sway added mass m'y (by 1/2 rho L^2 d)"},
      {"Jz", "-", "added yaw moment of inertia J'z (by 1/2 rho L^4 d)"},
      {"tP", "-", "thrust deduction factor t_P"},
      {"wP0", "-", "propeller wake fraction in straight motion w_P0"},
      {"k0", "-", "open-water K_T(J) = k0 + k1 J + k2 J^2: constant"},
      {"k1", "-", "open-water K_T(J): linear coefficient"},
      {"k2", "-", "open-water K_T(J): quadratic coefficient"},
      {"xP", "-", "longitudinal propeller position x'_P (by L, negative aft)"},
      {"C1", "-", "wake model constant C_1 (Yasukawa)"},
      {"C2pos", "-", "wake model constant C_2 for beta_P > 0"},
      {"C2neg", "-", "wake model constant C_2 for beta_P <= 0"},
      {"tR", "-", "steering resistance deduction factor t_R"},
      {"aH", "-", "rudder force increase factor a_H"},
      {"xH", "-", "position of the additional lateral force x'_H (by L)"},
      {"xR", "-", "longitudinal rudder position x'_R (by L, -0.5 at the stern)"},
      {"lR", "-", "effective longitudinal rudder position l'_R (by L)"},
      {"gammaRneg", "-", "flow-straightening coefficient gamma_R for beta_R < 0"},
      {"gammaRpos", "-", "flow-straightening coefficient gamma_R for beta_R >= 0"},
      {"epsilon", "-", "wake ratio epsilon = (1 - w_R) / (1 - w_P)"},
      {"kappa", "-", "propeller slipstream correction kappa"},
      {"falpha", "-", "rudder normal-force lift slope f_alpha [1/rad]"},
  };
  f.ranges = {
      {"Yv", {-kInf, 0.0, kDamping}},
      {"Nr", {-kInf, 0.0, kDamping}},
      {"R0", {0.0, kInf, "the straight-running resistance is positive"}},
      {"mx", {0.0, kInf, kAddedMass}},
      {"my", {0.0, kInf, kAddedMass}},
      {"Jz", {0.0, kInf, kAddedMass}},
      {"tP", {0.0, 1.0, kFraction}},
      {"wP0", {0.0, 1.0, kFraction}},
      {"tR", {0.0, 1.0, kFraction}},
      {"aH", {0.0, 1.0, kFraction}},
      {"k0", {0.0, kInf, "the open-water thrust at J = 0 is positive"}},
      {"xP", {-1.0, 0.0, "the propeller lies aft of midship, on the hull: x'_P in [-1, 0]"}},
      {"xH", {-1.0, 0.0, "the rudder-induced hull force acts aft of midship: x'_H in [-1, 0]"}},
      {"xR", {-1.0, 0.0, "the rudder lies aft of midship, on the hull: x'_R in [-1, 0]"}},
      {"lR", {-kInf, 0.0, "the effective rudder lever lies aft (negative)"}},
      {"gammaRneg", {0.0, 1.0, "the hull straightens the flow to the rudder: gamma_R in (0, 1)"}},
      {"gammaRpos", {0.0, 1.0, "the hull straightens the flow to the rudder: gamma_R in (0, 1)"}},
      {"epsilon", {0.0, kInf, "a wake ratio is positive"}},
      {"kappa", {0.0, kInf, "the slipstream correction is positive"}},
      {"falpha", {0.0, kInf, "the rudder's lift slope is positive"}},
  };
  f.may_be_empty = true;
  f.needs_revolutions = true;
  f.wind = "wind_cx, wind_cy, wind_cn (docs/environment.md)";
  f.fill_method = "mmg";
  return f;
}

}  // namespace shipfit
