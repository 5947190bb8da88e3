#pragma once
// The scenario's world as the campaign figures draw it (apps/columba/campaign_plot_world.hpp):
// {"terrain": {"alpha", "beta", "amplitude"} for the analytic terrain, or {"grid": {"x", "y", "z"}}
// sampled over the flight corridor for a raster; "threats": [{"x", "y", "radius", "level"}];
// "start", "goal"}. Computed once per problem and added to every report.

#include <nlohmann/json.hpp>

#include "model.hpp"

namespace columba::uav {

nlohmann::json describe_world(const Model& model);

}  // namespace columba::uav
