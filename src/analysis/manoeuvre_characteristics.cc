#include "shipfit/analysis/manoeuvre_characteristics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shipfit/characteristics/pullout.h"
#include "shipfit/characteristics/manoeuvre_frame.h"
#include "shipfit/characteristics/stopping.h"
#include "shipfit/characteristics/turning.h"
#include "shipfit/characteristics/zigzag.h"
#include "shipfit/core/options.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

namespace {

std::string Line(const char* label, const std::optional<double>& value, const char* unit, double scale = 1.0,
                 const std::optional<double>& length = std::nullopt) {
  char buf[160];
  if (!value) {
    std::snprintf(buf, sizeof(buf), "  %-28s %12s\n", label, "not reached");
  } else if (length) {
    std::snprintf(buf, sizeof(buf), "  %-28s %12.2f %-5s (%.3f L)\n", label, *value * scale, unit, *value / *length);
  } else {
    std::snprintf(buf, sizeof(buf), "  %-28s %12.3f %s\n", label, *value * scale, unit);
  }
  return buf;
}

std::string Criteria(const std::vector<CriterionCheck>& checks) {
  std::string out;
  for (const auto& c : checks) {
    char buf[200];
    if (c.evaluated) {
      std::snprintf(buf, sizeof(buf), "  IMO %-24s %12.3f <= %.3f %s: %s (margin %.3f)\n", c.key.c_str(), c.value,
                    c.limit, c.unit.c_str(), c.pass ? "pass" : "FAIL", c.margin);
    } else {
      std::snprintf(buf, sizeof(buf), "  IMO %-24s not assessable (value not reached)\n", c.key.c_str());
    }
    out += buf;
  }
  return out;
}

// The rudder-to-midship order of a pull-out: from the run's recorded executes, else the first
// time after the turn when the rudder is back within 0.5 deg of midship.
double ReleaseTime(const Trajectory& run, const ManoeuvreSpec& spec) {
  const std::vector<std::string> executes = Split(run.Comment("execute_times_s"), ' ');
  double t = 0.0;
  if (executes.size() >= 2 && ParseDouble(executes[1], &t)) return t;
  if (!run.Has(Channel::kDelta)) throw InputError("pull-out: the record has no rudder channel to find the release");
  const auto& d = run[Channel::kDelta];
  bool turned = false;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (std::abs(d[i]) > 0.5 * DegToRad(spec.rudder_deg)) turned = true;
    if (turned && std::abs(d[i]) < DegToRad(0.5)) return run.t[i];
  }
  throw InputError("pull-out: the rudder never returns to midship in the record");
}

// The steady yaw rate at the end of each spiral step (the r-delta curve of the direct spiral) and its loop.
SpiralCharacteristics SpiralCharacteristicsOf(const Trajectory& run, const ManoeuvreSpec& spec, double length,
                                              double approach_speed, std::string* text) {
  // Steady yaw rate at the end of each rudder step (the r-delta curve of the direct spiral).
  if (!run.Has(Channel::kR)) throw InputError("spiral: the record has no yaw rate channel");
  SpiralCharacteristics result;
  result.hold_s = spec.spiral_hold_s;
  std::vector<SpiralStep>& steps = result.steps;
  *text += "  step  rudder_deg   r_degps   r'\n";
  for (std::size_t k = 0; k < spec.spiral_steps_deg.size(); ++k) {
    const double t_end = (static_cast<double>(k) + 1.0) * spec.spiral_hold_s - 1e-6;
    if (t_end > run.t.back() + 1e-6) break;
    const double r = InterpolateLinear(run.t, run[Channel::kR], t_end);
    const double u = run.Has(Channel::kU) ? InterpolateLinear(run.t, run[Channel::kU], t_end) : approach_speed;
    const double v = run.Has(Channel::kV) ? InterpolateLinear(run.t, run[Channel::kV], t_end) : 0.0;
    const double r_prime = r * length / std::hypot(u, v);
    steps.push_back({spec.spiral_steps_deg[k], RadToDeg(r), r_prime});
    char buf[120];
    std::snprintf(buf, sizeof(buf), "  %4zu  %10.2f  %8.4f  %8.4f\n", k + 1, spec.spiral_steps_deg[k], RadToDeg(r),
                  r_prime);
    *text += buf;
  }
  // Hysteresis (standards.md §5): the two legs (starboard to port, then back) at the same rudder
  // angle. A course-unstable ship turns the other way on the return leg near midship: the loop's
  // width is the range of rudder angles where the legs' yaw rates differ in sign, its height the
  // largest difference of r' between the legs.
  const std::size_t n = steps.size();
  const std::size_t half = (spec.spiral_steps_deg.size() + 1) / 2;  // first leg: +MAX ... -MAX
  if (n == spec.spiral_steps_deg.size()) {
    double width_lo = 1e9, width_hi = -1e9, height = 0.0;
    for (std::size_t i = 0; i < half; ++i) {
      for (std::size_t j = half; j < n; ++j) {
        if (steps[i].rudder_deg != steps[j].rudder_deg) continue;
        const double a = steps[i].r_prime, b = steps[j].r_prime;
        height = std::max(height, std::abs(a - b));
        if (a * b < 0) {
          width_lo = std::min(width_lo, steps[i].rudder_deg);
          width_hi = std::max(width_hi, steps[i].rudder_deg);
        }
      }
    }
    const double width = width_hi >= width_lo ? width_hi - width_lo : 0.0;
    result.complete = true;
    result.loop_width_deg = width;
    result.loop_height_r_prime = height;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "  hysteresis loop: width %.2f deg, height %.4f in r' (%s)\n", width, height,
                  width > 0 ? "course-unstable" : "no loop: course-stable");
    *text += buf;
  }
  return result;
}

