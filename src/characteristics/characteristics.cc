#include "shipfit/characteristics/characteristics.h"

#include "report_helpers.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit {

namespace {

using C = ManoeuvreCharacteristics;
using Value = std::optional<double>;
using List = std::optional<std::vector<double>>;

const std::vector<CriterionCheck> kNoCriteria;
const std::vector<std::string> kNoNotes;

constexpr MetricDefinition S(const char* name, const char* unit, Value (*value)(const C&)) {
  return {name, unit, value, nullptr};
}
constexpr MetricDefinition L(const char* name, const char* unit, List (*values)(const C&)) {
  return {name, unit, nullptr, values};
}

// The same arithmetic as the JSON encoders (report_helpers.h): value * scale, value / divisor.
Value Scaled(const Value& v, double scale) { return v ? Value(*v * scale) : std::nullopt; }
Value Ratio(const Value& v, double divisor) { return v ? Value(*v / divisor) : std::nullopt; }
List Pair(const Value& a, const Value& b, double scale = 1.0) {
  return a ? List(std::vector<double>{*a * scale, *b * scale}) : std::nullopt;
}

// Rows in the key order of ToJson(const TurningCharacteristics&).
std::vector<MetricDefinition> TurningTable() {
  return {
      S("rudder_deg", "deg", [](const C& c) -> Value { return c.turning->rudder_deg; }),
      S("length_m", "m", [](const C& c) -> Value { return c.turning->length; }),
      S("approach_speed_mps", "m/s", [](const C& c) -> Value { return c.turning->approach_speed; }),
      S("execute_time_s", "s", [](const C& c) -> Value { return c.turning->frame.execute_time; }),
      S("psi0_deg", "deg", [](const C& c) -> Value { return RadToDeg(c.turning->frame.psi0); }),
      S("approach_window_s", "s", [](const C& c) -> Value { return c.turning->frame.approach_window_used; }),
      S("advance_m", "m", [](const C& c) { return c.turning->advance; }),
      S("transfer_m", "m", [](const C& c) { return c.turning->transfer; }),
      S("tactical_diameter_m", "m", [](const C& c) { return c.turning->tactical_diameter; }),
      S("t90_s", "s", [](const C& c) { return c.turning->t90; }),
      S("t180_s", "s", [](const C& c) { return c.turning->t180; }),
      S("steady_turning_diameter_m", "m", [](const C& c) { return c.turning->steady_turning_diameter; }),
      S("steady_turning_diameter_fit_m", "m", [](const C& c) { return c.turning->steady_turning_diameter_fit; }),
      S("steady_speed_ratio", "", [](const C& c) { return c.turning->steady_speed_ratio; }),
      S("steady_drift_deg", "deg", [](const C& c) { return Scaled(c.turning->steady_drift, kRadToDeg); }),
      S("max_advance_m", "m", [](const C& c) { return c.turning->max_advance; }),
      S("max_transfer_m", "m", [](const C& c) { return c.turning->max_transfer; }),
      S("advance_L", "L", [](const C& c) { return Ratio(c.turning->advance, c.turning->length); }),
      S("transfer_L", "L", [](const C& c) { return Ratio(c.turning->transfer, c.turning->length); }),
      S("tactical_diameter_L", "L", [](const C& c) { return Ratio(c.turning->tactical_diameter, c.turning->length); }),
      S("steady_turning_diameter_L", "L",
        [](const C& c) { return Ratio(c.turning->steady_turning_diameter, c.turning->length); }),
      S("steady_turning_diameter_fit_L", "L",
        [](const C& c) { return Ratio(c.turning->steady_turning_diameter_fit, c.turning->length); }),
      S("max_advance_L", "L", [](const C& c) { return Ratio(c.turning->max_advance, c.turning->length); }),
      S("max_transfer_L", "L", [](const C& c) { return Ratio(c.turning->max_transfer, c.turning->length); }),
      S("speed_loss_percent", "%",
        [](const C& c) -> Value {
          const Value& ratio = c.turning->steady_speed_ratio;
          return ratio ? Value(100.0 * (1.0 - *ratio)) : std::nullopt;
        }),
      S("initial_speed_mps", "m/s", [](const C& c) -> Value { return c.turning->initial_speed; }),
      S("steady_speed_mps", "m/s", [](const C& c) { return c.turning->steady_speed; }),
      S("steady_yaw_rate_degps", "deg/s", [](const C& c) { return Scaled(c.turning->steady_yaw_rate, kRadToDeg); }),
      S("steady_yaw_rate_variation", "", [](const C& c) { return c.turning->steady_yaw_rate_variation; }),
      L("steady_window_s", "s",
        [](const C& c) { return Pair(c.turning->steady_window_start, c.turning->steady_window_end); }),
      L("steady_window_deg", "deg",
        [](const C& c) {
          return Pair(c.turning->steady_window_start_heading, c.turning->steady_window_end_heading, kRadToDeg);
        }),
  };
}

// Rows in the key order of ToJson(const ZigzagCharacteristics&).
std::vector<MetricDefinition> ZigzagTable() {
  return {
      S("rudder_deg", "deg", [](const C& c) -> Value { return c.zigzag->rudder_deg; }),
      S("check_heading_deg", "deg", [](const C& c) -> Value { return c.zigzag->check_heading_deg; }),
      S("length_m", "m", [](const C& c) -> Value { return c.zigzag->length; }),
      S("approach_speed_mps", "m/s", [](const C& c) -> Value { return c.zigzag->approach_speed; }),
      S("execute_time_s", "s", [](const C& c) -> Value { return c.zigzag->frame.execute_time; }),
      S("psi0_deg", "deg", [](const C& c) -> Value { return RadToDeg(c.zigzag->frame.psi0); }),
      S("approach_window_s", "s", [](const C& c) -> Value { return c.zigzag->frame.approach_window_used; }),
      L("overshoots_deg", "deg",
        [](const C& c) -> List {
          std::vector<double> deg;
          for (double a : c.zigzag->overshoots) deg.push_back(RadToDeg(a));
          return deg;
        }),
      L("overshoot_times_s", "s", [](const C& c) -> List { return c.zigzag->overshoot_times; }),
      L("execute_times_s", "s", [](const C& c) -> List { return c.zigzag->execute_times; }),
      S("time_to_first_execute_s", "s", [](const C& c) { return c.zigzag->initial_turning_time; }),
      S("period_s", "s", [](const C& c) { return c.zigzag->period; }),
      S("period2_s", "s", [](const C& c) { return c.zigzag->period2; }),
      L("time_to_check_yaw_s", "s", [](const C& c) -> List { return c.zigzag->time_to_check_yaw; }),
      S("initial_turning_time_s", "s", [](const C& c) { return c.zigzag->initial_turning_time; }),
      S("initial_turning_distance_m", "m", [](const C& c) { return c.zigzag->initial_turning_distance; }),
      S("initial_turning_distance_L", "L",
        [](const C& c) { return Ratio(c.zigzag->initial_turning_distance, c.zigzag->length); }),
      S("initial_turning_advance_m", "m", [](const C& c) { return c.zigzag->initial_turning_advance; }),
      S("initial_turning_heading_time_s", "s", [](const C& c) { return c.zigzag->initial_turning_heading_time; }),
  };
}

// Rows in the key order of ToJson(const PullOutCharacteristics&).
std::vector<MetricDefinition> PullOutTable() {
  return {
      S("release_time_s", "s", [](const C& c) -> Value { return c.pull_out->release_time; }),
      S("initial_yaw_rate_degps", "deg/s", [](const C& c) -> Value { return RadToDeg(c.pull_out->initial_yaw_rate); }),
      S("residual_yaw_rate_degps", "deg/s", [](const C& c) { return Scaled(c.pull_out->residual_yaw_rate, kRadToDeg); }),
      S("residual_yaw_rate_std_degps", "deg/s",
        [](const C& c) { return Scaled(c.pull_out->residual_yaw_rate_std, kRadToDeg); }),
      S("residual_ratio", "", [](const C& c) { return c.pull_out->residual_ratio; }),
      S("time_constant_s", "s", [](const C& c) { return c.pull_out->time_constant; }),
      L("fit_window_s", "s", [](const C& c) { return Pair(c.pull_out->fit_start, c.pull_out->fit_end); }),
      S("fit_points", "", [](const C& c) -> Value { return static_cast<double>(c.pull_out->fit_points); }),
      S("fit_r_squared", "", [](const C& c) { return c.pull_out->fit_r_squared; }),
  };
}

// Rows in the key order of ToJson(const StoppingCharacteristics&).
std::vector<MetricDefinition> StoppingTable() {
  return {
      S("length_m", "m", [](const C& c) -> Value { return c.stopping->length; }),
      S("approach_speed_mps", "m/s", [](const C& c) -> Value { return c.stopping->approach_speed; }),
      S("order_time_s", "s", [](const C& c) -> Value { return c.stopping->order_time; }),
      S("psi0_deg", "deg", [](const C& c) -> Value { return RadToDeg(c.stopping->psi0); }),
      S("time_to_stop_s", "s", [](const C& c) { return c.stopping->time_to_stop; }),
      S("head_reach_m", "m", [](const C& c) { return c.stopping->head_reach; }),
      S("track_reach_m", "m", [](const C& c) { return c.stopping->track_reach; }),
      S("lateral_deviation_m", "m", [](const C& c) { return c.stopping->lateral_deviation; }),
      S("heading_change_deg", "deg", [](const C& c) { return Scaled(c.stopping->heading_change, kRadToDeg); }),
      S("head_reach_L", "L", [](const C& c) { return Ratio(c.stopping->head_reach, c.stopping->length); }),
      S("track_reach_L", "L", [](const C& c) { return Ratio(c.stopping->track_reach, c.stopping->length); }),
      S("lateral_deviation_L", "L", [](const C& c) { return Ratio(c.stopping->lateral_deviation, c.stopping->length); }),
  };
}

std::vector<MetricDefinition> SpiralTable() {
  return {
      S("hold_s", "s", [](const C& c) -> Value { return c.spiral->hold_s; }),
      S("loop_width_deg", "deg",
        [](const C& c) { return c.spiral->complete ? Value(c.spiral->loop_width_deg) : std::nullopt; }),
      S("loop_height_r_prime", "",
        [](const C& c) { return c.spiral->complete ? Value(c.spiral->loop_height_r_prime) : std::nullopt; }),
  };
}

std::vector<MetricDefinition> RudderTableTable() {
  return {
      S("duration_s", "s", [](const C& c) -> Value { return c.rudder_table->duration; }),
      S("final_heading_change_deg", "deg",
        [](const C& c) { return Scaled(c.rudder_table->final_heading_change, kRadToDeg); }),
  };
}

// "key_N" -> "key" when N is a positive integer, else "".
std::string ListName(const std::string& name) {
  const std::size_t underscore = name.rfind('_');
  if (underscore == std::string::npos || underscore + 1 >= name.size() || name[underscore + 1] == '0') return "";
  for (std::size_t i = underscore + 1; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return "";
  }
  return name.substr(0, underscore);
}

}  // namespace

