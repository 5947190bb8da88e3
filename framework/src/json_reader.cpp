#include "columba/json_reader.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>

#include "columba/error.hpp"
#include "columba/json_text.hpp"

namespace columba {

namespace {

const char* type_name(const nlohmann::json& value) {
  if (value.is_number()) return "number";
  return value.type_name();
}

}  // namespace

std::string JsonReader::format(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

nlohmann::json JsonReader::parse(std::string_view text) const {
  JsonTextFailure failure;
  auto root = try_parse_json(text, failure);
  if (!root)
    throw usage_error(input_ + ": line " + std::to_string(failure.line) + ", column " +
                      std::to_string(failure.column) + ": " + failure.reason);
  return std::move(*root);
}

void JsonReader::fail(const std::string& key, const std::string& message) const {
  throw usage_error(input_ + ": key '" + key + "': " + message);
}

void JsonReader::expect_object(const nlohmann::json& value, const std::string& key,
                               std::initializer_list<const char*> required,
                               std::initializer_list<const char*> optional) const {
  if (!value.is_object()) {
    fail(key.empty() ? "(root)" : key,
         std::string("must be an object (got ") + type_name(value) + ")");
  }
  for (const char* name : required) {
    if (!value.contains(name)) fail(child(key, name), "missing");
  }
  for (const auto& item : value.items()) {
    // A named reference, not a structured binding: C++20 lets a lambda capture bindings, but
    // clang 14 does not implement that yet.
    const std::string& name = item.key();
    const auto is = [&name](const char* candidate) { return name == candidate; };
    if (std::none_of(required.begin(), required.end(), is) &&
        std::none_of(optional.begin(), optional.end(), is)) {
      std::string valid;
      for (const auto* list : {&required, &optional}) {
        for (const char* candidate : *list)
          valid += (valid.empty() ? "" : ", ") + std::string(candidate);
      }
      fail(child(key, name.c_str()), "unknown key (valid keys: " + valid + ")");
    }
  }
}

double JsonReader::number(const nlohmann::json& value, const std::string& key) const {
  if (!value.is_number()) fail(key, std::string("must be a number (got ") + type_name(value) + ")");
  const double number = value.get<double>();
  if (!std::isfinite(number)) fail(key, "must be finite (got " + format(number) + ")");
  return number;
}

long long JsonReader::integer(const nlohmann::json& value, const std::string& key) const {
  if (!value.is_number_integer()) {
    fail(key, std::string("must be an integer (got ") +
                  (value.is_number() ? value.dump() : type_name(value)) + ")");
  }
  if (value.is_number_unsigned() &&
      value.get<unsigned long long>() > static_cast<unsigned long long>(LLONG_MAX))
    fail(key, "must be an integer of at most " + std::to_string(LLONG_MAX) + " (got " +
                  value.dump() + ")");
  return value.get<long long>();
}

std::string JsonReader::text(const nlohmann::json& value, const std::string& key) const {
  if (!value.is_string()) fail(key, std::string("must be a string (got ") + type_name(value) + ")");
  return value.get<std::string>();
}

const nlohmann::json& JsonReader::array(const nlohmann::json& value, const std::string& key) const {
  if (!value.is_array()) fail(key, std::string("must be an array (got ") + type_name(value) + ")");
  return value;
}

double JsonReader::number(const nlohmann::json& object, const std::string& parent,
                          const char* name) const {
  return number(object.at(name), child(parent, name));
}

long long JsonReader::integer(const nlohmann::json& object, const std::string& parent,
                              const char* name) const {
  return integer(object.at(name), child(parent, name));
}

std::string JsonReader::text(const nlohmann::json& object, const std::string& parent,
                             const char* name) const {
  return text(object.at(name), child(parent, name));
}

const nlohmann::json& JsonReader::array(const nlohmann::json& object, const std::string& parent,
                                        const char* name) const {
  return array(object.at(name), child(parent, name));
}

void JsonReader::require_positive(double value, const std::string& key) const {
  if (!(value > 0)) fail(key, "must be > 0 (got " + format(value) + ")");
}

void JsonReader::require_non_negative(double value, const std::string& key) const {
  if (!(value >= 0)) fail(key, "must be >= 0 (got " + format(value) + ")");
}

void JsonReader::require_magnitude(double value, const std::string& key, double limit) const {
  if (!(std::abs(value) <= limit))
    fail(key, "must be at most " + format(limit) + " in magnitude (got " + format(value) +
                  "), or the cost could overflow to infinity");
}

void JsonReader::require_range(double value, const std::string& key, const char* what,
                               double lowest, double highest) const {
  if (!(value >= lowest && value <= highest))
    fail(key, std::string(what) + " must be in [" + format(lowest) + ", " + format(highest) +
                  "] (got " + format(value) + ")");
}

std::string JsonReader::child(const std::string& parent, const char* name) {
  return parent.empty() ? std::string(name) : parent + "." + name;
}

std::string JsonReader::element(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

}  // namespace columba
