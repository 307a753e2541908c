// The model-family interface (docs/simulation.md, "Model families"): a const 3-DOF manoeuvring
// model built from a ship and a coefficient set. Everything above the models (manoeuvres,
// identification, sensitivity, uncertainty, plots, the report, the GUI and the CLI) works through
// this interface and names no concrete family.
//
//   std::shared_ptr<const Model> model = BuildModel(ship, ship.FindSet(""), ModelOptions());
//   InputSample in;                       // revolutions, true wind, current at this instant
//   in.n = 11.9;
//   ModelState<double> x = model->ApproachState(model->design_speed());
//   ModelState<double> x_dot;
//   model->Derivative(model->parameters().data(), x, DegToRad(35.0), in, model->design_speed(), &x_dot);
//
// A model is data: the parameter vector p (one entry per coefficient of the set, in set order, in
// shipfit's rudder convention: delta > 0 = starboard), the particulars, and the family's
// interpretation of them. The accelerations are evaluated for double and for the Jet of the
// identification's cost functions (FitJet), from one templated implementation per family
// (ModelFamily<Derived> below), so one model serves many threads and differentiates exactly.
//
// States: u, v [m/s] body velocities of the midship point OVER GROUND, r [rad/s], x0, y0 [m]
// (north, east), psi [rad], delta [rad] (actual rudder angle). With a current, the hydrodynamics
// act on the velocity through the water (docs/environment.md); the state stays over ground.
#ifndef SHIPFIT_MODELS_MODEL_H_
#define SHIPFIT_MODELS_MODEL_H_

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ceres/jet.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/coefficients/schema.h"

namespace shipfit {

// The one state layout of simulation, prediction and identification.
template <typename T>
using ModelState = Eigen::Matrix<T, 7, 1>;
enum StateIndex { kU = 0, kV = 1, kR = 2, kX0 = 3, kY0 = 4, kPsi = 5, kDelta = 6 };
// The motion states: the model state without the rudder, its first kMotionStates entries (u, v, r,
// x0, y0, psi) in the same order and under the same indices. Identification integrates these with
// the recorded rudder as an input (docs/identification.md, "State layout").
constexpr int kMotionStates = kDelta;
template <typename T>
using MotionState = Eigen::Matrix<T, kMotionStates, 1>;

// The kinematics of the layout: the position and heading rates dx0/dt, dy0/dt, dpsi/dt from u, v,
// r, psi (body velocities over ground rotated to north/east by the heading), for any state that
// indexes like ModelState (a ModelState, a MotionState, a T[kMotionStates]).
template <typename T, typename State, typename Rates>
void Kinematics(const State& x, Rates* x_dot) {
  using std::cos;
  using std::sin;
  const T c = cos(x[kPsi]);
  const T s = sin(x[kPsi]);
  (*x_dot)[kX0] = x[kU] * c - x[kV] * s;
  (*x_dot)[kY0] = x[kU] * s + x[kV] * c;
  (*x_dot)[kPsi] = x[kR];
}

// The Jet type of identification's cost functions (DynamicAutoDiffCostFunction, stride 16).
using FitJet = ceres::Jet<double, 16>;

// Options of the model build. A family's row lists those it reads (FamilyTraits::options); today
// only the Abkowitz family reads any, the others ignore them.
struct ModelOptions {
  bool drift_correction = false;         // Abkowitz: evaluate delta terms at delta_e = delta - beta_R (model.md §3.1)
  std::optional<double> x_rudder;        // Abkowitz [m]; default: particular x_rudder, else -L/2
  std::optional<double> gamma_rudder;    // Abkowitz [-]; default: particular gamma_rudder, else 1
};

// The coefficients of one evaluation: p (scalar T) where free_mask[i] != 0, the plain value
// p_fixed[i] elsewhere (a scalar times a Jet is much cheaper than a Jet times a Jet); a null mask
// means all of p.
template <typename T>
struct Coefficients {
  const T* p = nullptr;
  const double* p_fixed = nullptr;
  const unsigned char* free_mask = nullptr;
  bool Fixed(int i) const { return free_mask != nullptr && free_mask[i] == 0; }
  T operator[](int i) const { return Fixed(i) ? T(p_fixed[i]) : p[i]; }
};

// The inputs besides the rudder at one instant, SI (docs/environment.md).
struct InputSample {
  double n = 0.0;              // propeller revolutions [1/s], > 0 ahead, < 0 astern, 0 stopped (or not given)
  double wind_speed = 0.0;     // true wind speed over ground [m/s]
  double wind_from = 0.0;      // direction the true wind comes from, clockwise from north [rad]
  double current_speed = 0.0;  // [m/s]
  double current_to = 0.0;     // direction the current flows towards, clockwise from north [rad]
};

// Quantities evaluated alongside the accelerations, for output and plots.
template <typename T>
struct ModelOutputs {
  T speed;            // U through the water [m/s]
  T drift;            // beta = atan2(-v_r, u_r) at midship [rad]
  T drift_rudder;     // drift angle at the rudder [rad]
  T effective_rudder; // effective rudder angle (Abkowitz delta_e, MMG alpha_R) [rad]
};

// The one set of divergence limits of simulation, identification and prediction: a state beyond
// them is not a manoeuvre but a numerical or physical breakdown of the model.
struct DivergenceLimits {
  double min_surge_fraction = 0.01;  // u > 0.01 U_ref (-infinity: any surge speed, the harbour family)
  double max_sway_fraction = 3.0;    // |v| < 3 U_ref
  double max_yaw_prime = 20.0;       // |r| L / U_ref < 20
  // Why the state (u, v, r) is not acceptable, or "" when it is.
  std::string Check(double u, double v, double r, double reference_speed, double length) const;
};

class Model {
 public:
  virtual ~Model() = default;

