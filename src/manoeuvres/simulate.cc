#include "shipfit/manoeuvres/simulate.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/options.h"
#include "shipfit/core/text.h"

namespace shipfit {

bool SimulationConfig::IsValid(std::string* why) const {
  if (!integrator.IsValid(why)) return false;
  if (!CheckRange("approach_speed", approach_speed, 0.0, 100.0, why, "m/s (0 = the model's reference speed)")) {
    return false;
  }
  if (!CheckRange("duration", duration, 0.0, 1e5, why, "s (0 = until the manoeuvre is complete)")) return false;
  if (!CheckRange("sample", sample, 1e-3, 60.0, why, "s")) return false;
  if (duration / sample > 1e7) {
    *why = "duration " + FormatDouble(duration) + " s with sample " + FormatDouble(sample) +
           " s gives more than 1e7 samples: give a larger sample or a shorter duration";
    return false;
  }
  if (!CheckRange("max_duration", max_duration, 1.0, 1e6, why, "s")) return false;
  if (!std::isfinite(start_time)) {
    *why = "start_time must be a finite number of seconds";
    return false;
  }
  if (initial_state) {
    for (int i = 0; i < 7; ++i) {
      if (!std::isfinite((*initial_state)[i])) {
        *why = "initial_state must be finite";
        return false;
      }
    }
    if (neutral_rudder) {
      *why = "initial_state and neutral_rudder exclude each other";
      return false;
    }
  }
  return true;
}

std::string SimulationEnvelope::Check(const ModelState<double>& x, double psi_start) const {
  const std::string of = basis.empty() ? "" : " (" + basis + ")";
  auto fmt = [](double v) { return FormatDouble(std::round(v * 1000.0) / 1000.0); };
  const double speed = std::hypot(x[kU], x[kV]);
  if (max_speed > 0 && speed > max_speed) {
    return "speed " + fmt(speed) + " m/s beyond " + fmt(max_speed) + " m/s" + of;
  }
  if (max_yaw_rate > 0 && std::abs(x[kR]) > max_yaw_rate) {
    return "yaw rate " + fmt(RadToDeg(std::abs(x[kR]))) + " deg/s beyond " + fmt(RadToDeg(max_yaw_rate)) +
           " deg/s" + of;
  }
  if (max_heading_change > 0 && std::abs(x[kPsi] - psi_start) > max_heading_change) {
    return "spin: heading change " + fmt(RadToDeg(std::abs(x[kPsi] - psi_start))) + " deg beyond " +
           fmt(RadToDeg(max_heading_change)) + " deg" + of;
  }
  return "";
}

namespace {

using Vec7 = ModelState<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The rudder programme of a manoeuvre: the commanded angle now, its scheduled breakpoints, and
// the heading-triggered logic (zigzag switches, completion events).
class RudderProgramme {
 public:
  using Source = std::function<double(double t, const Vec7& x)>;
  RudderProgramme(const ManoeuvreSpec& spec, bool run_to_completion, const Source& source)
      : spec_(spec), complete_on_event_(run_to_completion), source_(source) {
    side_ = spec.side;
    switch (spec.type) {
      case ManoeuvreType::kTurn:
      case ManoeuvreType::kPullout:
      case ManoeuvreType::kZigzag:
        command_ = side_ * DegToRad(spec.rudder_deg);
        break;
      case ManoeuvreType::kSpiral:
        command_ = DegToRad(spec.spiral_steps_deg.front());
        break;
      case ManoeuvreType::kRudderTable:
        command_ = DegToRad(InterpolateLinear(spec.table_t, spec.table_delta_deg, 0.0));
        break;
      case ManoeuvreType::kStop:
        command_ = 0.0;  // rudder amidships; the revolutions are the order
        break;
    }
  }

  // Commanded angle at time t in state x [rad]: the caller's source when given, else the schedule.
  double Command(double t, const Vec7& x) const { return source_ ? source_(t, x) : Command(t); }

