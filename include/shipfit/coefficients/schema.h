// The coefficient schema of each model family: which names a set of that family accepts, and
// what they mean. The database checks every coefficient against its set's family on load (file,
// line and element in the error); the model families (src/models/<family>/) interpret them.
//
//   Family f = FamilyOf(set.model);                 // kAbkowitz for linear/nonlinear, kMmg for mmg,
//                                                   // kMmgHarbour for mmg-harbour
//   std::string why;
//   if (!AcceptsCoefficient(f, "tP", &why)) ...      // false for an Abkowitz set, with the reason
//
// Names shared by every family: the wind coefficients wind_cx, wind_cy, wind_cn of
// docs/environment.md.
#ifndef SHIPFIT_COEFFICIENTS_SCHEMA_H_
#define SHIPFIT_COEFFICIENTS_SCHEMA_H_

#include <optional>
#include <string>
#include <vector>

#include "shipfit/core/enum_table.h"

namespace shipfit {

enum class ModelKind;

enum class Family { kAbkowitz, kMmg, kMmgHarbour };
constexpr EnumEntry<Family> kFamilyTable[] = {
    {Family::kAbkowitz, "abkowitz"}, {Family::kMmg, "mmg"}, {Family::kMmgHarbour, "mmg-harbour"}};

Family FamilyOf(ModelKind kind);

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

// One row per model family: what the database, `check`, `fill` and the fit need to know of a
// family's sets. The model itself is built by the family's folder under src/models/ (registry.cc).
struct FamilyTraits {
  Family family;
  const char* name;             // the model_family of RUN.json and FIT.json
  const char* model_attribute;  // how a set declares it: model="..." (the Abkowitz family: linear|nonlinear)
  const char* description;      // for `check`
  // Coefficients are Abkowitz monomials (X, Y, N with u v r d letters): the set states its speed
  // normalisation, rigid-body terms and rudder sign; otherwise the prime system is fixed and the
  // rudder is starboard positive.
  bool abkowitz_terms;
  bool hull_monomials;          // MMG hull monomials X/Y/N + v, r letters (Yasukawa 2015)
  const std::vector<NamedCoefficientInfo>& (*named)();  // the named coefficients (empty for Abkowitz)
  bool may_be_empty;            // a set may be declared empty, to be filled from the particulars
  const char* docs;             // where the family is documented
};
const FamilyTraits& TraitsOf(Family f);
inline const FamilyTraits& TraitsOf(ModelKind kind) { return TraitsOf(FamilyOf(kind)); }
const std::vector<FamilyTraits>& Families();

// The wind coefficients of the three-coefficient model (every family).
const std::vector<NamedCoefficientInfo>& WindCoefficients();
bool IsWindCoefficient(const std::string& name);

// The MMG family's named (non-hull-monomial) coefficients: R0, mx, my, Jz, tP, wP0, k0, ...
const std::vector<NamedCoefficientInfo>& MmgNamedCoefficients();

// The harbour family's coefficients (docs/harbour.md): added masses, the cross-flow hull, the
// four-quadrant propeller, the rudder and the Fujiwara wind series wind_X0 ... wind_N3.
const std::vector<NamedCoefficientInfo>& HarbourCoefficients();
// A coefficient of the set's family by name (nullptr when the family has no such named coefficient).
const NamedCoefficientInfo* FindNamedCoefficient(Family f, const std::string& name);

// An MMG hull monomial: X, Y or N followed by v and r letters (at most degree 4), e.g. "Yvvr"
// -> Y_H' term v'^2 r'. Fills the powers into *pv, *pr and the equation (0 X, 1 Y, 2 N).
bool ParseMmgHullName(const std::string& name, int* equation, int* pv, int* pr);

// The physical range of a coefficient, with its reason (docs/identification.md, "Physical ranges"):
// the sign a hydrodynamic derivative must have, the interval a fraction lies in, a positive added mass.
// A strict inequality is stored as the closed bound (Yv < 0: upper 0). The fit applies these as bounds
// by default. Values in the set's stored convention (every ranged coefficient is even in the rudder).
struct PhysicalRange {
  double lower;  // -infinity when none
  double upper;  // +infinity when none
  const char* reason;
};
// nullopt when the family states no range for the name.
std::optional<PhysicalRange> PhysicalRangeOf(Family f, const std::string& name);

// True when a set of family f may hold a coefficient called `name`; otherwise *why says why (and
// names the family the name belongs to, when it belongs to another).
bool AcceptsCoefficient(Family f, const std::string& name, std::string* why);

}  // namespace shipfit

#endif  // SHIPFIT_COEFFICIENTS_SCHEMA_H_
