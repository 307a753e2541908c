// Private helpers shared by the characteristics sources: number formatting for messages, the
// JSON encodings of optional values and the common input checks. Not installed.
#ifndef SHIPFIT_CHARACTERISTICS_REPORT_HELPERS_H_
#define SHIPFIT_CHARACTERISTICS_REPORT_HELPERS_H_

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/core/error.h"
#include "shipfit/core/json.h"

namespace shipfit::internal {

// %.9g: enough digits for a message, short enough to read.
inline std::string FormatNumber(double x) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.9g", x);
  return buf;
}

// The value times `scale`, or null.
inline Json NumberOrNull(const std::optional<double>& value, double scale = 1.0) {
  return value ? Json(*value * scale) : Json();
}

// The value divided by `divisor`, or null.
inline Json RatioOrNull(const std::optional<double>& value, double divisor) {
  return value ? Json(*value / divisor) : Json();
}

inline Json ToJson(const std::vector<std::string>& strings) {
  Json j = Json::Array();
  for (const std::string& s : strings) j.Push(s);
  return j;
}

inline const char* SideName(int side) { return side > 0 ? "starboard" : "port"; }

// Input checks shared by the characteristics: @throws InputError "<context>: ...".
inline void RequireSide(int side, const char* context) {
  if (side != 1 && side != -1) {
    throw InputError(std::string(context) + ": side must be +1 (starboard) or -1 (port), got " +
                     std::to_string(side));
  }
}
inline void RequirePositive(double x, const char* what, const char* context) {
  if (!(x > 0.0) || !std::isfinite(x)) {
    throw InputError(std::string(context) + ": " + what + " must be finite and > 0, got " + FormatNumber(x));
  }
}

}  // namespace shipfit::internal

#endif  // SHIPFIT_CHARACTERISTICS_REPORT_HELPERS_H_
