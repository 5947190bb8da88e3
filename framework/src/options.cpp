#include "columba/options.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "columba/error.hpp"

namespace columba {

const char* to_string(OptionType type) {
  switch (type) {
    case OptionType::integer:
      return "integer";
    case OptionType::real:
      return "real";
    case OptionType::boolean:
      return "boolean";
    case OptionType::choice:
      return "choice";
    case OptionType::text:
      return "text";
  }
  return "?";
}

bool Range::contains(double value) const {
  if (min && (min_exclusive ? value <= *min : value < *min)) return false;
  if (max && (max_exclusive ? value >= *max : value > *max)) return false;
  return true;
}

namespace {

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(15);
  out << value;
  return out.str();
}

std::string join(const std::vector<std::string>& items) {
  std::string all;
  for (const auto& item : items) all += (all.empty() ? "" : ", ") + item;
  return all;
}

}  // namespace

std::string Range::to_string() const {
  if (!min && !max) return "any";
  return std::string(min && !min_exclusive ? "[" : "(") + (min ? number_text(*min) : "-inf") +
         ", " + (max ? number_text(*max) : "inf") + (max && !max_exclusive ? "]" : ")");
}

OptionSet& OptionSet::add(OptionSpec spec) {
  if (find(spec.name) != nullptr) throw Error("option '" + spec.name + "' declared twice");
  specs_.push_back(std::move(spec));
  return *this;
}

OptionSet& OptionSet::integer(std::string name, std::int64_t default_value,
                              std::optional<double> min, std::optional<double> max,
                              std::string doc) {
  return add({std::move(name),
              OptionType::integer,
              default_value,
              Range{min, max},
              {},
              std::move(doc),
              {}});
}

OptionSet& OptionSet::real(std::string name, double default_value, Range range, std::string doc) {
  return add({std::move(name), OptionType::real, default_value, range, {}, std::move(doc), {}});
}

OptionSet& OptionSet::real(std::string name, double default_value, std::optional<double> min,
                           std::optional<double> max, std::string doc) {
  return real(std::move(name), default_value, Range{min, max}, std::move(doc));
}

OptionSet& OptionSet::boolean(std::string name, bool default_value, std::string doc) {
  return add({std::move(name), OptionType::boolean, default_value, {}, {}, std::move(doc), {}});
}

OptionSet& OptionSet::choice(std::string name, std::string default_value,
                             std::vector<std::string> choices, std::string doc) {
  return add({std::move(name),
              OptionType::choice,
              std::move(default_value),
              {},
              std::move(choices),
              std::move(doc),
              {}});
}

OptionSet& OptionSet::text(std::string name, std::string default_value, std::string doc) {
  return add(
      {std::move(name), OptionType::text, std::move(default_value), {}, {}, std::move(doc), {}});
}

OptionSet& OptionSet::optional_integer(std::string name, std::optional<double> min,
                                       std::optional<double> max, std::string doc) {
  return add(
      {std::move(name), OptionType::integer, nullptr, Range{min, max}, {}, std::move(doc), {}});
}

OptionSet& OptionSet::optional_real(std::string name, Range range, std::string doc) {
  return add({std::move(name), OptionType::real, nullptr, range, {}, std::move(doc), {}});
}

const OptionSpec* OptionSet::find(const std::string& name) const {
  for (const auto& spec : specs_)
    if (spec.name == name) return &spec;
  return nullptr;
}

namespace {

// Converts one given value to the declared type, or explains why it cannot.
class ValueParser {
 public:
  ValueParser(const OptionSpec& spec, const std::string& owner) : spec_(spec), owner_(owner) {}

  nlohmann::json parse(const nlohmann::json& given) const {
    switch (spec_.type) {
      case OptionType::integer:
        return in_range(integer(given));
      case OptionType::real:
        return in_range(real(given));
      case OptionType::boolean:
        return boolean(given);
      case OptionType::choice:
        return choice(given);
      case OptionType::text:
        return text(given);
    }
    return nullptr;
  }

 private:
  [[noreturn]] void fail(const nlohmann::json& given, const std::string& expected) const {
    const std::string shown = given.is_string() ? given.get<std::string>() : given.dump();
    throw usage_error(owner_ + ": option '" + spec_.name + "' must be " + expected + ", got '" +
                      shown + "'");
  }

  template <class T>
  nlohmann::json in_range(T value) const {
    if (!spec_.range.contains(static_cast<double>(value)))
      fail(value, "in " + spec_.range.to_string());
    return value;
  }

