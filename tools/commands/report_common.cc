// Helpers of the report's sections (report_context.h).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "commands/metric_names.h"
#include "commands/report_context.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/analysis/sensitivity.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/text.h"

namespace shipfit::tools::report {

double JNum(const Json& j, const std::string& key) {
  const Json& v = j[key];
  return v.type() == Json::Type::kNumber ? v.AsNumber() : kNaN;
}

// "turn:35" -> "turn-35", "turn:-35" -> "turn-m35", "zigzag:10/10" -> "zigzag-10-10"; for ids.
std::string Slug(const std::string& text) {
  std::string s;
  for (char ch : text) {
    if (std::isalnum(static_cast<unsigned char>(ch))) s += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    else if (ch == '-') s += 'm';
    else if (!s.empty() && s.back() != '-') s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s.empty() ? "x" : s;
}

// A value with its unit for prose, e.g. "1029 m".
std::string WithUnit(double v, const std::string& unit, int significant) {
  if (unit == "deg" || unit == "\xC2\xB0") return Num(v, significant) + "\xC2\xB0";
  return Num(v, significant) + (unit.empty() ? "" : "\xC2\xA0" + Esc(unit));
}

double Metric(const ManoeuvreCharacteristics& characteristics, const std::string& name) {
  const std::optional<double> v = FindMetric(characteristics, name);
  return v ? *v : kNaN;
}

// The IMO criterion of a metric, if any: its limit from the characteristics' criteria.
std::optional<double> ImoLimit(const ManoeuvreCharacteristics& characteristics, const std::string& metric,
                               std::string* rule) {
  static const std::map<std::string, std::string> kCriterion = {{"advance_m", "advance"},
                                                                {"tactical_diameter_m", "tactical_diameter"},
                                                                {"overshoots_deg_1", "first_overshoot"},
                                                                {"overshoots_deg_2", "second_overshoot"},
                                                                {"initial_turning_distance_m", "initial_turning_distance"}};
  const auto it = kCriterion.find(metric);
  if (it == kCriterion.end()) return std::nullopt;
  const CriterionCheck* check = characteristics.FindCriterion(it->second);
  if (check == nullptr) return std::nullopt;
  if (rule != nullptr) *rule = check->rule;
  return check->limit;
}

std::string CriterionLabel(const std::string& key) {
  std::string s = key;
  for (char& ch : s) ch = ch == '_' ? ' ' : ch;
  return s;
}

void ImoFindings(Context* c, const std::string& what, const ManoeuvreCharacteristics& characteristics,
                 const std::string& anchor) {
  for (const CriterionCheck& crit : characteristics.imo()) {
    if (!crit.evaluated) continue;
    const bool pass = crit.pass;
    c->findings.push_back({pass ? "pass" : "fail",
                           html::Badge(pass ? "pass" : "fail", pass ? "IMO pass" : "IMO fail") + " <a href=\"#" +
                               anchor + "\">" + Esc(what) + "</a>: " + Esc(CriterionLabel(crit.key)) + " " +
                               WithUnit(crit.value, crit.unit) + (pass ? " \xE2\x89\xA4 " : " &gt; ") +
                               WithUnit(crit.limit, crit.unit) + " limit"});
  }
}

}  // namespace shipfit::tools::report
