// Butcher tableaus of the explicit Runge-Kutta methods shipfit offers (docs/model.md §3.2).
//
//  - RK4: the classical fourth-order method (Kutta 1901), fixed step.
//  - Cash-Karp 4(5): Cash & Karp, ACM TOMS 16 (1990) 201-222, as in Numerical Recipes §16.2;
//    the fifth-order solution is propagated (local extrapolation).
//  - Dormand-Prince 5(4): Dormand & Prince, J. Comp. Appl. Math. 6 (1980) 19-26, FSAL, with
//    the fourth-order continuous extension of Shampine (Math. Comp. 46 (1986) 135-150) as
//    tabulated by Hairer, Norsett & Wanner, "Solving ODEs I", §II.6 (dense output).
#ifndef SHIPFIT_INTEGRATORS_TABLEAU_H_
#define SHIPFIT_INTEGRATORS_TABLEAU_H_

#include <string>
#include <vector>

#include "shipfit/core/enum_table.h"

namespace shipfit {

enum class IntegratorType { kRk4, kCashKarp, kDormandPrince };
constexpr EnumEntry<IntegratorType> kIntegratorTypeTable[] = {{IntegratorType::kRk4, "rk4"},
                                                              {IntegratorType::kCashKarp, "cashkarp"},
                                                              {IntegratorType::kDormandPrince, "dopri"}};

struct ButcherTableau {
  int stages = 0;
  std::vector<double> c;                  // nodes
  std::vector<std::vector<double>> a;     // a[i][j], j < i
  std::vector<double> b;                  // propagated solution
  std::vector<double> b_error;            // b - b_hat (empty: no error estimate)
  int order = 0;                          // order of the propagated solution
  int error_order = 0;                    // order of the embedded solution
  bool fsal = false;                      // last stage = f at the new point
  std::vector<std::vector<double>> dense; // dense[i] = coefficients of theta^1..theta^4 (Dopri only)
};

const ButcherTableau& Rk4Tableau();
const ButcherTableau& CashKarpTableau();
const ButcherTableau& DormandPrinceTableau();
const ButcherTableau& TableauFor(IntegratorType type);

}  // namespace shipfit

#endif  // SHIPFIT_INTEGRATORS_TABLEAU_H_
