#pragma once
// The one error type of Columba. Every failure that reaches a user is an Error whose message names
// what was wrong (the file, the key, the plugin) and, for names, the valid choices.

#include <stdexcept>
#include <string>

#include "columba/export.hpp"

namespace columba {

class COLUMBA_EXPORT Error : public std::runtime_error {
 public:
  // usage: the user asked for something invalid (unknown plugin or option, bad value, malformed
  // input file); the CLI exits with 2. failure: something went wrong during a run; exit 1.
  enum class Kind { usage, failure };

  explicit Error(const std::string& message, Kind kind = Kind::failure)
      : std::runtime_error(message), kind_(kind) {}
  ~Error() override;

  Kind kind() const noexcept { return kind_; }
  bool is_usage() const noexcept { return kind_ == Kind::usage; }

 private:
  Kind kind_;
};

// Shorthand for the common case of a usage error.
inline Error usage_error(const std::string& message) { return Error(message, Error::Kind::usage); }

}  // namespace columba
