// Open-loop simulation of a trial with its recorded rudder by fixed-step RK4, templated on the
// scalar so the same code runs for residuals under ceres::Jet and for plain re-simulation.
// Private to the identification module.
#ifndef SHIPFIT_IDENTIFICATION_TRIAL_SIMULATION_H_
#define SHIPFIT_IDENTIFICATION_TRIAL_SIMULATION_H_

#include <cmath>
#include <vector>

#include "shipfit/core/scalar.h"
#include "shipfit/models/abkowitz_model.h"

namespace shipfit::internal {

// State order inside identification: u, v, r, x, y, psi.
constexpr int kFitStates = 6;

// Trial samples in SI, with the rudder angle used as a known input.
struct TrialSamples {
  std::vector<double> t;
  std::vector<double> delta;
  // measured[s][i] for state s (u, v, r, x, y, psi); empty when the channel is absent.
  std::vector<double> measured[kFitStates];
  std::vector<int> substeps;  // RK4 steps in [t_i, t_i+1]
};

// The coefficients: p (scalar T) where free_mask[i] != 0, else the plain p_fixed[i]; a null mask
// means all of p.
template <typename T>
struct FitCoefficients {
  const T* p;
  const double* p_fixed = nullptr;
  const unsigned char* free_mask = nullptr;
};

template <typename T>
void FitRhs(const AbkowitzModel& model, const FitCoefficients<T>& coefficients, const T* x, double delta, const T& approach_speed,
            T* f) {
  using std::cos;
  using std::sin;
  T accel[3];
  model.AccelerationsMasked(coefficients.p, coefficients.p_fixed, coefficients.free_mask, x[0], x[1], x[2], T(delta), approach_speed, accel,
                            static_cast<ModelOutputs<T>*>(nullptr));
  const T c = cos(x[5]);
  const T s = sin(x[5]);
  f[0] = accel[0];
  f[1] = accel[1];
  f[2] = accel[2];
  f[3] = x[0] * c - x[1] * s;
  f[4] = x[0] * s + x[1] * c;
  f[5] = x[2];
}

// Advances x from sample i to sample i + 1. Returns false when the state stops being finite or
// plausible (speed through zero, spurious spin): a diverged simulation.
template <typename T>
bool AdvanceSample(const AbkowitzModel& model, const FitCoefficients<T>& p, const TrialSamples& trial, int i,
                   const T& approach_speed, T* x) {
  const double t0 = trial.t[static_cast<std::size_t>(i)];
  const double t1 = trial.t[static_cast<std::size_t>(i) + 1];
  const double d0 = trial.delta[static_cast<std::size_t>(i)];
  const double d1 = trial.delta[static_cast<std::size_t>(i) + 1];
  const int n = trial.substeps[static_cast<std::size_t>(i)];
  const double h = (t1 - t0) / n;
  auto rudder = [&](double tau) { return d0 + (d1 - d0) * (tau - t0) / (t1 - t0); };
  T k1[kFitStates], k2[kFitStates], k3[kFitStates], k4[kFitStates], xs[kFitStates];
  for (int step = 0; step < n; ++step) {
    const double ts = t0 + step * h;
    FitRhs(model, p, x, rudder(ts), approach_speed, k1);
    for (int s = 0; s < kFitStates; ++s) xs[s] = x[s] + (0.5 * h) * k1[s];
    FitRhs(model, p, xs, rudder(ts + 0.5 * h), approach_speed, k2);
    for (int s = 0; s < kFitStates; ++s) xs[s] = x[s] + (0.5 * h) * k2[s];
    FitRhs(model, p, xs, rudder(ts + 0.5 * h), approach_speed, k3);
    for (int s = 0; s < kFitStates; ++s) xs[s] = x[s] + h * k3[s];
    FitRhs(model, p, xs, rudder(ts + h), approach_speed, k4);
    for (int s = 0; s < kFitStates; ++s) x[s] += (h / 6.0) * (k1[s] + 2.0 * (k2[s] + k3[s]) + k4[s]);
  }
  for (int s = 0; s < kFitStates; ++s) {
    if (!AllFinite(x[s])) return false;
  }
  const double u = Value(x[0]), v = Value(x[1]), r = Value(x[2]), u0 = Value(approach_speed);
  if (u <= 0.05 * u0 || std::abs(v) > 2.0 * u0 || std::abs(r) * model.length() / u0 > 10.0) return false;
  return true;
}

}  // namespace shipfit::internal

#endif  // SHIPFIT_IDENTIFICATION_TRIAL_SIMULATION_H_
