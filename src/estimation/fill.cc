#include "shipfit/estimation/fill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "shipfit/coefficients/term.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/estimation/clarke1983.h"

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

// The coefficient of `set` that is the same term as `name` ("Nvr" and "Nrv" are one term).
const Coefficient* FindTerm(const CoefficientSet& set, const std::string& name) {
  const std::string key = CanonicalTermName(ParseKnownTerm(name));
  for (const Coefficient& c : set.coefficients) {
    if (CanonicalTermName(c.term) == key) return &c;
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

}  // namespace

bool FillOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  const std::vector<std::string> fillable = FillableNames(method);
  for (const std::string& name : only) {
    if (!Contains(fillable, name)) {
      return fail("'" + name + "' cannot be filled by method " + EnumToString(kFillMethodTable, method) +
                  " (it fills " + JoinList(fillable) + ")");
    }
  }
  if (!(default_gyration_ratio > 0 && default_gyration_ratio < 1)) {
    return fail("the default yaw radius of gyration k_zz/L must be in (0, 1)");
  }
  return true;
}

std::vector<std::string> FillableNames(FillMethod method) {
  switch (method) {
    case FillMethod::kClarke1983: {
      std::vector<std::string> names = HullNames();
      names.insert(names.end(), RudderNames().begin(), RudderNames().end());
      names.insert(names.end(), ParticularNames().begin(), ParticularNames().end());
      return names;
    }
  }
  return {};
}

