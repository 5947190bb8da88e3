#include "passages.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace columba::lattice {

Passages::Passages(const StationGrid& grid, Scan scan, ThreadPool* pool,
                   const std::function<bool()>& out_of_time)
    : grid_(grid),
      scan_(scan),
      cell_width_((grid.lateral_max() - grid.lateral_min()) / scan.cells) {
  if (!grid.has_altitude()) scan_.rows = 1;
  const std::size_t count =
      static_cast<std::size_t>(scan_.lines_per_station) * (grid.stations() + 1) + 1;
  lines_.assign(count, {});
  std::atomic<bool> stopped{false};
  auto scan_one = [&](std::size_t i) {
    if (stopped.load(std::memory_order_relaxed) || out_of_time()) {
      stopped.store(true, std::memory_order_relaxed);
      return;
    }
    lines_[i] = scan_line(static_cast<double>(i) / scan_.lines_per_station);
    label(lines_[i]);
  };
  if (pool != nullptr) {
    pool->parallel_for(count, scan_one);
  } else {
    for (std::size_t i = 0; i < count; ++i) scan_one(i);
  }
  complete_ = !stopped.load();
  if (!complete_) lines_.clear();
}

Passages::Line Passages::scan_line(double station) const {
  Line line;
  Vector point = grid_.point(station, 0, 0);
  for (int row = 0; row < scan_.rows; ++row) {
    bool open = false;
    for (int cell = 0; cell < scan_.cells; ++cell) {
      grid_.place(station, lateral_of(cell), altitude_of(row), point);
      const bool free = grid_.form().valid(point);
      if (free && !open) line.push_back({row, cell, cell, -1});
      if (free) line.back().last = cell;
      open = free;
    }
  }
  return line;
}

// Components over the runs: two runs of neighbouring rows that share a cell are one. Rows are in
// order and each row's runs sorted, so one pass with a union–find over run indices does it.
void Passages::label(Line& line) {
  std::vector<int> parent(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) parent[i] = static_cast<int>(i);
  const auto root = [&parent](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::size_t below = 0;  // first run of the row under the current one
  for (std::size_t i = 0; i < line.size(); ++i) {
    while (below < i && line[below].row < line[i].row - 1) ++below;
    for (std::size_t j = below; j < i && line[j].row == line[i].row - 1; ++j)
      if (line[j].first <= line[i].last && line[i].first <= line[j].last)
        parent[root(static_cast<int>(i))] = root(static_cast<int>(j));
  }
  std::vector<int> number(line.size(), -1);
  int components = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const int r = root(static_cast<int>(i));
    if (number[r] < 0) number[r] = components++;
    line[i].component = number[r];
  }
}

int Passages::cell_of(double lateral) const {
  return static_cast<int>(std::floor((lateral - grid_.lateral_min()) / cell_width_));
}

double Passages::lateral_of(double cell) const {
  return grid_.lateral_min() + (cell + 0.5) * cell_width_;
}

double Passages::altitude_of(int row) const {
  if (scan_.rows == 1) return grid_.altitude_min();
  return grid_.altitude_min() +
         row * (grid_.altitude_max() - grid_.altitude_min()) / (scan_.rows - 1);
}

// The component of the run holding (lateral, altitude): the first row at or above the altitude
// whose run holds the cell (a point clear of the ground is, in most worlds, clear above too).
int Passages::component_at(const Line& line, double lateral, double altitude) const {
  const int cell = cell_of(lateral);
  int row = 0;
  while (row + 1 < scan_.rows && altitude_of(row) < altitude - 1e-9) ++row;
  for (; row < scan_.rows; ++row)
    for (const Run& run : line)
      if (run.row == row && run.first <= cell && cell <= run.last) return run.component;
  return -1;
}

std::vector<Node> Passages::missed(int station, double width,
                                   const std::vector<Node>& nodes) const {
  std::vector<Node> added;
  const auto known = [&](const Node& node) {
    const auto same = [&](const Node& other) {
      return other.lateral == node.lateral && other.altitude == node.altitude;
    };
    return std::any_of(added.begin(), added.end(), same) ||
           std::any_of(nodes.begin(), nodes.end(), same);
  };
  const int per = scan_.lines_per_station;
  for (int i = per * (station - 1) + 1; i < per * (station + 1); ++i) {
    for (const Run& run : lines_[static_cast<std::size_t>(i)]) {
      if ((run.last - run.first + 1) * cell_width_ >= width) continue;
      const double lateral = lateral_of(0.5 * (run.first + run.last));
      const double altitude = grid_.has_altitude() ? altitude_of(run.row) : 0.0;
      Node node{lateral, altitude, grid_.point(station, lateral, altitude)};
      if (!known(node) && grid_.form().valid(node.point)) added.push_back(std::move(node));
    }
  }
  return added;
}

int Passages::component(int station, const Node& node) const {
  if (!complete_) return -1;
  const auto line = static_cast<std::size_t>(station * scan_.lines_per_station);
  return component_at(lines_[line], node.lateral, node.altitude);
}

std::vector<int> Passages::signature(const LatticePath& path, const Node& start,
                                     const Node& goal) const {
  std::vector<int> out(lines_.size(), -1);
  if (!complete_) return out;
  const auto waypoint = [&](std::size_t s) -> const Node& {
    if (s == 0) return start;
    return s <= path.waypoints.size() ? path.waypoints[s - 1] : goal;
  };
  const auto per = static_cast<std::size_t>(scan_.lines_per_station);
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    // The segment from station s to s + 1 is straight: its crossing of a line between them is
    // the interpolation of its ends.
    const std::size_t s = std::min(i / per, path.waypoints.size());
    const double f = static_cast<double>(i - s * per) / static_cast<double>(per);
    const Node& a = waypoint(s);
    const Node& b = f > 0 ? waypoint(s + 1) : a;
    out[i] = component_at(lines_[i], (1 - f) * a.lateral + f * b.lateral,
                          (1 - f) * a.altitude + f * b.altitude);
  }
  return out;
}

}  // namespace columba::lattice
