#include "shipfit/models/abkowitz_model.h"

#include "shipfit/coefficients/schema.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {

AbkowitzModel AbkowitzModel::Build(const Ship& ship, const CoefficientSet& set, const ModelOptions& options) {
  AbkowitzModel model;
  const std::string where = Context(ship, set);
  model.BuildCommon(ship, set, "abkowitz", options);
  const double L = model.length_;
  model.n0_ = ship.Get("n0");
  if (model.n0_ && !(*model.n0_ > 0)) throw InputError(where + ": n0 must be positive");

  // Mass: m' directly, or from the displacement (m' = rho V / (rho/2 L^3) = 2 V / L^3).
  if (auto m = ship.Get("m_prime")) {
    model.m_ = *m;
  } else if (auto disp = ship.Get("displacement")) {
    model.m_ = 2.0 * *disp / (L * L * L);
  } else {
    throw InputError(where + ": missing particular m_prime (or displacement)");
  }
  if (!(model.m_ > 0)) throw InputError(where + ": the mass m' must be positive");
  if (auto xg = ship.Get("xG_prime")) {
    model.xg_ = *xg;
  } else if (auto xg_m = ship.Get("xG")) {
    model.xg_ = *xg_m / L;
  } else {
    throw InputError(where + ": missing particular xG_prime (or xG in m)");
  }
  if (auto iz = ship.Get("Iz_prime")) {
    model.iz_ = *iz;
  } else if (auto k = ship.Get("k_zz")) {
    model.iz_ = model.m_ * (*k / L) * (*k / L);  // Iz' = m' (k_zz / L)^2
  } else {
    throw InputError(where + ": missing particular Iz_prime (or k_zz)");
  }
  if (!(model.iz_ > 0)) throw InputError(where + ": the yaw inertia Iz' must be positive");

  model.x_rudder_ = options.x_rudder ? *options.x_rudder : ship.Get("x_rudder").value_or(-0.5 * L);
  model.gamma_rudder_ =
      options.gamma_rudder ? *options.gamma_rudder : ship.Get("gamma_rudder").value_or(1.0);
  model.instantaneous_ = set.normalisation == SpeedNormalisation::kInstantaneous;
  model.explicit_rigid_body_ = set.rigid_body == RigidBodyTerms::kExplicit;

  for (std::size_t k = 0; k < set.coefficients.size(); ++k) {
    const Coefficient& c = set.coefficients[k];
    const int index = static_cast<int>(k);
    if (IsWindCoefficient(c.name)) continue;  // the wind model of the base (models/model.h)
    switch (c.term.acceleration) {
      case AccelerationTerm::kXudot: model.idx_xudot_ = index; continue;
      case AccelerationTerm::kYvdot: model.idx_yvdot_ = index; continue;
      case AccelerationTerm::kYrdot: model.idx_yrdot_ = index; continue;
      case AccelerationTerm::kNvdot: model.idx_nvdot_ = index; continue;
      case AccelerationTerm::kNrdot: model.idx_nrdot_ = index; continue;
      case AccelerationTerm::kNone: break;
    }
    const int max_power = std::max({c.term.pu, c.term.pv, c.term.pr, c.term.pd});
    if (max_power > kMaxPower) {
      throw InputError(where + ": coefficient " + c.name + " has a power above 8, which shipfit does not support");
    }
    model.max_power_ = std::max(model.max_power_, max_power);
    TermEntry entry{index, static_cast<int>(c.term.equation), -1};
    if (c.term.Degree() > 0) {
      for (std::size_t k = 0; k < model.monomials_.size(); ++k) {
        const Monomial& m = model.monomials_[k];
        if (m.pu == c.term.pu && m.pv == c.term.pv && m.pr == c.term.pr && m.pd == c.term.pd) {
          entry.monomial = static_cast<int>(k);
        }
      }
      if (entry.monomial < 0) {
        if (static_cast<int>(model.monomials_.size()) >= kMaxMonomials) {
          throw InputError(where + ": more than " + std::to_string(kMaxMonomials) + " distinct monomials");
        }
        Monomial m{c.term.pu, c.term.pv, c.term.pr, c.term.pd, 0, {0, 0, 0, 0}};
        const int powers[4] = {c.term.pu, c.term.pv, c.term.pr, c.term.pd};
        for (int var = 0; var < 4; ++var) {
          if (powers[var] > 0) m.factor[m.num_factors++] = var * (kMaxPower + 1) + powers[var];
        }
        entry.monomial = static_cast<int>(model.monomials_.size());
        model.monomials_.push_back(m);
      }
    }
    model.terms_.push_back(entry);
  }
  // The mass matrix must be positive definite for the equations to be solvable.
  const double m11 = model.m_ - (model.idx_xudot_ >= 0 ? model.parameters_[model.idx_xudot_] : 0.0);
  const double m22 = model.m_ - (model.idx_yvdot_ >= 0 ? model.parameters_[model.idx_yvdot_] : 0.0);
  const double m23 = model.m_ * model.xg_ - (model.idx_yrdot_ >= 0 ? model.parameters_[model.idx_yrdot_] : 0.0);
  const double m32 = model.m_ * model.xg_ - (model.idx_nvdot_ >= 0 ? model.parameters_[model.idx_nvdot_] : 0.0);
  const double m33 = model.iz_ - (model.idx_nrdot_ >= 0 ? model.parameters_[model.idx_nrdot_] : 0.0);
  if (!(m11 > 0) || !(m22 * m33 - m23 * m32 > 0) || !(m22 > 0)) {
    throw InputError(where + ": the mass matrix (m' - X'udot, m' - Y'vdot, ...) is not positive definite; "
                     "check the signs of the acceleration derivatives");
  }
  model.description_ = where + " (" + set.model + ", " +
                       EnumToString(kSpeedNormalisationTable, set.normalisation) + " speed, " +
                       EnumToString(kRigidBodyTermsTable, set.rigid_body) + " rigid-body terms, " +
                       EnumToString(kRudderSignTable, set.rudder_sign) + "-positive rudder data" +
                       (options.drift_correction ? ", drift-angle correction" : "") + ")";
  return model;
}

std::string AbkowitzModel::RevolutionsProblem(double n) const {
  if (!std::isfinite(n)) return "propeller revolutions must be finite";
  if (!(n > 0)) {
    return "the Abkowitz family expands about a propeller turning ahead: revolutions must be positive (cut the "
           "record before the propeller stops or reverses, e.g. shipfit import --to T)";
  }
  return "";
}

double AbkowitzModel::ReferenceSpeed(double n) const {
  // The expansion's approach speed follows the propeller setting (docs/environment.md).
  if (n0_ && n > 0) return design_speed_ * n / *n0_;
  return design_speed_;
}

}  // namespace shipfit
