// The convention of the library's options structs (Ceres' Solver::Options::IsValid): each struct has
// `bool IsValid(std::string* why) const`, which checks the range of every field once, and its
// message begins with the name of the field it is about (docs/architecture.md, "Where checks live"):
//
//   "tolerance must be in [1e-14, 0.1]"
//   "samples must be in [2, 1000000], got 1"
//
// The library's entry points call IsValid(); a front end binds its own names to the fields (the
// command line's --tolerance, Python's tolerance=) and prefixes the library's message with the name
// of the field it names:
//
//   WithOptionName(why, {{"tolerance", "--tolerance"}})  // "--tolerance: tolerance must be in [1e-14, 0.1]"
#ifndef SHIPFIT_CORE_OPTIONS_H_
#define SHIPFIT_CORE_OPTIONS_H_

#include <cmath>
#include <string>
#include <vector>

#include "shipfit/core/text.h"

namespace shipfit {

// A field of an options struct and the name a front end gives it.
struct OptionName {
  std::string field;  // as IsValid() names it: "tolerance", "approach_speed"
  std::string name;   // the front end's: "--tolerance", "speed"
};

// `why` prefixed with "NAME: " of the field it begins with (the longest such field), else unchanged.
inline std::string WithOptionName(const std::string& why, const std::vector<OptionName>& names) {
  const OptionName* best = nullptr;
  for (const OptionName& n : names) {
    const std::size_t k = n.field.size();
    if (k == 0 || why.size() <= k || why.compare(0, k, n.field) != 0 || why[k] != ' ') continue;
    if (best == nullptr || k > best->field.size()) best = &n;
  }
  return best == nullptr ? why : best->name + ": " + why;
}

// The range check of one field, with the message of the convention: false and *why = "FIELD must be in
// [LO, HI] UNIT, got VALUE" ("(LO, HI]" with open_low) when `value` is outside or not a number.
inline bool CheckRange(const char* field, double value, double lo, double hi, std::string* why,
                       const std::string& unit = "", bool open_low = false) {
  if (value <= hi && (open_low ? value > lo : value >= lo)) return true;
  *why = std::string(field) + " must be in " + (open_low ? "(" : "[") + FormatDouble(lo) + ", " + FormatDouble(hi) +
         "]" + (unit.empty() ? "" : " " + unit) + ", got " + FormatDouble(value);
  return false;
}

}  // namespace shipfit

#endif  // SHIPFIT_CORE_OPTIONS_H_