// A stopping manoeuvre's characteristics and its text block.
StoppingCharacteristics StoppingCharacteristicsOf(const Trajectory& run, double length, double approach_speed,
                                                  std::string* text) {
  StoppingInput in;
  in.order_time = ResolveExecuteTime(run, std::nullopt, "stopping");
  in.length = length;
  in.approach_speed = approach_speed;
  StoppingCharacteristics c;
  ComputeStopping(run, in, &c);
  const std::optional<double> L = length;
  *text += Line("time to stop", c.time_to_stop, "s") + Line("head reach", c.head_reach, "m", 1.0, L) +
           Line("track reach", c.track_reach, "m", 1.0, L) +
           Line("lateral deviation", c.lateral_deviation, "m", 1.0, L) + Criteria(c.imo);
  for (const auto& n : c.notes) *text += "  note: " + n + "\n";
  return c;
}

void AnalyseTurning(const Trajectory& run, const ManoeuvreSpec& spec, double length, double approach_speed,
                    std::string* text, ManoeuvreCharacteristics* out) {
  TurningInput in;
  in.side = spec.side;
  in.length = length;
  in.approach_speed = approach_speed;
  in.rudder_deg = spec.rudder_deg;
  TurningCharacteristics c;
  ComputeTurning(run, in, TurningOptions(), &c);
  const std::optional<double> L = length;
  *text += Line("advance", c.advance, "m", 1.0, L) + Line("transfer", c.transfer, "m", 1.0, L) +
           Line("tactical diameter", c.tactical_diameter, "m", 1.0, L) + Line("T90", c.t90, "s") +
           Line("T180", c.t180, "s") + Line("steady turning diameter", c.steady_turning_diameter, "m", 1.0, L) +
           Line("steady speed ratio", c.steady_speed_ratio, "") +
           Line("steady drift angle", c.steady_drift, "deg", kRadToDeg) +
           Line("max advance", c.max_advance, "m", 1.0, L) + Line("max transfer", c.max_transfer, "m", 1.0, L) +
           Criteria(c.imo);
  for (const auto& n : c.notes) *text += "  note: " + n + "\n";
  out->turning = std::move(c);
}

