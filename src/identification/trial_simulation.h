// Open-loop simulation of a trial with its recorded rudder and inputs by the library's one stepper
// (integrators/integrator.h, fixed-step RK4), templated on the scalar so the same code runs for
// residuals under ceres::Jet and for plain re-simulation. Private to the identification module.
#ifndef SHIPFIT_IDENTIFICATION_TRIAL_SIMULATION_H_
#define SHIPFIT_IDENTIFICATION_TRIAL_SIMULATION_H_

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "shipfit/core/scalar.h"
#include "shipfit/integrators/integrator.h"
#include "shipfit/models/model.h"

namespace shipfit::internal {

// Identification integrates the motion states of the models' layout (models/model.h: u, v, r, x0,
// y0, psi under kU ... kPsi, kMotionStates of them); the rudder is the recorded input, not a state.

// Trial samples in SI, with the rudder angle and the other inputs used as known inputs.
struct TrialSamples {
  std::vector<double> t;
  std::vector<double> delta;
  std::vector<InputSample> inputs;  // at each sample (revolutions, wind, current)
  // measured[s][i] for motion state s (kU ... kPsi); empty when the channel is absent; NaN where a
  // sample is missing (its residual is 0).
  std::vector<double> measured[kMotionStates];
  std::vector<double> weight_sqrt;  // sqrt of each sample's weight (empty: all 1)
  std::vector<int> substeps;        // RK4 steps in [t_i, t_i+1]
  double reference_speed = 0.0;     // the Abkowitz reference speed of this trial [m/s]
  // The record's envelope (docs/identification.md): largest admissible simulated speed [m/s] and
  // yaw rate [rad/s]; infinity when unchecked.
  double max_speed = std::numeric_limits<double>::infinity();
  double max_yaw_rate = std::numeric_limits<double>::infinity();
};

// Why the state leaves the model's limits or the record's envelope, or "" when it does not.
inline std::string Diverges(const Model& model, const TrialSamples& s, double u, double v, double r, double u_ref) {
  std::string why = model.limits().Check(u, v, r, u_ref, model.length());
  if (!why.empty()) return why;
  if (std::hypot(u, v) > s.max_speed) return "speed beyond the record's envelope (twice its largest speed)";
  if (std::abs(r) > s.max_yaw_rate) return "yaw rate beyond the record's envelope (three times its largest: " + std::to_string(r) + " > " + std::to_string(s.max_yaw_rate) + " rad/s)";
  return "";
}

inline InputSample Lerp(const InputSample& a, const InputSample& b, double w) {
  InputSample s;
  s.n = a.n + (b.n - a.n) * w;
  s.wind_speed = a.wind_speed + (b.wind_speed - a.wind_speed) * w;
  s.wind_from = a.wind_from + (b.wind_from - a.wind_from) * w;
  s.current_speed = a.current_speed + (b.current_speed - a.current_speed) * w;
  s.current_to = a.current_to + (b.current_to - a.current_to) * w;
  return s;
}

// The right-hand side over the sample interval `interval`: the model's MotionDerivative with the
// rudder and inputs interpolated linearly between its two samples.
template <typename T>
struct FitSystem {
  using Vector = MotionState<T>;
  const Model* model;
  Coefficients<T> coefficients;
  const TrialSamples* samples;
  T approach_speed;
  int interval = 0;

  void operator()(double t, const Vector& x, Vector* f) const {
    const std::size_t i = static_cast<std::size_t>(interval);
    const double t0 = samples->t[i], t1 = samples->t[i + 1];
    const double w = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    const double delta = samples->delta[i] + (samples->delta[i + 1] - samples->delta[i]) * w;
    const InputSample in = Lerp(samples->inputs[i], samples->inputs[i + 1], w);
    model->MotionDerivative(coefficients, x, T(delta), in, approach_speed, f, static_cast<ModelOutputs<T>*>(nullptr));
  }
};

// Integrates a trial from sample i0 onwards, one sample interval at a time; after each interval
// `visit(i + 1, x)` sees the state. Returns false when the state stops being finite or leaves the
// model's divergence limits or the record's envelope (a diverged simulation); *why then says why
// and at which time.
template <typename T, typename Visit>
bool IntegrateTrial(const Model& model, const Coefficients<T>& c, const TrialSamples& s, int i0, int i1,
                    const T& approach_speed, T* x, const Visit& visit, std::string* why = nullptr) {
  using System = FitSystem<T>;
  System system{&model, c, &s, approach_speed, i0};
  IntegratorOptions options;
  options.type = IntegratorType::kRk4;
  const MotionState<double> scale = MotionState<double>::Ones();
  Integrator<kMotionStates, System, T> integ(options, system, scale);
  typename System::Vector state;
  for (int k = 0; k < kMotionStates; ++k) state[k] = x[k];
  integ.Reset(s.t[static_cast<std::size_t>(i0)], state);
  const double u_ref = Value(approach_speed);
  for (int i = i0; i < i1; ++i) {
    system.interval = i;
    const double t1 = s.t[static_cast<std::size_t>(i) + 1];
    const int n = s.substeps[static_cast<std::size_t>(i)];
    integ.set_step((t1 - s.t[static_cast<std::size_t>(i)]) / n);
    for (int step = 0; step < n; ++step) integ.Step(t1);
    const auto& xs = integ.x();
    bool finite = true;
    for (int k = 0; k < kMotionStates; ++k) finite = finite && AllFinite(xs[k]);
    const std::string bad = finite ? Diverges(model, s, Value(xs[kU]), Value(xs[kV]), Value(xs[kR]), u_ref)
                                   : std::string("non-finite state");
    if (!bad.empty()) {
      if (why != nullptr) *why = bad + " at t = " + std::to_string(t1) + " s";
      return false;
    }
    for (int k = 0; k < kMotionStates; ++k) x[k] = xs[k];
    if (!visit(i + 1, x)) return false;
  }
  return true;
}

}  // namespace shipfit::internal

#endif  // SHIPFIT_IDENTIFICATION_TRIAL_SIMULATION_H_