  // Commanded angle of the schedule at time t [rad], including the neutral-rudder offset.
  double Command(double t) const {
    if (spec_.type == ManoeuvreType::kRudderTable) {
      return neutral_ + DegToRad(InterpolateLinear(spec_.table_t, spec_.table_delta_deg, t));
    }
    return neutral_ + command_;
  }

  // Every order is given relative to this angle (the neutral rudder angle), 0 by default.
  void SetNeutral(double neutral) { neutral_ = neutral; }
  // The heading at the first execute (0 for a run from the approach).
  void SetStartHeading(double psi) { psi_start_ = psi; }
  // A stopping manoeuvre is complete when u falls to this speed (dead in the water).
  void SetStopSpeed(double u) { stop_speed_ = u; }

  // The kinks of a stopping manoeuvre's revolutions (the end of the ramp, n passing 0).
  void SetInputBreakpoints(std::vector<double> times) { input_breaks_ = std::move(times); }

  // The next scheduled change of the command or of an ordered input after t (table breakpoints, spiral
  // steps, the kinks of a stopping manoeuvre's revolutions).
  double NextBreakpoint(double t) const {
    if (spec_.type == ManoeuvreType::kStop) {
      for (double b : input_breaks_) {
        if (b > t + 1e-12) return b;
      }
      return kInf;
    }
    if (spec_.type == ManoeuvreType::kRudderTable) {
      const auto it = std::upper_bound(spec_.table_t.begin(), spec_.table_t.end(), t + 1e-12);
      return it == spec_.table_t.end() ? kInf : *it;
    }
    if (spec_.type == ManoeuvreType::kSpiral) {
      const double k = std::floor(t / spec_.spiral_hold_s + 1e-9) + 1.0;
      return k < static_cast<double>(spec_.spiral_steps_deg.size()) ? k * spec_.spiral_hold_s : kInf;
    }
    return kInf;
  }

  // Called exactly at a breakpoint.
  void OnBreakpoint(double t, std::vector<double>* executes) {
    if (spec_.type == ManoeuvreType::kSpiral) {
      const std::size_t k = static_cast<std::size_t>(std::llround(t / spec_.spiral_hold_s));
      if (k < spec_.spiral_steps_deg.size()) command_ = DegToRad(spec_.spiral_steps_deg[k]);
      executes->push_back(t);
    }
  }

  // The natural end of the manoeuvre when it has a fixed one (spiral, table).
  double ScheduledEnd() const {
    if (spec_.type == ManoeuvreType::kSpiral) {
      return spec_.spiral_hold_s * static_cast<double>(spec_.spiral_steps_deg.size());
    }
    if (spec_.type == ManoeuvreType::kRudderTable) return spec_.table_t.back();
    return kInf;
  }

  bool HasEvent() const { return event_ != kNone; }

  // Event function: the event happens when it crosses zero from below.
  double EventFunction(const Vec7& x) const {
    const double dpsi = x[kPsi] - psi_start_;  // heading change from the execute
    switch (event_) {
      case kTurnComplete: return side_ * dpsi - DegToRad(540.0);
      case kPulloutRelease: return side_ * dpsi - DegToRad(360.0);
      case kZigzagSwitch: return check_side_ * dpsi - DegToRad(spec_.check_deg);
      case kZigzagPeak: return check_side_ * x[kR];
      case kStopped: return stop_speed_ - x[kU];
      case kNone: break;
    }
    return -1.0;
  }