bool ManoeuvreCharacteristics::empty() const {
  return !turning && !zigzag && !pull_out && !spiral && !stopping && !rudder_table;
}

CharacteristicsKind ManoeuvreCharacteristics::kind() const {
  const int parts = turning.has_value() + zigzag.has_value() + pull_out.has_value() + spiral.has_value() +
                    stopping.has_value() + rudder_table.has_value();
  SHIPFIT_CHECK(parts == 1);
  if (turning) return CharacteristicsKind::kTurning;
  if (zigzag) return CharacteristicsKind::kZigzag;
  if (pull_out) return CharacteristicsKind::kPullOut;
  if (spiral) return CharacteristicsKind::kSpiral;
  if (stopping) return CharacteristicsKind::kStopping;
  return CharacteristicsKind::kRudderTable;
}

bool ManoeuvreCharacteristics::has_imo() const { return turning || zigzag || stopping; }

const std::vector<CriterionCheck>& ManoeuvreCharacteristics::imo() const {
  if (turning) return turning->imo;
  if (zigzag) return zigzag->imo;
  if (stopping) return stopping->imo;
  return kNoCriteria;
}

const CriterionCheck* ManoeuvreCharacteristics::FindCriterion(const std::string& key) const {
  for (const CriterionCheck& check : imo()) {
    if (check.key == key) return &check;
  }
  return nullptr;
}

