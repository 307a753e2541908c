#include "shipfit/coefficients/schema.h"

#include <algorithm>
#include <deque>
#include <mutex>

#include "families/families.h"
#include "shipfit/coefficients/term.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"

namespace shipfit {

namespace {

// The rows, in registration order; a deque, so a row never moves once registered.
struct Registry {
  std::mutex mutex;
  std::deque<FamilyTraits> rows;
};

std::string Taken(const FamilyTraits& traits, const Registry& registry) {
  for (const FamilyTraits& row : registry.rows) {
    if (std::string(row.name) == traits.name) return std::string("the family name '") + traits.name + "'";
    for (const ModelAttribute& m : traits.models) {
      if (row.FindModel(m.value) != nullptr) {
        return std::string("model=\"") + m.value + "\" (the " + row.noun + " family)";
      }
    }
  }
  return "";
}

Registry& TheRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry;  // never destroyed: rows outlive every static that refers to them
    // The built-in families, one line each (src/coefficients/families/, models in src/models/).
    r->rows.push_back(AbkowitzFamily());
    r->rows.push_back(MmgFamily());
    r->rows.push_back(HarbourFamily());
    return r;
  }();
  return *registry;
}

}  // namespace

const ModelAttribute* FamilyTraits::FindModel(const std::string& value) const {
  for (const ModelAttribute& m : models) {
    if (value == m.value) return &m;
  }
  return nullptr;
}

std::string FamilyTraits::ModelNames() const {
  std::string out;
  for (const ModelAttribute& m : models) out += (out.empty() ? "" : "|") + std::string(m.value);
  return out;
}

const char* FamilyTraits::LinearModel() const {
  for (const ModelAttribute& m : models) {
    if (m.linear_terms_only) return m.value;
  }
  return nullptr;
}

const NamedCoefficientInfo* FamilyTraits::FindNamed(const std::string& coefficient) const {
  for (const NamedCoefficientInfo& i : named) {
    if (coefficient == i.name) return &i;
  }
  return nullptr;
}

const FamilyTraits& RegisterFamily(FamilyTraits traits) {
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  if (traits.name == nullptr || *traits.name == '\0' || traits.models.empty()) {
    throw InputError("RegisterFamily: a family needs a name and at least one model attribute");
  }
  const std::string taken = Taken(traits, registry);
  if (!taken.empty()) throw InputError("RegisterFamily: " + taken + " is already registered");
  registry.rows.push_back(std::move(traits));
  return registry.rows.back();
}

std::vector<const FamilyTraits*> Families() {
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  std::vector<const FamilyTraits*> out;
  for (const FamilyTraits& row : registry.rows) out.push_back(&row);
  return out;
}

const FamilyTraits* FindFamily(const std::string& name) {
  for (const FamilyTraits* row : Families()) {
    if (name == row->name) return row;
  }
  return nullptr;
}

const FamilyTraits* FindFamilyOfModel(const std::string& model) {
  for (const FamilyTraits* row : Families()) {
    if (row->FindModel(model) != nullptr) return row;
  }
  return nullptr;
}

std::string ModelAttributeChoices() {
  std::vector<std::string> choices;
  for (const FamilyTraits* row : Families()) {
    std::vector<std::string> values;
    for (const ModelAttribute& m : row->models) values.emplace_back(m.value);
    choices.push_back(JoinNames(values) + " (the " + row->noun + " family)");
  }
  return JoinNames(choices);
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

const NamedCoefficientInfo* FindNamedCoefficient(const FamilyTraits& f, const std::string& name) {
  return f.FindNamed(name);
}

std::optional<PhysicalRange> PhysicalRangeOf(const FamilyTraits& f, const std::string& name) {
  // An Abkowitz term by its canonical name (Yvdot is Yvd, Nrv is Nvr).
  std::string key = name;
  if (f.abkowitz_terms) {
    Term term;
    std::string why;
    if (!ParseTermName(name, &term, &why)) return std::nullopt;
    key = CanonicalTermName(term);
  }
  for (const PhysicalRangeRow& row : f.ranges) {
    std::string row_key = row.name;
    if (f.abkowitz_terms) {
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

bool AcceptsCoefficient(const FamilyTraits& traits, const std::string& name, std::string* why) {
  if (IsWindCoefficient(name)) return true;
  int eq = 0, pv = 0, pr = 0;
  if (!traits.abkowitz_terms) {
    if (traits.FindNamed(name) != nullptr) return true;
    if (traits.hull_monomials && ParseMmgHullName(name, &eq, &pv, &pr)) return true;
    Term term;
    std::string unused;
    const std::string family = "model=\"" + traits.ModelNames() + "\"";
    if (ParseTermName(name, &term, &unused) && !ParseMmgHullName(name, &eq, &pv, &pr)) {
      *why = "'" + name + "' is an Abkowitz term, not a coefficient of " + family;
    } else {
      *why = "'" + name + "' is not a coefficient of " + family;
    }
    if (traits.hull_monomials) {
      *why += " (MMG hull terms are X, Y or N followed by v and r letters up to degree 4)";
    }
    for (const FamilyTraits* other : Families()) {
      if (other != &traits && !other->abkowitz_terms && other->FindNamed(name) != nullptr) {
        *why += "; it is a coefficient of model=\"" + other->ModelNames() + "\"";
        break;
      }
    }
    *why += std::string("; ") + traits.docs + " lists them";
    return false;
  }
  Term term;
  if (ParseTermName(name, &term, why)) return true;
  for (const FamilyTraits* other : Families()) {
    if (other->abkowitz_terms || other->FindNamed(name) == nullptr) continue;
    const std::string noun = *other->coefficient_noun != '\0'
                                 ? std::string(other->coefficient_noun)
                                 : std::string("a coefficient of the ") + other->noun + " family";
    *why = "'" + name + "' is " + noun + ", not an Abkowitz term (declare the set model=\"" + other->ModelNames() +
           "\")";
    break;
  }
  return false;
}

}  // namespace shipfit
