#include "world.hpp"

#include <algorithm>
#include <variant>

namespace columba::uav {

namespace {

// A raster would make every report megabytes long; a 41 x 41 grid over the corridor (the box
// around every point the bounds allow) is plenty for a figure.
constexpr int kGridPoints = 41;

nlohmann::json corridor_grid(const Model& m) {
  const double w = m.scenario.half_width;
  const double xs[] = {m.start.x + w * m.nx, m.start.x - w * m.nx, m.goal.x + w * m.nx, m.goal.x - w * m.nx};
  const double ys[] = {m.start.y + w * m.ny, m.start.y - w * m.ny, m.goal.y + w * m.ny, m.goal.y - w * m.ny};
  const auto [x_low, x_high] = std::minmax_element(std::begin(xs), std::end(xs));
  const auto [y_low, y_high] = std::minmax_element(std::begin(ys), std::end(ys));
  nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array(), z = nlohmann::json::array();
  for (int i = 0; i < kGridPoints; ++i) {
    x.push_back(*x_low + (*x_high - *x_low) * i / (kGridPoints - 1));
    y.push_back(*y_low + (*y_high - *y_low) * i / (kGridPoints - 1));
  }
  for (int j = 0; j < kGridPoints; ++j) {
    nlohmann::json row = nlohmann::json::array();
    for (int i = 0; i < kGridPoints; ++i)
      row.push_back(m.terrain->height(x[i].get<double>(), y[j].get<double>()));
    z.push_back(std::move(row));
  }
  return {{"grid", {{"x", x}, {"y", y}, {"z", z}}}};
}

nlohmann::json terrain_of(const Model& m) {
  if (const auto* analytic = std::get_if<AnalyticTerrainSpec>(&m.scenario.terrain))
    return {{"alpha", analytic->alpha}, {"beta", analytic->beta}, {"amplitude", analytic->amplitude}};
  return corridor_grid(m);
}

}  // namespace

nlohmann::json describe_world(const Model& m) {
  nlohmann::json threats = nlohmann::json::array();
  for (const auto& t : m.scenario.threats)
    threats.push_back({{"x", t.x}, {"y", t.y}, {"radius", t.radius}, {"level", t.level}});
  return {{"terrain", terrain_of(m)},
          {"threats", std::move(threats)},
          {"start", {m.start.x, m.start.y, m.start.z}},
          {"goal", {m.goal.x, m.goal.y, m.goal.z}}};
}

}  // namespace columba::uav
