#pragma once
// The maps shipped with the plugin (maps/*.json), compiled in at build time so that `map=map1`
// works wherever the plugin is installed. The JSON files stay the source of truth: CMake turns
// them into bundled_maps.cpp (from bundled_maps.cpp.in) whenever one changes.

#include <string>
#include <string_view>
#include <vector>

namespace columba::uav {

// The names of the bundled maps (file names without .json), sorted.
std::vector<std::string> bundled_map_names();
// The JSON text of a bundled map; a usage error listing the names for an unknown one.
std::string_view bundled_map(std::string_view name);

}  // namespace columba::uav
