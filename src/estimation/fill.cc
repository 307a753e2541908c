#include "shipfit/estimation/fill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "shipfit/coefficients/schema.h"
#include "shipfit/coefficients/term.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/estimation/clarke1983.h"
#include "shipfit/estimation/mmg_estimates.h"

namespace shipfit {

namespace {

// Clarke et al. (1983) derivatives, in the order they are written to a set.
const std::vector<std::string>& HullNames() {
  static const std::vector<std::string> names = {"Yvdot", "Yrdot", "Nvdot", "Nrdot", "Yv", "Yr", "Nv", "Nr"};
  return names;
}
const std::vector<std::string>& RudderNames() {
  static const std::vector<std::string> names = {"Yd", "Nd"};
  return names;
}
const std::vector<std::string>& ParticularNames() {
  static const std::vector<std::string> names = {"m_prime", "Iz_prime"};
  return names;
}
// The coefficients of the linear model (docs/model.md, "Linear and non-linear models").
const std::vector<std::string>& LinearModelNames() {
  static const std::vector<std::string> names = {"Xudot", "Yvdot", "Yrdot", "Nvdot", "Nrdot", "Xu",
                                                 "Yv",    "Yr",    "Yd",    "Nv",    "Nr",    "Nd"};
  return names;
}

// The MMG coefficients method mmg fills, in the order they are written (that of Yasukawa &
// Yoshimura's table, coefficients/kvlcc2.xml). C1, C2pos, C2neg are not estimated: without them the
// model uses the wake model 1 - w_P = 1 - w_P0 exp(-4 beta_P^2) (docs/mmg.md).
const std::vector<std::string>& MmgNames() {
  static const std::vector<std::string> names = {
      "R0",  "Xvv", "Xvr", "Xrr", "Xvvvv", "Yv", "Yr", "Yvvv", "Yvvr", "Yvrr",      "Yrrr",      "Nv",
      "Nr",  "Nvvv", "Nvvr", "Nvrr", "Nrrr", "mx", "my", "Jz",  "tP",   "wP0",       "k0",        "k1",
      "k2",  "xP",  "tR",  "aH",  "xH",    "xR", "lR", "gammaRneg", "gammaRpos", "epsilon", "kappa", "falpha"};
  return names;
}
const std::vector<std::string>& MmgParticularNames() {
  static const std::vector<std::string> names = {"displacement"};
  return names;
}
const std::vector<std::string>& WindNames() {
  static const std::vector<std::string> names = {"wind_cx", "wind_cy", "wind_cn"};
  return names;
}
// What an MMG model needs besides the filled coefficients (src/models/mmg/mmg_model.cc).
const std::vector<std::string>& MmgModelParticulars() {
  static const std::vector<std::string> names = {"T", "displacement", "D_P", "H_R", "A_R", "rudder_max_deg",
                                                 "rudder_rate_max_degps"};
  return names;
}

constexpr int kSignificantDigits = 6;
constexpr char kClarkeSource[] = "clarke1983";

// A value written with kSignificantDigits significant digits; `value` is the parse of the text,
// so what is used in memory is what a later read of the file gives.
Quantity Rounded(double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", kSignificantDigits, value);
  Quantity q;
  q.text = buf;
  const bool parsed = ParseDouble(q.text, &q.value);
  SHIPFIT_CHECK(parsed);
  return q;
}

std::string Format(double value) { return Rounded(value).text; }

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

Term ParseKnownTerm(const std::string& name) {
  Term term;
  std::string why;
  const bool parsed = ParseTermName(name, &term, &why);
  SHIPFIT_CHECK(parsed);
  return term;
}

// The coefficient of `set` that is the same term as `name` ("Nvr" and "Nrv" are one term; named
// coefficients such as wind_cx or tP by their name).
const Coefficient* FindTerm(const CoefficientSet& set, const std::string& name) {
  if (IsWindCoefficient(name)) return set.Find(name);
  if (set.family().hull_monomials) {
    int eq = 0, pv = 0, pr = 0;
    if (!ParseMmgHullName(name, &eq, &pv, &pr)) return set.Find(name);
    for (const Coefficient& c : set.coefficients) {
      int ceq = 0, cpv = 0, cpr = 0;
      if (ParseMmgHullName(c.name, &ceq, &cpv, &cpr) && ceq == eq && cpv == pv && cpr == pr) return &c;
    }
    return nullptr;
  }
  const std::string key = CanonicalTermName(ParseKnownTerm(name));
  for (const Coefficient& c : set.coefficients) {
    if (!IsWindCoefficient(c.name) && CanonicalTermName(c.term) == key) return &c;
  }
  return nullptr;
}

std::string ParticularMeaning(const std::string& name) {
  for (const auto& k : Ship::KnownParticulars()) {
    if (name == k.name) return std::string(k.meaning) + ", " + k.unit;
  }
  return name;
}

// Reads the particulars an estimate needs, with errors that name the ship, the particular and
// what it was needed for.
class Particulars {
 public:
  Particulars(const Ship& ship, std::string method) : ship_(ship), method_(std::move(method)) {}

  [[noreturn]] void Missing(const std::string& what, const std::string& purpose) const {
    throw InputError("ship '" + ship_.id + "': method " + method_ + " needs particular " + what + " to estimate " +
                     purpose);
  }

  std::optional<double> Optional(const std::string& name, const std::string& purpose) const {
    const std::optional<double> v = ship_.Get(name);
    if (v && !(*v > 0)) {
      throw InputError("ship '" + ship_.id + "': particular " + name + " = " + ship_.FindParticular(name)->quantity.text +
                       " must be positive to estimate " + purpose);
    }
    return v;
  }

