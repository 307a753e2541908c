// Rudder derivatives Y'delta, N'delta from the rudder's area, aspect ratio and position by a
// lift-slope estimate (docs/filling.md §3).
//
// The rudder is treated as an isolated wing of geometric aspect ratio Lambda = span^2 / A_R in a
// uniform inflow equal to the ship's speed U (no propeller slipstream, no wake, no hull
// interaction, no mirror effect of the hull bottom). Its side force per radian of rudder angle is
// 1/2 rho U^2 A_R C_L_alpha, so in the prime system
//
//   |Y'delta| = A_R C_L_alpha / L^2,     N'delta = (x_R / L) Y'delta,
//
// with x_R the rudder's position forward of midship (x_R < 0, default -L/2). In shipfit's
// convention (delta > 0 = rudder to starboard, turning the ship to starboard) the force on a
// stern rudder deflected to starboard points to port: Y'delta < 0 and N'delta > 0.
//
//   RudderDerivatives d = EstimateRudderDerivatives(100.0, 20.0, 1.25, -50.0, LiftSlopeFormula::kHelmbold);
//   // d.yd = -0.00360399, d.nd = 0.00180199 (starboard-positive, per radian)
//
// Common mistakes: storing these unchanged in a rudder_sign="port" set (flip both signs);
// expecting them to match a propeller-fed rudder (the slipstream raises the inflow speed, so the
// estimate is low for a rudder behind a working propeller).
#ifndef SHIPFIT_ESTIMATION_RUDDER_LIFT_H_
#define SHIPFIT_ESTIMATION_RUDDER_LIFT_H_

#include <string>

#include "shipfit/core/enum_table.h"

namespace shipfit {

// How the lift-curve slope of a finite wing is estimated from its aspect ratio Lambda.
enum class LiftSlopeFormula {
  // Helmbold (1942): C_L_alpha = 2 pi Lambda / (2 + sqrt(Lambda^2 + 4)). Tends to Jones' slender
  // wing pi Lambda / 2 for Lambda -> 0 and to 2 pi for Lambda -> infinity; the usual choice for
  // the low aspect ratios (0.5 to 3) of ship rudders.
  kHelmbold,
  // Prandtl's lifting line with elliptic loading: C_L_alpha = 2 pi Lambda / (Lambda + 2). Higher
  // than Helmbold at low aspect ratio (by 34 % at Lambda = 1.25).
  kPrandtl,
};

inline constexpr EnumEntry<LiftSlopeFormula> kLiftSlopeFormulaTable[] = {
    {LiftSlopeFormula::kHelmbold, "helmbold"},
    {LiftSlopeFormula::kPrandtl, "prandtl"},
};

// C_L_alpha [1/rad] of a wing of aspect ratio `aspect_ratio` (> 0, finite).
double RudderLiftSlope(double aspect_ratio, LiftSlopeFormula formula);

// Prime rudder derivatives, per radian, in shipfit's starboard-positive convention.
struct RudderDerivatives {
  double yd = 0.0;  // Y'delta = Y_delta / (1/2 rho L^2 U^2)
  double nd = 0.0;  // N'delta = N_delta / (1/2 rho L^3 U^2)
};

// @param length        L [m] > 0
// @param rudder_area   A_R [m^2] > 0
// @param aspect_ratio  Lambda = span^2 / A_R [-] > 0
// @param x_rudder      x_R [m], rudder position forward of midship (negative aft)
// @pre all finite and positive where stated (SHIPFIT_CHECK; validate user input before).
RudderDerivatives EstimateRudderDerivatives(double length, double rudder_area, double aspect_ratio,
                                            double x_rudder, LiftSlopeFormula formula);

}  // namespace shipfit

#endif  // SHIPFIT_ESTIMATION_RUDDER_LIFT_H_
