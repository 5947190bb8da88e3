#pragma once
// The plugin index: beside each plugin file `columba_X.so`, an entry `columba_X.so.index.json`
// naming the components the file provides, so that the registry opens only the files a command
// needs. An entry is written when the plugin is built (columba_add_plugin runs
// `columba plugins index FILE`) and again when it is installed (the installed file's size and
// time); it reads
//
//   {"index": 1, "abi": 3, "file": "columba_pso.so", "size": 204816, "mtime": 1765800000,
//    "components": [{"kind": "solver", "name": "pso"}]}
//
// It is trusted only while it describes the file beside it: the same name, size and modification
// time (whole seconds, as CMake's install step can read them) and this framework's ABI version.
// Anything else (no entry, a malformed one, a rebuilt or replaced file) and the registry opens the
// file as it would without an index.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "columba/plugin.hpp"

namespace columba::detail {

struct IndexEntry {
  std::vector<std::pair<ComponentKind, std::string>> components;
};

std::filesystem::path index_file_of(const std::filesystem::path& plugin);

// The entry of `plugin` when there is one and it still describes the file; nothing otherwise.
std::optional<IndexEntry> read_index_entry(const std::filesystem::path& plugin);

// Writes the entry of `plugin` (its current size and time), replacing any old one.
void write_index_entry(const std::filesystem::path& plugin, const IndexEntry& entry);

}  // namespace columba::detail
