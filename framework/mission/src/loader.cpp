#include "mission_library.hpp"

#include "columba/sibling_library.hpp"

namespace columba::cli {

using namespace mission::library;

Written write_report_mission(const nlohmann::json& report, const std::string& where,
                             mission::Format format, const mission::ExportOptions& options,
                             const std::filesystem::path& file) {
  static auto* const write = sibling_function<WriteReport>(kFile, kWriteReport);
  return write(report, where, format, options, file);
}

Vector import_mission_file(const Problem& problem, const std::filesystem::path& file,
                           mission::Format format, const mission::ImportSettings& settings) {
  static auto* const read = sibling_function<Import>(kFile, kImport);
  return read(problem, file, format, settings);
}

}  // namespace columba::cli
