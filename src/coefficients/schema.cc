#include "shipfit/coefficients/schema.h"

#include <algorithm>
#include <limits>

#include "shipfit/coefficients/database.h"
#include "shipfit/coefficients/term.h"

namespace shipfit {

Family FamilyOf(ModelKind kind) {
  switch (kind) {
    case ModelKind::kLinear:
    case ModelKind::kNonlinear: return Family::kAbkowitz;
    case ModelKind::kMmg: return Family::kMmg;
    case ModelKind::kMmgHarbour: return Family::kMmgHarbour;
  }
  return Family::kAbkowitz;
}

namespace {

const std::vector<NamedCoefficientInfo>& NoNamedCoefficients() {
  static const std::vector<NamedCoefficientInfo> none;
  return none;
}

}  // namespace

const std::vector<FamilyTraits>& Families() {
  static const std::vector<FamilyTraits> table = {
      {Family::kAbkowitz, "abkowitz", "linear|nonlinear", "Abkowitz", true, false, &NoNamedCoefficients, false,
       "docs/simulation.md"},
      {Family::kMmg, "mmg", "mmg", "mmg (Yasukawa & Yoshimura 2015)", false, true, &MmgNamedCoefficients, true,
       "docs/mmg.md"},
      {Family::kMmgHarbour, "mmg-harbour", "mmg-harbour",
       "mmg-harbour (four-quadrant propeller, cross-flow hull, Yoshimura 2009 / Miyauchi 2022)", false, false,
       &HarbourCoefficients, false, "docs/harbour.md"},
  };
  return table;
}

const FamilyTraits& TraitsOf(Family f) {
  for (const FamilyTraits& t : Families()) {
    if (t.family == f) return t;
  }
  return Families().front();
}

const std::vector<NamedCoefficientInfo>& WindCoefficients() {
  static const std::vector<NamedCoefficientInfo> table = {
      {"wind_cx", "-", "wind surge coefficient c_X: C_X = -c_X cos(gamma_A)"},
      {"wind_cy", "-", "wind sway coefficient c_Y: C_Y = -c_Y sin(gamma_A)"},
      {"wind_cn", "-", "wind yaw coefficient c_N: C_N = -c_N sin(2 gamma_A)"},
  };
  return table;
}

bool IsWindCoefficient(const std::string& name) {
  const auto& t = WindCoefficients();
  return std::any_of(t.begin(), t.end(), [&](const NamedCoefficientInfo& i) { return name == i.name; });
}

// Yasukawa & Yoshimura (2015) notation (docs/mmg.md); lengths non-dimensional by L.
const std::vector<NamedCoefficientInfo>& MmgNamedCoefficients() {
  static const std::vector<NamedCoefficientInfo> table = {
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
  return table;
}

// docs/harbour.md, section 9 (the Esso Osaka 3 m EFD set of Miyauchi et al. 2022 uses these names).
const std::vector<NamedCoefficientInfo>& HarbourCoefficients() {
  static const std::vector<NamedCoefficientInfo> table = {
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
  return table;
}

const NamedCoefficientInfo* FindNamedCoefficient(Family f, const std::string& name) {
  for (const NamedCoefficientInfo& i : TraitsOf(f).named()) {
    if (name == i.name) return &i;
  }
  return nullptr;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct RangeRow {
  const char* name;
  PhysicalRange range;
};

// The ranges every hull model shares, and those of each family's named coefficients.
constexpr const char* kDamping = "hydrodynamic damping: a drifting or turning hull is resisted (negative)";
constexpr const char* kAddedMass = "an added mass or inertia is positive";
constexpr const char* kFraction = "a fraction of the flow or the force, in [0, 1)";
const std::vector<RangeRow>& RangeTable(Family f) {
  static const std::vector<RangeRow> abkowitz = {
      {"Yv", {-kInf, 0.0, kDamping}},
      {"Nr", {-kInf, 0.0, kDamping}},
      {"Xu", {-kInf, 0.0, "the surge derivative resists a speed increase (negative)"}},
      {"Xudot", {-kInf, 0.0, "an acceleration derivative is minus an added mass (negative)"}},
      {"Yvdot", {-kInf, 0.0, "an acceleration derivative is minus an added mass (negative)"}},
      {"Nrdot", {-kInf, 0.0, "an acceleration derivative is minus an added inertia (negative)"}},
  };
  static const std::vector<RangeRow> mmg = {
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
  static const std::vector<RangeRow> harbour = {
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
  switch (f) {
    case Family::kAbkowitz: return abkowitz;
    case Family::kMmg: return mmg;
    case Family::kMmgHarbour: return harbour;
  }
  return abkowitz;
}

}  // namespace

std::optional<PhysicalRange> PhysicalRangeOf(Family f, const std::string& name) {
  // An Abkowitz term by its canonical name (Yvdot is Yvd, Nrv is Nvr).
  std::string key = name;
  if (TraitsOf(f).abkowitz_terms) {
    Term term;
    std::string why;
    if (!ParseTermName(name, &term, &why)) return std::nullopt;
    key = CanonicalTermName(term);
  }
  for (const RangeRow& row : RangeTable(f)) {
    std::string row_key = row.name;
    if (TraitsOf(f).abkowitz_terms) {
      Term term;
      std::string why;
      ParseTermName(row.name, &term, &why);
      row_key = CanonicalTermName(term);
    }
    if (key == row_key) return row.range;
  }
  return std::nullopt;
}

bool ParseMmgHullName(const std::string& name, int* equation, int* pv, int* pr) {
  if (name.size() < 2 || name.size() > 5) return false;
  switch (name[0]) {
    case 'X': *equation = 0; break;
    case 'Y': *equation = 1; break;
    case 'N': *equation = 2; break;
    default: return false;
  }
  *pv = 0;
  *pr = 0;
  for (std::size_t i = 1; i < name.size(); ++i) {
    if (name[i] == 'v') ++*pv;
    else if (name[i] == 'r') ++*pr;
    else return false;
  }
  return true;
}

namespace {

bool IsMmgNamed(const std::string& name) {
  const auto& t = MmgNamedCoefficients();
  return std::any_of(t.begin(), t.end(), [&](const NamedCoefficientInfo& i) { return name == i.name; });
}

}  // namespace

bool AcceptsCoefficient(Family f, const std::string& name, std::string* why) {
  if (IsWindCoefficient(name)) return true;
  const FamilyTraits& traits = TraitsOf(f);
  int eq = 0, pv = 0, pr = 0;
  if (!traits.abkowitz_terms) {
    if (FindNamedCoefficient(f, name) != nullptr) return true;
    if (traits.hull_monomials && ParseMmgHullName(name, &eq, &pv, &pr)) return true;
    Term term;
    std::string unused;
    const std::string family = std::string("model=\"") + traits.model_attribute + "\"";
    if (ParseTermName(name, &term, &unused) && !ParseMmgHullName(name, &eq, &pv, &pr)) {
      *why = "'" + name + "' is an Abkowitz term, not a coefficient of " + family;
    } else {
      *why = "'" + name + "' is not a coefficient of " + family;
    }
    if (traits.hull_monomials) {
      *why += " (MMG hull terms are X, Y or N followed by v and r letters up to degree 4)";
    }
    for (const FamilyTraits& other : Families()) {
      if (other.family != f && !other.abkowitz_terms && FindNamedCoefficient(other.family, name) != nullptr) {
        *why += "; it is a coefficient of model=\"" + std::string(other.model_attribute) + "\"";
        break;
      }
    }
    *why += std::string("; ") + traits.docs + " lists them";
    return false;
  }
  Term term;
  if (ParseTermName(name, &term, why)) return true;
  if (IsMmgNamed(name)) {
    *why = "'" + name + "' is an MMG coefficient, not an Abkowitz term (declare the set model=\"mmg\")";
  } else if (FindNamedCoefficient(Family::kMmgHarbour, name) != nullptr) {
    *why = "'" + name + "' is a coefficient of the harbour family, not an Abkowitz term (declare the set "
           "model=\"mmg-harbour\")";
  }
  return false;
}

}  // namespace shipfit
