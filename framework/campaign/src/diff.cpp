#include "columba/campaign/diff.hpp"

#include <algorithm>

#include "columba/error.hpp"

namespace columba::campaign {

namespace {

std::string shown(const nlohmann::json* value) {
  if (value == nullptr) return "(absent)";
  std::string text = value->dump();
  constexpr std::size_t kLongest = 60;
  return text.size() <= kLongest ? text : text.substr(0, kLongest - 3) + "...";
}

void differences(const nlohmann::json* before, const nlohmann::json* after, const std::string& path,
                 std::vector<std::string>& out) {
  const auto where = path.empty() ? std::string("(top level)") : path;
  if (before != nullptr && after != nullptr) {
    if (before->is_object() && after->is_object()) {
      for (const auto& [key, value] : before->items()) {
        const auto it = after->find(key);
        differences(&value, it == after->end() ? nullptr : &*it,
                    path.empty() ? key : path + "." + key, out);
      }
      for (const auto& [key, value] : after->items())
        if (!before->contains(key))
          differences(nullptr, &value, path.empty() ? key : path + "." + key, out);
      return;
    }
    if (before->is_array() && after->is_array()) {
      const std::size_t n = std::max(before->size(), after->size());
      for (std::size_t i = 0; i < n; ++i)
        differences(i < before->size() ? &(*before)[i] : nullptr,
                    i < after->size() ? &(*after)[i] : nullptr,
                    path + "[" + std::to_string(i) + "]", out);
      return;
    }
    if (*before == *after) return;
  }
  out.push_back(where + ": " + shown(before) + " \u2192 " + shown(after));
}

bool runs_grew(const nlohmann::json& stored, const nlohmann::json& current) {
  const auto old_runs = stored.value("runs", nlohmann::json());
  const auto new_runs = current.value("runs", nlohmann::json());
  return old_runs.is_number_integer() && new_runs.is_number_integer() &&
         new_runs.get<std::int64_t>() > old_runs.get<std::int64_t>();
}

}  // namespace

std::vector<std::string> json_differences(const nlohmann::json& before,
                                          const nlohmann::json& after) {
  std::vector<std::string> out;
  differences(&before, &after, "", out);
  return out;
}

void check_resumable(const nlohmann::json& stored, const nlohmann::json& current,
                     const std::string& directory) {
  nlohmann::json stored_rest = stored, current_rest = current;
  // Prose: editing it changes no run.
  if (stored_rest.is_object()) stored_rest.erase("description");
  if (current_rest.is_object()) current_rest.erase("description");
  if (runs_grew(stored, current)) {
    stored_rest.erase("runs");
    current_rest.erase("runs");
  }
  const auto changes = json_differences(stored_rest, current_rest);
  if (changes.empty()) return;
  std::string message = "the campaign differs from the one whose results are in '" + directory +
                        "' (its campaign.json):";
  for (const auto& change : changes) message += "\n  " + change;
  message +=
      "\nrestore the file, raise only \"runs\", or start over with --fresh (or another --out)";
  throw usage_error(message);
}

}  // namespace columba::campaign
