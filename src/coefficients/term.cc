#include "shipfit/coefficients/term.h"

namespace shipfit {

bool ParseTermName(const std::string& name, Term* term, std::string* why) {
  *term = Term();
  if (name.size() < 2) {
    *why = "name '" + name + "' is too short to spell a term";
    return false;
  }
  switch (name[0]) {
    case 'X': term->equation = Equation::kX; break;
    case 'Y': term->equation = Equation::kY; break;
    case 'N': term->equation = Equation::kN; break;
    default:
      *why = "name '" + name + "' must start with X, Y or N";
      return false;
  }
  if (name.size() == 5 && name.compare(2, 3, "dot") == 0) {
    const std::string key = name.substr(0, 2);
    if (key == "Xu") term->acceleration = AccelerationTerm::kXudot;
    else if (key == "Yv") term->acceleration = AccelerationTerm::kYvdot;
    else if (key == "Yr") term->acceleration = AccelerationTerm::kYrdot;
    else if (key == "Nv") term->acceleration = AccelerationTerm::kNvdot;
    else if (key == "Nr") term->acceleration = AccelerationTerm::kNrdot;
    else {
      *why = "acceleration derivative '" + name +
             "' is not part of the 3-DOF model (Xudot, Yvdot, Yrdot, Nvdot, Nrdot)";
      return false;
    }
    return true;
  }
  std::size_t i = 1;
  const bool constant_family = name[1] == '0';
  if (constant_family) ++i;
  for (; i < name.size(); ++i) {
    switch (name[i]) {
      case 'u': ++term->pu; break;
      case 'v': ++term->pv; break;
      case 'r': ++term->pr; break;
      case 'd': ++term->pd; break;
      default:
        *why = "name '" + name + "': '" + std::string(1, name[i]) +
               "' is not one of u, v, r, d (delta)";
        return false;
    }
  }
  if (!constant_family && term->Degree() == 0) {
    *why = "name '" + name + "' spells no monomial";
    return false;
  }
  return true;
}

std::string CanonicalTermName(const Term& term) {
  static const char kForce[] = {'X', 'Y', 'N'};
  std::string name(1, kForce[static_cast<int>(term.equation)]);
  switch (term.acceleration) {
    case AccelerationTerm::kXudot: return "Xudot";
    case AccelerationTerm::kYvdot: return "Yvdot";
    case AccelerationTerm::kYrdot: return "Yrdot";
    case AccelerationTerm::kNvdot: return "Nvdot";
    case AccelerationTerm::kNrdot: return "Nrdot";
    case AccelerationTerm::kNone: break;
  }
  if (term.Degree() == 0) return name + "0";
  name += std::string(term.pu, 'u') + std::string(term.pv, 'v') + std::string(term.pr, 'r') +
          std::string(term.pd, 'd');
  return name;
}

}  // namespace shipfit