  // The family's row (coefficients/schema.h): its name, schema and what it needs.
  const FamilyTraits& family() const { return *family_; }
  // p in shipfit's convention, one per coefficient of the set, in set order.
  const std::vector<double>& parameters() const { return parameters_; }
  int NumParameters() const { return static_cast<int>(parameters_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  int IndexOf(const std::string& name) const;  // -1 when absent
  // +1, or -1 for a term odd in delta of a port-positive set: internal = sign * stored.
  double ConventionSign(int index) const { return signs_[static_cast<std::size_t>(index)]; }
  double StoredToInternal(int index, double stored) const { return ConventionSign(index) * stored; }

  double length() const { return length_; }
  double water_density() const { return rho_; }
  double design_speed() const { return design_speed_; }       // the particular U0 [m/s]
  double rudder_max() const { return rudder_max_; }            // [rad]
  double rudder_rate_max() const { return rudder_rate_; }      // [rad/s]
  double rudder_time_constant() const { return rudder_tc_; }   // [s] (> 0) of the servo ODE
  // The servo lag as the ship states it (0: none, a pure rate limit). Below 0.05 s the servo ODE
  // uses 0.05 s (a continuous right-hand side); simulations with a piecewise-constant command use
  // the closed-form servo with this value instead.
  double rudder_lag() const { return rudder_lag_; }
  const ModelOptions& options() const { return options_; }
  const std::string& description() const { return description_; }
  const DivergenceLimits& limits() const { return limits_; }

  // Whether the model takes the propeller revolutions as an input (its family's row), and the wind.
  bool NeedsRevolutions() const { return family_->needs_revolutions; }
  bool UsesWind() const { return wind_.used; }
  // The revolutions for which X = 0 in straight motion at speed u (self-propulsion), when the
  // family has a propeller; nullopt otherwise or when no n in (0, 1000] rps does it.
  std::optional<double> SelfPropulsionRevolutions(double speed) const;
  // The reference (approach) speed of the expansion at revolutions n: Abkowitz sets use U0, or
  // U0 n / n0 when the ship states n0; families that need no reference speed return U0.
  virtual double ReferenceSpeed(double n) const;
  // Why the model cannot take the revolutions n [1/s] ("" when it can): the Abkowitz family takes
  // n > 0 only, the MMG standard method n >= 0, the harbour family (and this default) any finite n.
  virtual std::string RevolutionsProblem(double n) const;
  ModelState<double> ApproachState(double speed) const;

  // Accelerations du/dt, dv/dt [m/s^2], dr/dt [rad/s^2] at body velocities over ground (u, v, r),
  // heading psi, actual rudder angle delta and inputs; approach_speed is the Abkowitz reference
  // speed (a scalar so that identification can tie it to an estimated state).
  virtual void Accelerations(const Coefficients<double>& c, const double& u, const double& v, const double& r,
                             const double& psi, const double& delta, const InputSample& in,
                             const double& approach_speed, double accel[3], ModelOutputs<double>* out) const = 0;
  virtual void Accelerations(const Coefficients<FitJet>& c, const FitJet& u, const FitJet& v, const FitJet& r,
                             const FitJet& psi, const FitJet& delta, const InputSample& in,
                             const FitJet& approach_speed, FitJet accel[3], ModelOutputs<FitJet>* out) const = 0;

  // Convenience: all coefficients from p.
  template <typename T>
  void Accelerations(const T* p, const T& u, const T& v, const T& r, const T& psi, const T& delta,
                     const InputSample& in, const T& approach_speed, T accel[3], ModelOutputs<T>* out) const {
    Coefficients<T> c;
    c.p = p;
    Accelerations(c, u, v, r, psi, delta, in, approach_speed, accel, out);
  }

  // Rudder servo rate [rad/s] for actual angle delta and command delta_c: clipped to +-delta_max,
  // first-order lag T_R, rate limit.
  template <typename T>
  T RudderRate(const T& delta, double delta_command) const {
    const double dc = std::clamp(delta_command, -rudder_max_, rudder_max_);
    T rate = (T(dc) - delta) / rudder_tc_;
    if (rate > T(rudder_rate_)) rate = T(rudder_rate_);
    if (rate < T(-rudder_rate_)) rate = T(-rudder_rate_);
    return rate;
  }

  // The motion's right-hand side: the first kMotionStates rates of the layout (the family's
  // accelerations and Kinematics) at the actual rudder angle delta, for a ModelState or a
  // MotionState x; the one right-hand side of simulation and identification.
  template <typename T, typename State, typename Rates>
  void MotionDerivative(const Coefficients<T>& c, const State& x, const T& delta, const InputSample& in,
                        const T& approach_speed, Rates* x_dot, ModelOutputs<T>* outputs = nullptr) const {
    T accel[3];
    Accelerations(c, x[kU], x[kV], x[kR], x[kPsi], delta, in, approach_speed, accel, outputs);
    (*x_dot)[kU] = accel[0];
    (*x_dot)[kV] = accel[1];
    (*x_dot)[kR] = accel[2];
    Kinematics<T>(x, x_dot);
  }

  // Full simulation right-hand side with the rudder actuator driven by the command delta_c [rad].
  template <typename T>
  void Derivative(const T* p, const ModelState<T>& x, double delta_command, const InputSample& in,
                  double approach_speed, ModelState<T>* x_dot, ModelOutputs<T>* outputs = nullptr) const {
    Coefficients<T> c;
    c.p = p;
    MotionDerivative(c, x, x[kDelta], in, T(approach_speed), x_dot, outputs);
    (*x_dot)[kDelta] = RudderRate(x[kDelta], delta_command);
  }

  // The wind model of docs/environment.md, shared by every family.
  struct Wind {
    bool used = false;
    int cx = -1, cy = -1, cn = -1;  // parameter indices (-1: absent, coefficient 0)
    double area_frontal = 0.0, area_lateral = 0.0, rho_air = 1.225;
  };
  const Wind& wind() const { return wind_; }

 protected:
  Model() = default;
  // Reads what every family shares: L, U0, the rudder actuator, the wind model, and the parameter
  // vector (names, convention signs). @throws InputError naming ship, set and particular.
  // `family`: the name of the builder's family (a set of another family is refused).
  void BuildCommon(const Ship& ship, const CoefficientSet& set, const char* family, const ModelOptions& options);
  static std::string Context(const Ship& ship, const CoefficientSet& set);
  // A particular that must be given and positive. @throws InputError "WHERE: missing particular NAME (WHAT)".
  static double RequirePositive(const Ship& ship, const std::string& where, const char* name, const char* what);
  // x_G [m] forward of midship: the particular xG, else xG_prime L, else 0.
  static double CentreOfGravity(const Ship& ship, double length);

  const FamilyTraits* family_ = nullptr;
  std::vector<double> parameters_;
  std::vector<double> signs_;
  std::vector<std::string> names_;
  double length_ = 0, design_speed_ = 0;
  double rho_ = 1025.0;  // water density [kg/m^3]
  double rudder_max_ = 0, rudder_rate_ = 0, rudder_tc_ = 1, rudder_lag_ = 1;
  ModelOptions options_;
  std::string description_;
  DivergenceLimits limits_;
  Wind wind_;
};

// The current's velocity in body axes at heading psi: (u_c, v_c).
template <typename T>
void CurrentInBody(const InputSample& in, const T& psi, T* uc, T* vc) {
  using std::cos;
  using std::sin;
  *uc = in.current_speed * cos(in.current_to - psi);
  *vc = in.current_speed * sin(in.current_to - psi);
}

// Wind loads [N, N, N m] on a ship with ground velocity (u, v) and heading psi (docs/environment.md):
// apparent wind (u_A, v_A) = R(psi)^T w_true - (u, v), gamma_A = atan2(-v_A, -u_A);
// X_A = 1/2 rho_air A_T U_A^2 (-c_X cos gamma_A), Y_A = 1/2 rho_air A_L U_A^2 (-c_Y sin gamma_A),
// N_A = 1/2 rho_air A_L L U_A^2 (-c_N sin 2 gamma_A). In terms of (u_A, v_A), without atan2:
// cos gamma_A = -u_A / U_A, sin gamma_A = -v_A / U_A, so U_A^2 cos gamma_A = -U_A u_A, etc.
template <typename T>
void WindLoads(const Model::Wind& w, double length, const Coefficients<T>& c, const T& u, const T& v, const T& psi,
               const InputSample& in, T loads[3]) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  loads[0] = loads[1] = loads[2] = T(0.0);
  if (!w.used || in.wind_speed == 0.0) return;
  // True wind velocity (north, east): it blows towards wind_from + pi.
  const double wn = -in.wind_speed * std::cos(in.wind_from);
  const double we = -in.wind_speed * std::sin(in.wind_from);
  const T cp = cos(psi), sp = sin(psi);
  const T ua = cp * wn + sp * we - u;
  const T va = -sp * wn + cp * we - v;
  const T ua2 = ua * ua + va * va;
  if (!(ua2 > T(1e-18))) return;
  const T big_u = sqrt(ua2);
  const double q = 0.5 * w.rho_air;
  // U_A^2 cos(gamma_A) = -U_A u_A; U_A^2 sin(gamma_A) = -U_A v_A;
  // U_A^2 sin(2 gamma_A) = 2 U_A^2 sin cos = 2 u_A v_A.
  if (w.cx >= 0) loads[0] = q * w.area_frontal * c[w.cx] * (big_u * ua);
  if (w.cy >= 0) loads[1] = q * w.area_lateral * c[w.cy] * (big_u * va);
  if (w.cn >= 0) loads[2] = -q * w.area_lateral * length * c[w.cn] * (2.0 * ua * va);
}

// Implements both virtual Accelerations() from one template of the derived family:
//   template <typename T> void AccelerationsT(const Coefficients<T>&, const T& u, ..., ModelOutputs<T>*) const;
template <typename Derived>
class ModelFamily : public Model {
 public:
  void Accelerations(const Coefficients<double>& c, const double& u, const double& v, const double& r,
                     const double& psi, const double& delta, const InputSample& in, const double& approach_speed,
                     double accel[3], ModelOutputs<double>* out) const final {
    static_cast<const Derived*>(this)->AccelerationsT(c, u, v, r, psi, delta, in, approach_speed, accel, out);
  }
  void Accelerations(const Coefficients<FitJet>& c, const FitJet& u, const FitJet& v, const FitJet& r,
                     const FitJet& psi, const FitJet& delta, const InputSample& in, const FitJet& approach_speed,
                     FitJet accel[3], ModelOutputs<FitJet>* out) const final {
    static_cast<const Derived*>(this)->AccelerationsT(c, u, v, r, psi, delta, in, approach_speed, accel, out);
  }
  using Model::Accelerations;
};

// The families (src/models/registry.cc): the model of a set, by the family its `model` attribute
// declares. @throws InputError naming the ship, set and what is missing or inconsistent.
std::shared_ptr<const Model> BuildModel(const Ship& ship, const CoefficientSet& set, const ModelOptions& options);

// How a family makes its model of a set (e.g. a ModelFamily<Derived>'s static Build).
using ModelBuilder =
    std::function<std::shared_ptr<const Model>(const Ship& ship, const CoefficientSet& set, const ModelOptions& options)>;

// Adds a family at run time (docs/simulation.md, "Adding a model family"): its row, registered in
// coefficients/schema.h so that the database reads its sets (model="..."), and its builder. Every
// front end and workflow then simulates, fits and predicts it through BuildModel.
// @throws InputError when the row's name or a model attribute is taken (RegisterFamily).
const FamilyTraits& RegisterModelFamily(FamilyTraits traits, ModelBuilder build);

}  // namespace shipfit

#endif  // SHIPFIT_MODELS_MODEL_H_