  double Required(const std::string& name, const std::string& purpose) const {
    const std::optional<double> v = Optional(name, purpose);
    if (!v) Missing(name + " (" + ParticularMeaning(name) + ")", purpose);
    return *v;
  }

  double Length() const { return *ship_.Get("L"); }  // the reader requires L > 0

  // Volume displacement V [m^3]: the particular, else C_B L B T.
  double Volume(const std::string& purpose) const {
    if (auto v = Optional("displacement", purpose)) return *v;
    const auto cb = Optional("CB", purpose), b = Optional("B", purpose), t = Optional("T", purpose);
    if (cb && b && t) return *cb * Length() * *b * *t;
    Missing("displacement (or CB, B and T)", purpose);
  }

  // m' = m / (1/2 rho L^3) = 2 V / L^3: the particular, else from the displacement.
  double MassPrime(const std::string& purpose) const {
    if (auto m = Optional("m_prime", purpose)) return *m;
    const double l = Length();
    return 2.0 * Volume(purpose) / (l * l * l);
  }

  // xG' = xG / L: xG_prime, else xG [m] / L. Either sign is valid.
  double XgPrime(const std::string& purpose) const {
    if (auto xg = ship_.Get("xG_prime")) return *xg;
    if (auto xg = ship_.Get("xG")) return *xg / Length();
    Missing("xG_prime (or xG)", purpose);
  }

  HullForm Hull(const std::string& purpose, std::string* note) const {
    HullForm hull;
    hull.length = Length();
    hull.breadth = Required("B", purpose);
    hull.draught = Required("T", purpose);
    if (auto cb = Optional("CB", purpose)) {
      hull.block_coefficient = *cb;
    } else if (auto v = Optional("displacement", purpose)) {
      hull.block_coefficient = *v / (hull.length * hull.breadth * hull.draught);
      *note = "C_B = V/(L B T) = " + Format(hull.block_coefficient);
    } else {
      Missing("CB (or displacement)", purpose);
    }
    std::string why;
    if (!hull.IsValid(&why)) throw InputError("ship '" + ship_.id + "': " + why + " to estimate " + purpose);
    return hull;
  }

