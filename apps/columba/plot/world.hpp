#pragma once
// What a path figure draws under the paths: the terrain and the threat cylinders of a path
// problem's world. The problem describes it in its report as an optional "world" object (the
// report keys of docs/plugins.md), or the user gives the same object in a file
// (`columba plot --world LABEL=FILE.json`, e.g. the "world" of a `columba evaluate` report):
//
//   {"terrain_grid": {"x": [x0, ...], "y": [y0, ...], "z": [[z(x0,y0), z(x1,y0), ...], ...]},
//    "threats": [{"x": 36, "y": 42, "radius": 8}, ...],
//    "start": [18, 20, 2], "goal": [90, 105, 2], "name": "map1", "description": "..."}
//
// Every key is optional: a figure draws what is there. The terrain is the problem's to sample;
// between grid points it is interpolated bilinearly, outside the grid held at the edge.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace columba::cli {

struct ThreatCircle {
  double x = 0, y = 0, radius = 0;
};

class Terrain2D {
 public:
  // The "terrain_grid" object above; `where` names the source in errors.
  static Terrain2D from_json(const nlohmann::json& json, const std::string& where);
  double height(double x, double y) const;
  const std::vector<double>& xs() const { return xs_; }
  const std::vector<double>& ys() const { return ys_; }
  const std::vector<std::vector<double>>& heights() const { return z_; }  // [j][i]

 private:
  std::vector<double> xs_, ys_;
  std::vector<std::vector<double>> z_;  // z_[j][i] at (xs_[i], ys_[j])
};

struct World {
  std::string name, description;  // the scenario's, shown as text by `columba view`
  std::optional<Terrain2D> terrain;
  std::vector<ThreatCircle> threats;
  std::optional<std::array<double, 3>> start, goal;
};

World world_from_json(const nlohmann::json& json, const std::string& where);

}  // namespace columba::cli
