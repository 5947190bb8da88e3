#pragma once
// The free space of the track's cross-sections, seen finely. On scan lines across the track (at
// every station and `lines_per_station − 1` more between each two), the path form's valid() is
// asked on a fine lateral scan (scan_cells across the lateral extent) at a few altitudes. Two
// things come of it:
//
// - Nodes for passages the first level's grid is too coarse to thread. A run of valid scan cells
//   narrower than two grid cells, on a line between the stations either side of a station, gets
//   a node at its middle on that station, where valid: a gap between two threats, a notch cut in
//   a ridge. So the first level sees every passage wider than a scan cell, whatever its own cell
//   size, and the cell size stays a matter of cost, not of what is seen.
// - The corridor of a path: on each line, the connected component (runs that overlap at
//   neighbouring altitudes) its straight segment crosses. Two paths lie in different corridors
//   when they cross some line in different components: on opposite sides of an obstacle there,
//   or through different gaps of a wall.
//
// Everything here is built from valid() alone: it knows nothing of what the obstacles are.

#include <functional>
#include <vector>

#include "columba/thread_pool.hpp"
#include "search.hpp"
#include "station_grid.hpp"

namespace columba::lattice {

struct Scan {
  int cells = 768;            // across the lateral extent
  int rows = 7;               // altitudes, evenly over the workspace's range (1 in 2-D)
  int lines_per_station = 4;  // lines from one station to the next
};

class Passages {
 public:
  // Scans every line; when out_of_time() says so first, it is left incomplete (complete() false:
  // no nodes added, no corridor told apart).
  Passages(const StationGrid& grid, Scan scan, ThreadPool* pool,
           const std::function<bool()>& out_of_time);

  bool complete() const { return complete_; }

  // The nodes for station s (1..W) at the middle of each run narrower than `width` on the lines
  // strictly between stations s − 1 and s + 1, valid at s and not already in `nodes`.
  std::vector<Node> missed(int station, double width, const std::vector<Node>& nodes) const;

  // The component a node of station s lies in on the station's own line, −1 when unknown.
  int component(int station, const Node& node) const;

  // The component the path (start, waypoints, goal) crosses on every line, −1 where unknown.
  std::vector<int> signature(const LatticePath& path, const Node& start, const Node& goal) const;

 private:
  struct Run {
    int row = 0;              // the altitude index
    int first = 0, last = 0;  // scan cells, inclusive
    int component = -1;
  };
  using Line = std::vector<Run>;  // by row, then by first cell

  Line scan_line(double station) const;
  static void label(Line& line);
  int cell_of(double lateral) const;
  double lateral_of(double cell) const;
  double altitude_of(int row) const;
  int component_at(const Line& line, double lateral, double altitude) const;

  const StationGrid& grid_;
  Scan scan_;
  double cell_width_;
  std::vector<Line> lines_;  // line i lies at station i / lines_per_station
  bool complete_ = false;
};

}  // namespace columba::lattice
