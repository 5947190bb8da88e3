#include "columba/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "columba/error.hpp"

namespace columba {

namespace {

// A field of /proc/meminfo in bytes ("MemAvailable:  123456 kB").
std::optional<double> meminfo_bytes(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) != 0) continue;
    std::istringstream fields(line.substr(key.size() + 1));
    double kilobytes = 0;
    if (fields >> kilobytes) return kilobytes * 1024.0;
  }
  return std::nullopt;
}

// The address space left under RLIMIT_AS: the limit less what the process maps already.
std::optional<double> address_space_left() {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
  std::ifstream statm("/proc/self/statm");
  double pages = 0;
  if (!(statm >> pages)) return std::nullopt;
  const double mapped = pages * static_cast<double>(sysconf(_SC_PAGESIZE));
  return std::max(static_cast<double>(limit.rlim_cur) - mapped, 0.0);
}

// COLUMBA_MEMORY_LIMIT: bytes, or a number with a K, M or G suffix (powers of 1024).
std::optional<double> documented_limit() {
  const char* text = std::getenv("COLUMBA_MEMORY_LIMIT");
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  double value = std::strtod(text, &end);
  const char suffix = static_cast<char>(std::toupper(static_cast<unsigned char>(*end)));
  if (suffix == 'K' || suffix == 'M' || suffix == 'G') {
    value *= suffix == 'K' ? 1024.0 : suffix == 'M' ? 1048576.0 : 1073741824.0;
    ++end;
  }
  if (end == text || *end != '\0' || !(value >= 0) || value > 1e300)
    throw usage_error(std::string("COLUMBA_MEMORY_LIMIT = '") + text +
                      "' is not a number of bytes (a K, M or G suffix allowed: 3G)");
  return value;
}

std::string gigabytes(double bytes) {
  std::ostringstream out;
  // Fixed for what a machine may have, scientific beyond (a product of options can be 1e300).
  out.setf(bytes < 1e15 ? std::ios::fixed : std::ios::scientific, std::ios::floatfield);
  out.precision(bytes < 1e10 ? 1 : 0);
  out << bytes / 1e9 << " GB";
  return out.str();
}

}  // namespace

std::optional<double> available_memory_bytes() {
  std::optional<double> available;
  for (const std::optional<double> bound :
       {meminfo_bytes("MemAvailable"), address_space_left(), documented_limit()})
    if (bound) available = available ? std::min(*available, *bound) : *bound;
  return available;
}

void require_memory(double bytes, const std::string& what) {
  const std::optional<double> available = available_memory_bytes();
  if (!available || !(bytes > *available)) return;
  throw usage_error(what + " would need about " + gigabytes(bytes) +
                    " of memory; this machine can give " + gigabytes(*available) +
                    " (MemAvailable, ulimit -v, COLUMBA_MEMORY_LIMIT): lower it");
}

}  // namespace columba
