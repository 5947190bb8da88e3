// The exports of libcolumba_mission (library.hpp).

#include "library.hpp"

#include <boost/dll/alias.hpp>

namespace columba::mission::library {

Written write_report(const nlohmann::json& report, const std::string& where, Format format,
                     const ExportOptions& options, const std::filesystem::path& file) {
  const Mission mission = mission_from_report(report, where);
  write_mission(mission, format, options, file);
  return {mission.path.size(), mission.threats.size()};
}

}  // namespace columba::mission::library

BOOST_DLL_ALIAS(columba::mission::library::write_report, columba_mission_write_report)
BOOST_DLL_ALIAS(columba::mission::import_mission, columba_mission_import)
