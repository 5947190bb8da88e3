#pragma once
// What every fuzz target checks beside the sanitizers: a reader given any bytes accepts them or
// throws a columba::Error of the usage kind (the CLI's exit 2) whose message leaks no library
// internals. Anything else is a finding: another exception escapes and terminates, a failure-kind
// Error or a leaky message aborts here, and ASan, UBSan and libFuzzer's memory limit catch the
// rest.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "columba/error.hpp"

namespace columba::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs read(); see above. A fragment that the input itself contains may be echoed back.
template <class Read>
void expect_clean(std::string_view input, Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    const std::string message = e.what();
    if (!e.is_usage()) finding("a failure, not a usage error: " + message);
    for (const char* leak : {"json.exception", "what():", "std::"})
      if (message.find(leak) != std::string::npos && input.find(leak) == std::string_view::npos)
        finding("the message leaks '" + std::string(leak) + "': " + message);
  }
}

}  // namespace columba::fuzz
