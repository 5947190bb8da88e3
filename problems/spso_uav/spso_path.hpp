#pragma once
// The benchmark's scenario (CreateModel.m) and a read-only view of one candidate path over it.

#include <array>
#include <cstddef>

#include "columba/types.hpp"
#include "spso_terrain.hpp"

namespace columba::spso {

// MyCost.m's drone size: a threat's collision cylinder has radius R + kDroneSize.
constexpr double kDroneSize = 1.0;

struct Threat {
  double x;
  double y;
  double radius;
};

// The fixed scenario of CreateModel.m. Start and goal heights, like the nodes', are above ground.
struct Scenario {
  double start_x = 200.0, start_y = 100.0, start_z = 150.0;
  double goal_x = 800.0, goal_y = 800.0, goal_z = 150.0;
  double z_min = 100.0;
  double z_max = 200.0;
  std::array<Threat, 6> threats{{{400.0, 500.0, 80.0},
                                 {600.0, 200.0, 70.0},
                                 {500.0, 350.0, 80.0},
                                 {350.0, 200.0, 70.0},
                                 {700.0, 550.0, 70.0},
                                 {650.0, 750.0, 80.0}}};
};

// The full path [start, node_1 .. node_n, goal] of a decision vector [x_1..x_n, y_1..y_n,
// z_1..z_n], point k = 0 .. n + 1. Reads x in place, so building one allocates nothing.
class PathView {
 public:
  PathView(const Scenario& scenario, const Terrain& terrain, ConstVectorRef x)
      : scenario_(scenario),
        terrain_(terrain),
        x_(x),
        nodes_(static_cast<std::size_t>(x.size() / 3)) {}

  std::size_t nodes() const { return nodes_; }
  std::size_t points() const { return nodes_ + 2; }

  double x(std::size_t k) const { return pick(k, scenario_.start_x, 0, scenario_.goal_x); }
  double y(std::size_t k) const { return pick(k, scenario_.start_y, 1, scenario_.goal_y); }
  // Height above ground, as in the decision vector.
  double z(std::size_t k) const { return pick(k, scenario_.start_z, 2, scenario_.goal_z); }
  // z + H(round(y), round(x)); requires indexable(k).
  double z_abs(std::size_t k) const { return terrain_.absolute_altitude(x(k), y(k), z(k)); }
  bool indexable(std::size_t k) const { return terrain_.indexable(x(k), y(k)); }

  const Scenario& scenario() const { return scenario_; }
  const Terrain& terrain() const { return terrain_; }

 private:
  double pick(std::size_t k, double start, std::size_t block, double goal) const {
    if (k == 0) return start;
    if (k == nodes_ + 1) return goal;
    return x_[static_cast<Eigen::Index>(block * nodes_ + k - 1)];
  }

  const Scenario& scenario_;
  const Terrain& terrain_;
  ConstVectorRef x_;
  std::size_t nodes_;
};

}  // namespace columba::spso
