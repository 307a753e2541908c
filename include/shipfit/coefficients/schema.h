// The model families as registered rows (docs/simulation.md, "Model families"): which names a set of
// each family accepts and what they mean, its physical ranges, how a set declares it, what it needs
// and what `check`, `fill` and the fit say of it. The database checks every coefficient against its
// set's family on load (file, line and element in the error); the family's folder under src/models/
// interprets them (models/model.h: RegisterModelFamily adds a family and its builder at run time).
//
//   const FamilyTraits& f = set.family();           // the row of the set's model="..." attribute
//   std::string why;
//   if (!AcceptsCoefficient(f, "tP", &why)) ...      // false for an Abkowitz set, with the reason
//   if (f.needs_revolutions) ...                     // ask the row for the property, not for the family
//
// Names shared by every family: the wind coefficients wind_cx, wind_cy, wind_cn of
// docs/environment.md.
#ifndef SHIPFIT_COEFFICIENTS_SCHEMA_H_
#define SHIPFIT_COEFFICIENTS_SCHEMA_H_

#include <optional>
#include <string>
#include <vector>

namespace shipfit {

// A named, non-monomial coefficient of a family (MMG propeller and rudder parameters, added
// masses, wind coefficients), with its unit and meaning for `check` and the docs. hull_degree:
// the degree of a named hull term in (v, r) (the harbour family's Yv, Xvr; 0 for the rest), used
// by the fit's linear/nonlinear presets.
struct NamedCoefficientInfo {
  const char* name;
  const char* unit;
  const char* meaning;
  int hull_degree = 0;
};

// The physical range of a coefficient, with its reason (docs/identification.md, "Physical ranges"):
// the sign a hydrodynamic derivative must have, the interval a fraction lies in, a positive added mass.
// A strict inequality is stored as the closed bound (Yv < 0: upper 0). The fit applies these as bounds
// by default. Values in the set's stored convention (every ranged coefficient is even in the rudder).
struct PhysicalRange {
  double lower;  // -infinity when none
  double upper;  // +infinity when none
  const char* reason;
};
struct PhysicalRangeRow {
  const char* name;  // an Abkowitz family matches it by term (Yvdot is Yvd)
  PhysicalRange range;
};

// A value of the model="..." attribute that declares a set of the family.
struct ModelAttribute {
  const char* value;               // "linear", "nonlinear", "mmg", ...
  bool linear_terms_only = false;  // the set may hold linear terms only (model="linear")
};

// One row per model family. Built-in rows: src/coefficients/families/; a family added at run time
// brings its own (RegisterFamily, or models/model.h RegisterModelFamily with its builder).
struct FamilyTraits {
  const char* name = "";         // the model_family of RUN.json and FIT.json: "abkowitz", "mmg", ...
  std::vector<ModelAttribute> models;  // how a set declares it: model="..." (Abkowitz: linear|nonlinear)
  const char* noun = "";         // in messages: "the <noun> family", "a <noun> set" (Abkowitz, MMG, harbour)
  const char* coefficient_noun = "";  // "an MMG coefficient"; default "a coefficient of the <noun> family"
  const char* description = "";  // for `check` and the report
  const char* docs = "";         // where the family is documented ("docs/mmg.md")
  // Coefficients are Abkowitz monomials (X, Y, N with u v r d letters): the set states its speed
  // normalisation, rigid-body terms and rudder sign; otherwise the prime system is fixed and the
  // rudder is starboard positive.
  bool abkowitz_terms = false;
  bool hull_monomials = false;   // MMG hull monomials X/Y/N + v, r letters (Yasukawa 2015)
  std::vector<NamedCoefficientInfo> named;  // the named coefficients (empty for Abkowitz)
  std::vector<PhysicalRangeRow> ranges;     // the physical ranges the fit bounds by default
  bool may_be_empty = false;     // a set may be declared empty, to be filled from the particulars
  // What the model needs: the propeller revolutions as an input (MMG families), and an
  // expansion about a reference (approach) speed, U0 or U0 n / n0 (the Abkowitz family).
  bool needs_revolutions = false;
  bool reference_speed = false;
  const char* wind = "";         // the wind loads it takes (docs/environment.md)
  std::vector<const char*> options;  // the ModelOptions fields (models/model.h) it reads
  // The `shipfit fill` method that estimates its sets (estimation/fill.h: "clarke1983", "mmg"),
  // or nullptr; then no_fill says why fill refuses them.
  const char* fill_method = nullptr;
  const char* no_fill = nullptr;

  const ModelAttribute* FindModel(const std::string& value) const;  // nullptr when not its attribute
  std::string ModelNames() const;       // "linear|nonlinear"
  const char* LinearModel() const;      // the attribute of the linear-terms-only variant, or nullptr
  const NamedCoefficientInfo* FindNamed(const std::string& name) const;
};

// The registry. Built in: abkowitz, mmg, mmg-harbour (in this order). RegisterFamily adds a row
// (a copy, kept for the life of the program) and returns it; @throws InputError when its name or
// one of its model attributes is taken, or it has none. Thread-safe; rows never move.
const FamilyTraits& RegisterFamily(FamilyTraits traits);
std::vector<const FamilyTraits*> Families();
const FamilyTraits* FindFamily(const std::string& name);            // by name; nullptr when none
const FamilyTraits* FindFamilyOfModel(const std::string& model);    // by attribute; nullptr when none
// The registered attributes for a message: "linear or nonlinear (the Abkowitz family), mmg (the
// MMG family) or mmg-harbour (the harbour family)".
std::string ModelAttributeChoices();

// The wind coefficients of the three-coefficient model (every family).
const std::vector<NamedCoefficientInfo>& WindCoefficients();
bool IsWindCoefficient(const std::string& name);

// A coefficient of the family by name (nullptr when the family has no such named coefficient).
const NamedCoefficientInfo* FindNamedCoefficient(const FamilyTraits& f, const std::string& name);

// An MMG hull monomial: X, Y or N followed by v and r letters (at most degree 4), e.g. "Yvvr"
// -> Y_H' term v'^2 r'. Fills the powers into *pv, *pr and the equation (0 X, 1 Y, 2 N).
bool ParseMmgHullName(const std::string& name, int* equation, int* pv, int* pr);

// The family's physical range of a coefficient (its `ranges` row); nullopt when it states none.
std::optional<PhysicalRange> PhysicalRangeOf(const FamilyTraits& f, const std::string& name);

// True when a set of family f may hold a coefficient called `name`; otherwise *why says why (and
// names the family the name belongs to, when it belongs to another).
bool AcceptsCoefficient(const FamilyTraits& f, const std::string& name, std::string* why);

}  // namespace shipfit

#endif  // SHIPFIT_COEFFICIENTS_SCHEMA_H_
