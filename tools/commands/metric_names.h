// Metric names shared by `shipfit verify` and `shipfit validate`: the rows of the metric table of the
// typed characteristics (shipfit/characteristics/characteristics.h), in its order, with lists
// flattened to key_1, key_2, ... as NumericMetrics() does.
#ifndef SHIPFIT_TOOLS_COMMANDS_METRIC_NAMES_H_
#define SHIPFIT_TOOLS_COMMANDS_METRIC_NAMES_H_

#include <map>
#include <string>
#include <vector>

#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/workflows/validation.h"
#include "shipfit/workflows/verification.h"

namespace shipfit::tools {

// Every metric the characteristics define, including those not reached, in the table's order;
// and the check of --metrics against them (shipfit/workflows/verification.h).
using shipfit::CheckMetricsDefined;
using shipfit::DefinedMetricNames;

// "advance_m, transfer_m" -> {"advance_m", "transfer_m"}; "" -> {}.
// @throws InputError naming `option` on an empty name ("a,,b").
std::vector<std::string> ParseNameList(const std::string& text, const std::string& option);

// The characteristics compared by default (shipfit/workflows/validation.h).
using shipfit::DefaultValidationMetrics;

// The value of `name` in NumericMetrics form, or nullptr when absent or not reached.
const double* FindMetric(const std::map<std::string, double>& metrics, const std::string& name);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_METRIC_NAMES_H_
