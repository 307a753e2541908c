#include "shipfit/manoeuvres/manoeuvre.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

namespace {

[[noreturn]] void Bad(const std::string& text, const std::string& why) {
  throw InputError("manoeuvre '" + text + "': " + why +
                   " (expected turn:ANGLE, zigzag:ANGLE/CHECK, pullout:ANGLE, spiral[:MAX/HOLD_S], "
                   "stop:N_RPS/RAMP_S or rudder:FILE.csv)");
}

double Number(const std::string& text, const std::string& field, const char* what) {
  double v = 0.0;
  // Decimal only (core/text.h), as the data files: "turn:0x10" is refused, not read as 16.
  if (!ParseDecimal(field, &v)) Bad(text, std::string(what) + " '" + field + "' is not a decimal number");
  return v;
}

}  // namespace

const std::vector<ManoeuvreTraits>& ManoeuvreTypes() {
  using F = ManoeuvreForm;
  using S = ManoeuvreSpec;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const ManoeuvreParameter rudder35{"rudder [deg]", 1.0f, 40.0f, 10.0f, "%.1f", 35.0, &F::rudder_deg, &S::rudder_deg};
  const ManoeuvreParameter rudder10{"rudder [deg]", 1.0f, 40.0f, 10.0f, "%.1f", 10.0, &F::rudder_deg, &S::rudder_deg};
  const ManoeuvreParameter check{"check [deg]", 1.0f, 40.0f, 10.0f, "%.1f", 10.0, &F::check_deg, &S::check_deg};
  const ManoeuvreParameter largest{"largest [deg]", 5.0f, 40.0f, 1.0f, "%.0f", 25.0, &F::spiral_max_deg,
                                   &S::spiral_max_deg};
  const ManoeuvreParameter hold{"hold [s]", 100.0f, 1200.0f, 1.0f, "%.0f", 600.0, &F::spiral_hold_s, &S::spiral_hold_s};
  const ManoeuvreParameter rps{"ordered n [rps]", -30.0f, 30.0f, 10.0f, "%.1f", -8.0, &F::stop_rps,
                               &S::stop_revolutions};
  const ManoeuvreParameter ramp{"ramp [s]", 0.0f, 60.0f, 1.0f, "%.0f", 5.0, &F::stop_ramp_s, &S::stop_ramp_s};
  using K = CharacteristicsKind;
  using G = ManoeuvreFigure;
  // type, display name, grammar, has characteristics, analysis, default metrics, parameters, sided,
  // file hint, reset above, closed loop, names the trial, figure.
  static const std::vector<ManoeuvreTraits> table = {
      {ManoeuvreType::kTurn, "turning circle", "turn:ANGLE", true, K::kTurning,
       {"advance_m", "transfer_m", "t90_s", "t180_s", "tactical_diameter_m"}, {rudder35}, true, nullptr, kNever,
       false, true, G::kTrack},
      {ManoeuvreType::kZigzag, "zigzag", "zigzag:ANGLE/CHECK", true, K::kZigzag,
       {"overshoots_deg_1", "overshoots_deg_2", "initial_turning_time_s", "period_s"}, {rudder10, check}, true,
       nullptr, 20.0, true, true, G::kZigzag},
      {ManoeuvreType::kPullout, "pull-out", "pullout:ANGLE", true, K::kPullOut,
       {"residual_yaw_rate_degps", "time_constant_s"}, {rudder35}, true, nullptr, kNever, false, true, G::kNone},
      {ManoeuvreType::kSpiral, "direct spiral", "spiral[:MAX/HOLD_S]", false, K::kSpiral, {}, {largest, hold}, false,
       nullptr, kNever, false, true, G::kNone},
      {ManoeuvreType::kRudderTable, "rudder table", "rudder:FILE.csv", false, K::kRudderTable, {}, {}, false,
       "rudder table CSV (t_s,delta_deg)", kNever, false, false, G::kNone},
      {ManoeuvreType::kStop, "stopping (crash stop)", "stop:N_RPS/RAMP_S", true, K::kStopping,
       {"head_reach_m", "track_reach_m", "lateral_deviation_m", "time_to_stop_s"}, {rps, ramp}, false, nullptr,
       kNever, false, true, G::kNone},
  };
  return table;
}

