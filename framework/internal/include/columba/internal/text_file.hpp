#pragma once
// Whole text files read and written with errors that name them: what the CLI, the registry's
// plugin index and the mission writers share, so a failure reads the same wherever it happens.
//
// Internal to Columba's own tree (framework/internal/include is not installed).

#include <filesystem>
#include <string>

namespace columba {

// The reason for a failed system call, from its errno ("unknown reason" when it set none).
std::string reason_of(int error);

// A file's whole content. A missing, unreadable or directory path is a usage error (exit 2)
// naming the file and the reason: what a file is read for is the caller's input.
std::string read_text(const std::filesystem::path& path);

// Writes text to path.tmp, then renames it over path, so a reader never sees half a file and an
// interrupted write leaves the old one. A failure is an Error (exit 1) naming the file and why.
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace columba
