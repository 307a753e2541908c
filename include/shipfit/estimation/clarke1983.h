// Linear sway-yaw derivatives of a conventional hull from its main dimensions: the regressions of
// Clarke, Gedling & Hine (1983), "The application of manoeuvring criteria in hull design using
// linear theory", Trans. RINA 125, 45-68 (docs/filling.md §2).
//
// Clarke et al. regressed rotary-arm and PMM results on L, B, T and C_B and published each
// derivative divided by the slender-body scale pi (T/L)^2, e.g.
//
//   -Y'v / (pi (T/L)^2) = 1 + 0.40 C_B B/T
//
// where Y'v is in the prime system of docs/model.md (Y_v / (1/2 rho L^2 U)). Multiplying by
// pi (T/L)^2 therefore gives the prime value directly; no other conversion is needed
// (the other normalisations in use are listed in docs/filling.md §2.2).
//
//   HullForm hull{100.0, 16.0, 6.0, 0.7};            // L, B, T [m], C_B
//   LinearHullDerivatives d = Clarke1983Derivatives(hull);
//   // d.yv = -0.0197543, d.nr = -0.00299029 (pure hydrodynamic, prime system)
//
// Common mistakes:
//  - Adding these to a `folded` set as they stand. They are pure hydrodynamic derivatives; a
//    folded set holds Y'r - m' and N'r - m' xG' (FillShip() converts, docs/model.md).
//  - Using them far outside conventional single-screw merchant hull forms: they are regressions.
#ifndef SHIPFIT_ESTIMATION_CLARKE1983_H_
#define SHIPFIT_ESTIMATION_CLARKE1983_H_

#include <string>

namespace shipfit {

// Main dimensions of the hull.
struct HullForm {
  double length = 0.0;             // L [m], length between perpendiculars
  double breadth = 0.0;            // B [m], moulded breadth
  double draught = 0.0;            // T [m], mean draught
  double block_coefficient = 0.0;  // C_B [-] = V / (L B T)

  // True when L, B, T > 0 and 0 < C_B <= 1; otherwise false with the reason in *why (may be null).
  bool IsValid(std::string* why) const;
};

// The eight linear derivatives, prime system of docs/model.md, pure hydrodynamic (no rigid-body
// terms): velocity derivatives by 1/2 rho L^2 U (Y'v), 1/2 rho L^3 U (Y'r, N'v), 1/2 rho L^4 U
// (N'r); acceleration derivatives by 1/2 rho L^3 (Y'vdot), 1/2 rho L^4 (Y'rdot, N'vdot),
// 1/2 rho L^5 (N'rdot).
struct LinearHullDerivatives {
  double yv = 0.0, yr = 0.0, nv = 0.0, nr = 0.0;
  double yvdot = 0.0, yrdot = 0.0, nvdot = 0.0, nrdot = 0.0;
};

// pi (T/L)^2, the factor Clarke et al. divide every derivative by.
double Clarke1983Scale(const HullForm& hull);

// The regressions, with S = pi (T/L)^2:
//   Y'v    = -S (1 + 0.40 C_B B/T)              Y'vdot = -S (1 + 0.16 C_B B/T - 5.1 (B/L)^2)
//   Y'r    = -S (-1/2 + 2.2 B/L - 0.080 B/T)    Y'rdot = -S (0.67 B/L - 0.0033 (B/T)^2)
//   N'v    = -S (1/2 + 2.4 T/L)                 N'vdot = -S (1.1 B/L - 0.041 B/T)
//   N'r    = -S (1/4 + 0.039 B/T - 0.56 B/L)    N'rdot = -S (1/12 + 0.017 C_B B/T - 0.33 B/L)
// @pre hull.IsValid() (checked: SHIPFIT_CHECK; callers validate user input first).
LinearHullDerivatives Clarke1983Derivatives(const HullForm& hull);

}  // namespace shipfit

#endif  // SHIPFIT_ESTIMATION_CLARKE1983_H_