const ManoeuvreTraits& TraitsOf(ManoeuvreType type) {
  for (const ManoeuvreTraits& t : ManoeuvreTypes()) {
    if (t.type == type) return t;
  }
  return ManoeuvreTypes().front();
}

std::string ManoeuvreForm::Spec() const {
  const ManoeuvreTraits& row = TraitsOf(type);
  std::string text = EnumToString(kManoeuvreTypeTable, type);
  if (row.file_hint != nullptr) return text + ":" + table_file;
  for (std::size_t i = 0; i < row.parameters.size(); ++i) {
    double v = this->*row.parameters[i].value;
    if (i == 0 && row.sided && side < 0) v = -v;
    text += (i == 0 ? ":" : "/") + FormatDouble(v);
  }
  return text;
}

ManoeuvreForm ManoeuvreForm::FromSpec(const ManoeuvreSpec& spec) {
  ManoeuvreForm form;
  form.type = spec.type;
  form.side = spec.side >= 0 ? 1 : -1;
  const ManoeuvreTraits& row = TraitsOf(spec.type);
  for (const ManoeuvreParameter& p : row.parameters) form.*p.value = spec.*p.parsed;
  if (row.file_hint != nullptr) form.table_file = spec.table_file;
  return form;
}

void ManoeuvreForm::Choose(ManoeuvreType chosen) {
  type = chosen;
  const ManoeuvreTraits& row = TraitsOf(chosen);
  if (row.parameters.empty() || !(this->*row.parameters.front().value > row.reset_above)) return;
  for (const ManoeuvreParameter& p : row.parameters) this->*p.value = p.default_value;
}

