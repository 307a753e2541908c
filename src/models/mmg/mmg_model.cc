#include "shipfit/models/mmg_model.h"

#include "shipfit/coefficients/schema.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

std::string MmgModel::RevolutionsProblem(double n) const {
  if (!std::isfinite(n)) return "propeller revolutions must be finite";
  if (n < 0) {
    return "the MMG standard method (model=\"mmg\") covers a propeller turning ahead or at rest (n >= 0); astern "
           "revolutions need the four-quadrant family model=\"mmg-harbour\" (docs/harbour.md)";
  }
  return "";
}

MmgModel MmgModel::Build(const Ship& ship, const CoefficientSet& set, const ModelOptions& options) {
  MmgModel model;
  const std::string where = Context(ship, set);
  model.BuildCommon(ship, set, "mmg", options);
  const double L = model.length_;
  auto require = [&](const char* name, const char* what) { return RequirePositive(ship, where, name, what); };
  model.draught_ = require("T", "draught, m");
  model.mass_ = model.rho_ * require("displacement", "volume displacement, m^3");
  model.xg_ = CentreOfGravity(ship, L);
  const double kzz = ship.Get("k_zz").value_or(0.25 * L);
  if (!(kzz > 0)) throw InputError(where + ": particular k_zz must be positive");
  model.izg_ = model.mass_ * kzz * kzz;
  model.dp_ = require("D_P", "propeller diameter, m");
  const double h_r = require("H_R", "rudder span, m");
  model.eta_ = model.dp_ / h_r;
  model.area_rudder_ = require("A_R", "movable rudder area, m^2");

  auto index = [&](const char* name, bool required) {
    const int i = model.IndexOf(name);
    if (i < 0 && required) throw InputError(where + ": missing MMG coefficient " + std::string(name) + " (docs/mmg.md)");
    return i;
  };
  Index& x = model.idx_;
  x.r0 = index("R0", true);
  x.mx = index("mx", true);
  x.my = index("my", true);
  x.jz = index("Jz", true);
  x.tp = index("tP", true);
  x.wp0 = index("wP0", true);
  x.k0 = index("k0", true);
  x.k1 = index("k1", true);
  x.k2 = index("k2", true);
  x.xp = index("xP", true);
  x.c1 = index("C1", false);
  x.c2pos = index("C2pos", false);
  x.c2neg = index("C2neg", false);
  if (x.c1 >= 0 && (x.c2pos < 0 || x.c2neg < 0)) {
    throw InputError(where + ": Yasukawa's wake model needs C1, C2pos and C2neg together (or none of them: "
                     "1 - w_P = 1 - w_P0 exp(-4 beta_P^2))");
  }
  x.tr = index("tR", true);
  x.ah = index("aH", true);
  x.xh = index("xH", true);
  x.xr = index("xR", true);
  x.lr = index("lR", true);
  x.gneg = index("gammaRneg", true);
  x.gpos = index("gammaRpos", true);
  x.eps = index("epsilon", true);
  x.kappa = index("kappa", true);
  x.falpha = index("falpha", false);
  if (x.falpha < 0) {
    // Fujii's estimate of the normal-force lift slope from the aspect ratio (mmg.md).
    const auto lambda = ship.Get("rudder_aspect_ratio");
    if (!lambda) {
      throw InputError(where + ": missing MMG coefficient falpha (or the particular rudder_aspect_ratio for "
                       "Fujii's estimate)");
    }
    if (!(*lambda > 0)) throw InputError(where + ": rudder_aspect_ratio must be positive");
    model.falpha_particular_ = 6.13 * *lambda / (*lambda + 2.25);
  }
  for (std::size_t k = 0; k < set.coefficients.size(); ++k) {
    int eq = 0, pv = 0, pr = 0;
    if (ParseMmgHullName(set.coefficients[k].name, &eq, &pv, &pr)) {
      model.hull_.push_back({static_cast<int>(k), eq, pv, pr});
    }
  }
  // The mass matrix must be positive definite.
  const double q = 0.5 * model.rho_ * L * L * model.draught_;
  const double a11 = model.mass_ + model.parameters_[static_cast<std::size_t>(x.mx)] * q;
  const double a22 = model.mass_ + model.parameters_[static_cast<std::size_t>(x.my)] * q;
  const double a33 = model.izg_ + model.xg_ * model.xg_ * model.mass_ +
                     model.parameters_[static_cast<std::size_t>(x.jz)] * q * L * L;
  if (!(a11 > 0) || !(a22 > 0) || !(a22 * a33 - std::pow(model.mass_ * model.xg_, 2) > 0)) {
    throw InputError(where + ": the mass matrix (m + m_x, m + m_y, I_zG + x_G^2 m + J_z) is not positive definite");
  }
  model.description_ = where + " (mmg, Yasukawa & Yoshimura 2015 standard method, " +
                       (x.c1 >= 0 ? "Yasukawa wake model" : "exp(-4 beta_P^2) wake model") +
                       (model.wind_.used ? ", wind" : "") + ")";
  return model;
}

}  // namespace shipfit
