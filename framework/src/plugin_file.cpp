#include "plugin_file.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <vector>

namespace columba::detail {

std::optional<std::string> truncation_problem(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  Elf64_Ehdr header{};
  if (!in.read(reinterpret_cast<char*>(&header), sizeof header)) return std::nullopt;
  if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 || header.e_ident[EI_CLASS] != ELFCLASS64)
    return std::nullopt;
  const auto needed = [&](std::uint64_t end) {
    return "is truncated: " + std::to_string(size) + " bytes, but its headers describe " +
           std::to_string(end) + "; copy or rebuild it again";
  };
  const std::uint64_t headers_end =
      header.e_phoff + std::uint64_t{header.e_phnum} * header.e_phentsize;
  if (header.e_phentsize != sizeof(Elf64_Phdr) || headers_end > size) return needed(headers_end);
  std::vector<Elf64_Phdr> segments(header.e_phnum);
  in.seekg(static_cast<std::streamoff>(header.e_phoff));
  in.read(reinterpret_cast<char*>(segments.data()),
          static_cast<std::streamsize>(segments.size() * sizeof(Elf64_Phdr)));
  for (const auto& segment : segments)
    if (segment.p_type == PT_LOAD && segment.p_offset + segment.p_filesz > size)
      return needed(segment.p_offset + segment.p_filesz);
  return std::nullopt;
}

}  // namespace columba::detail
