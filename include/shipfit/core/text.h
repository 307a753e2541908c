// Strict text-to-number parsing and small string helpers shared by the readers.
#ifndef SHIPFIT_CORE_TEXT_H_
#define SHIPFIT_CORE_TEXT_H_

#include <string>
#include <vector>

namespace shipfit {

// Parses the whole of `text` (surrounding blanks allowed) as a finite double. False on anything
// else: empty text, trailing characters, NaN, infinity, overflow.
bool ParseDouble(const std::string& text, double* value);

// Like ParseDouble, but only in decimal notation: [+-] digits [. digits] [(e|E) [+-] digits], with
// at least one digit before the exponent (".5" and "5." are fine). Refuses the other forms strtod
// accepts: hexadecimal ("0x10", "-0x1.8p-7"), "infinity", "nan(...)". The readers of data files
// (the coefficient database, trial CSVs) use it, so a value means the same in every tool that
// reads the file.
bool ParseDecimal(const std::string& text, double* value);

// True when `text` (surrounding blanks allowed) is a number in the notation ParseDecimal accepts,
// whatever its magnitude.
bool IsDecimalNumber(const std::string& text);

// The shortest decimal text that reads back as exactly `value` (at most 17 significant digits), as
// Python's repr: 1/3 -> "0.3333333333333333", 0.0467 -> "0.0467".
std::string ShortestDecimal(double value);
// Formats a double so that it reads back to the same value (shortest of %.15g / %.17g).
std::string FormatDouble(double value);

std::string Trim(const std::string& text);
std::vector<std::string> Split(const std::string& text, char separator);
// A comma-separated list of names: "A, B ,C" -> {"A", "B", "C"}; empty items are dropped.
std::vector<std::string> SplitNames(const std::string& text);

// The edit distance between a and b: insertions, deletions, substitutions and swaps of two
// adjacent letters (optimal string alignment), letters compared without regard to case.
std::size_t EditDistance(const std::string& a, const std::string& b);

// The name among `names` closest to `name` by EditDistance (the first of equals), when it is close:
// at most max(1, size / 3) edits for a name of that many letters. "" when none is. For the
// "did you mean Nr?" of a message on an unknown name: ClosestName("Nrr", {"Yv", "Nr"}) == "Nr".
std::string ClosestName(const std::string& name, const std::vector<std::string>& names);
// The end of a message on an unknown name: the closest name, if any, and the known ones as the
// unknown ship id's message lists them (JoinNames): UnknownNameHint("Nrr", {"Yv", "Nr"}, "the set has")
// == "; did you mean Nr? (the set has Yv or Nr)".
std::string UnknownNameHint(const std::string& name, const std::vector<std::string>& names, const std::string& known);

}  // namespace shipfit

#endif  // SHIPFIT_CORE_TEXT_H_
