// The built-in family rows of the registry (coefficients/schema.h), one file each; their models
// are in src/models/<family>/. Private to the coefficients module.
#ifndef SHIPFIT_SRC_COEFFICIENTS_FAMILIES_FAMILIES_H_
#define SHIPFIT_SRC_COEFFICIENTS_FAMILIES_FAMILIES_H_

#include <limits>

#include "shipfit/coefficients/schema.h"

namespace shipfit {

// The reasons the physical ranges of several families share.
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kDamping = "hydrodynamic damping: a drifting or turning hull is resisted (negative)";
constexpr const char* kAddedMass = "an added mass or inertia is positive";
constexpr const char* kFraction = "a fraction of the flow or the force, in [0, 1)";

FamilyTraits AbkowitzFamily();
FamilyTraits MmgFamily();
FamilyTraits HarbourFamily();

}  // namespace shipfit

#endif  // SHIPFIT_SRC_COEFFICIENTS_FAMILIES_FAMILIES_H_
