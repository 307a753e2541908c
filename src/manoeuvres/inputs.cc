#include "shipfit/manoeuvres/inputs.h"

#include <cmath>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

InputChannel InputChannel::Constant(double value, const std::string& source) {
  InputChannel c;
  c.given = true;
  c.constant = value;
  c.source = source;
  return c;
}

double InputChannel::At(double time) const {
  if (!given) return 0.0;
  if (t.empty()) return constant;
  return InterpolateLinear(t, values, time);
}

const std::vector<InputColumnInfo>& InputColumns() {
  static const std::vector<InputColumnInfo> table = {
      {"n_rps", 1.0, false},
      {"wind_true_mps", 1.0, false},
      {"wind_true_dir_deg", kPi / 180.0, true},
      {"current_mps", 1.0, false},
      {"current_dir_deg", kPi / 180.0, true},
  };
  return table;
}

void InputSchedule::AddRecorded(const Trajectory& record, const std::string& file) {
  InputChannel* targets[] = {&n, &wind_speed, &wind_from, &current_speed, &current_to};
  const auto& columns = InputColumns();
  for (std::size_t k = 0; k < columns.size(); ++k) {
    InputChannel* target = targets[k];
    if (target->given || (k == 0 && self_propelled)) continue;
    for (const ExtraColumn& column : record.extra) {
      if (column.name != columns[k].column) continue;
      InputChannel c;
      c.source = column.name + " of " + file;
      for (std::size_t i = 0; i < column.values.size() && i < record.t.size(); ++i) {
        if (!std::isfinite(column.values[i])) continue;  // an empty cell: missing at this sample
        double value = column.values[i] * columns[k].to_si;
        if (columns[k].direction && !c.values.empty()) {
          value -= 2.0 * kPi * std::round((value - c.values.back()) / (2.0 * kPi));  // unwrap
        }
        c.t.push_back(record.t[i]);
        c.values.push_back(value);
      }
      if (c.t.empty()) continue;
      c.given = true;
      *target = c;
    }
  }
}

bool InputSchedule::AnyGiven() const {
  return n.given || self_propelled || wind_speed.given || current_speed.given;
}

void InputSchedule::Prepare(const Model& model, double approach_speed, std::vector<std::string>* notes) {
  if (wind_speed.given != wind_from.given) {
    throw InputError(std::string("the wind needs both its speed and its direction (") +
                     (wind_speed.given ? "wind_true_dir_deg" : "wind_true_mps") + " is missing)");
  }
  if (current_speed.given != current_to.given) {
    throw InputError(std::string("the current needs both its speed and its direction (") +
                     (current_speed.given ? "current_dir_deg" : "current_mps") + " is missing)");
  }
  if (self_propelled) {
    if (!model.NeedsRevolutions()) {
      throw InputError("--rpm self-propelled: this model (" + std::string(model.family().name) +
                       ") has no propeller");
    }
    const auto n_sp = model.SelfPropulsionRevolutions(approach_speed);
    if (!n_sp) {
      throw InputError("no propeller revolutions in (0, 1000] rps balance the resistance at " +
                       FormatDouble(approach_speed) + " m/s (check R0, tP, wP0 and K_T)");
    }
    n = InputChannel::Constant(*n_sp, "self-propelled");
  }
  if (model.NeedsRevolutions() && !n.given) {
    throw InputError(model.description() + " needs the propeller revolutions: give --rpm N [rps], "
                     "--rpm self-propelled, or an n_rps column");
  }
  if (n.given) {
    // The family says which revolutions it takes (the Abkowitz family n > 0, the MMG standard
    // method n >= 0, the harbour family any sign); the message says where.
    const std::vector<double> values = n.recorded() ? n.values : std::vector<double>{n.constant};
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string problem = model.RevolutionsProblem(values[i]);
      if (!problem.empty()) {
        throw InputError(problem + " (" + (n.source.empty() ? "n" : n.source) + ": " + FormatDouble(values[i]) +
                         " rps" + (n.recorded() ? " at t = " + FormatDouble(n.t[i]) + " s" : "") + ")");
      }
    }
  }
  if (!std::isfinite(wind_speed.constant) || wind_speed.constant < 0) throw InputError("the wind speed must not be negative");
  if (!std::isfinite(current_speed.constant) || current_speed.constant < 0) {
    throw InputError("the current speed must not be negative");
  }
  if (notes != nullptr) {
    if (n.given && !model.NeedsRevolutions() && model.ReferenceSpeed(n.At(0.0)) == model.design_speed()) {
      notes->push_back("the propeller revolutions are not used by this model (an Abkowitz set uses them only "
                       "with the particular n0)");
    }
    if (wind_speed.given && !model.UsesWind()) {
      notes->push_back("the wind input is not used: the set has no wind coefficient (wind_cx, wind_cy, wind_cn)");
    }
  }
}

void InputSchedule::SetRevolutions(double value, const std::string& option) {
  if (!(std::abs(value) <= 1000) || !std::isfinite(value)) {
    throw InputError(option + " '" + FormatDouble(value) +
                     "': expected revolutions per second in [-1000, 1000] (negative: astern) or self-propelled");
  }
  n = InputChannel::Constant(value, option);
  self_propelled = false;
}

void InputSchedule::SetRevolutions(const std::string& text, const std::string& option) {
  if (text == "self-propelled") {
    SetSelfPropelled();
    return;
  }
  double value = 0.0;
  if (!ParseDecimal(text, &value)) {
    throw InputError(option + " '" + text +
                     "': expected revolutions per second in [-1000, 1000] (negative: astern) or self-propelled");
  }
  SetRevolutions(value, option);
}

namespace {

void SetSpeedDirection(double speed, double deg, const std::string& option, InputChannel* speed_channel,
                       InputChannel* direction_channel) {
  if (!(speed >= 0 && speed <= 200) || !(std::abs(deg) <= 3600)) {
    throw InputError(option + " " + FormatDouble(speed) + "@" + FormatDouble(deg) +
                     ": the speed must be in [0, 200] m/s and the direction in degrees");
  }
  *speed_channel = InputChannel::Constant(speed, option);
  *direction_channel = InputChannel::Constant(DegToRad(deg), option);
}

}  // namespace

void InputSchedule::SetWind(double speed, double from_deg, const std::string& option) {
  SetSpeedDirection(speed, from_deg, option, &wind_speed, &wind_from);
}

void InputSchedule::SetCurrent(double speed, double towards_deg, const std::string& option) {
  SetSpeedDirection(speed, towards_deg, option, &current_speed, &current_to);
}

std::string InputSchedule::DescribeRevolutions(double n_used) const {
  if (!n.given && !self_propelled) return "none";
  std::string out = "n = " + FormatDouble(std::round(n_used * 1e4) / 1e4) + " rps";
  if (self_propelled) out += " (self-propelled)";
  else if (n.recorded()) out += " at t = 0 (" + n.source + ")";
  return out;
}

InputSample InputSchedule::At(double time) const {
  InputSample s;
  s.n = n.At(time);
  s.wind_speed = wind_speed.At(time);
  s.wind_from = wind_from.At(time);
  s.current_speed = current_speed.At(time);
  s.current_to = current_to.At(time);
  return s;
}

}  // namespace shipfit
