#include "columba/campaign/provenance.hpp"

#include <sys/stat.h>
#include <sys/utsname.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <set>

#include "columba/error.hpp"
#include "columba/thread_pool.hpp"

namespace columba::campaign {

namespace {

void add_first_seen(std::vector<std::string>& list, const nlohmann::json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end() || !it->is_string()) return;
  const std::string value = it->get<std::string>();
  if (std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
}

void add_plugins(std::set<std::string>& plugins, const nlohmann::json& record) {
  const auto it = record.find("plugins");
  if (it == record.end() || !it->is_array()) return;
  for (const auto& plugin : *it)
    if (plugin.is_object() && plugin.value("name", nlohmann::json()).is_string() &&
        plugin.value("version", nlohmann::json()).is_string())
      plugins.insert(plugin["name"].get<std::string>() + " " +
                     plugin["version"].get<std::string>());
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const auto first = line.find_first_not_of(" \t", colon + 1);
    return first == std::string::npos ? std::string() : line.substr(first);
  }
  return {};
}

}  // namespace

RecordProvenance provenance_of(const std::vector<nlohmann::json>& records) {
  RecordProvenance out;
  std::set<std::string> plugins;
  for (const auto& record : records) {
    add_first_seen(out.commits, record, "commit");
    add_first_seen(out.columba_versions, record, "columba_version");
    add_plugins(plugins, record);
  }
  out.plugins.assign(plugins.begin(), plugins.end());
  return out;
}

std::string machine_description() {
  struct utsname name {};
  std::string text = ::uname(&name) == 0
                         ? std::string(name.sysname) + " " + name.release + " " + name.machine
                         : std::string("unknown system");
  const int cores = ThreadPool::hardware_threads();
  text += ", " + std::to_string(cores) + (cores == 1 ? " core" : " cores");
  if (const std::string model = cpu_model(); !model.empty()) text += ", " + model;
  return text;
}

std::string modification_date(const std::filesystem::path& file) {
  struct stat status {};
  if (::stat(file.c_str(), &status) != 0)
    throw usage_error(file.string() + ": cannot read its date: " + std::strerror(errno));
  std::tm utc{};
  ::gmtime_r(&status.st_mtime, &utc);
  char date[11];
  std::strftime(date, sizeof date, "%Y-%m-%d", &utc);
  return date;
}

}  // namespace columba::campaign
