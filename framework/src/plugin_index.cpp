#include "plugin_index.hpp"

#include <sys/stat.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "columba/abi.hpp"
#include "columba/error.hpp"
#include "columba/internal/text_file.hpp"

namespace columba::detail {

namespace {

constexpr int kIndexFormat = 1;

struct FileStamp {
  std::int64_t size = 0;
  std::int64_t mtime = 0;  // whole seconds since the epoch
};

std::optional<FileStamp> stamp_of(const std::filesystem::path& file) {
  struct stat info {};
  if (::stat(file.c_str(), &info) != 0) return std::nullopt;
  return FileStamp{static_cast<std::int64_t>(info.st_size),
                   static_cast<std::int64_t>(info.st_mtim.tv_sec)};
}

std::optional<ComponentKind> kind_from(const nlohmann::json& text) {
  if (text == "problem") return ComponentKind::problem;
  if (text == "solver") return ComponentKind::solver;
  return std::nullopt;
}

// The entry's components when every field checks out against the file; nothing otherwise.
std::optional<IndexEntry> parse_entry(const nlohmann::json& json, const std::string& file_name,
                                      const FileStamp& stamp) {
  if (!json.is_object() || json.value("index", 0) != kIndexFormat ||
      json.value("abi", -1) != kAbiVersion || json.value("file", "") != file_name ||
      json.value("size", std::int64_t{-1}) != stamp.size ||
      json.value("mtime", std::int64_t{-1}) != stamp.mtime)
    return std::nullopt;
  const auto components = json.find("components");
  if (components == json.end() || !components->is_array()) return std::nullopt;
  IndexEntry entry;
  for (const auto& c : *components) {
    if (!c.is_object() || !c.contains("kind") || !c.contains("name") || !c["name"].is_string())
      return std::nullopt;
    const auto kind = kind_from(c["kind"]);
    if (!kind) return std::nullopt;
    entry.components.emplace_back(*kind, c["name"].get<std::string>());
  }
  return entry;
}

}  // namespace

std::filesystem::path index_file_of(const std::filesystem::path& plugin) {
  return plugin.string() + ".index.json";
}

std::optional<IndexEntry> read_index_entry(const std::filesystem::path& plugin) {
  const auto stamp = stamp_of(plugin);
  if (!stamp) return std::nullopt;
  std::ifstream in(index_file_of(plugin), std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  const auto json = nlohmann::json::parse(text.str(), nullptr, false);
  if (json.is_discarded()) return std::nullopt;
  try {
    return parse_entry(json, plugin.filename().string(), *stamp);
  } catch (const nlohmann::json::exception&) {  // a field of the wrong type: not a usable entry
    return std::nullopt;
  }
}

void write_index_entry(const std::filesystem::path& plugin, const IndexEntry& entry) {
  const auto stamp = stamp_of(plugin);
  if (!stamp) throw Error("cannot index '" + plugin.string() + "': the file cannot be read");
  nlohmann::json components = nlohmann::json::array();
  for (const auto& [kind, name] : entry.components)
    components.push_back({{"kind", to_string(kind)}, {"name", name}});
  const nlohmann::json json = {
      {"index", kIndexFormat}, {"abi", kAbiVersion},    {"file", plugin.filename().string()},
      {"size", stamp->size},   {"mtime", stamp->mtime}, {"components", components}};
  write_text(index_file_of(plugin), json.dump() + "\n");
}

}  // namespace columba::detail