 private:
  const Ship& ship_;
  std::string method_;
};

struct Planned {
  std::string name;
  bool particular = false;
  double value = 0.0;
  std::string source;
  std::string note;
};

std::string JoinList(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The set `options` selects: its index in ship.sets, or -1 for a new set.
int TargetIndex(const FillOptions& options, const Ship& ship) {
  if (options.set_name.empty()) return ship.sets.empty() ? -1 : 0;
  for (std::size_t i = 0; i < ship.sets.size(); ++i) {
    if (ship.sets[i].name == options.set_name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> AllFillableNames(const std::optional<FillMethod>& method) {
  std::vector<std::string> names;
  auto add = [&](FillMethod m) {
    for (const std::string& n : FillableNames(m)) {
      if (!Contains(names, n)) names.push_back(n);
    }
  };
  if (method) {
    add(*method);
  } else {
    add(FillMethod::kClarke1983);
    add(FillMethod::kMmg);
  }
  names.insert(names.end(), WindNames().begin(), WindNames().end());
  return names;
}

std::string MethodName(FillMethod method) { return EnumToString(kFillMethodTable, method); }

// Sorts the estimable names of `target` into kept (present), not requested and to fill. The wind
// coefficients are filled only when the ship has A_T and A_L, or when `only` names them (a missing
// area is then an error).
void Classify(const std::vector<std::string>& particular_names, const std::vector<std::string>& coefficient_names,
              const CoefficientSet& target, const Ship& ship, const FillOptions& options, FillSummary* summary,
              std::vector<std::string>* to_fill) {
  auto requested = [&](const std::string& name) { return options.only.empty() || Contains(options.only, name); };
  for (const std::string& name : particular_names) {
    if (ship.FindParticular(name) != nullptr) {
      summary->kept.push_back(name + " (particular)");
    } else if (!requested(name)) {
      summary->not_requested.push_back(name);
    } else {
      to_fill->push_back(name);
    }
  }
  std::vector<std::string> names = coefficient_names;
  names.insert(names.end(), WindNames().begin(), WindNames().end());
  const bool windage = ship.FindParticular("A_T") != nullptr && ship.FindParticular("A_L") != nullptr;
  bool wind_skipped = false;  // set for every wind name, or for none
  for (const std::string& name : names) {
    const bool wind = IsWindCoefficient(name);
    if (const Coefficient* c = FindTerm(target, name)) {
      summary->kept.push_back(c->name + " (" + EnumToString(kProvenanceTable, c->provenance) + ")");
    } else if (wind && !windage && !Contains(options.only, name)) {
      // Not estimable without the windage areas, and not asked for by name.
      wind_skipped = options.only.empty();
    } else if (!requested(name)) {
      summary->not_requested.push_back(name);
    } else {
      to_fill->push_back(name);
    }
  }
  if (wind_skipped) {
    summary->notes.push_back("wind_cx, wind_cy, wind_cn not filled: the ship has no windage areas A_T and A_L");
  }
}

// The wind coefficients of `to_fill`: Isherwood (1972) fitted to the three-coefficient model.
void PlanWind(const Particulars& particulars, const std::vector<std::string>& to_fill, std::vector<Planned>* plan) {
  std::vector<std::string> wind;
  for (const std::string& n : to_fill) {
    if (IsWindCoefficient(n)) wind.push_back(n);
  }
  if (wind.empty()) return;
  const std::string purpose = JoinList(wind);
  const double a_t = particulars.Required("A_T", purpose);
  const double a_l = particulars.Required("A_L", purpose);
  const double b = particulars.Required("B", purpose);
  for (const EstimatedValue& e : EstimateWindCoefficients(a_t, a_l, particulars.Length(), b)) {
    if (Contains(wind, e.name)) plan->push_back({e.name, false, e.value, e.source, ""});
  }
}

// Writes `plan` into the ship. A new set (`fresh`) is created only when a coefficient goes into it
// (the database reader rejects an empty Abkowitz set). Returns the set filled, or null.
CoefficientSet* Apply(const std::vector<Planned>& plan, const CoefficientSet& fresh, int existing_index,
                      const std::string& method, Ship* ship, FillSummary* summary) {
  const bool any_coefficient = std::any_of(plan.begin(), plan.end(), [](const Planned& p) { return !p.particular; });
  CoefficientSet* set = nullptr;
  if (any_coefficient) {
    if (existing_index < 0) {
      ship->sets.push_back(fresh);
      set = &ship->sets.back();
      summary->created_set = true;
    } else {
      set = &ship->sets[static_cast<std::size_t>(existing_index)];
    }
  }
  std::vector<std::string> particulars_filled;
  for (const Planned& p : plan) {
    FilledValue filled{p.name, p.particular, Rounded(p.value), p.source, p.note};
    if (p.particular) {
      ship->particulars.push_back(Particular{p.name, filled.quantity, 0});
      particulars_filled.push_back(p.name + " (" + p.note + ")");
    } else {
      Coefficient c;
      c.name = p.name;
      // Abkowitz monomials carry their parsed term; MMG and wind coefficients are named.
      if (set->family().abkowitz_terms && !IsWindCoefficient(p.name)) c.term = ParseKnownTerm(p.name);
      c.quantity = filled.quantity;
      c.provenance = Provenance::kEstimated;
      c.source = p.source;
      set->coefficients.push_back(std::move(c));
    }
    summary->filled.push_back(std::move(filled));
  }
  if (!particulars_filled.empty()) {
    ship->source += std::string(ship->source.empty() ? "" : " ") + "[Particulars estimated by shipfit fill --method " +
                    method + ": " + JoinList(particulars_filled) + ".]";
  }
  const CoefficientSet* after =
      set != nullptr ? set : (existing_index >= 0 ? &ship->sets[static_cast<std::size_t>(existing_index)] : nullptr);
  summary->set_name = after != nullptr ? after->name : "";
  return set;
}

// ---- method clarke1983 ------------------------------------------------------------------------

// The linear set method clarke1983 creates when the ship has none to fill.
CoefficientSet FreshClarkeSet(const std::string& set_name, const std::string& method, const std::string& lift_name) {
  CoefficientSet fresh;
  fresh.name = set_name;
  fresh.model = "linear";
  fresh.normalisation = SpeedNormalisation::kApproach;
  // Folded: the linear set then has no X' rigid-body term, so the surge is decoupled and stays at
  // U0, as in the constant-speed linear theory Clarke's derivatives come from. (Explicit terms
  // would add m' v' r' to X' with no surge damping to balance it: the ship would stop in a turn.)
  fresh.rigid_body = RigidBodyTerms::kFolded;
  fresh.rudder_sign = RudderSign::kStarboard;
  fresh.citation = "Estimated by shipfit fill --method " + method +
                   " from the ship's particulars: linear hull derivatives from Clarke, D., Gedling, P. and Hine, G. "
                   "(1983), The application of manoeuvring criteria in hull design using linear theory, Trans. RINA "
                   "125, 45-68 (as reproduced in T.I. Fossen's MSS toolbox, clarke83.m); rudder derivatives from a " +
                   lift_name +
                   " lift-slope estimate with the rudder inflow speed equal to the ship's speed. Rigid-body terms folded "
                   "into Y'r and N'r (rigid_body folded). See docs/filling.md.";
  return fresh;
}

// m' for the other estimates: the particular, else the value being filled, else from V.
double MassPrimeFor(const Particulars& particulars, const std::optional<double>& m_prime_written,
                    const std::string& purpose) {
  return m_prime_written ? *m_prime_written : particulars.MassPrime(purpose);
}

// Plans m' and Iz' when they are to be filled; returns m' as it will be written, when it is filled.
std::optional<double> PlanClarkeMass(const Particulars& particulars, const std::vector<std::string>& to_fill,
                                     const FillOptions& options, const std::string& method,
                                     std::vector<Planned>* plan) {
  const double length = particulars.Length();
  std::optional<double> m_prime_written;
  if (Contains(to_fill, "m_prime")) {
    const double volume = particulars.Volume("m_prime");
    const double l3 = length * length * length;
    plan->push_back({"m_prime", true, 2.0 * volume / l3, method,
                     "m' = 2 V / L^3, V = " + Format(volume) + " m^3"});
    m_prime_written = Rounded(plan->back().value).value;
  }
  if (Contains(to_fill, "Iz_prime")) {
    const double m_prime = MassPrimeFor(particulars, m_prime_written, "Iz_prime");
    const std::optional<double> k_zz = particulars.Optional("k_zz", "Iz_prime");
    const double k_over_l = k_zz ? *k_zz / length : options.default_gyration_ratio;
    const std::string k_note = k_zz ? "k_zz = " + Format(*k_zz) + " m"
                                    : "k_zz = " + Format(options.default_gyration_ratio) + " L (default)";
    plan->push_back({"Iz_prime", true, m_prime * k_over_l * k_over_l, method, "Iz' = m' (k_zz/L)^2, " + k_note});
  }
  return m_prime_written;
}

// Plans Clarke's linear hull derivatives that are to be filled; in a folded set Y'r and N'r take the rigid-body
// terms m' and m' xG' off, since the model adds them back.
void PlanClarkeHull(const Particulars& particulars, const std::vector<std::string>& to_fill,
                    const std::string& set_name, bool folded, const std::optional<double>& m_prime_written,
                    std::vector<Planned>* plan) {
  auto filling = [&](const std::string& name) { return Contains(to_fill, name); };
  std::vector<std::string> hull_to_fill;
  for (const std::string& name : HullNames()) {
    if (filling(name)) hull_to_fill.push_back(name);
  }
  if (hull_to_fill.empty()) return;
  const std::string purpose = JoinList(hull_to_fill);
  std::string hull_note;
  const HullForm hull = particulars.Hull(purpose, &hull_note);
  const LinearHullDerivatives d = Clarke1983Derivatives(hull);
  auto add = [&](const std::string& name, double value, std::string note) {
    if (!filling(name)) return;
    if (!hull_note.empty()) note += (note.empty() ? "" : "; ") + hull_note;
    plan->push_back({name, false, value, kClarkeSource, note});
  };
  add("Yvdot", d.yvdot, "");
  add("Yrdot", d.yrdot, "");
  add("Nvdot", d.nvdot, "");
  add("Nrdot", d.nrdot, "");
  add("Yv", d.yv, "");
  if (folded && filling("Yr")) {
    const double m_prime =
        MassPrimeFor(particulars, m_prime_written, "the rigid-body part of Yr in folded set '" + set_name + "'");
    add("Yr", d.yr - m_prime, "Y'r - m' (folded set), Y'r = " + Format(d.yr) + ", m' = " + Format(m_prime));
  } else {
    add("Yr", d.yr, "");
  }
  add("Nv", d.nv, "");
  if (folded && filling("Nr")) {
    const std::string purpose_nr = "the rigid-body part of Nr in folded set '" + set_name + "'";
    const double m_prime = MassPrimeFor(particulars, m_prime_written, purpose_nr);
    const double xg_prime = particulars.XgPrime(purpose_nr);
    add("Nr", d.nr - m_prime * xg_prime,
        "N'r - m' xG' (folded set), N'r = " + Format(d.nr) + ", m' = " + Format(m_prime) + ", xG' = " +
            Format(xg_prime));
  } else {
    add("Nr", d.nr, "");
  }
}

// Plans Y'delta and N'delta from the rudder lift slope when they are to be filled.
void PlanClarkeRudder(const Particulars& particulars, const Ship& ship, const std::vector<std::string>& to_fill,
                      const FillOptions& options, const std::string& lift_name, double rudder_sign,
                      std::vector<Planned>* plan) {
  const bool yd = Contains(to_fill, "Yd"), nd = Contains(to_fill, "Nd");
  if (!yd && !nd) return;
  const double length = particulars.Length();
  const std::string purpose = yd && nd ? "Yd, Nd" : (yd ? "Yd" : "Nd");
  const double area = particulars.Required("rudder_area", purpose);
  const double span = particulars.Required("rudder_span", purpose);
  const std::optional<double> x_rudder_given = ship.Get("x_rudder");
  const double x_rudder = x_rudder_given ? *x_rudder_given : -0.5 * length;
  const double aspect_ratio = span * span / area;
  const RudderDerivatives d =
      EstimateRudderDerivatives(length, area, aspect_ratio, x_rudder, options.lift_slope);
  const std::string source = "rudder lift-slope estimate (" + lift_name + ")";
  std::string note = "A_R = " + Format(area) + " m^2, Lambda = " + Format(aspect_ratio) + ", C_L_alpha = " +
                     Format(RudderLiftSlope(aspect_ratio, options.lift_slope)) + "/rad, x_R = " + Format(x_rudder) +
                     " m" + (x_rudder_given ? "" : " (default -L/2)");
  if (rudder_sign < 0) note += "; sign flipped for the port-positive set";
  if (yd) plan->push_back({"Yd", false, rudder_sign * d.yd, source, note});
  if (nd) plan->push_back({"Nd", false, rudder_sign * d.nd, source, note});
}

// What a simulation of the linear model would still miss after the fill.
void ClarkeStillMissing(const CoefficientSet* after, const Ship& ship, FillSummary* summary) {
  for (const std::string& name : LinearModelNames()) {
    if (after == nullptr || FindTerm(*after, name) == nullptr) summary->still_missing.push_back(name);
  }
  auto has_any = [&](std::initializer_list<const char*> names) {
    for (const char* n : names) {
      if (ship.FindParticular(n) != nullptr) return true;
    }
    return false;
  };
  if (!has_any({"m_prime", "displacement"})) summary->still_missing.push_back("m_prime");
  if (!has_any({"xG_prime", "xG"})) summary->still_missing.push_back("xG_prime");
  if (!has_any({"Iz_prime", "k_zz"})) summary->still_missing.push_back("Iz_prime");
  if (!has_any({"rudder_max_deg"})) summary->still_missing.push_back("rudder_max_deg");
  if (!has_any({"rudder_rate_max_degps"})) summary->still_missing.push_back("rudder_rate_max_degps");
}

void FillClarke(const FillOptions& options, Ship* ship, FillSummary* summary) {
  const std::string method = MethodName(FillMethod::kClarke1983);
  const Particulars particulars(*ship, method);

  // The target set: an existing one, or the description of the one to create.
  const int existing_index = TargetIndex(options, *ship);
  const CoefficientSet* existing = existing_index >= 0 ? &ship->sets[static_cast<std::size_t>(existing_index)] : nullptr;
  std::string set_name = options.set_name;
  if (set_name.empty()) set_name = existing != nullptr ? existing->name : kDefaultEstimatedSetName;
  const std::string lift_name = options.lift_slope == LiftSlopeFormula::kHelmbold ? "Helmbold" : "Prandtl";
  const CoefficientSet fresh = FreshClarkeSet(set_name, method, lift_name);
  const CoefficientSet& target = existing != nullptr ? *existing : fresh;
  const bool folded = target.rigid_body == RigidBodyTerms::kFolded;
  const double rudder_sign = target.rudder_sign == RudderSign::kPort ? -1.0 : 1.0;

  // Classify every estimable name: kept (present), not requested, or to fill.
  std::vector<std::string> coefficient_names = HullNames();
  coefficient_names.insert(coefficient_names.end(), RudderNames().begin(), RudderNames().end());
  std::vector<std::string> to_fill;
  Classify(ParticularNames(), coefficient_names, target, *ship, options, summary, &to_fill);

  // Compute everything before touching the ship, so that an error leaves it as it was.
  std::vector<Planned> plan;
  const std::optional<double> m_prime_written = PlanClarkeMass(particulars, to_fill, options, method, &plan);
  PlanClarkeHull(particulars, to_fill, set_name, folded, m_prime_written, &plan);
  PlanClarkeRudder(particulars, *ship, to_fill, options, lift_name, rudder_sign, &plan);
  PlanWind(particulars, to_fill, &plan);

  CoefficientSet* set = Apply(plan, fresh, existing_index, method, ship, summary);
  ClarkeStillMissing(set != nullptr ? set : existing, *ship, summary);
}

// ---- method mmg -------------------------------------------------------------------------------

// The particulars an MMG estimate needs, as keys: "B", "T", "CB" (C_B, or the displacement with B
// and T), "D_P", "rudder" (rudder_aspect_ratio, or H_R and A_R), "A_T", "A_L".
std::vector<std::string> MmgNeeds(const std::string& name) {
  int eq = 0, pv = 0, pr = 0;
  if (ParseMmgHullName(name, &eq, &pv, &pr) || name == "mx" || name == "my" || name == "Jz" || name == "R0" ||
      name == "displacement") {
    return {"B", "T", "CB"};
  }
  if (name == "tP") return {"B", "T", "CB", "D_P"};
  if (name == "wP0" || name == "aH") return {"CB"};
  if (name == "epsilon" || name == "kappa" || name == "gammaRneg" || name == "gammaRpos") return {"B", "CB"};
  if (name == "k0" || name == "k1" || name == "k2") return {"D_P"};
  if (name == "falpha") return {"rudder"};
  if (IsWindCoefficient(name)) return {"B", "A_T", "A_L"};
  return {};  // tR, xH, xR, xP, lR: constants
}

bool ContainsAny(const std::vector<std::string>& names, std::initializer_list<const char*> candidates) {
  for (const char* n : candidates) {
    if (Contains(names, n)) return true;
  }
  return false;
}

// Checks every particular the requested MMG estimates need before anything is computed, so that the error names
// the particular and all the estimates that need it.
void CheckMmgParticulars(const Particulars& particulars, const std::vector<std::string>& to_fill) {
  const char* const keys[] = {"B", "T", "CB", "D_P", "rudder", "A_T", "A_L"};
  std::vector<std::pair<std::string, std::vector<std::string>>> needed;
  for (const char* key : keys) {
    std::vector<std::string> purposes;
    for (const std::string& name : to_fill) {
      const std::vector<std::string> needs = MmgNeeds(name);
      if (Contains(needs, key)) purposes.push_back(name);
    }
    if (!purposes.empty()) needed.push_back({key, purposes});
  }
  for (const auto& [key, purposes] : needed) {
    const std::string purpose = JoinList(purposes);
    if (key == "CB") {
      if (particulars.Optional("CB", purpose)) continue;
      if (!particulars.Optional("displacement", purpose)) particulars.Missing("CB (or displacement)", purpose);
      particulars.Required("B", purpose);
      particulars.Required("T", purpose);
    } else if (key == "rudder") {
      if (particulars.Optional("rudder_aspect_ratio", purpose)) continue;
      if (!particulars.Optional("H_R", purpose)) {
        particulars.Missing("H_R (rudder span, m; or rudder_aspect_ratio)", purpose);
      }
      if (!particulars.Optional("A_R", purpose)) {
        particulars.Missing("A_R (movable rudder area, m^2; or rudder_aspect_ratio)", purpose);
      }
    } else {
      particulars.Required(key, purpose);
    }
  }
}

// The particulars of the MMG regressions, and what the later steps need to know about how they were obtained.
struct MmgInputs {
  MmgParticulars p;
  std::optional<double> volume;  // the displacement, when given
  bool hull_given = false;       // B, T and C_B are the ship's (not placeholders): validity warnings apply
  std::string cb_note;           // how C_B was derived, when it was not given
};

// B, T and C_B stand in with placeholders when no requested estimate needs them (those outputs are then not used).
MmgInputs ReadMmgParticulars(const Particulars& particulars, const Ship& ship) {
  const double length = particulars.Length();
  MmgInputs in;
  MmgParticulars& p = in.p;
  p.L = length;
  const std::optional<double> b = particulars.Optional("B", "the MMG estimates");
  const std::optional<double> t = particulars.Optional("T", "the MMG estimates");
  const std::optional<double> cb = particulars.Optional("CB", "the MMG estimates");
  in.volume = particulars.Optional("displacement", "the MMG estimates");
  p.B = b.value_or(0.15 * length);
  p.T = t.value_or(0.05 * length);
  in.hull_given = b && t;
  if (cb) {
    p.C_B = *cb;
  } else if (in.volume && b && t) {
    p.C_B = *in.volume / (length * *b * *t);
    in.cb_note = "C_B = V/(L B d) = " + Format(p.C_B);
  } else {
    p.C_B = 0.7;
    in.hull_given = false;
  }
  if (const auto trim = ship.Get("trim"); trim && t) {
    if (!(std::abs(*trim) < 2.0 * *t)) {
      throw InputError("ship '" + ship.id + "': particular trim = " + Format(*trim) +
                       " m must be less than 2 T in size");
    }
    p.trim = *trim;
  }
  if (auto xg = ship.Get("xG")) {
    p.x_G = *xg;
  } else if (auto xgp = ship.Get("xG_prime")) {
    p.x_G = *xgp * length;
  }
  p.D_P = particulars.Optional("D_P", "the MMG estimates");
  p.P_D = particulars.Optional("P_D", "k0, k1, k2");
  p.AE_A0 = particulars.Optional("AE_A0", "k0, k1, k2");
  if (const auto z = particulars.Optional("blades", "k0, k1, k2")) {
    if (!(*z >= 2 && *z <= 7 && std::floor(*z) == *z)) {
      throw InputError("ship '" + ship.id + "': particular blades = " + Format(*z) +
                       " must be a whole number 2..7 (the Wageningen B-series)");
    }
    p.blades = static_cast<int>(*z);
  }
  p.A_R = particulars.Optional("A_R", "falpha");
  p.H_R = particulars.Optional("H_R", "falpha");
  p.rudder_aspect_ratio = particulars.Optional("rudder_aspect_ratio", "falpha");
  p.A_T = particulars.Optional("A_T", "wind_cx, wind_cy, wind_cn");
  p.A_L = particulars.Optional("A_L", "wind_cx, wind_cy, wind_cn");
  std::string why;
  if (!p.IsValid(&why)) throw InputError("ship '" + ship.id + "': " + why + " (method mmg)");
  return in;
}

// K_T(J) of the Wageningen B-series, with a typical propeller for what is not given (and a note saying so).
std::vector<EstimatedValue> EstimateMmgPropeller(const MmgParticulars& p, const Ship& ship, FillSummary* summary) {
  std::string assumed;
  auto assume = [&](const std::string& what) { assumed += (assumed.empty() ? "" : ", ") + what; };
  const double p_d = p.P_D.value_or(kTypicalPitchRatio);
  const double ae_a0 = p.AE_A0.value_or(kTypicalBladeAreaRatio);
  if (!p.P_D) assume("P_D = " + Format(kTypicalPitchRatio));
  if (!p.AE_A0) assume("AE_A0 = " + Format(kTypicalBladeAreaRatio));
  if (!ship.FindParticular("blades")) assume("blades = " + std::to_string(kTypicalBlades));
  const int blades = ship.FindParticular("blades") ? p.blades : kTypicalBlades;
  std::vector<EstimatedValue> kt = EstimatePropellerKT(*p.D_P, p_d, ae_a0, blades);
  if (!assumed.empty()) {
    const std::string note = "typical propeller assumed (not given: " + assumed + ")";
    for (EstimatedValue& e : kt) e.source += "; " + note;
    summary->notes.push_back("k0, k1, k2: " + note +
                             "; give P_D, AE_A0 and blades for the ship's own propeller (docs/filling.md)");
  }
  return kt;
}

// The estimates, by group; only the groups something to fill is in are computed. *hull gets the hull group
// (empty when not computed), which the completion of Y'r and X'vr needs.
std::vector<EstimatedValue> EstimateMmg(const MmgParticulars& p, const FillOptions& options, const Ship& ship,
                                        const std::vector<std::string>& to_fill, FillSummary* summary,
                                        std::vector<EstimatedValue>* hull) {
  std::vector<EstimatedValue> estimates;
  auto append = [&](const std::vector<EstimatedValue>& values) {
    estimates.insert(estimates.end(), values.begin(), values.end());
  };
  bool any_hull = ContainsAny(to_fill, {"mx", "my", "Jz"});
  for (const std::string& n : to_fill) {
    int eq = 0, pv = 0, pr = 0;
    if (ParseMmgHullName(n, &eq, &pv, &pr)) any_hull = true;
  }
  *hull = any_hull || Contains(to_fill, "Yr") || Contains(to_fill, "Xvr") ? EstimateMmgHull(p, options.mmg_nonlinear)
                                                                          : std::vector<EstimatedValue>();
  append(*hull);
  if (Contains(to_fill, "R0")) append(EstimateMmgResistance(p, *ship.Get("U0"), options.kinematic_viscosity));
  if (ContainsAny(to_fill, {"tP", "wP0", "tR", "aH", "xH", "epsilon", "kappa", "gammaRneg", "gammaRpos", "lR", "xR",
                            "xP", "falpha"})) {
    append(EstimateMmgInteraction(p));
  }
  if (ContainsAny(to_fill, {"k0", "k1", "k2"})) append(EstimateMmgPropeller(p, ship, summary));
  return estimates;
}

// The value of `name` in the target set (saying so in *which), else its hull estimate.
double SetOrEstimate(const CoefficientSet& target, const std::vector<EstimatedValue>& hull, const std::string& name,
                     std::string* which) {
  if (const Coefficient* c = FindTerm(target, name)) {
    *which = name + " of the set = " + c->quantity.text;
    return c->value();
  }
  return FindEstimate(hull, name)->value;
}

// The plan of an MMG fill: the displacement and every coefficient to fill but the wind ones, with notes.
std::vector<Planned> PlanMmg(const MmgInputs& in, const CoefficientSet& target, const std::vector<EstimatedValue>& hull,
                             const std::vector<EstimatedValue>& estimates, const std::vector<std::string>& to_fill,
                             const Ship& ship, const std::string& method) {
  const MmgParticulars& p = in.p;
  const double length = p.L;
  // Kijima's Y'r and Yoshimura & Masumoto's X'vr are regressions of the totals Y'r - (m' + m'x) and
  // X'vr - m'y; the pure values are completed with the m' of the ship's displacement and the m'x,
  // m'y the set will hold, so that the model's total is the regressed one.
  const double m_prime_regression = 2.0 * p.C_B * p.B / length;
  const double m_prime_ship = in.volume ? 2.0 * *in.volume / (length * length * p.T) : m_prime_regression;

  std::vector<Planned> plan;
  if (Contains(to_fill, "displacement")) {
    const double v = p.C_B * length * p.B * p.T;
    plan.push_back({"displacement", true, v, method, "V = C_B L B T = " + Format(v) + " m^3"});
  }
  for (const std::string& name : to_fill) {
    if (name == "displacement" || IsWindCoefficient(name)) continue;
    const EstimatedValue* e = FindEstimate(estimates, name);
    SHIPFIT_CHECK(e != nullptr);
    double value = e->value;
    std::string note;
    const std::vector<std::string> uses = MmgNeeds(name);
    if (!in.cb_note.empty() && Contains(uses, "CB")) note = in.cb_note;
    auto add_note = [&](const std::string& text) { note += (note.empty() ? "" : "; ") + text; };
    if (name == "Yr") {
      std::string which = "m'x estimated";
      const double mx = SetOrEstimate(target, hull, "mx", &which);
      const double total = e->value - (m_prime_regression + FindEstimate(hull, "mx")->value);
      value = total + m_prime_ship + mx;
      if (std::abs(value - e->value) > 1e-12) {
        add_note("Y'r = " + Format(total) + " + m' + m'x with m' = 2V/(L^2 d) = " + Format(m_prime_ship) + ", " +
                 which);
      }
    } else if (name == "Xvr") {
      std::string which = "m'y estimated";
      const double my = SetOrEstimate(target, hull, "my", &which);
      const double total = e->value - FindEstimate(hull, "my")->value;
      value = total + my;
      if (std::abs(value - e->value) > 1e-12) add_note("X'vr = " + Format(total) + " + m'y, " + which);
    }
    if ((name == "Yv" || name == "Yr" || name == "Nv" || name == "Nr") && !ship.FindParticular("trim")) {
      add_note("trim not given: even keel");
    }
    plan.push_back({name, false, value, e->source, note});
  }
  return plan;
}

// Regressions used outside their range: one warning per formula that filled something.
void WarnMmgValidity(const MmgParticulars& p, const FillOptions& options, const std::vector<Planned>& plan,
                     FillSummary* summary) {
  std::vector<std::string> filled_names;
  for (const Planned& pl : plan) filled_names.push_back(pl.name);
  for (const ValidityWarning& w : CheckMmgValidity(p, options.mmg_nonlinear)) {
    const bool used = std::any_of(w.names.begin(), w.names.end(),
                                  [&](const std::string& n) { return Contains(filled_names, n); });
    if (used) summary->warnings.push_back(w.formula + ": " + w.message);
  }
}

// What the MMG model (src/models/mmg) would still miss after the fill.
void MmgStillMissing(const CoefficientSet* after, const Ship& ship, FillSummary* summary) {
  for (const std::string& name : MmgNames()) {
    if (after != nullptr && FindTerm(*after, name) != nullptr) continue;
    if (name == "falpha" && ship.FindParticular("rudder_aspect_ratio") != nullptr) continue;
    int eq = 0, pv = 0, pr = 0;
    const bool optional_hull = ParseMmgHullName(name, &eq, &pv, &pr);  // a set may drop any hull term
    if (!optional_hull) summary->still_missing.push_back(name);
  }
  for (const std::string& name : MmgModelParticulars()) {
    if (ship.FindParticular(name) == nullptr) summary->still_missing.push_back(name);
  }
}

void FillMmg(const FillOptions& options, Ship* ship, FillSummary* summary) {
  const std::string method = MethodName(FillMethod::kMmg);
  const Particulars particulars(*ship, method);

  const int existing_index = TargetIndex(options, *ship);
  const CoefficientSet* existing = existing_index >= 0 ? &ship->sets[static_cast<std::size_t>(existing_index)] : nullptr;
  std::string set_name = options.set_name;
  if (set_name.empty()) set_name = existing != nullptr ? existing->name : kDefaultMmgSetName;
  CoefficientSet fresh;
  fresh.name = set_name;
  fresh.model = "mmg";
  fresh.rudder_sign = RudderSign::kStarboard;
  fresh.citation =
      "Estimated by shipfit fill --method mmg from the ship's particulars (docs/filling.md, \"MMG sets\"): linear hull "
      "derivatives of Kijima et al. (1990), non-linear hull terms, added masses of Zhou et al. (1983), R0 from the "
      "ITTC-1957 line and Holtrop's form factor, interaction factors from published regressions and typical values, "
      "K_T(J) from the Wageningen B-series, f_alpha of Fujii; each coefficient's source names its formula.";
  const CoefficientSet& target = existing != nullptr ? *existing : fresh;

  std::vector<std::string> to_fill;
  Classify(MmgParticularNames(), MmgNames(), target, *ship, options, summary, &to_fill);
  CheckMmgParticulars(particulars, to_fill);
  const MmgInputs in = ReadMmgParticulars(particulars, *ship);

  std::vector<EstimatedValue> hull;
  const std::vector<EstimatedValue> estimates = EstimateMmg(in.p, options, *ship, to_fill, summary, &hull);
  std::vector<Planned> plan = PlanMmg(in, target, hull, estimates, to_fill, *ship, method);
  PlanWind(particulars, to_fill, &plan);
  if (in.hull_given) WarnMmgValidity(in.p, options, plan, summary);

  CoefficientSet* set = Apply(plan, fresh, existing_index, method, ship, summary);
  MmgStillMissing(set != nullptr ? set : existing, *ship, summary);
}

}  // namespace

bool FillOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  const std::vector<std::string> fillable = AllFillableNames(method);
  for (const std::string& name : only) {
    if (!Contains(fillable, name)) {
      return fail("'" + name + "' cannot be filled by method " +
                  (method ? MethodName(*method) : std::string("clarke1983 or mmg")) + " (it fills " +
                  JoinList(fillable) + ")");
    }
  }
  if (!(default_gyration_ratio > 0 && default_gyration_ratio < 1)) {
    return fail("the default yaw radius of gyration k_zz/L must be in (0, 1)");
  }
  if (!(kinematic_viscosity > 0 && std::isfinite(kinematic_viscosity))) {
    return fail("the kinematic viscosity must be positive");
  }
  return true;
}

std::vector<std::string> FillableNames(FillMethod method) {
  std::vector<std::string> names;
  switch (method) {
    case FillMethod::kClarke1983:
      names = HullNames();
      names.insert(names.end(), RudderNames().begin(), RudderNames().end());
      names.insert(names.end(), ParticularNames().begin(), ParticularNames().end());
      break;
    case FillMethod::kMmg:
      names = MmgNames();
      names.insert(names.end(), MmgParticularNames().begin(), MmgParticularNames().end());
      break;
  }
  return names;
}

std::vector<std::string> FillableWindNames() { return WindNames(); }

FillMethod ResolveFillMethod(const FillOptions& options, const Ship& ship) {
  const int index = TargetIndex(options, ship);
  const CoefficientSet* set = index >= 0 ? &ship.sets[static_cast<std::size_t>(index)] : nullptr;
  // The method the set's family row names (FamilyTraits::fill_method); a family without one is refused.
  const char* set_method = set != nullptr ? set->family().fill_method : nullptr;
  if (set != nullptr && set_method == nullptr) {
    const FamilyTraits& family = set->family();
    throw InputError("ship '" + ship.id + "', set '" + set->name + "' is a " + family.noun + " set (model=\"" +
                     set->model + "\"): " +
                     (family.no_fill != nullptr ? family.no_fill : "no method of shipfit fill estimates its coefficients"));
  }
  const bool mmg_set = set_method != nullptr && set_method == MethodName(FillMethod::kMmg);
  if (!options.method) return mmg_set ? FillMethod::kMmg : FillMethod::kClarke1983;
  if (set != nullptr) {
    const std::string where = "ship '" + ship.id + "', set '" + set->name + "'";
    if (*options.method == FillMethod::kClarke1983 && mmg_set) {
      throw InputError(where + " is an MMG set (model=\"mmg\"): method clarke1983 estimates Abkowitz derivatives; use "
                               "--method mmg, or leave --method out to let the set's family choose");
    }
    if (*options.method == FillMethod::kMmg && !mmg_set) {
      throw InputError(where + " is an Abkowitz set (model=\"" + set->model +
                       "\"): method mmg estimates MMG coefficients; use --method clarke1983, or --set NEW for a new "
                       "MMG set");
    }
  }
  return *options.method;
}

void FillShip(const FillOptions& options, Ship* ship, FillSummary* summary) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("fill: " + why);
  const FillMethod method = ResolveFillMethod(options, *ship);
  const std::vector<std::string> fillable = AllFillableNames(method);
  for (const std::string& name : options.only) {
    if (!Contains(fillable, name)) {
      throw InputError("fill: ship '" + ship->id + "': '" + name + "' cannot be filled by method " +
                       MethodName(method) + " (it fills " + JoinList(fillable) + ")");
    }
  }
  *summary = FillSummary();
  summary->method = method;
  summary->ship_id = ship->id;
  if (method == FillMethod::kMmg) {
    FillMmg(options, ship, summary);
  } else {
    FillClarke(options, ship, summary);
  }
}


std::string FillSummary::BriefReport() const {
  std::vector<std::string> names;
  for (const auto& f : filled) names.push_back(f.name);
  std::string out = "ship '" + ship_id + "'";
  if (!set_name.empty()) out += ", set '" + set_name + "'" + (created_set ? " (new)" : "");
  out += ": filled " + std::to_string(filled.size());
  if (!names.empty()) out += " (" + JoinList(names) + ")";
  out += ", kept " + std::to_string(kept.size());
  out += ", still missing: " + (still_missing.empty() ? std::string("none") : JoinList(still_missing));
  return out;
}

std::string FillSummary::FullReport() const {
  std::string out = BriefReport() + "\n";
  if (created_set) {
    out += "new set '" + set_name +
           (method == FillMethod::kMmg ? "': model mmg\n"
                                       : "': model linear, normalisation approach, rigid_body folded, rudder_sign "
                                         "starboard\n");
  }
  if (!filled.empty()) {
    out += "filled (provenance estimated):\n";
    for (const auto& f : filled) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "  %-9s %-13s %-11s ", f.name.c_str(), f.quantity.text.c_str(),
                    f.particular ? "particular" : "coefficient");
      out += buf + f.source;
      if (!f.note.empty()) out += "  [" + f.note + "]";
      out += "\n";
    }
  }
  out += "kept (not overwritten): " + (kept.empty() ? std::string("none") : JoinList(kept)) + "\n";
  if (!not_requested.empty()) out += "not requested (left absent): " + JoinList(not_requested) + "\n";
  out += "still missing: " + (still_missing.empty() ? std::string("none") : JoinList(still_missing)) + "\n";
  for (const std::string& n : notes) out += "note: " + n + "\n";
  for (const std::string& w : warnings) out += "warning: outside the regression's range: " + w + "\n";
  return out;
}

}  // namespace shipfit
