#pragma once
// The one strict reader of JSON text, for every file Columba reads (scenarios, campaigns,
// pipelines, worlds, stored campaigns, results lines), so that every bad file gets the same clear
// message with its position instead of a raw library exception.
//
// Strict means: a syntax error, a number beyond a double's range (1e400, which would read as
// infinite) and a key given twice in one object ({"waypoints": 8, "waypoints": 9}, which a plain
// parser resolves silently to one of them) are all failures, each with the 1-based line and column
// where it is.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace columba {

struct JsonTextFailure {
  std::size_t line = 1;
  std::size_t column = 1;
  // "JSON syntax error: unexpected ']'; expected '[', '{', or a literal",
  // "number out of range: 1e400", "duplicate key \"waypoints\"".
  std::string reason;
};

// Parses text, or returns nullopt and fills `failure`.
std::optional<nlohmann::json> try_parse_json(std::string_view text, JsonTextFailure& failure);

// Parses text; a failure is a usage error "SOURCE:LINE:COLUMN: REASON".
nlohmann::json parse_json(std::string_view text, const std::string& source);

}  // namespace columba
