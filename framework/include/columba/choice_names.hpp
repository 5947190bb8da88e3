#pragma once
// An enum-bound choice's names, spelled once: the same table declares the option
// (OptionSet::choice) and names a value in a settings summary or a message.
//
//   const columba::ChoiceNames<Init>& inits() {
//     static const columba::ChoiceNames<Init> names{{"chaotic", Init::chaotic},
//                                                   {"uniform", Init::uniform}};
//     return names;
//   }
//   set.choice("init", Init::chaotic, inits(), "initial population");
//   out << "init = " << columba::name_of(inits(), settings.init);

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "columba/error.hpp"

namespace columba {

template <class E>
using ChoiceNames = std::vector<std::pair<std::string, E>>;

// The name `value` has in `names`; a value the table lacks is a bug in the plugin (an Error).
template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
const std::string& name_of(const ChoiceNames<E>& names, E value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  throw Error("a choice value with no name (" +
              std::to_string(static_cast<std::underlying_type_t<E>>(value)) + ")");
}

}  // namespace columba