  // Returns true when the manoeuvre is complete at t. May extend *t_end.
  bool OnEvent(double t, std::vector<double>* executes, double* t_end) {
    switch (event_) {
      case kStopped:
        event_ = kNone;
        return true;
      case kTurnComplete:
        event_ = kNone;
        return true;
      case kPulloutRelease:
        command_ = 0.0;
        executes->push_back(t);
        event_ = kNone;
        if (complete_on_event_) *t_end = t + kPulloutRecord;
        return false;
      case kZigzagSwitch:
        command_ = -check_side_ * DegToRad(spec_.rudder_deg);
        check_side_ = -check_side_;
        executes->push_back(t);
        if (complete_on_event_ && executes->size() == 4) event_ = kZigzagPeak;
        return false;
      case kZigzagPeak:
        // The peak after the 4th execute: its overshoot is the last one reported.
        event_ = kNone;
        *t_end = t + kZigzagMargin;
        return false;
      case kNone: break;
    }
    return false;
  }

  void Start() {
    check_side_ = side_;
    switch (spec_.type) {
      case ManoeuvreType::kTurn: event_ = complete_on_event_ ? kTurnComplete : kNone; break;
      case ManoeuvreType::kPullout: event_ = kPulloutRelease; break;
      case ManoeuvreType::kZigzag: event_ = kZigzagSwitch; break;
      case ManoeuvreType::kStop: event_ = complete_on_event_ ? kStopped : kNone; break;
      default: event_ = kNone;
    }
  }

  static constexpr double kPulloutRecord = 600.0;  // [s] recorded after the rudder is returned
  static constexpr double kZigzagMargin = 10.0;    // [s] recorded past the last peak

