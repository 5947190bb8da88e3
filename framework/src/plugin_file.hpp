#pragma once
// Checks made on a plugin file before the dynamic loader sees it. dlopen() maps an ELF file's
// segments as its program headers describe them; a file cut short (a half-finished copy) then
// faults with SIGBUS at the first touch of the missing pages and takes the host down with it.

#include <filesystem>
#include <optional>
#include <string>

namespace columba::detail {

// Why the file cannot be a loadable plugin (too short for the segments its headers describe),
// or nothing when it looks whole. Files that are not ELF at all are left to the loader's message.
std::optional<std::string> truncation_problem(const std::filesystem::path& file);

}  // namespace columba::detail
