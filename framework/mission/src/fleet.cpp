#include "columba/mission/fleet.hpp"

#include <algorithm>
#include <cctype>

#include "columba/error.hpp"

namespace columba::mission {

bool is_fleet_report(const nlohmann::json& report) {
  return report.is_object() && report.contains("vehicles") && report["vehicles"].is_array();
}

nlohmann::json vehicle_report(const nlohmann::json& fleet, const nlohmann::json& vehicle) {
  nlohmann::json one = vehicle;
  for (const char* key : {"geo", "world"})
    if (fleet.contains(key)) one[key] = fleet[key];
  return one;
}

bool holds_fleet(Format format) {
  return format == Format::kKml || format == Format::kGeoJson || format == Format::kGpx;
}

std::filesystem::path vehicle_file(const std::filesystem::path& file, const std::string& name,
                                   const std::string& where) {
  const bool valid =
      !name.empty() && name.front() != '.' && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
      });
  if (!valid)
    throw usage_error(where + ": the vehicle name '" + name +
                      "' cannot name a mission file (letters, digits, '-', '_' and '.', not "
                      "starting with '.')");
  return file.parent_path() / (file.stem().string() + "-" + name + file.extension().string());
}

}  // namespace columba::mission
