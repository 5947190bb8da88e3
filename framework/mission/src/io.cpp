// The exports of libcolumba_mission_io (io.hpp).

#include "io.hpp"

#include <boost/dll/alias.hpp>

namespace columba::mission::io {

Written write_report(const nlohmann::json& report, const std::string& where, Format format,
                     const ExportOptions& options, const std::filesystem::path& file) {
  const Mission mission = mission_from_report(report, where);
  write_mission(mission, format, options, file);
  return {mission.path.size(), mission.threats.size()};
}

}  // namespace columba::mission::io

BOOST_DLL_ALIAS(columba::mission::io::write_report, columba_mission_write_report)
BOOST_DLL_ALIAS(columba::mission::import_mission, columba_mission_import)
