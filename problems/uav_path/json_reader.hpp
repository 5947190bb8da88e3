#pragma once
// Reading a scenario file's JSON with errors that name the file and the key.
//
// Every failure is a columba::usage_error of the form
//   scenario 'FILE': key 'threats[1].radius': must be > 0 (got -3)
// so a user can go straight to the offending value. Keys are written as paths from the root
// ("bounds.z_min", "threats[0].x"); the root object itself is the key "(root)".

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace columba::uav {

class JsonReader {
 public:
  // source names the input in messages (a file path, or "bundled map 'map1'").
  explicit JsonReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  // Parses text strictly (columba/json_text.hpp): a syntax error, a number out of range or a
  // duplicate key is reported with its line and column.
  nlohmann::json parse(std::string_view text) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  // value must be an object holding every key of `required`, and no key outside `required` and
  // `optional`.
  void expect_object(const nlohmann::json& value, const std::string& key,
                     std::initializer_list<const char*> required,
                     std::initializer_list<const char*> optional = {}) const;

  // Typed reads of a member of an object (the key is "parent.name").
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

  static std::string child(const std::string& parent, const char* name);
  static std::string element(const std::string& parent, std::size_t index);

 private:
  std::string source_;
};

// A number formatted for a message: shortest round-trip form.
std::string format_number(double value);

}  // namespace columba::uav
