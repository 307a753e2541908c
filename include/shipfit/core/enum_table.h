// One table per enum: a constexpr array of {value, name} drives ToString,
// FromString and Names, for the command line, the XML reader and the reports alike.
//
//   enum class Side { kStarboard, kPort };
//   constexpr EnumEntry<Side> kSideTable[] = {{Side::kStarboard, "starboard"}, {Side::kPort, "port"}};
//   std::string s = EnumToString(kSideTable, Side::kPort);   // "port"
#ifndef SHIPFIT_CORE_ENUM_TABLE_H_
#define SHIPFIT_CORE_ENUM_TABLE_H_

#include <cstddef>
#include <string>
#include <vector>

namespace shipfit {

template <typename E>
struct EnumEntry {
  E value;
  const char* name;
};

template <typename E, std::size_t N>
std::string EnumToString(const EnumEntry<E> (&table)[N], E value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "unknown";
}

template <typename E, std::size_t N>
bool EnumFromString(const EnumEntry<E> (&table)[N], const std::string& name, E* value) {
  for (const auto& entry : table) {
    if (name == entry.name) {
      *value = entry.value;
      return true;
    }
  }
  return false;
}

template <typename E, std::size_t N>
std::vector<std::string> EnumNames(const EnumEntry<E> (&table)[N]) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

// "a, b or c": for error messages.
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace shipfit

#endif  // SHIPFIT_CORE_ENUM_TABLE_H_
