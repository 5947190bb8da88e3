#pragma once
// Not part of the SDK: whole-file reading and writing is internal to Columba's own tree
// (framework/internal/include/columba/internal/text_file.hpp, not installed). This copy of its
// declarations keeps code built against an earlier SDK building for one more version; libcolumba
// still exports the functions. Read and write files with the standard library instead.

#pragma message( \
    "columba/text_file.hpp is not part of the Columba SDK and goes in the next version; use the standard library's file streams")

#include <filesystem>
#include <string>

namespace columba {

// The reason for a failed system call, from its errno ("unknown reason" when it set none).
std::string reason_of(int error);

// A file's whole content. A missing, unreadable or directory path is a usage error (exit 2)
// naming the file and the reason.
std::string read_text(const std::filesystem::path& path);

// Writes text to path.tmp, then renames it over path. A failure is an Error (exit 1) naming the
// file and why.
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace columba
