#pragma once
// Declared parameters of a plugin (OptionSet) and their resolved values (Options).
//
// A plugin declares each parameter once, with its type, default, range and a one-line doc:
//
//   static columba::OptionSet options() {
//     return columba::OptionSet()
//         .integer("population", 150, 2, 100000, "swarm size N")
//         .real("w", 0.7298, Range::closed(0.0, 2.0), "inertia weight")
//         .choice("init", Init::chaotic, {{"chaotic", Init::chaotic}, {"uniform", Init::uniform}},
//                 "initial population");
//   }
//
// and reads them back typed: options.integer("population"), options.choice<Init>("init").
//
// The registry resolves what the user gave (a JSON object whose values may be typed JSON or the
// strings of KEY=VALUE on the command line) against the declaration: unknown keys, wrong types and
// out-of-range values are usage errors naming the key and the valid choices; missing keys take
// their defaults. The plugin then reads typed values from Options.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace columba {

enum class OptionType { integer, real, boolean, choice, text };

const char* to_string(OptionType type);

struct Range {
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;  // (min, ...] instead of [min, ...]
  bool max_exclusive = false;

  // Named forms, so that a declaration says which ends are open.
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }     // [lo, hi]
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }         // (lo, hi)
  static Range left_open(double lo, double hi) { return {lo, hi, true, false}; }   // (lo, hi]
  static Range right_open(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
  static Range at_least(double lo) { return {lo, std::nullopt, false, false}; }    // [lo, inf)
  static Range above(double lo) { return {lo, std::nullopt, true, false}; }        // (lo, inf)

  bool contains(double value) const;
  std::string to_string() const;  // "[2, 100000]", "(0, 1)", "[0, inf)"
};

struct OptionSpec {
  std::string name;
  OptionType type = OptionType::real;
  nlohmann::json default_value;      // null means "no default: the option is unset unless given"
  Range range;                       // integer and real only
  std::vector<std::string> choices;  // choice only
  std::string doc;
  std::vector<std::pair<std::string, int>> choice_values;  // an enum-bound choice's values
};

class Options;

class OptionSet {
 public:
  OptionSet& integer(std::string name, std::int64_t default_value, std::optional<double> min,
                     std::optional<double> max, std::string doc);
  OptionSet& real(std::string name, double default_value, Range range, std::string doc);
  OptionSet& real(std::string name, double default_value, std::optional<double> min,
                  std::optional<double> max, std::string doc);
  OptionSet& boolean(std::string name, bool default_value, std::string doc);
  OptionSet& choice(std::string name, std::string default_value, std::vector<std::string> choices,
                    std::string doc);
  // A choice bound to an enum, declared once: each name with the value it stands for. Read it
  // back with Options::choice<E>(name).
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  OptionSet& choice(std::string name, E default_value,
                    std::vector<std::pair<std::string, E>> choices, std::string doc) {
    std::vector<std::string> names;
    std::string default_name;
    std::vector<std::pair<std::string, int>> values;
    for (const auto& [choice_name, value] : choices) {
      names.push_back(choice_name);
      values.emplace_back(choice_name, static_cast<int>(value));
      if (value == default_value) default_name = choice_name;
    }
    choice(name, default_name, std::move(names), std::move(doc));
    specs_.back().choice_values = std::move(values);
    return *this;
  }
  // A free-text option; an empty default means "not given".
  OptionSet& text(std::string name, std::string default_value, std::string doc);
  // An integer or real option with no default: Options::has(name) is false unless the user gives
  // it.
  OptionSet& optional_integer(std::string name, std::optional<double> min,
                              std::optional<double> max, std::string doc);
  OptionSet& optional_real(std::string name, Range range, std::string doc);

  const std::vector<OptionSpec>& specs() const { return specs_; }
  const OptionSpec* find(const std::string& name) const;

  // Validates `given` (a JSON object, or null for "nothing given") and fills in the defaults.
  // `owner` names the plugin in error messages ("solver 'pso'").
  Options resolve(const nlohmann::json& given, const std::string& owner) const;

 private:
  OptionSet& add(OptionSpec spec);
  std::vector<OptionSpec> specs_;
};

// Resolved, validated option values. Typed getters throw Error for an undeclared name (a bug in
// the plugin, not a user error).
class Options {
 public:
  Options() = default;
  Options(nlohmann::json values, std::string owner,
          std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>>
              choice_values = {})
      : values_(std::move(values)),
        owner_(std::move(owner)),
        choice_values_(std::move(choice_values)) {}

  bool has(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  double real(const std::string& name) const;
  bool boolean(const std::string& name) const;
  std::string text(const std::string& name) const;  // text and choice options
  // An enum-bound choice (OptionSet::choice<E>) as its enum value.
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  E choice(const std::string& name) const {
    return static_cast<E>(choice_value(name));
  }

  // All values after defaults, as recorded in result files.
  const nlohmann::json& json() const { return values_; }
  const std::string& owner() const { return owner_; }

 private:
  const nlohmann::json& at(const std::string& name) const;
  int choice_value(const std::string& name) const;
  nlohmann::json values_ = nlohmann::json::object();
  std::string owner_;
  // For each enum-bound choice: its names and values.
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>> choice_values_;
};

// Parses "KEY=VALUE" command-line arguments into a JSON object of strings (values are typed later
// by OptionSet::resolve). A missing '=' or an empty key is a usage error naming the argument.
nlohmann::json parse_key_values(const std::vector<std::string>& arguments, const std::string& flag);

}  // namespace columba
