#pragma once
// A choice's names, spelled once: one table declares the option (OptionSet::choice), reads a name
// back to its value, names a value in a settings summary or a message, and lists the valid names
// in an error or a --help text.
//
//   const columba::ChoiceNames<Init>& inits() {
//     static const columba::ChoiceNames<Init> names{{"chaotic", Init::chaotic},
//                                                   {"uniform", Init::uniform}};
//     return names;
//   }
//   set.choice("init", Init::chaotic, inits(), "initial population");
//   out << "init = " << columba::name_of(inits(), settings.init);
//
// A table is any range of entries that are either (name, value) pairs, as ChoiceNames holds and
// OptionSet::choice takes, or structs with `name` and `value` members, which may carry more (a
// constexpr array of Named, or of a struct that adds a file extension to each name).

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "columba/error.hpp"

namespace columba {

template <class E>
using ChoiceNames = std::vector<std::pair<std::string, E>>;

// An entry of a constexpr table: {"multirotor", 2}.
template <class T>
struct Named {
  const char* name;
  T value;
};

namespace choice_detail {
template <class Entry>
const auto& name(const Entry& entry) {
  if constexpr (requires { entry.name; })
    return entry.name;
  else
    return entry.first;
}
template <class Entry>
const auto& value(const Entry& entry) {
  if constexpr (requires { entry.value; })
    return entry.value;
  else
    return entry.second;
}
}  // namespace choice_detail

// "a, b, c": the table's names in its order, for messages and --help.
template <class Table>
std::string names_of(const Table& table) {
  std::string names;
  for (const auto& entry : table)
    names += (names.empty() ? "" : ", ") + std::string(choice_detail::name(entry));
  return names;
}

// The entry called `name`; otherwise a usage error "OPTION: 'NAME' is not WHAT (a, b, c)".
template <class Table>
const auto& entry_named(const Table& table, const std::string& name, const std::string& option,
                        const std::string& what) {
  for (const auto& entry : table)
    if (name == choice_detail::name(entry)) return entry;
  throw usage_error(option + ": '" + name + "' is not " + what + " (" + names_of(table) + ")");
}

// The name `value` has in `table`; a value the table lacks is a bug in its owner (an Error).
template <class Table, class T>
const auto& name_of(const Table& table, const T& value) {
  for (const auto& entry : table)
    if (choice_detail::value(entry) == value) return choice_detail::name(entry);
  if constexpr (std::is_enum_v<T>)
    throw Error("a choice value with no name (" +
                std::to_string(static_cast<std::underlying_type_t<T>>(value)) + ")");
  else if constexpr (std::is_arithmetic_v<T>)
    throw Error("a choice value with no name (" + std::to_string(value) + ")");
  else
    throw Error("a choice value with no name");
}

}  // namespace columba
