#pragma once
// The scenario's world as figures draw it, in the report's "world" key (docs/plugins.md, "Report
// keys"): {"terrain_grid": {"x": [...], "y": [...], "z": [[z(x0, y0), z(x1, y0), ...], ...]},
// the terrain sampled from the model's own terrain (analytic or raster) over the corridor and the
// threats; "threats": [{"x", "y", "radius", "level"}]; "start", "goal": [x, y, z]}. Computed once
// per problem and added to every report, so a figure needs no terrain formula of its own.

#include <nlohmann/json.hpp>
#include <vector>

#include "model.hpp"

namespace columba::uav {

nlohmann::json describe_world(const Model& model);

// The world under several paths over one terrain (a fleet's vehicles): the grid covers every
// model's corridor and the threats; without start and goal, which each path carries itself.
nlohmann::json describe_shared_world(const std::vector<const Model*>& models);

}  // namespace columba::uav
