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

const double* FindMetric(const std::map<std::string, double>& metrics, const std::string& name) {
  const auto it = metrics.find(name);
  return it != metrics.end() ? &it->second : nullptr;
}

}  // namespace shipfit::tools
