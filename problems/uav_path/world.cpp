#include "world.hpp"

#include <algorithm>
#include <cmath>

namespace columba::uav {

namespace {

// Every report carries the world, so the grid is a figure's worth, not the model's: 61 x 61
// heights (about 1.7 km apart on the bundled maps), every number rounded to 0.1 m, keep the
// world near 25 kB.
constexpr int kGridPoints = 61;
constexpr double kPerKm = 1e4;  // 0.1 m

// k / 10⁴ (not k · 10⁻⁴) is the double nearest the decimal, so the JSON holds "6.773", not
// "6.773000000000001".
double rounded(double km) { return std::round(km * kPerKm) / kPerKm; }

struct Box {
  double x0, x1, y0, y1;
};

// The corridor (the box around every point the bounds allow) and the threat circles, with a
// margin, so that a figure framed on the paths and the threats lies inside the grid.
Box figure_box(const std::vector<const Model*>& models) {
  Box box{INFINITY, -INFINITY, INFINITY, -INFINITY};
  auto cover = [&](double x, double y, double r) {
    box.x0 = std::min(box.x0, x - r), box.x1 = std::max(box.x1, x + r);
    box.y0 = std::min(box.y0, y - r), box.y1 = std::max(box.y1, y + r);
  };
  for (const Model* path : models) {
    const double w = path->scenario.half_width;
    for (const double side : {w, -w}) {
      cover(path->start.x + side * path->nx, path->start.y + side * path->ny, 0);
      cover(path->goal.x + side * path->nx, path->goal.y + side * path->ny, 0);
    }
  }
  const Model& m = *models.front();
  for (int k = 0; k < m.threat_count(); ++k)
    cover(m.threat_x[k], m.threat_y[k], m.threat_radius[k]);
  const double margin = 0.05 * std::max(box.x1 - box.x0, box.y1 - box.y0);
  return {box.x0 - margin, box.x1 + margin, box.y0 - margin, box.y1 + margin};
}

nlohmann::json terrain_grid(const std::vector<const Model*>& models) {
  const Model& m = *models.front();
  const Box box = figure_box(models);
  std::vector<double> xs(kGridPoints), ys(kGridPoints);
  for (int i = 0; i < kGridPoints; ++i) {
    xs[i] = rounded(box.x0 + (box.x1 - box.x0) * i / (kGridPoints - 1));
    ys[i] = rounded(box.y0 + (box.y1 - box.y0) * i / (kGridPoints - 1));
  }
  nlohmann::json z = nlohmann::json::array();
  for (const double y : ys) {
    nlohmann::json row = nlohmann::json::array();
    for (const double x : xs) row.push_back(rounded(m.terrain->height(x, y)));
    z.push_back(std::move(row));
  }
  return {{"x", xs}, {"y", ys}, {"z", std::move(z)}};
}

}  // namespace

nlohmann::json describe_shared_world(const std::vector<const Model*>& models) {
  nlohmann::json threats = nlohmann::json::array();
  for (const auto& t : models.front()->scenario.threats)
    threats.push_back({{"x", t.x}, {"y", t.y}, {"radius", t.radius}, {"level", t.level}});
  nlohmann::json world = {{"terrain_grid", terrain_grid(models)}, {"threats", std::move(threats)}};
  // The scenario's own words, for a page that names the map it draws.
  const Scenario& scenario = models.front()->scenario;
  if (!scenario.name.empty()) world["name"] = scenario.name;
  if (!scenario.description.empty()) world["description"] = scenario.description;
  return world;
}

nlohmann::json describe_world(const Model& m) {
  nlohmann::json world = describe_shared_world({&m});
  world["start"] = {m.start.x, m.start.y, m.start.z};
  world["goal"] = {m.goal.x, m.goal.y, m.goal.z};
  return world;
}

}  // namespace columba::uav
