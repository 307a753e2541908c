#include "commands/metric_names.h"

#include <algorithm>

#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit::tools {

std::vector<std::string> ParseNameList(const std::string& text, const std::string& option) {
  std::vector<std::string> names;
  if (Trim(text).empty()) return names;
  for (const std::string& part : Split(text, ',')) {
    const std::string name = Trim(part);
    if (name.empty()) throw InputError(option + " '" + text + "': empty name in the list");
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> DefaultValidationMetrics(const ManoeuvreSpec& spec) {
  switch (spec.type) {
    case ManoeuvreType::kTurn:
      return {"advance_m", "transfer_m", "t90_s", "t180_s", "tactical_diameter_m"};
    case ManoeuvreType::kZigzag:
      return {"overshoots_deg_1", "overshoots_deg_2", "initial_turning_time_s", "period_s"};
    case ManoeuvreType::kPullout:
      return {"residual_yaw_rate_degps", "time_constant_s"};
    case ManoeuvreType::kSpiral:
    case ManoeuvreType::kRudderTable:
      break;
  }
  return {};
}

const double* FindMetric(const std::map<std::string, double>& metrics, const std::string& name) {
  const auto it = metrics.find(name);
  return it != metrics.end() ? &it->second : nullptr;
}

}  // namespace shipfit::tools