 private:
  enum Event { kNone, kTurnComplete, kPulloutRelease, kZigzagSwitch, kZigzagPeak, kStopped };
  const ManoeuvreSpec& spec_;
  bool complete_on_event_;
  const Source& source_;
  int side_ = 1;
  int check_side_ = 1;
  double command_ = 0.0;
  double neutral_ = 0.0;
  double psi_start_ = 0.0;
  double stop_speed_ = 0.0;
  std::vector<double> input_breaks_;
  Event event_ = kNone;
};

// The actual rudder angle of the servo (clip, rate limit r, lag T) for a command dc held constant
// since t_reset, from delta_reset: a ramp at the rate limit until |dc - delta| = r T, then the
// exponential approach with T. The closed form of RudderRate()'s ODE.
struct ServoSolution {
  double delta, rate;
};
ServoSolution SolveServo(double delta_reset, double dc, double elapsed, double rate_max, double tc) {
  const double e0 = dc - delta_reset;
  if (e0 == 0.0) return {dc, 0.0};
  const double sign = e0 > 0 ? 1.0 : -1.0;
  const double ramp = std::max(0.0, (std::abs(e0) - rate_max * tc) / rate_max);  // duration of the ramp
  // The ramp's end belongs to the ramp: a step that ends there sees the ramp's rate throughout.
  if (elapsed <= ramp) return {delta_reset + sign * rate_max * elapsed, sign * rate_max};
  if (tc <= 0.0) return {dc, 0.0};  // no lag: a pure rate limit, at the command after the ramp
  const double e1 = ramp > 0 ? sign * rate_max * tc : e0;  // error when the lag takes over
  const double x = (elapsed - ramp) / tc;
  const double decay = x > 40.0 ? 0.0 : std::exp(-x);  // exp(-40) = 4e-18: the lag is over
  return {dc - e1 * decay, e1 / tc * decay};
}

struct Rhs {
  const Model* model;
  const double* p;
  double approach_speed;
  const RudderProgramme* programme;
  const InputSchedule* inputs;
  // The servo in closed form when the command is piecewise constant and the ship's lag is below
  // the ODE's 0.05 s stand-in (0: a pure rate limit): integrating that stiff mode would limit the
  // explicit steps to ~0.16 s (Dormand-Prince's stability bound), whatever the tolerance.
  bool exact_servo = false;
  double t_reset = 0.0, delta_reset = 0.0;
  void Restart(double t, const Vec7& x) {
    t_reset = t;
    delta_reset = x[kDelta];
  }
  // The command clipped to the rudder limit.
  double ClippedCommand(double t) const {
    return std::clamp(programme->Command(t), -model->rudder_max(), model->rudder_max());
  }
  // Without lag the rudder's rate jumps from the limit to 0 where the ramp reaches the command: a
  // step boundary, like a command switch (infinity when there is none after t).
  double ServoKinkAfter(double t) const {
    if (!exact_servo || model->rudder_lag() > 0.0) return std::numeric_limits<double>::infinity();
    const double e0 = ClippedCommand(t) - delta_reset;
    const double kink = t_reset + std::abs(e0) / model->rudder_rate_max();
    return e0 != 0.0 && kink > t + 1e-12 ? kink : std::numeric_limits<double>::infinity();
  }
  // The rudder follows the table (the actual angle of a record).
  bool as_recorded = false;
  void operator()(double t, const Vec7& x, Vec7* x_dot) const {
    const double command = programme->Command(t, x);
    if (as_recorded) {
      Vec7 xs = x;
      xs[kDelta] = std::clamp(command, -model->rudder_max(), model->rudder_max());
      model->Derivative<double>(p, xs, command, inputs->At(t), approach_speed, x_dot, nullptr);
      (*x_dot)[kDelta] = 0.0;  // the state's rudder is not integrated: the table is the rudder
      return;
    }
    if (!exact_servo) {
      model->Derivative<double>(p, x, command, inputs->At(t), approach_speed, x_dot, nullptr);
      return;
    }
    const double dc = std::clamp(command, -model->rudder_max(), model->rudder_max());
    const ServoSolution servo = SolveServo(delta_reset, dc, t - t_reset, model->rudder_rate_max(), model->rudder_lag());
    Vec7 xs = x;
    xs[kDelta] = servo.delta;
    model->Derivative<double>(p, xs, command, inputs->At(t), approach_speed, x_dot, nullptr);
    (*x_dot)[kDelta] = servo.rate;
  }
};

// Root of g on [a, b] with g(a) < 0 <= g(b), by the Illinois variant of regula falsi.
template <typename G>
double FindRoot(const G& g, double a, double b, double ga, double gb) {
  int side = 0;
  for (int iter = 0; iter < 100; ++iter) {
    const double c = (a * gb - b * ga) / (gb - ga);
    const double gc = g(c);
    if (std::abs(b - a) < 1e-10 * std::max(1.0, std::abs(b)) || gc == 0.0) return c;
    if (gc < 0) {
      a = c;
      ga = gc;
      if (side == -1) gb *= 0.5;
      side = -1;
    } else {
      b = c;
      gb = gc;
      if (side == 1) ga *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (a + b);
}

class Recorder {
 public:
  Recorder(const Model& model, const double* p, double approach_speed, const RudderProgramme& prog,
           const InputSchedule& inputs, const SimulationConfig& config, Trajectory* out)
      : model_(model), p_(p), u0_(approach_speed), programme_(prog), inputs_(inputs), config_(config), out_(out),
        t0_(config.start_time) {
    if (out_ != nullptr && config_.store) {
      for (auto& c : out_->data) c.clear();
      out_->t.clear();
      out_->extra.clear();
      if (config_.extra_channels) {
        for (const char* name : {"delta_c_deg", "delta_eff_deg", "beta_deg", "beta_rudder_deg", "U_mps"}) {
          out_->extra.push_back({name, {}});
        }
        // The recorded inputs, when given (columns of docs/environment.md).
        if (inputs_.n.given) out_->extra.push_back({"n_rps", {}});
        if (inputs_.wind_speed.given) {
          out_->extra.push_back({"wind_true_mps", {}});
          out_->extra.push_back({"wind_true_dir_deg", {}});
        }
        if (inputs_.current_speed.given) {
          out_->extra.push_back({"current_mps", {}});
          out_->extra.push_back({"current_dir_deg", {}});
        }
      }
    }
  }

  double next_sample() const { return next_; }
  bool as_recorded = false;  // the table is the rudder (Rhs::as_recorded)

  void Record(double t, const Vec7& x_state) {
    next_ = t0_ + static_cast<double>(++count_) * config_.sample;
    if (out_ == nullptr || !config_.store) return;
    Vec7 x = x_state;
    if (as_recorded) {
      x[kDelta] = std::clamp(programme_.Command(t, x), -model_.rudder_max(), model_.rudder_max());
    }
    out_->t.push_back(t);
    (*out_)[Channel::kX].push_back(x[kX0]);
    (*out_)[Channel::kY].push_back(x[kY0]);
    (*out_)[Channel::kPsi].push_back(x[kPsi]);
    (*out_)[Channel::kU].push_back(x[kU]);
    (*out_)[Channel::kV].push_back(x[kV]);
    (*out_)[Channel::kR].push_back(x[kR]);
    (*out_)[Channel::kDelta].push_back(x[kDelta]);
    if (config_.extra_channels) {
      double accel[3];
      ModelOutputs<double> o;
      const InputSample in = inputs_.At(t);
      model_.Accelerations<double>(p_, x[kU], x[kV], x[kR], x[kPsi], x[kDelta], in, u0_, accel, &o);
      const double dc = std::clamp(programme_.Command(t, x), -model_.rudder_max(), model_.rudder_max());
      out_->extra[0].values.push_back(RadToDeg(dc));
      out_->extra[1].values.push_back(RadToDeg(o.effective_rudder));
      out_->extra[2].values.push_back(RadToDeg(o.drift));
      out_->extra[3].values.push_back(RadToDeg(o.drift_rudder));
      out_->extra[4].values.push_back(o.speed);
      std::size_t k = 5;
      if (inputs_.n.given) out_->extra[k++].values.push_back(in.n);
      if (inputs_.wind_speed.given) {
        out_->extra[k++].values.push_back(in.wind_speed);
        out_->extra[k++].values.push_back(RadToDeg(in.wind_from));
      }
      if (inputs_.current_speed.given) {
        out_->extra[k++].values.push_back(in.current_speed);
        out_->extra[k++].values.push_back(RadToDeg(in.current_to));
      }
    }
  }

 private:
  const Model& model_;
  const double* p_;
  double u0_;
  const RudderProgramme& programme_;
  const InputSchedule& inputs_;
  const SimulationConfig& config_;
  Trajectory* out_;
  double t0_ = 0.0;
  long count_ = 0;
  double next_ = 0.0;
};

}  // namespace

void CheckRudderOrders(const ManoeuvreSpec& spec, const Model& model, const std::string& where) {
  double largest = 0.0;  // [deg]
  switch (spec.type) {
    case ManoeuvreType::kTurn:
    case ManoeuvreType::kZigzag:
    case ManoeuvreType::kPullout:
      largest = std::abs(spec.rudder_deg);
      break;
    case ManoeuvreType::kSpiral:
      for (double d : spec.spiral_steps_deg) largest = std::max(largest, std::abs(d));
      break;
    case ManoeuvreType::kRudderTable:
      for (double d : spec.table_delta_deg) largest = std::max(largest, std::abs(d));
      break;
    case ManoeuvreType::kStop:
      break;  // rudder amidships
  }
  const double limit = RadToDeg(model.rudder_max());
  if (largest > limit * (1.0 + 1e-9)) {
    throw InputError(spec.text + ": rudder " + FormatDouble(largest) + " deg exceeds the ship's rudder_max_deg " +
                     FormatDouble(limit) + (where.empty() ? "" : " " + where));
  }
}

bool FindNeutralRudder(const Model& model, const double* p, double approach_speed, double* v0,
                       double* delta0, const InputSample& inputs) {
  // Newton on (dv/dt, dr/dt) = 0 at u = U0, r = 0 in the unknowns (v, delta), with a
  // central-difference Jacobian. Sets without asymmetry terms return (0, 0) at once.
  double v = 0.0, d = 0.0;
  auto residual = [&](double vv, double dd, double out[2]) {
    double a[3];
    model.Accelerations<double>(p, approach_speed, vv, 0.0, 0.0, dd, inputs, approach_speed, a, nullptr);
    out[0] = a[1];
    out[1] = a[2] * model.length();  // both in m/s^2
  };
  const double hv = 1e-6 * approach_speed, hd = 1e-6;
  for (int iter = 0; iter < 50; ++iter) {
    double f[2], fvp[2], fvm[2], fdp[2], fdm[2];
    residual(v, d, f);
    if (std::abs(f[0]) + std::abs(f[1]) < 1e-14 * approach_speed * approach_speed / model.length()) break;
    residual(v + hv, d, fvp);
    residual(v - hv, d, fvm);
    residual(v, d + hd, fdp);
    residual(v, d - hd, fdm);
    const double j00 = (fvp[0] - fvm[0]) / (2 * hv), j01 = (fdp[0] - fdm[0]) / (2 * hd);
    const double j10 = (fvp[1] - fvm[1]) / (2 * hv), j11 = (fdp[1] - fdm[1]) / (2 * hd);
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
    v -= (j11 * f[0] - j01 * f[1]) / det;
    d -= (-j10 * f[0] + j00 * f[1]) / det;
    if (!std::isfinite(v) || !std::isfinite(d)) return false;
  }
  if (std::abs(d) > model.rudder_max()) return false;
  *v0 = v;
  *delta0 = d;
  return true;
}

namespace {

// The state at the start: the given initial state, or the approach at u0 (over ground: plus the
// current), on the neutral rudder when asked. False (status diverged, with the message) when no
// neutral rudder angle keeps the approach straight.
bool StartState(const Model& model, const double* p, double u0, const SimulationConfig& config, const InputSample& in0,
                RudderProgramme* programme, SimulationStatus* status, Vec7* x0) {
  *x0 = config.initial_state ? *config.initial_state : model.ApproachState(u0);
  if (in0.current_speed != 0.0 && !config.initial_state) {
    // The approach is a straight run at u0 through the water: over ground the current adds.
    double uc = 0.0, vc = 0.0;
    CurrentInBody(in0, 0.0, &uc, &vc);
    (*x0)[kU] += uc;
    (*x0)[kV] += vc;
  }
  if (config.neutral_rudder) {
    double v0 = 0.0, delta0 = 0.0;
    if (!FindNeutralRudder(model, p, u0, &v0, &delta0, in0)) {
      status->reason = SimulationStatus::kDiverged;
      status->message = "no neutral rudder angle within +-" + FormatDouble(RadToDeg(model.rudder_max())) +
                        " deg keeps the approach straight";
      return false;
    }
    (*x0)[kV] = v0;
    (*x0)[kDelta] = delta0;
    programme->SetNeutral(delta0);
    status->neutral_rudder = delta0;
  }
  return true;
}

// Why the state after a step ends the run (non-finite, the model's limits, the envelope), or "".
std::string Divergence(const Model& model, const SimulationConfig& config, const Vec7& xs, double u0,
                       double psi_start) {
  for (int i = 0; i < 7; ++i) {
    if (!std::isfinite(xs[i])) return "non-finite state";
  }
  std::string bad = model.limits().Check(xs[kU], xs[kV], xs[kR], u0, model.length());
  if (bad.empty() && config.envelope) bad = config.envelope->Check(xs, psi_start);
  return bad;
}

// A stopping manoeuvre starts from the approach at constant revolutions: given, else self-propelled.
void PrepareStoppingApproach(const ManoeuvreSpec& manoeuvre, InputSchedule* inputs) {
  if (inputs->n.recorded()) {
    throw InputError(manoeuvre.text + ": a stopping manoeuvre orders the revolutions itself; give the approach "
                     "revolutions as a constant (rpm N or self-propelled), not a recorded n_rps channel");
  }
  if (!inputs->n.given && !inputs->self_propelled) inputs->SetSelfPropelled();
}

// The stopping order: from the approach's revolutions to the ordered ones, linearly over the ramp from t0. Returns
// the kinks of n (n passing 0, the end of the ramp), step boundaries of the integration.
std::vector<double> StoppingOrder(const Model& model, const ManoeuvreSpec& manoeuvre, double t0, InputSchedule* inputs) {
  const double n_approach = inputs->n.constant, n_order = manoeuvre.stop_revolutions;
  const std::string problem = model.RevolutionsProblem(n_order);
  if (!problem.empty()) throw InputError(manoeuvre.text + ": " + problem);
  InputChannel order;
  order.given = true;
  order.source = inputs->n.source + ", then the stopping order";
  const double ramp = manoeuvre.stop_ramp_s;
  order.t = {t0, t0 + std::max(ramp, 1e-9)};
  order.values = {ramp > 0 ? n_approach : n_order, n_order};
  std::vector<double> breaks;
  if (ramp > 0) {
    if (n_approach * n_order < 0) breaks.push_back(t0 + ramp * n_approach / (n_approach - n_order));
    breaks.push_back(t0 + ramp);
  }
  inputs->n = order;
  return breaks;
}

}  // namespace

SimulationStatus Simulate(const Model& model, const ManoeuvreSpec& manoeuvre, const SimulationConfig& config,
                          Trajectory* out, const std::vector<double>* parameters) {
  std::string why;
  if (!config.IsValid(&why)) throw InputError("simulation settings: " + why);
  InputSchedule inputs = config.inputs;
  if (manoeuvre.type == ManoeuvreType::kRudderTable) inputs.AddRecorded(manoeuvre.table_inputs, manoeuvre.table_file);
  // The approach speed: given, or the model's reference speed at the revolutions of the start.
  const double t0 = config.start_time;
  const double n_start = inputs.n.given ? inputs.n.At(t0) : 0.0;
  const double u0 = config.approach_speed > 0 ? config.approach_speed : model.ReferenceSpeed(n_start);
  SimulationStatus status;
  const bool stopping = manoeuvre.type == ManoeuvreType::kStop;
  if (stopping) PrepareStoppingApproach(manoeuvre, &inputs);
  inputs.Prepare(model, u0, &status.notes);
  const std::vector<double> input_breaks = stopping ? StoppingOrder(model, manoeuvre, t0, &inputs) : std::vector<double>();
  status.approach_speed = u0;
  status.revolutions = inputs.n.At(t0);
  const double* p = parameters != nullptr ? parameters->data() : model.parameters().data();
  SHIPFIT_CHECK(parameters == nullptr || static_cast<int>(parameters->size()) == model.NumParameters());

  const bool to_completion = config.duration <= 0;
  RudderProgramme programme(manoeuvre, to_completion, config.rudder_command);
  programme.SetInputBreakpoints(input_breaks);
  programme.SetStopSpeed(0.01 * u0);
  programme.Start();
  const double t_cap = t0 + config.max_duration;
  double t_end = to_completion ? std::min(t_cap, programme.ScheduledEnd()) : t0 + config.duration;

  status.execute_times.push_back(t0);
  Rhs rhs{&model, p, u0, &programme, &inputs};
  rhs.as_recorded = config.rudder_as_recorded && manoeuvre.type == ManoeuvreType::kRudderTable;
  // A caller's command depends on the state: not piecewise constant, so the servo ODE.
  rhs.exact_servo = manoeuvre.type != ManoeuvreType::kRudderTable && model.rudder_lag() < 0.05 &&
                    !config.rudder_command;
  Vec7 scale;
  const double L = model.length();
  scale << u0, u0, u0 / L, L, L, 1.0, 0.1;
  Integrator<7, Rhs> integ(config.integrator, rhs, scale);
  Vec7 x0;
  if (!StartState(model, p, u0, config, inputs.At(t0), &programme, &status, &x0)) return status;
  const double psi_start = x0[kPsi];
  programme.SetStartHeading(psi_start);
  rhs.Restart(t0, x0);
  integ.Reset(t0, x0);
  Recorder recorder(model, p, u0, programme, inputs, config, out);
  recorder.as_recorded = rhs.as_recorded;
  recorder.Record(t0, integ.x());

  bool complete = false;
  while (integ.t() < t_end) {
    const double t_breakpoint = programme.NextBreakpoint(integ.t());
    const double t_kink = rhs.ServoKinkAfter(integ.t());
    const double t_limit = std::min({t_end, t_breakpoint, t_kink});
    const double g_prev = programme.HasEvent() ? programme.EventFunction(integ.x()) : -1.0;
    if (!integ.Step(t_limit)) {
      status.reason = SimulationStatus::kIntegratorFailed;
      status.time = integ.t();
      status.message = "the integrator could not advance at t = " + FormatDouble(integ.t()) +
                       " s (step size underflow or step budget spent)";
      break;
    }
    const std::string bad = Divergence(model, config, integ.x(), u0, psi_start);
    if (!bad.empty()) {
      status.reason = SimulationStatus::kDiverged;
      status.time = integ.t();
      status.message = "simulation diverged at t = " + FormatDouble(std::round(integ.t() * 100) / 100) +
                       " s: " + bad;
      break;
    }
    double t_stop = integ.t();
    bool event = false;
    if (programme.HasEvent()) {
      const double g_now = programme.EventFunction(integ.x());
      if (g_prev < 0.0 && g_now >= 0.0) {
        auto g = [&](double t) { return programme.EventFunction(integ.Interpolate(t)); };
        t_stop = FindRoot(g, integ.t_prev(), integ.t(), g_prev, g_now);
        event = true;
      }
    }
    while (recorder.next_sample() <= t_stop + 1e-9 && recorder.next_sample() <= t_end + 1e-9) {
      const double ts = std::min(recorder.next_sample(), t_stop);
      recorder.Record(recorder.next_sample(), ts >= integ.t() ? integ.x() : integ.Interpolate(ts));
    }
    if (event) {
      const Vec7 x_event = integ.StepFromPreviousTo(t_stop);
      const bool done = programme.OnEvent(t_stop, &status.execute_times, &t_end);
      t_end = std::min(t_end, t_cap);
      rhs.Restart(t_stop, x_event);
      integ.Reset(t_stop, x_event);
      if (done) {
        complete = true;
        break;
      }
    } else if (integ.t() >= t_limit && t_limit < t_end) {
      Vec7 x = integ.x();
      if (t_limit == t_kink) x[kDelta] = rhs.ClippedCommand(integ.t());  // the ramp has arrived: exactly
      if (t_limit == t_breakpoint) programme.OnBreakpoint(integ.t(), &status.execute_times);
      rhs.Restart(integ.t(), x);
      integ.Reset(integ.t(), x);
    }
  }
  status.statistics = integ.statistics();
  if (status.ok()) {
    status.time = integ.t();
    if (complete || (to_completion && integ.t() >= t_end && t_end < t_cap)) {
      status.reason = SimulationStatus::kManoeuvreComplete;
    } else {
      status.reason = SimulationStatus::kReachedEndTime;
      if (to_completion) {
        status.message = "the manoeuvre did not complete within " + FormatDouble(config.max_duration) + " s";
      }
    }
    // Last sample exactly at the end when it is not on the sampling grid.
    if (out != nullptr && config.store && !out->t.empty() && integ.t() - out->t.back() > 1e-6) {
      recorder.Record(integ.t(), integ.x());
    }
  }
  return status;
}

}  // namespace shipfit