void FillShip(const FillOptions& options, Ship* ship, FillSummary* summary) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("fill: " + why);
  *summary = FillSummary();
  summary->ship_id = ship->id;
  const std::string method = EnumToString(kFillMethodTable, options.method);
  const Particulars particulars(*ship, method);
  const double length = particulars.Length();
  auto requested = [&](const std::string& name) { return options.only.empty() || Contains(options.only, name); };

  // The target set: an existing one, or the description of the one to create.
  int existing_index = -1;
  std::string set_name = options.set_name;
  if (set_name.empty()) {
    if (!ship->sets.empty()) existing_index = 0;
  } else {
    for (std::size_t i = 0; i < ship->sets.size(); ++i) {
      if (ship->sets[i].name == set_name) existing_index = static_cast<int>(i);
    }
  }
  const CoefficientSet* existing = existing_index >= 0 ? &ship->sets[static_cast<std::size_t>(existing_index)] : nullptr;
  if (set_name.empty()) set_name = existing != nullptr ? existing->name : kDefaultEstimatedSetName;
  CoefficientSet fresh;
  fresh.name = set_name;
  fresh.model = ModelKind::kLinear;
  fresh.normalisation = SpeedNormalisation::kApproach;
  // Folded: the linear set then has no X' rigid-body term, so the surge is decoupled and stays at
  // U0, as in the constant-speed linear theory Clarke's derivatives come from. (Explicit terms
  // would add m' v' r' to X' with no surge damping to balance it: the ship would stop in a turn.)
  fresh.rigid_body = RigidBodyTerms::kFolded;
  fresh.rudder_sign = RudderSign::kStarboard;
  const std::string lift_name = options.lift_slope == LiftSlopeFormula::kHelmbold ? "Helmbold" : "Prandtl";
  fresh.citation = "Estimated by shipfit fill --method " + method +
                   " from the ship's particulars: linear hull derivatives from Clarke, D., Gedling, P. and Hine, G. "
                   "(1983), The application of manoeuvring criteria in hull design using linear theory, Trans. RINA "
                   "125, 45-68 (as reproduced in T.I. Fossen's MSS toolbox, clarke83.m); rudder derivatives from a " +
                   lift_name +
                   " lift-slope estimate with the rudder inflow speed equal to the ship's speed. Rigid-body terms folded "
                   "into Y'r and N'r (rigid_body folded). See docs/filling.md.";
  const CoefficientSet& target = existing != nullptr ? *existing : fresh;
  const bool folded = target.rigid_body == RigidBodyTerms::kFolded;
  const double rudder_sign = target.rudder_sign == RudderSign::kPort ? -1.0 : 1.0;

  // Classify every estimable name: kept (present), not requested, or to fill.
  std::vector<std::string> to_fill;
  for (const std::string& name : ParticularNames()) {
    if (ship->FindParticular(name) != nullptr) {
      summary->kept.push_back(name + " (particular)");
    } else if (!requested(name)) {
      summary->not_requested.push_back(name);
    } else {
      to_fill.push_back(name);
    }
  }
  std::vector<std::string> coefficient_names = HullNames();
  coefficient_names.insert(coefficient_names.end(), RudderNames().begin(), RudderNames().end());
  for (const std::string& name : coefficient_names) {
    if (const Coefficient* c = FindTerm(target, name)) {
      summary->kept.push_back(c->name + " (" + EnumToString(kProvenanceTable, c->provenance) + ")");
    } else if (!requested(name)) {
      summary->not_requested.push_back(name);
    } else {
      to_fill.push_back(name);
    }
  }
  auto filling = [&](const std::string& name) { return Contains(to_fill, name); };

  // Compute everything before touching the ship, so that an error leaves it as it was.
  std::vector<Planned> plan;
  std::optional<double> m_prime_written;  // m' as it will be written, when it is filled
  if (filling("m_prime")) {
    const double volume = particulars.Volume("m_prime");
    const double l3 = length * length * length;
    plan.push_back({"m_prime", true, 2.0 * volume / l3, method,
                    "m' = 2 V / L^3, V = " + Format(volume) + " m^3"});
    m_prime_written = Rounded(plan.back().value).value;
  }
  // m' for the other estimates: the particular, else the value being filled, else from V.
  auto mass_prime = [&](const std::string& purpose) {
    return m_prime_written ? *m_prime_written : particulars.MassPrime(purpose);
  };
  if (filling("Iz_prime")) {
    const double m_prime = mass_prime("Iz_prime");
    const std::optional<double> k_zz = particulars.Optional("k_zz", "Iz_prime");
    const double k_over_l = k_zz ? *k_zz / length : options.default_gyration_ratio;
    const std::string k_note = k_zz ? "k_zz = " + Format(*k_zz) + " m"
                                    : "k_zz = " + Format(options.default_gyration_ratio) + " L (default)";
    plan.push_back({"Iz_prime", true, m_prime * k_over_l * k_over_l, method, "Iz' = m' (k_zz/L)^2, " + k_note});
  }
  std::vector<std::string> hull_to_fill;
  for (const std::string& name : HullNames()) {
    if (filling(name)) hull_to_fill.push_back(name);
  }
  if (!hull_to_fill.empty()) {
    const std::string purpose = JoinList(hull_to_fill);
    std::string hull_note;
    const HullForm hull = particulars.Hull(purpose, &hull_note);
    const LinearHullDerivatives d = Clarke1983Derivatives(hull);
    auto add = [&](const std::string& name, double value, std::string note) {
      if (!filling(name)) return;
      if (!hull_note.empty()) note += (note.empty() ? "" : "; ") + hull_note;
      plan.push_back({name, false, value, kClarkeSource, note});
    };
    add("Yvdot", d.yvdot, "");
    add("Yrdot", d.yrdot, "");
    add("Nvdot", d.nvdot, "");
    add("Nrdot", d.nrdot, "");
    add("Yv", d.yv, "");
    if (folded && filling("Yr")) {
      const double m_prime = mass_prime("the rigid-body part of Yr in folded set '" + set_name + "'");
      add("Yr", d.yr - m_prime, "Y'r - m' (folded set), Y'r = " + Format(d.yr) + ", m' = " + Format(m_prime));
    } else {
      add("Yr", d.yr, "");
    }
    add("Nv", d.nv, "");
    if (folded && filling("Nr")) {
      const std::string purpose_nr = "the rigid-body part of Nr in folded set '" + set_name + "'";
      const double m_prime = mass_prime(purpose_nr);
      const double xg_prime = particulars.XgPrime(purpose_nr);
      add("Nr", d.nr - m_prime * xg_prime,
          "N'r - m' xG' (folded set), N'r = " + Format(d.nr) + ", m' = " + Format(m_prime) + ", xG' = " +
              Format(xg_prime));
    } else {
      add("Nr", d.nr, "");
    }
  }
  if (filling("Yd") || filling("Nd")) {
    const std::string purpose = filling("Yd") && filling("Nd") ? "Yd, Nd" : (filling("Yd") ? "Yd" : "Nd");
    const double area = particulars.Required("rudder_area", purpose);
    const double span = particulars.Required("rudder_span", purpose);
    const std::optional<double> x_rudder_given = ship->Get("x_rudder");
    const double x_rudder = x_rudder_given ? *x_rudder_given : -0.5 * length;
    const double aspect_ratio = span * span / area;
    const RudderDerivatives d =
        EstimateRudderDerivatives(length, area, aspect_ratio, x_rudder, options.lift_slope);
    const std::string source = "rudder lift-slope estimate (" + lift_name + ")";
    std::string note = "A_R = " + Format(area) + " m^2, Lambda = " + Format(aspect_ratio) + ", C_L_alpha = " +
                       Format(RudderLiftSlope(aspect_ratio, options.lift_slope)) + "/rad, x_R = " + Format(x_rudder) +
                       " m" + (x_rudder_given ? "" : " (default -L/2)");
    if (rudder_sign < 0) note += "; sign flipped for the port-positive set";
    if (filling("Yd")) plan.push_back({"Yd", false, rudder_sign * d.yd, source, note});
    if (filling("Nd")) plan.push_back({"Nd", false, rudder_sign * d.nd, source, note});
  }

  // Apply. A new set is created only when a coefficient goes into it (the database reader rejects
  // an empty set).
  const bool any_coefficient =
      std::any_of(plan.begin(), plan.end(), [](const Planned& p) { return !p.particular; });
  CoefficientSet* set = nullptr;
  if (any_coefficient) {
    if (existing == nullptr) {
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
      c.term = ParseKnownTerm(p.name);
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

  // What a simulation would still miss.
  const CoefficientSet* after = set != nullptr ? set : existing;
  summary->set_name = after != nullptr ? after->name : "";
  for (const std::string& name : LinearModelNames()) {
    if (after == nullptr || FindTerm(*after, name) == nullptr) summary->still_missing.push_back(name);
  }
  auto has_any = [&](std::initializer_list<const char*> names) {
    for (const char* n : names) {
      if (ship->FindParticular(n) != nullptr) return true;
    }
    return false;
  };
  if (!has_any({"m_prime", "displacement"})) summary->still_missing.push_back("m_prime");
  if (!has_any({"xG_prime", "xG"})) summary->still_missing.push_back("xG_prime");
  if (!has_any({"Iz_prime", "k_zz"})) summary->still_missing.push_back("Iz_prime");
  if (!has_any({"rudder_max_deg"})) summary->still_missing.push_back("rudder_max_deg");
  if (!has_any({"rudder_rate_max_degps"})) summary->still_missing.push_back("rudder_rate_max_degps");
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
           "': model linear, normalisation approach, rigid_body folded, rudder_sign starboard\n";
  }
  if (!filled.empty()) {
    out += "filled (provenance estimated):\n";
    for (const auto& f : filled) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "  %-9s %-13s %-11s %s", f.name.c_str(), f.quantity.text.c_str(),
                    f.particular ? "particular" : "coefficient", f.source.c_str());
      out += buf;
      if (!f.note.empty()) out += "  [" + f.note + "]";
      out += "\n";
    }
  }
  out += "kept (not overwritten): " + (kept.empty() ? std::string("none") : JoinList(kept)) + "\n";
  if (!not_requested.empty()) out += "not requested (left absent): " + JoinList(not_requested) + "\n";
  out += "still missing: " + (still_missing.empty() ? std::string("none") : JoinList(still_missing)) + "\n";
  return out;
}

}  // namespace shipfit
