#include "shipfit/models/model.h"

#include "shipfit/coefficients/schema.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

std::string DivergenceLimits::Check(double u, double v, double r, double reference_speed, double length) const {
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(r)) return "non-finite state";
  if (u <= min_surge_fraction * reference_speed) {
    return "surge speed through zero (u = " + FormatDouble(u) + " m/s)";
  }
  if (std::abs(v) > max_sway_fraction * reference_speed) {
    return "sway speed beyond " + FormatDouble(max_sway_fraction) + " U0 (spurious spin)";
  }
  if (std::abs(r) * length / reference_speed > max_yaw_prime) {
    return "yaw rate beyond r' = " + FormatDouble(max_yaw_prime) + " (spurious spin)";
  }
  return "";
}

int Model::IndexOf(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string Model::Context(const Ship& ship, const CoefficientSet& set) {
  return "ship '" + ship.id + "', set '" + set.name + "'";
}

double Model::RequirePositive(const Ship& ship, const std::string& where, const char* name, const char* what) {
  const auto value = ship.Get(name);
  if (!value) throw InputError(where + ": missing particular " + name + " (" + what + ")");
  if (!(*value > 0)) throw InputError(where + ": particular " + std::string(name) + " must be positive");
  return *value;
}

double Model::CentreOfGravity(const Ship& ship, double length) {
  double xg = ship.Get("xG").value_or(0.0);
  if (auto xg_prime = ship.Get("xG_prime"); xg_prime && !ship.Get("xG")) xg = *xg_prime * length;
  return xg;
}

ModelState<double> Model::ApproachState(double speed) const {
  ModelState<double> x = ModelState<double>::Zero();
  x[kU] = speed;
  return x;
}

double Model::ReferenceSpeed(double /*n*/) const { return design_speed_; }

std::string Model::RevolutionsProblem(double n) const {
  return std::isfinite(n) ? "" : "propeller revolutions must be finite";
}

std::optional<double> Model::SelfPropulsionRevolutions(double speed) const {
  if (!NeedsRevolutions()) return std::nullopt;
  const double* p = parameters_.data();
  auto surge = [&](double n) {
    InputSample in;
    in.n = n;
    double a[3];
    Accelerations<double>(p, speed, 0.0, 0.0, 0.0, 0.0, in, speed, a, nullptr);
    return a[0];
  };
  // Bracket upwards from a small n (thrust < resistance), then the Illinois variant of regula
  // falsi: X(n) is nearly quadratic in n, so it converges in a few evaluations.
  double lo = 1e-3, hi = 1e-3;
  double f_lo = surge(lo);
  if (!(f_lo < 0)) return std::nullopt;
  double f_hi = f_lo;
  while (f_hi < 0 && hi < 1000.0) {
    lo = hi;
    f_lo = f_hi;
    hi *= 3.0;
    f_hi = surge(hi);
  }
  if (!(f_hi >= 0)) return std::nullopt;
  int side = 0;
  double n = hi;
  for (int iter = 0; iter < 200; ++iter) {
    n = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    const double f = surge(n);
    if (f == 0.0 || hi - lo < 1e-14 * hi) break;
    if (f < 0) {
      if (std::abs(n - lo) < 1e-15 * n) break;
      lo = n;
      f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      if (std::abs(hi - n) < 1e-15 * n) break;
      hi = n;
      f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
    if (std::abs(f) < 1e-14 * speed * speed / length_) break;
  }
  return n;
}

void Model::BuildCommon(const Ship& ship, const CoefficientSet& set, const char* family, const ModelOptions& options) {
  options_ = options;
  family_ = &set.family();
  const std::string where = Context(ship, set);
  if (std::string(family_->name) != family) throw InputError(where + ": not a set of the " + family + " family");
  auto require = [&](const std::string& what) {
    const auto value = ship.Get(what);
    if (!value) throw InputError(where + ": missing particular " + what);
    return *value;
  };
  length_ = require("L");
  design_speed_ = require("U0");
  if (!(length_ > 0) || !(design_speed_ > 0)) throw InputError(where + ": L and U0 must be positive");
  rho_ = ship.Get("rho").value_or(1025.0);
  if (!(rho_ > 0)) throw InputError(where + ": rho must be positive");
  rudder_max_ = DegToRad(require("rudder_max_deg"));
  rudder_rate_ = DegToRad(require("rudder_rate_max_degps"));
  if (!(rudder_max_ > 0) || !(rudder_rate_ > 0)) {
    throw InputError(where + ": rudder_max_deg and rudder_rate_max_degps must be positive");
  }
  // T_R -> 0 is a pure rate-limited servo; it is represented by a 0.05 s time constant, which
  // keeps the right-hand side continuous (docs/model.md, "Rudder actuator"; docs/simulation.md).
  const double tc = ship.Get("rudder_time_constant").value_or(0.0);
  if (tc < 0) throw InputError(where + ": rudder_time_constant must not be negative");
  rudder_tc_ = tc > 0.05 ? tc : 0.05;
  rudder_lag_ = tc;

  for (const Coefficient& c : set.coefficients) {
    const bool odd = family_->abkowitz_terms && !IsWindCoefficient(c.name) && c.term.OddInRudder();
    const double sign = (set.rudder_sign == RudderSign::kPort && odd) ? -1.0 : 1.0;
    parameters_.push_back(sign * c.value());
    signs_.push_back(sign);
    names_.push_back(c.name);
  }
  wind_.cx = IndexOf("wind_cx");
  wind_.cy = IndexOf("wind_cy");
  wind_.cn = IndexOf("wind_cn");
  wind_.used = wind_.cx >= 0 || wind_.cy >= 0 || wind_.cn >= 0;
  if (wind_.used) {
    const auto a_t = ship.Get("A_T"), a_l = ship.Get("A_L");
    if (wind_.cx >= 0 && !a_t) throw InputError(where + ": the wind coefficient wind_cx needs the particular A_T (frontal windage area, m^2)");
    if ((wind_.cy >= 0 || wind_.cn >= 0) && !a_l) {
      throw InputError(where + ": the wind coefficients wind_cy and wind_cn need the particular A_L (lateral windage area, m^2)");
    }
    wind_.area_frontal = a_t.value_or(0.0);
    wind_.area_lateral = a_l.value_or(0.0);
    wind_.rho_air = ship.Get("rho_air").value_or(1.225);
    if (wind_.area_frontal < 0 || wind_.area_lateral < 0 || !(wind_.rho_air > 0)) {
      throw InputError(where + ": A_T and A_L must not be negative and rho_air must be positive");
    }
  }
}

}  // namespace shipfit