ManoeuvreSpec ManoeuvreSpec::Parse(const std::string& text) {
  ManoeuvreSpec spec;
  spec.text = text;
  const auto colon = text.find(':');
  const std::string kind = Trim(text.substr(0, colon));
  const std::string arg = colon == std::string::npos ? "" : Trim(text.substr(colon + 1));
  if (!EnumFromString(kManoeuvreTypeTable, kind, &spec.type)) Bad(text, "unknown manoeuvre '" + kind + "'");
  switch (spec.type) {
    case ManoeuvreType::kTurn:
    case ManoeuvreType::kPullout: {
      if (arg.empty()) Bad(text, "the rudder angle is missing");
      const double angle = Number(text, arg, "rudder angle");
      if (angle == 0.0 || std::abs(angle) > 90.0) Bad(text, "the rudder angle must be non-zero and at most 90 deg");
      spec.rudder_deg = std::abs(angle);
      spec.side = angle > 0 ? 1 : -1;
      break;
    }
    case ManoeuvreType::kZigzag: {
      const auto parts = Split(arg, '/');
      if (parts.size() != 2) Bad(text, "a zigzag is given as ANGLE/CHECK, e.g. zigzag:10/10");
      const double angle = Number(text, parts[0], "rudder angle");
      const double check = Number(text, parts[1], "check heading");
      if (angle == 0.0 || std::abs(angle) > 90.0) Bad(text, "the rudder angle must be non-zero and at most 90 deg");
      if (!(check > 0.0) || check >= 180.0) Bad(text, "the check heading must lie in (0, 180) deg");
      spec.rudder_deg = std::abs(angle);
      spec.check_deg = check;
      spec.side = angle > 0 ? 1 : -1;
      break;
    }
    case ManoeuvreType::kSpiral: {
      if (!arg.empty()) {
        const auto parts = Split(arg, '/');
        if (parts.size() != 2) Bad(text, "a spiral is given as spiral or spiral:MAX/HOLD_S");
        spec.spiral_max_deg = Number(text, parts[0], "largest rudder angle");
        spec.spiral_hold_s = Number(text, parts[1], "hold time");
        if (!(spec.spiral_max_deg > 0.0) || spec.spiral_max_deg > 90.0) Bad(text, "MAX must lie in (0, 90] deg");
        if (!(spec.spiral_hold_s > 0.0)) Bad(text, "the hold time must be positive");
      }
      // Dieudonne: starboard to port and back, finer steps near midship.
      const double fractions[] = {1.0, 0.8, 0.6, 0.4, 0.2, 0.12, 0.04, 0.0, -0.04, -0.12, -0.2, -0.4, -0.6, -0.8, -1.0};
      for (double f : fractions) spec.spiral_steps_deg.push_back(f * spec.spiral_max_deg);
      for (int i = 13; i >= 0; --i) spec.spiral_steps_deg.push_back(fractions[i] * spec.spiral_max_deg);
      spec.rudder_deg = spec.spiral_max_deg;
      break;
    }
    case ManoeuvreType::kStop: {
      const auto parts = Split(arg, '/');
      if (parts.size() != 2) Bad(text, "a stopping manoeuvre is given as N_RPS/RAMP_S, e.g. stop:-8/5");
      spec.stop_revolutions = Number(text, parts[0], "ordered revolutions");
      spec.stop_ramp_s = Number(text, parts[1], "ramp time");
      if (!(std::abs(spec.stop_revolutions) <= 1000.0)) Bad(text, "the ordered revolutions must lie in [-1000, 1000] rps");
      if (!(spec.stop_ramp_s >= 0.0) || spec.stop_ramp_s > 3600.0) Bad(text, "the ramp time must lie in [0, 3600] s");
      spec.rudder_deg = 0.0;
      spec.side = 1;
      break;
    }
    case ManoeuvreType::kRudderTable: {
      if (arg.empty()) Bad(text, "the rudder table file is missing");
      spec.table_file = arg;
      const Trajectory table = ReadTrajectoryCsv(arg);
      if (!table.Has(Channel::kDelta)) throw InputError(arg + ": a rudder table needs the columns t_s,delta_deg");
      spec.table_t = table.t;
      spec.table_inputs.t = table.t;
      spec.table_inputs.extra = table.extra;
      for (double d : table[Channel::kDelta]) spec.table_delta_deg.push_back(d * 180.0 / 3.14159265358979323846);
      if (spec.table_t.front() < 0.0) throw InputError(arg + ": the rudder table must start at t >= 0");
      const double first = spec.table_delta_deg.front();
      spec.side = first > 0 ? 1 : (first < 0 ? -1 : 1);
      for (double d : spec.table_delta_deg) {
        if (d != 0.0) {
          spec.side = d > 0 ? 1 : -1;
          break;
        }
      }
      break;
    }
  }
  return spec;
}

std::string ManoeuvreSpec::Describe() const {
  char buf[160];
  const char* side_name = side > 0 ? "starboard" : "port";
  switch (type) {
    case ManoeuvreType::kTurn:
      std::snprintf(buf, sizeof(buf), "turning circle, %g deg rudder to %s", rudder_deg, side_name);
      break;
    case ManoeuvreType::kZigzag:
      std::snprintf(buf, sizeof(buf), "%g/%g zigzag, first execute to %s", rudder_deg, check_deg, side_name);
      break;
    case ManoeuvreType::kPullout:
      std::snprintf(buf, sizeof(buf), "pull-out from a %g deg turn to %s", rudder_deg, side_name);
      break;
    case ManoeuvreType::kSpiral:
      std::snprintf(buf, sizeof(buf), "direct spiral, +-%g deg, %g s per step", spiral_max_deg, spiral_hold_s);
      break;
    case ManoeuvreType::kRudderTable:
      std::snprintf(buf, sizeof(buf), "rudder table %s", table_file.c_str());
      break;
    case ManoeuvreType::kStop:
      std::snprintf(buf, sizeof(buf), "stopping: propeller to %g rps in %g s, rudder amidships", stop_revolutions,
                    stop_ramp_s);
      break;
  }
  return buf;
}

}  // namespace shipfit