const std::vector<std::string>& ManoeuvreCharacteristics::notes() const {
  if (turning) return turning->notes;
  if (zigzag) return zigzag->notes;
  if (pull_out) return pull_out->notes;
  if (stopping) return stopping->notes;
  return kNoNotes;
}

std::optional<double> ManoeuvreCharacteristics::approach_heading() const {
  if (turning) return turning->frame.psi0;
  if (zigzag) return zigzag->frame.psi0;
  if (stopping) return stopping->psi0;
  return std::nullopt;
}

std::optional<double> ManoeuvreCharacteristics::execute_time() const {
  if (turning) return turning->frame.execute_time;
  if (zigzag) return zigzag->frame.execute_time;
  return std::nullopt;
}

const std::vector<MetricDefinition>& MetricTable(CharacteristicsKind kind) {
  static const std::vector<MetricDefinition> turning = TurningTable(), zigzag = ZigzagTable(),
                                             pull_out = PullOutTable(), spiral = SpiralTable(),
                                             stopping = StoppingTable(), rudder_table = RudderTableTable();
  switch (kind) {
    case CharacteristicsKind::kTurning: return turning;
    case CharacteristicsKind::kZigzag: return zigzag;
    case CharacteristicsKind::kPullOut: return pull_out;
    case CharacteristicsKind::kSpiral: return spiral;
    case CharacteristicsKind::kStopping: return stopping;
    case CharacteristicsKind::kRudderTable: return rudder_table;
  }
  return rudder_table;
}

