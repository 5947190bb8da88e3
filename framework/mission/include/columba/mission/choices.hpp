#pragma once
// The names the command line gives mission settings (formats, altitude references, vehicle and
// firmware types), each spelled once, in a table beside the value it stands for: reading a name,
// printing a value, the error's list of valid names and the --help text all read that table
// (kFormats and kVehicleTypes in formats.hpp, kAltitudeReferences in mission.hpp).
//
// A table is an array of entries with a `name` and a `value` (an entry may hold more).

#include <string>

#include "columba/error.hpp"

namespace columba::mission {

template <class T>
struct Named {
  const char* name;
  T value;
};

// "a, b, c": the table's names in its order, for messages and --help.
template <class Table>
std::string names_of(const Table& table) {
  std::string names;
  for (const auto& entry : table) names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

// The entry called `name`; otherwise a usage error "OPTION: 'NAME' is not WHAT (a, b, c)".
template <class Table>
const auto& entry_named(const Table& table, const std::string& name, const std::string& option,
                        const std::string& what) {
  for (const auto& entry : table)
    if (name == entry.name) return entry;
  throw usage_error(option + ": '" + name + "' is not " + what + " (" + names_of(table) + ")");
}

// The name of `value` in the table; "?" for a value it does not hold.
template <class Table, class T>
const char* name_of(const Table& table, const T& value) {
  for (const auto& entry : table)
    if (entry.value == value) return entry.name;
  return "?";
}

}  // namespace columba::mission
