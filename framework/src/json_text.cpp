#include "columba/json_text.hpp"

#include <algorithm>
#include <iterator>
#include <set>
#include <vector>

#include "columba/error.hpp"

namespace columba {

namespace {

using json = nlohmann::json;

// A pointer into the text that publishes how far the parser has read: nlohmann reports no
// position for a key, so the handler asks this iterator where the key just read ended.
class TrackedChar {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackedChar(const char* at, const char** furthest) : at_(at), furthest_(furthest) {}
  reference operator*() const { return *at_; }
  TrackedChar& operator++() {
    ++at_;
    *furthest_ = std::max(*furthest_, at_);
    return *this;
  }
  TrackedChar operator++(int) {
    TrackedChar before = *this;
    ++*this;
    return before;
  }
  bool operator==(const TrackedChar& other) const { return at_ == other.at_; }
  bool operator!=(const TrackedChar& other) const { return at_ != other.at_; }

 private:
  const char* at_;
  const char** furthest_;
};

// nlohmann's message starts "[json.exception.parse_error.101] parse error at line L, column C: ";
// keep only the reason after it, since the position is reported separately.
std::string parse_reason(const std::string& what) {
  const auto column = what.find("column ");
  const auto colon = column == std::string::npos ? column : what.find(": ", column);
  if (colon != std::string::npos) return what.substr(colon + 2);
  const auto bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

// The DOM builder, plus the checks a plain parse does not make; stops at the first failure.
class StrictHandler {
 public:
  StrictHandler(json& result, std::string_view text, const char** furthest)
      : dom_(result, /*allow_exceptions=*/false), text_(text), furthest_(furthest) {}

  bool null() { return dom_.null(); }
  bool boolean(bool value) { return dom_.boolean(value); }
  bool number_integer(json::number_integer_t value) { return dom_.number_integer(value); }
  bool number_unsigned(json::number_unsigned_t value) { return dom_.number_unsigned(value); }
  bool number_float(json::number_float_t value, const json::string_t& token) {
    return dom_.number_float(value, token);
  }
  bool string(json::string_t& value) { return dom_.string(value); }
  bool binary(json::binary_t& value) { return dom_.binary(value); }
  bool start_object(std::size_t elements) {
    keys_.emplace_back();
    return dom_.start_object(elements);
  }
  bool key(json::string_t& name) {
    if (!keys_.back().insert(name).second)
      return fail(key_start(static_cast<std::size_t>(*furthest_ - text_.data())),
                  "duplicate key \"" + name + "\"");
    return dom_.key(name);
  }
  bool end_object() {
    keys_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t elements) { return dom_.start_array(elements); }
  bool end_array() { return dom_.end_array(); }

  template <class Exception>
  bool parse_error(std::size_t byte, const std::string& token, const Exception& e) {
    // A number too large for a double: point at its first character, not past its end.
    if constexpr (std::is_same_v<Exception, json::out_of_range>)
      return fail(byte - std::min(byte, token.size()), "number out of range: " + token);
    return fail(byte > 0 ? byte - 1 : 0, "JSON syntax error: " + parse_reason(e.what()));
  }

  const JsonTextFailure& failure() const { return failure_; }

 private:
  // The offset of the opening quote of the key whose closing quote ends just before `end`.
  std::size_t key_start(std::size_t end) const {
    std::size_t at = end >= 2 ? end - 2 : 0;
    while (at > 0) {
      if (text_[at] == '"') {
        std::size_t slashes = 0;
        while (at > slashes && text_[at - 1 - slashes] == '\\') ++slashes;
        if (slashes % 2 == 0) break;
      }
      --at;
    }
    return at;
  }

  bool fail(std::size_t offset, std::string reason) {
    failure_.line = 1;
    failure_.column = 1;
    for (std::size_t i = 0; i < std::min(offset, text_.size()); ++i) {
      if (text_[i] == '\n') {
        ++failure_.line;
        failure_.column = 1;
      } else {
        ++failure_.column;
      }
    }
    failure_.reason = std::move(reason);
    return false;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::string_view text_;
  const char** furthest_;
  std::vector<std::set<std::string>> keys_;  // the keys seen so far in each open object
  JsonTextFailure failure_;
};

}  // namespace

std::optional<json> try_parse_json(std::string_view text, JsonTextFailure& failure) {
  json result;
  const char* furthest = text.data();
  StrictHandler handler(result, text, &furthest);
  const TrackedChar begin(text.data(), &furthest), end(text.data() + text.size(), &furthest);
  if (json::sax_parse(begin, end, &handler)) return result;
  failure = handler.failure();
  return std::nullopt;
}

json parse_json(std::string_view text, const std::string& source) {
  JsonTextFailure failure;
  auto result = try_parse_json(text, failure);
  if (!result)
    throw usage_error(source + ":" + std::to_string(failure.line) + ":" +
                      std::to_string(failure.column) + ": " + failure.reason);
  return std::move(*result);
}

}  // namespace columba
