// The exports of libcolumba_mission_io (io.hpp).

#include "io.hpp"

#include <boost/dll/alias.hpp>

#include "columba/mission/fleet.hpp"

namespace columba::mission::io {

Written write_report(const nlohmann::json& report, const std::string& where, Format format,
                     const ExportOptions& options, const std::filesystem::path& file) {
  const Mission mission = mission_from_report(report, where);
  write_mission(mission, format, options, file);
  return {mission.path.size(), mission.threats.size()};
}

Written write_fleet(const nlohmann::json& report, const std::string& where, Format format,
                    const ExportOptions& options, const std::filesystem::path& file) {
  const std::vector<Mission> missions = missions_from_fleet_report(report, where);
  write_missions(missions, format, options, file);
  Written written{0, missions.front().threats.size()};
  for (const Mission& m : missions) written.vertices += m.path.size();
  return written;
}

}  // namespace columba::mission::io

BOOST_DLL_ALIAS(columba::mission::io::write_report, columba_mission_write_report)
BOOST_DLL_ALIAS(columba::mission::import_mission, columba_mission_import)
BOOST_DLL_ALIAS(columba::mission::io::write_fleet, columba_mission_write_fleet)
BOOST_DLL_ALIAS(columba::mission::import_fleet_mission, columba_mission_import_fleet)