void AnalyseZigzag(const Trajectory& run, const ManoeuvreSpec& spec, double length, double approach_speed,
                   std::string* text, ManoeuvreCharacteristics* out) {
  ZigzagInput in;
  in.side = spec.side;
  in.rudder_deg = spec.rudder_deg;
  in.check_heading_deg = spec.check_deg;
  in.length = length;
  in.approach_speed = approach_speed;
  ZigzagCharacteristics c;
  ComputeZigzag(run, in, ZigzagOptions(), &c);
  for (std::size_t k = 0; k < c.overshoots.size(); ++k) {
    const std::string label = "overshoot " + std::to_string(k + 1);
    *text += Line(label.c_str(), c.overshoots[k], "deg", kRadToDeg);
  }
  for (std::size_t k = 1; k < c.execute_times.size(); ++k) {
    const std::string label = "execute " + std::to_string(k + 1) + " time";
    *text += Line(label.c_str(), c.execute_times[k], "s");
  }
  *text += Line("initial turning time", c.initial_turning_time, "s") + Line("period", c.period, "s") +
           Line("initial turning distance", c.initial_turning_distance, "m", 1.0, std::optional<double>(length)) +
           Criteria(c.imo);
  for (const auto& n : c.notes) *text += "  note: " + n + "\n";
  out->zigzag = std::move(c);
}

void AnalysePullOut(const Trajectory& run, const ManoeuvreSpec& spec, double, double, std::string* text,
                    ManoeuvreCharacteristics* out) {
  PullOutInput in;
  in.release_time = ReleaseTime(run, spec);
  PullOutCharacteristics c;
  ComputePullOut(run, in, PullOutOptions(), &c);
  *text += Line("release time", c.release_time, "s") +
           Line("yaw rate at release", c.initial_yaw_rate, "deg/s", kRadToDeg) +
           Line("residual yaw rate", c.residual_yaw_rate, "deg/s", kRadToDeg) +
           Line("decay time constant", c.time_constant, "s");
  for (const auto& n : c.notes) *text += "  note: " + n + "\n";
  out->pull_out = std::move(c);
}

void AnalyseSpiral(const Trajectory& run, const ManoeuvreSpec& spec, double length, double approach_speed,
                   std::string* text, ManoeuvreCharacteristics* out) {
  out->spiral = SpiralCharacteristicsOf(run, spec, length, approach_speed, text);
}

void AnalyseStopping(const Trajectory& run, const ManoeuvreSpec&, double length, double approach_speed,
                     std::string* text, ManoeuvreCharacteristics* out) {
  out->stopping = StoppingCharacteristicsOf(run, length, approach_speed, text);
}

void AnalyseRudderTable(const Trajectory& run, const ManoeuvreSpec&, double, double, std::string* text,
                        ManoeuvreCharacteristics* out) {
  RudderTableCharacteristics table;
  table.duration = run.t.back() - run.t.front();
  if (run.Has(Channel::kPsi)) table.final_heading_change = run[Channel::kPsi].back() - run[Channel::kPsi].front();
  *text += "  rudder table: no standard characteristics; see the run CSV\n";
  out->rudder_table = table;
}

// The analysis of each kind of characteristics; a manoeuvre's row names its kind (ManoeuvreTraits).
struct Analysis {
  CharacteristicsKind kind;
  void (*compute)(const Trajectory& run, const ManoeuvreSpec& spec, double length, double approach_speed,
                  std::string* text, ManoeuvreCharacteristics* out);
};
constexpr Analysis kAnalyses[] = {
    {CharacteristicsKind::kTurning, AnalyseTurning},   {CharacteristicsKind::kZigzag, AnalyseZigzag},
    {CharacteristicsKind::kPullOut, AnalysePullOut},   {CharacteristicsKind::kSpiral, AnalyseSpiral},
    {CharacteristicsKind::kStopping, AnalyseStopping}, {CharacteristicsKind::kRudderTable, AnalyseRudderTable}};

}  // namespace

ManoeuvreCharacteristics ComputeCharacteristics(const Trajectory& run, const ManoeuvreSpec& spec, double length,
                                                double approach_speed, std::string* text) {
  text->clear();
  ManoeuvreCharacteristics out;
  const CharacteristicsKind kind = TraitsOf(spec.type).characteristics;
  for (const Analysis& a : kAnalyses) {
    if (a.kind != kind) continue;
    a.compute(run, spec, length, approach_speed, text, &out);
    return out;
  }
  out.rudder_table = RudderTableCharacteristics();
  return out;
}

bool IsValidForCharacteristics(const SimulationConfig& simulation, std::string* why) {
  if (!simulation.store) {
    *why = "store: the simulation must store its samples (the characteristics are computed from them)";
    return false;
  }
  return simulation.IsValid(why);
}

}  // namespace shipfit
