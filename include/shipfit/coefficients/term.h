// A coefficient's name spells its monomial (docs/model.md, "Equations of motion"):
//   "Yvvr"  -> Y' term v'^2 r'        "Xuvd" -> X' term u' v' delta
//   "Y0"    -> constant Y' term       "N0uu" -> N' term u'^2 (the '0' marks a constant family)
//   "Xudot", "Yvdot", "Yrdot", "Nvdot", "Nrdot" -> acceleration derivatives.
// Letters after the force letter are u, v, r and d (delta), in any order and any number.
#ifndef SHIPFIT_COEFFICIENTS_TERM_H_
#define SHIPFIT_COEFFICIENTS_TERM_H_

#include <string>

namespace shipfit {

enum class Equation { kX = 0, kY = 1, kN = 2 };

// Which acceleration an added-mass derivative multiplies.
enum class AccelerationTerm { kNone, kXudot, kYvdot, kYrdot, kNvdot, kNrdot };

struct Term {
  Equation equation = Equation::kX;
  AccelerationTerm acceleration = AccelerationTerm::kNone;  // kNone for a force term
  int pu = 0, pv = 0, pr = 0, pd = 0;                       // powers of u', v', r', delta

  bool IsAcceleration() const { return acceleration != AccelerationTerm::kNone; }
  int Degree() const { return pu + pv + pr + pd; }
  // A term of the linear Abkowitz model: an acceleration derivative or a monomial of degree 1
  // (constant terms Y0, N0 are not part of the linear model).
  bool IsLinear() const { return IsAcceleration() || Degree() == 1; }
  // Odd power of delta: changes sign when the rudder convention is flipped.
  bool OddInRudder() const { return pd % 2 == 1; }
};

// Parses a coefficient name. False (and *why set) when the name does not spell a term.
bool ParseTermName(const std::string& name, Term* term, std::string* why);

// The canonical name of a term (letters ordered u, v, r, d), e.g. for duplicate detection:
// "Nrv" and "Nvr" are the same term.
std::string CanonicalTermName(const Term& term);

}  // namespace shipfit

#endif  // SHIPFIT_COEFFICIENTS_TERM_H_
