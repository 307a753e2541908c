#include "shipfit/models/harbour_model.h"

#include <string>

#include "shipfit/coefficients/schema.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

std::string HarbourModel::RevolutionsProblem(double n) const {
  return std::isfinite(n) ? "" : "propeller revolutions must be finite";
}

HarbourModel HarbourModel::Build(const Ship& ship, const CoefficientSet& set, const ModelOptions& options) {
  HarbourModel model;
  const std::string where = Context(ship, set);
  model.BuildCommon(ship, set, "mmg-harbour", options);
  // Any surge speed, ahead or astern, is a state of this family.
  model.limits_.min_surge_fraction = -std::numeric_limits<double>::infinity();
  const double L = model.length_;
  auto require = [&](const char* name, const char* what) { return RequirePositive(ship, where, name, what); };
  model.draught_ = require("T", "draught, m");
  model.mass_ = model.rho_ * require("displacement", "volume displacement, m^3");
  model.xg_ = CentreOfGravity(ship, L);
  model.dp_ = require("D_P", "propeller diameter, m");
  model.pitch_ = model.dp_ * require("P_D", "propeller pitch ratio P/D; P enters Y_P, N_P when n >= 0 and u < 0");
  model.area_rudder_ = require("A_R", "movable rudder area, m^2");
  const double lambda = require("rudder_aspect_ratio", "rudder aspect ratio, for Fujii's normal-force slope");
  model.falpha_ = 6.13 * lambda / (lambda + 2.25);
  // The rudder span: given, or sqrt(A_R Lambda).
  const double h_r = ship.Get("H_R").value_or(std::sqrt(model.area_rudder_ * lambda));
  if (!(h_r > 0)) throw InputError(where + ": particular H_R must be positive");
  model.eta_ = model.dp_ / h_r;
  model.x_rudder_ = ship.Get("x_rudder").value_or(-0.5 * L);
  if (!(model.x_rudder_ < 0 && model.x_rudder_ > -L)) {
    throw InputError(where + ": particular x_rudder must lie aft of midship, in (-L, 0) m");
  }

  auto index = [&](const char* name) {
    const int i = model.IndexOf(name);
    if (i < 0) throw InputError(where + ": missing coefficient " + std::string(name) + " of model=\"mmg-harbour\" (docs/harbour.md)");
    return i;
  };
  Index& x = model.idx_;
  x.mx = index("mx");
  x.my = index("my");
  x.izjz = index("IzJz");
  x.x0f = index("X0F");
  x.x0a = index("X0A");
  x.xvr = index("Xvr");
  x.yv = index("Yv");
  x.yr = index("Yr");
  x.nv = index("Nv");
  x.nr = index("Nr");
  x.cd = index("CD");
  x.cry = index("CrY");
  x.crn = index("CrN");
  x.k0 = index("k0");
  x.k1 = index("k1");
  x.k2 = index("k2");
  x.tp = index("tP");
  x.wp0 = index("wP0");
  x.taup = index("tauP");
  x.cp = index("CP");
  x.xp = index("xP");
  for (int k = 0; k < 8; ++k) {
    x.a[k] = index(("a" + std::to_string(k)).c_str());
    x.b[k] = index(("b" + std::to_string(k)).c_str());
  }
  for (int k = 0; k < 4; ++k) x.cc[k] = index(("c" + std::to_string(k)).c_str());
  x.tr = index("tR");
  x.ah = index("aH");
  x.xh = index("xH");
  x.lr = index("lR");
  x.kx = index("kx");
  x.kx_rev = index("kx_rev");
  x.eps = index("epsilon");
  x.cpr = index("cpr");
  x.gn = index("gammaN");
  x.gp = index("gammaP");
  // Fujiwara's wind series: all ten or none.
  static const char* const kWind[10] = {"wind_X0", "wind_X1", "wind_X3", "wind_X5", "wind_Y1",
                                        "wind_Y3", "wind_Y5", "wind_N1", "wind_N2", "wind_N3"};
  int present = 0;
  for (int k = 0; k < 10; ++k) {
    x.wind[k] = model.IndexOf(kWind[k]);
    if (x.wind[k] >= 0) ++present;
  }
  if (present != 0 && present != 10) {
    throw InputError(where + ": Fujiwara's wind series needs all ten coefficients wind_X0, wind_X1, wind_X3, wind_X5, "
                     "wind_Y1, wind_Y3, wind_Y5, wind_N1, wind_N2, wind_N3 (or none of them)");
  }
  model.fujiwara_ = present == 10;
  if (model.fujiwara_) {
    const auto a_t = ship.Get("A_T"), a_l = ship.Get("A_L");
    if (!a_t || !a_l || !(*a_t > 0) || !(*a_l > 0)) {
      throw InputError(where + ": the wind coefficients wind_X0 ... wind_N3 need the particulars A_T and A_L "
                       "(frontal and lateral windage areas, m^2, positive)");
    }
    model.wind_.used = true;
    model.wind_.area_frontal = *a_t;
    model.wind_.area_lateral = *a_l;
    model.wind_.rho_air = ship.Get("rho_air").value_or(1.225);
    if (!(model.wind_.rho_air > 0)) throw InputError(where + ": rho_air must be positive");
  }
  // The mass matrix must be positive definite.
  const double q = 0.5 * model.rho_ * L * L * model.draught_;
  const auto p = [&](int i) { return model.parameters_[static_cast<std::size_t>(i)]; };
  const double a11 = model.mass_ + p(x.mx) * q;
  const double a22 = model.mass_ + p(x.my) * q;
  const double a33 = p(x.izjz) * q * L * L + model.xg_ * model.xg_ * model.mass_;
  if (!(a11 > 0) || !(a22 > 0) || !(a22 * a33 - std::pow(model.mass_ * model.xg_, 2) > 0)) {
    throw InputError(where + ": the mass matrix (m + m_x, m + m_y, I_J + x_G^2 m) is not positive definite");
  }
  model.description_ = where + " (mmg-harbour: cross-flow hull, four-quadrant propeller, reversing rudder" +
                       std::string(model.fujiwara_ ? ", Fujiwara wind" : "") + ")";
  return model;
}

}  // namespace shipfit
