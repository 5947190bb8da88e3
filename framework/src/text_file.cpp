#include "columba/internal/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "columba/error.hpp"

namespace columba {

std::string reason_of(int error) { return error != 0 ? std::strerror(error) : "unknown reason"; }

std::string read_text(const std::filesystem::path& path) {
  const auto fail = [&](const std::string& why) {
    return usage_error("cannot read file '" + path.string() + "': " + why);
  };
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw fail("it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(reason_of(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw fail(reason_of(errno));
  return text.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  const auto fail = [](const std::filesystem::path& file, const std::string& why) {
    return Error("cannot write file '" + file.string() + "': " + why);
  };
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw fail(temporary, reason_of(errno));
    out << text;
    if (!out.flush()) throw fail(temporary, reason_of(errno));
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw fail(path, error.message());
}

}  // namespace columba
