// The front of libcolumba_mission_io (loader.hpp): each call goes there, opened on the first.

#include "columba/mission/loader.hpp"

#include "columba/error.hpp"
#include "columba/internal/sibling_library.hpp"
#include "io.hpp"

namespace columba::mission {

namespace {

// Set by framework/mission/CMakeLists.txt when libcolumba_mission_io is built.
#ifdef COLUMBA_MISSION_IO_BUILT
constexpr bool kMissionsBuilt = true;
#else
constexpr bool kMissionsBuilt = false;
#endif

template <class Signature>
Signature* entry_point(const char* alias) {
  require_missions();
  return sibling_function<Signature>(io::kLibrary, alias);
}

}  // namespace

void require_missions() {
  if (kMissionsBuilt) return;
  throw usage_error(
      "missions were not built: this columba was configured without GDAL and PROJ, which write "
      "and read mission files; install them (Debian: libgdal-dev, libproj-dev) and configure "
      "with -DCOLUMBA_WITH_GDAL=ON");
}

Written write_report_mission(const nlohmann::json& report, const std::string& where, Format format,
                             const ExportOptions& options, const std::filesystem::path& file) {
  static auto* const write = entry_point<io::WriteReport>(io::kWriteReport);
  return write(report, where, format, options, file);
}

Written write_fleet_report_mission(const nlohmann::json& report, const std::string& where,
                                   Format format, const ExportOptions& options,
                                   const std::filesystem::path& file) {
  static auto* const write = entry_point<io::WriteReport>(io::kWriteFleet);
  return write(report, where, format, options, file);
}

Vector import_fleet_mission_file(const Problem& problem, const std::filesystem::path& file,
                                 Format format, const ImportSettings& settings) {
  static auto* const read = entry_point<io::Import>(io::kImportFleet);
  return read(problem, file, format, settings);
}

Vector import_mission_file(const Problem& problem, const std::filesystem::path& file, Format format,
                           const ImportSettings& settings) {
  static auto* const read = entry_point<io::Import>(io::kImport);
  return read(problem, file, format, settings);
}

}  // namespace columba::mission
