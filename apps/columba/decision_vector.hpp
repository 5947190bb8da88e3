#pragma once
// The file `columba evaluate --x FILE` reads: the decision values, whitespace-separated.

#include <filesystem>
#include <string>
#include <string_view>

#include "columba/types.hpp"

namespace columba::cli {

// Every entry must be a finite number in full (from_chars); anything else is a usage error
// naming `source` and the entry's position.
Vector parse_decision_vector(std::string_view text, const std::string& source);
// The same from a file; an unreadable file is a usage error naming it.
Vector read_decision_vector(const std::filesystem::path& file);

}  // namespace columba::cli
