#pragma once
// The lattice's geometry: W stations evenly spaced along the horizontal start–goal line, and at
// each a grid of lateral offsets (along the horizontal normal) times absolute altitudes (the last
// coordinate of a 3-D workspace; a 2-D workspace has offsets only).
//
//   node (s, i, k) = base_s + lateral_i · n̂  (+ altitude_k as the last coordinate)
//   base_s = start + s/(W + 1) · (goal − start)   (horizontally; s = 1..W)
//
// A level of the search is such a grid, uniform or restricted to a window around a path found at
// a coarser level. Nodes the path form calls invalid are dropped: they lie outside what the
// decision vector can encode or inside an obstacle, where the cost only adds a penalty.

#include <vector>

#include "columba/path.hpp"

namespace columba::lattice {

struct Node {
  double lateral = 0;
  double altitude = 0;
  Vector point;  // in the workspace's coordinates
};

class StationGrid {
 public:
  explicit StationGrid(const PathForm& form);

  const PathForm& form() const { return form_; }
  int stations() const { return stations_; }
  bool has_altitude() const { return dimension_ == 3; }
  double spacing() const { return spacing_; }  // horizontal distance between stations
  // The lateral offsets and altitudes the workspace allows.
  double lateral_min() const { return lateral_min_; }
  double lateral_max() const { return lateral_max_; }
  double altitude_min() const { return altitude_min_; }
  double altitude_max() const { return altitude_max_; }
  // Lateral offset and altitude of a workspace point (the start and the goal: 0 and their own).
  double lateral_of(const Vector& p) const;

  // The point at a station (fractional stations lie between two: s + 0.5 is midway to s + 1).
  Vector point(double station, double lateral, double altitude) const;
  // The same into `p` (of the workspace's dimension), without allocating: for scans.
  void place(double station, double lateral, double altitude, Vector& p) const;

  // The valid nodes of one station on the grid lateral0 + i·dl, altitude0 + k·dz clipped to the
  // workspace. When none is valid, every node is kept, so that a path still exists.
  std::vector<Node> nodes(int station, double lateral0, double dl, int lateral_count,
                          double altitude0, double dz, int altitude_count) const;

 private:
  const PathForm& form_;
  int stations_, dimension_;
  Vector start_, goal_;
  Vector track_;           // goal − start, horizontally
  Vector along_, normal_;  // horizontal unit vectors (dimension_ entries, last 0 in 3-D)
  double spacing_ = 0;
  double lateral_min_ = 0, lateral_max_ = 0, altitude_min_ = 0, altitude_max_ = 0;
};

}  // namespace columba::lattice