  std::int64_t integer(const nlohmann::json& given) const {
    // An unsigned JSON value above INT64_MAX would wrap to a negative int64.
    if (given.is_number_integer() && !(given.is_number_unsigned() && given.get<std::int64_t>() < 0))
      return given.get<std::int64_t>();
    if (given.is_number_float()) {
      const double v = given.get<double>();
      if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9e15)
        return static_cast<std::int64_t>(v);
    }
    if (given.is_string()) {
      const std::string s = given.get<std::string>();
      std::int64_t value = 0;
      const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
      if (error == std::errc() && end == s.data() + s.size() && !s.empty()) return value;
    }
    fail(given, "an integer");
  }

  double real(const nlohmann::json& given) const {
    double value = 0.0;
    bool ok = false;
    if (given.is_number()) {
      value = given.get<double>();
      ok = true;
    } else if (given.is_string()) {
      const std::string s = given.get<std::string>();
      const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
      ok = error == std::errc() && end == s.data() + s.size() && !s.empty();
    }
    if (!ok || !std::isfinite(value)) fail(given, "a finite number");
    return value;
  }

  bool boolean(const nlohmann::json& given) const {
    if (given.is_boolean()) return given.get<bool>();
    if (given.is_string()) {
      const std::string s = given.get<std::string>();
      if (s == "true" || s == "1" || s == "on" || s == "yes") return true;
      if (s == "false" || s == "0" || s == "off" || s == "no") return false;
    }
    fail(given, "true or false");
  }

  std::string choice(const nlohmann::json& given) const {
    if (given.is_string()) {
      const std::string s = given.get<std::string>();
      for (const auto& c : spec_.choices)
        if (c == s) return s;
    }
    fail(given, "one of: " + join(spec_.choices));
  }

  std::string text(const nlohmann::json& given) const {
    if (!given.is_string()) fail(given, "a string");
    return given.get<std::string>();
  }

  const OptionSpec& spec_;
  const std::string& owner_;
};

std::vector<std::string> names_of(const std::vector<OptionSpec>& specs) {
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  return names;
}

}  // namespace

Options OptionSet::resolve(const nlohmann::json& given, const std::string& owner) const {
  if (!given.is_null() && !given.is_object())
    throw usage_error(owner + ": options must be an object of key/value pairs, got " +
                      given.dump());
  nlohmann::json values = nlohmann::json::object();
  for (const auto& spec : specs_)
    if (!spec.default_value.is_null()) values[spec.name] = spec.default_value;
  if (given.is_object()) {
    for (const auto& [key, value] : given.items()) {
      const OptionSpec* spec = find(key);
      if (spec == nullptr) {
        const std::string valid = specs_.empty() ? "none" : join(names_of(specs_));
        throw usage_error(owner + ": unknown option '" + key + "'; valid options: " + valid);
      }
      if (value.is_null()) continue;
      values[key] = ValueParser(*spec, owner).parse(value);
    }
  }
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>> choice_values;
  for (const auto& spec : specs_)
    if (!spec.choice_values.empty()) choice_values.emplace_back(spec.name, spec.choice_values);
  return Options(std::move(values), owner, std::move(choice_values));
}

bool Options::has(const std::string& name) const { return values_.contains(name); }

const nlohmann::json& Options::at(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end())
    throw Error(owner_ + ": option '" + name + "' is not set (undeclared or without default)");
  return *it;
}

int Options::choice_value(const std::string& name) const {
  const std::string chosen = at(name).get<std::string>();
  for (const auto& [option, values] : choice_values_) {
    if (option != name) continue;
    for (const auto& [choice, value] : values)
      if (choice == chosen) return value;
  }
  throw Error(owner_ + ": option '" + name + "' is not a choice declared with enum values");
}

std::int64_t Options::integer(const std::string& name) const {
  return at(name).get<std::int64_t>();
}
double Options::real(const std::string& name) const { return at(name).get<double>(); }
bool Options::boolean(const std::string& name) const { return at(name).get<bool>(); }
std::string Options::text(const std::string& name) const { return at(name).get<std::string>(); }

nlohmann::json parse_key_values(const std::vector<std::string>& arguments,
                                const std::string& flag) {
  nlohmann::json object = nlohmann::json::object();
  for (const auto& argument : arguments) {
    const auto equals = argument.find('=');
    if (equals == std::string::npos || equals == 0)
      throw usage_error(flag + " expects KEY=VALUE, got '" + argument + "'");
    object[argument.substr(0, equals)] = argument.substr(equals + 1);
  }
  return object;
}

}  // namespace columba
