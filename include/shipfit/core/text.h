// Strict text-to-number parsing and small string helpers shared by the readers.
#ifndef SHIPFIT_CORE_TEXT_H_
#define SHIPFIT_CORE_TEXT_H_

#include <string>
#include <vector>

namespace shipfit {

// Parses the whole of `text` (surrounding blanks allowed) as a finite double. False on anything
// else: empty text, trailing characters, NaN, infinity, overflow.
bool ParseDouble(const std::string& text, double* value);

// Formats a double so that it reads back to the same value (shortest of %.15g / %.17g).
std::string FormatDouble(double value);

std::string Trim(const std::string& text);
std::vector<std::string> Split(const std::string& text, char separator);
// A comma-separated list of names: "A, B ,C" -> {"A", "B", "C"}; empty items are dropped.
std::vector<std::string> SplitNames(const std::string& text);

}  // namespace shipfit

#endif  // SHIPFIT_CORE_TEXT_H_
