#pragma once
// Reading a JSON file with errors that name the file and the key: the one reader of every
// structured input (scenarios, mission plans, GeoJSON paths), on top of the strict parser of
// columba/json_text.hpp.
//
// Every failure is a columba::usage_error of the form
//   scenario 'FILE': key 'threats[1].radius': must be > 0 (got -3)
// so a user can go straight to the offending value. Keys are written as paths from the root
// ("bounds.z_min", "threats[0].x"); the root object itself is the key "(root)".

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "columba/export.hpp"

namespace columba {

class COLUMBA_EXPORT JsonReader {
 public:
  // `input` names the input at the start of every message, as it is: "run.json", or
  // "run.json: map1 / PSO (run 3)" for one record of a file.
  explicit JsonReader(std::string input) : input_(std::move(input)) {}
  // A file of a kind: ("scenario", "map1.json") reads as "scenario 'map1.json'".
  JsonReader(const std::string& kind, const std::string& file)
      : JsonReader(kind + " '" + file + "'") {}

  // Parses text strictly (columba/json_text.hpp): a syntax error, a number out of range or a
  // duplicate key is reported with its line and column.
  nlohmann::json parse(std::string_view text) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  // value must be an object holding every key of `required`, and no key outside `required` and
  // `optional`.
  void expect_object(const nlohmann::json& value, const std::string& key,
                     std::initializer_list<const char*> required,
                     std::initializer_list<const char*> optional = {}) const;

  // Typed reads of a value whose key is `key`: a finite number, an integer (16, never 16.5 or
  // "16"), a string, an array.
  double number(const nlohmann::json& value, const std::string& key) const;
  long long integer(const nlohmann::json& value, const std::string& key) const;
  std::string text(const nlohmann::json& value, const std::string& key) const;
  const nlohmann::json& array(const nlohmann::json& value, const std::string& key) const;

  // The same reads of a member of an object (the key is "parent.name"); the member must exist.
  double number(const nlohmann::json& object, const std::string& parent, const char* name) const;
  long long integer(const nlohmann::json& object, const std::string& parent,
                    const char* name) const;
  std::string text(const nlohmann::json& object, const std::string& parent, const char* name) const;
  const nlohmann::json& array(const nlohmann::json& object, const std::string& parent,
                              const char* name) const;

  // Range checks on a value already read.
  void require_positive(double value, const std::string& key) const;
  void require_non_negative(double value, const std::string& key) const;
  // |value| <= limit; the message says why the limit exists.
  void require_magnitude(double value, const std::string& key, double limit) const;
  // lowest <= value <= highest; `what` names the quantity ("latitude").
  void require_range(double value, const std::string& key, const char* what, double lowest,
                     double highest) const;

  static std::string child(const std::string& parent, const char* name);
  static std::string element(const std::string& parent, std::size_t index);
  // A number formatted for a message: its shortest round-trip form.
  static std::string format(double value);

 private:
  std::string input_;
};

}  // namespace columba
