// The Abkowitz family's row (coefficients/schema.h); its model: src/models/abkowitz/.
#include "families.h"

namespace shipfit {

FamilyTraits AbkowitzFamily() {
  FamilyTraits f;
  f.name = "abkowitz";
  f.models = {{"linear", true}, {"nonlinear", false}};
  f.noun = "Abkowitz";
  f.description = "Abkowitz";
  f.docs = "docs/simulation.md";
  f.abkowitz_terms = true;
  f.ranges = {
      {"Yv", {-kInf, 0.0, kDamping}},
      {"Nr", {-kInf, 0.0, kDamping}},
      {"Xu", {-kInf, 0.0, "the surge derivative resists a speed increase (negative)"}},
      {"Xudot", {-kInf, 0.0, "an acceleration derivative is minus an added mass (negative)"}},
      {"Yvdot", {-kInf, 0.0, "an acceleration derivative is minus an added mass (negative)"}},
      {"Nrdot", {-kInf, 0.0, "an acceleration derivative is minus an added inertia (negative)"}},
  };
  f.reference_speed = true;
  f.wind = "wind_cx, wind_cy, wind_cn (docs/environment.md)";
  f.options = {"drift_correction", "x_rudder", "gamma_rudder"};
  f.fill_method = "clarke1983";
  return f;
}

}  // namespace shipfit
