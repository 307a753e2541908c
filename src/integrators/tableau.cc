#include "shipfit/integrators/tableau.h"

namespace shipfit {

const ButcherTableau& Rk4Tableau() {
  static const ButcherTableau t = [] {
    ButcherTableau t;
    t.stages = 4;
    t.c = {0.0, 0.5, 0.5, 1.0};
    t.a = {{}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}};
    t.b = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
    t.order = 4;
    return t;
  }();
  return t;
}

const ButcherTableau& CashKarpTableau() {
  static const ButcherTableau t = [] {
    ButcherTableau t;
    t.stages = 6;
    t.c = {0.0, 1.0 / 5.0, 3.0 / 10.0, 3.0 / 5.0, 1.0, 7.0 / 8.0};
    t.a = {{},
           {1.0 / 5.0},
           {3.0 / 40.0, 9.0 / 40.0},
           {3.0 / 10.0, -9.0 / 10.0, 6.0 / 5.0},
           {-11.0 / 54.0, 5.0 / 2.0, -70.0 / 27.0, 35.0 / 27.0},
           {1631.0 / 55296.0, 175.0 / 512.0, 575.0 / 13824.0, 44275.0 / 110592.0, 253.0 / 4096.0}};
    t.b = {37.0 / 378.0, 0.0, 250.0 / 621.0, 125.0 / 594.0, 0.0, 512.0 / 1771.0};
    const std::vector<double> b_hat = {2825.0 / 27648.0, 0.0, 18575.0 / 48384.0, 13525.0 / 55296.0,
                                       277.0 / 14336.0, 1.0 / 4.0};
    for (int i = 0; i < 6; ++i) t.b_error.push_back(t.b[i] - b_hat[i]);
    t.order = 5;
    t.error_order = 4;
    return t;
  }();
  return t;
}

const ButcherTableau& DormandPrinceTableau() {
  static const ButcherTableau t = [] {
    ButcherTableau t;
    t.stages = 7;
    t.c = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
    t.a = {{},
           {1.0 / 5.0},
           {3.0 / 40.0, 9.0 / 40.0},
           {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
           {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
           {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
           {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}};
    t.b = {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0};
    const std::vector<double> b_hat = {5179.0 / 57600.0,     0.0,          7571.0 / 16695.0, 393.0 / 640.0,
                                       -92097.0 / 339200.0, 187.0 / 2100.0, 1.0 / 40.0};
    for (int i = 0; i < 7; ++i) t.b_error.push_back(t.b[i] - b_hat[i]);
    t.order = 5;
    t.error_order = 4;
    t.fsal = true;
    // Continuous extension: y(t + theta h) = y + h sum_i k_i (d_i1 theta + d_i2 theta^2 + ...).
    t.dense = {{1.0, -8048581381.0 / 2820520608.0, 8663915743.0 / 2820520608.0, -12715105075.0 / 11282082432.0},
               {0.0, 0.0, 0.0, 0.0},
               {0.0, 131558114200.0 / 32700410799.0, -68118460800.0 / 10900136933.0,
                87487479700.0 / 32700410799.0},
               {0.0, -1754552775.0 / 470086768.0, 14199869525.0 / 1410260304.0, -10690763975.0 / 1880347072.0},
               {0.0, 127303824393.0 / 49829197408.0, -318862633887.0 / 49829197408.0,
                701980252875.0 / 199316789632.0},
               {0.0, -282668133.0 / 205662961.0, 2019193451.0 / 616988883.0, -1453857185.0 / 822651844.0},
               {0.0, 40617522.0 / 29380423.0, -110615467.0 / 29380423.0, 69997945.0 / 29380423.0}};
    return t;
  }();
  return t;
}

const ButcherTableau& TableauFor(IntegratorType type) {
  switch (type) {
    case IntegratorType::kRk4: return Rk4Tableau();
    case IntegratorType::kCashKarp: return CashKarpTableau();
    case IntegratorType::kDormandPrince: return DormandPrinceTableau();
  }
  return DormandPrinceTableau();
}

}  // namespace shipfit
