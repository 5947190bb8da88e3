#pragma once
// What differs between two JSON documents, as lines a user can act on:
//   pipelines[1].options.Nc1: 150 → 100
//   problems[2]: (absent) → {"label":"map3",...}
// Used to refuse resuming a campaign whose file changed since its results were written.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace columba::campaign {

// Every leaf that differs, depth first, object keys in sorted order. Empty when equal.
std::vector<std::string> json_differences(const nlohmann::json& before,
                                          const nlohmann::json& after);

// Whether results written under `stored` may be continued under `current`: they must be equal
// except that "runs" may grow (the new runs get seeds of their own; the old ones keep theirs) and
// "description" (prose) may change.
// Otherwise a usage error naming `directory` and listing every difference.
void check_resumable(const nlohmann::json& stored, const nlohmann::json& current,
                     const std::string& directory);

}  // namespace columba::campaign
