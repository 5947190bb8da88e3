#include "plot/world.hpp"

#include <algorithm>
#include <iostream>

#include "columba/error.hpp"

namespace columba::cli {

namespace {

double number_at(const nlohmann::json& object, const char* key, const std::string& where) {
  if (!object.contains(key) || !object[key].is_number())
    throw usage_error(where + ": \"" + key + "\" must be a number");
  return object[key].get<double>();
}

std::vector<double> numbers(const nlohmann::json& json, const std::string& where) {
  if (!json.is_array() || json.empty())
    throw usage_error(where + ": expected a non-empty array of numbers");
  std::vector<double> out;
  for (const auto& v : json) {
    if (!v.is_number()) throw usage_error(where + ": expected numbers only");
    out.push_back(v.get<double>());
  }
  return out;
}

std::array<double, 3> point(const nlohmann::json& json, const std::string& where) {
  const auto v = numbers(json, where);
  if (v.size() != 3) throw usage_error(where + ": expected [x, y, z]");
  return {v[0], v[1], v[2]};
}

// The cell of a sorted axis that holds `value`, and the fraction across it (clamped to the grid).
std::pair<std::size_t, double> locate(const std::vector<double>& axis, double value) {
  if (axis.size() == 1) return {0, 0.0};
  const auto upper = std::upper_bound(axis.begin(), axis.end(), value);
  const std::size_t i =
      std::clamp<std::size_t>(static_cast<std::size_t>(upper - axis.begin()), 1, axis.size() - 1) -
      1;
  const double t = (value - axis[i]) / (axis[i + 1] - axis[i]);
  return {i, std::clamp(t, 0.0, 1.0)};
}

}  // namespace

Terrain2D Terrain2D::from_json(const nlohmann::json& grid, const std::string& where) {
  Terrain2D terrain;
  const std::string at = where + ": terrain_grid";
  if (!grid.is_object()) throw usage_error(at + " must be an object {\"x\", \"y\", \"z\"}");
  terrain.xs_ = numbers(grid.value("x", nlohmann::json()), at + ".x");
  terrain.ys_ = numbers(grid.value("y", nlohmann::json()), at + ".y");
  for (const auto* axis : {&terrain.xs_, &terrain.ys_})
    if (!std::is_sorted(axis->begin(), axis->end()) ||
        std::adjacent_find(axis->begin(), axis->end()) != axis->end())
      throw usage_error(at + ": x and y must be increasing");
  const auto& rows = grid.value("z", nlohmann::json());
  if (!rows.is_array() || rows.size() != terrain.ys_.size())
    throw usage_error(at + ".z: expected one row per y value");
  for (const auto& row : rows) {
    terrain.z_.push_back(numbers(row, at + ".z"));
    if (terrain.z_.back().size() != terrain.xs_.size())
      throw usage_error(at + ".z: every row needs one value per x value");
  }
  return terrain;
}

double Terrain2D::height(double x, double y) const {
  const auto [i, tx] = locate(xs_, x);
  const auto [j, ty] = locate(ys_, y);
  const std::size_t i1 = std::min(i + 1, xs_.size() - 1), j1 = std::min(j + 1, ys_.size() - 1);
  const double low = z_[j][i] * (1 - tx) + z_[j][i1] * tx;
  const double high = z_[j1][i] * (1 - tx) + z_[j1][i1] * tx;
  return low * (1 - ty) + high * ty;
}

World world_from_json(const nlohmann::json& json, const std::string& where) {
  if (!json.is_object()) throw usage_error(where + ": a world must be a JSON object");
  World world;
  if (json.contains("terrain_grid"))
    world.terrain = Terrain2D::from_json(json["terrain_grid"], where);
  else if (json.contains("terrain"))
    std::cerr << "columba: warning: " << where << ": \"terrain\" is a description, not heights; "
              << "the figures draw a \"terrain_grid\" (the \"world\" of a report has one) and "
              << "show the paths without terrain\n";
  const std::pair<const char*, std::string*> texts[] = {{"name", &world.name},
                                                        {"description", &world.description}};
  for (const auto& [key, text] : texts)
    if (json.contains(key)) {
      if (!json[key].is_string()) throw usage_error(where + ": \"" + key + "\" must be a string");
      *text = json[key].get<std::string>();
    }
  if (json.contains("start")) world.start = point(json["start"], where + ": start");
  if (json.contains("goal")) world.goal = point(json["goal"], where + ": goal");
  if (json.contains("threats")) {
    if (!json["threats"].is_array()) throw usage_error(where + ": \"threats\" must be an array");
    for (const auto& t : json["threats"])
      world.threats.push_back({number_at(t, "x", where + ": threat"),
                               number_at(t, "y", where + ": threat"),
                               number_at(t, "radius", where + ": threat")});
  }
  return world;
}

}  // namespace columba::cli