const char* KindPluralName(CharacteristicsKind kind) {
  switch (kind) {
    case CharacteristicsKind::kTurning: return "turning circles";
    case CharacteristicsKind::kZigzag: return "zigzags";
    case CharacteristicsKind::kPullOut: return "pull-outs";
    case CharacteristicsKind::kSpiral: return "spirals";
    case CharacteristicsKind::kStopping: return "stopping manoeuvres";
    case CharacteristicsKind::kRudderTable: return "rudder tables";
  }
  return "";
}

std::vector<MetricValue> Metrics(const ManoeuvreCharacteristics& c) {
  std::vector<MetricValue> out;
  if (c.empty()) return out;
  for (const MetricDefinition& row : MetricTable(c.kind())) {
    if (row.value != nullptr) {
      out.push_back({row.name, row.unit, row.value(c)});
      continue;
    }
    const List values = row.values(c);
    if (!values) {
      out.push_back({row.name, row.unit, std::nullopt});
      continue;
    }
    for (std::size_t i = 0; i < values->size(); ++i) {
      out.push_back({std::string(row.name) + "_" + std::to_string(i + 1), row.unit, (*values)[i]});
    }
  }
  return out;
}

std::map<std::string, double> NumericMetrics(const ManoeuvreCharacteristics& c) {
  std::map<std::string, double> out;
  for (const MetricValue& m : Metrics(c)) {
    if (m.value) out[m.name] = *m.value;
  }
  return out;
}

std::vector<std::string> ReportedMetricNames(const ManoeuvreCharacteristics& c) {
  std::vector<std::string> out;
  for (const MetricValue& m : Metrics(c)) {
    if (m.value) out.push_back(m.name);
  }
  return out;
}

std::vector<std::string> DefinedMetricNames(const ManoeuvreCharacteristics& c) {
  std::vector<std::string> out;
  for (const MetricValue& m : Metrics(c)) out.push_back(m.name);
  return out;
}

std::optional<double> FindMetric(const ManoeuvreCharacteristics& c, const std::string& name) {
  for (const MetricValue& m : Metrics(c)) {
    if (m.name == name) return m.value;
  }
  return std::nullopt;
}

bool KindDefinesMetric(CharacteristicsKind kind, const std::string& name) {
  const std::string list = ListName(name);
  for (const MetricDefinition& row : MetricTable(kind)) {
    if (name == row.name || (row.values != nullptr && list == row.name)) return true;
  }
  return false;
}

Json ToJson(const SpiralCharacteristics& s) {
  Json steps = Json::Array();
  for (const SpiralStep& step : s.steps) {
    steps.Push(Json::Object().Set("rudder_deg", step.rudder_deg).Set("r_degps", step.r_degps).Set("r_prime", step.r_prime));
  }
  Json j = Json::Object().Set("hold_s", s.hold_s).Set("steps", steps);
  if (s.complete) {
    j.Set("loop_width_deg", s.loop_width_deg).Set("loop_height_r_prime", s.loop_height_r_prime);
  } else {
    j.Set("note", "the record ends before the spiral is complete: no hysteresis loop");
  }
  return j;
}

Json ToJson(const RudderTableCharacteristics& t) {
  Json j = Json::Object();
  j.Set("duration_s", t.duration);
  if (t.final_heading_change) j.Set("final_heading_change_deg", RadToDeg(*t.final_heading_change));
  return j;
}

Json ToJson(const ManoeuvreCharacteristics& c) {
  if (c.empty()) return Json();
  switch (c.kind()) {
    case CharacteristicsKind::kTurning: return ToJson(*c.turning);
    case CharacteristicsKind::kZigzag: return ToJson(*c.zigzag);
    case CharacteristicsKind::kPullOut: return ToJson(*c.pull_out);
    case CharacteristicsKind::kSpiral: return ToJson(*c.spiral);
    case CharacteristicsKind::kStopping: return ToJson(*c.stopping);
    case CharacteristicsKind::kRudderTable: return ToJson(*c.rudder_table);
  }
  return Json::Object();
}

}  // namespace shipfit
