// lattice: an exact dynamic programme over a lattice of waypoints, refined coarse to fine.
//
// The problem's path form (columba/path.hpp) gives start, goal, workspace, validity and the cost
// as a sum of vertex and segment terms. The lattice puts the W waypoints on W stations evenly
// spaced along the start–goal line, each with a grid of lateral offsets × altitudes, and finds the
// cheapest path through it exactly (search.hpp). Then, level by level, it halves both grid steps
// in a window of ±band cells around the best path so far and searches again; the window holds that
// path, so a level never makes it worse. Steps between stations are bounded by slopes (lateral
// and vertical change per unit of station spacing), which keeps each search near-linear in the
// node count and rules out paths no vehicle would fly.
//
// What it leaves to a local refiner: the waypoints stay on their stations (evenly spaced along
// the track) and on the finest grid; `lattice -> nlopt:LD_SLSQP` polishes both.
//
// Budget: one evaluation is W + 1 segment costs (a whole path's worth), charged as the search
// goes, keeping one in reserve; each level's path is then scored through the evaluator (one
// evaluation), which also writes the trace row. When the budget runs out during a level, the best
// path of the levels before it is the result (the straight line, if the first level could not
// finish). The time budget is read before each station's nodes are built and before each node is
// relaxed, so a level too large for the time left ends the same way; the memory of the largest
// level is estimated before the first is built (a lattice beyond the machine is a usage error).
// Deterministic: no random numbers, and the search does not depend on the thread count.
//
// Timing the cost (RunSettings::time_cost): each level's validity tests and its search are
// timed as two batches of the problem's work (evaluator.hpp's CostClock).

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "columba/error.hpp"
#include "columba/evaluator.hpp"
#include "columba/memory.hpp"
#include "columba/plugin.hpp"
#include "search.hpp"
#include "station_grid.hpp"

namespace columba::lattice {
namespace {

class Lattice final : public Solver {
 public:
  static OptionSet options() {
    return OptionSet()
        .integer("lateral_cells", 40, 1, 10000,
                 "first level: cells across the workspace's lateral extent")
        .integer("vertical_cells", 24, 1, 10000,
                 "first level: cells over the workspace's altitude range (3-D workspaces)")
        .integer("levels", 4, 0, 30, "refinement levels after the first, each halving the steps")
        .integer("band", 3, 1, 1000, "half-width of a refinement window, in cells of its level")
        .real("lateral_slope", 1.0, Range::above(0.0),
              "largest lateral change between stations, per unit of station spacing")
        .real("vertical_slope", 1.5, Range::above(0.0),
              "largest altitude change between stations, per unit of station spacing");
  }

  explicit Lattice(const Options& o)
      : lateral_cells_(static_cast<int>(o.integer("lateral_cells"))),
        vertical_cells_(static_cast<int>(o.integer("vertical_cells"))),
        levels_(static_cast<int>(o.integer("levels"))),
        band_(static_cast<int>(o.integer("band"))),
        lateral_slope_(o.real("lateral_slope")),
        vertical_slope_(o.real("vertical_slope")) {}

  std::string name() const override { return "lattice"; }
  std::string extra_info() const override {
    std::ostringstream out;
    // Said before the workspace is known, so the altitude settings are marked as 3-D only.
    out << lateral_cells_ << " lateral cells, " << levels_ << " refinement levels (band " << band_
        << "), lateral slope " << lateral_slope_ << "; in 3-D also " << vertical_cells_
        << " vertical cells, vertical slope " << vertical_slope_;
    return out.str();
  }
  Requirements requirements() const override {
    Requirements needs;
    needs.path = true;
    needs.path_decomposition = true;
    return needs;
  }

  Result solve(const Problem& problem, const std::vector<Vector>& start,
               Context& context) override {
    const PathForm& form = *problem.path_form();
    const StationGrid grid(form);
    Evaluator& evaluator = context.evaluator();
    for (const Vector& point : start) evaluator.evaluate(point);  // a given start competes too

    const Node from{0.0, altitude_of(grid, form.start()), form.start()};
    const Node to{grid.lateral_of(form.goal()), altitude_of(grid, form.goal()), form.goal()};
    // One evaluation stays in reserve so that the path found can always be scored.
    std::int64_t unpaid = 0;  // segment costs not yet charged as a whole evaluation
    const auto charge = [&](std::int64_t segments) {
      unpaid += segments;
      const std::int64_t per_evaluation = form.waypoint_count() + 1;
      const std::int64_t due = unpaid / per_evaluation;
      const std::int64_t affordable = std::max<std::int64_t>(evaluator.remaining() - 1, 0);
      unpaid %= per_evaluation;
      evaluator.charge(std::min(due, affordable));
      return due <= affordable && !evaluator.time_up();
    };

    require_memory(level_bytes(grid, form),
                   "lateral_cells = " + std::to_string(lateral_cells_) + ", vertical_cells = " +
                       std::to_string(vertical_cells_) + ", band = " + std::to_string(band_) +
                       " on " + std::to_string(grid.stations()) + " stations");
    const auto out_of_time = [&evaluator] { return evaluator.time_up(); };
    double dl = (grid.lateral_max() - grid.lateral_min()) / lateral_cells_;
    double dz = (grid.altitude_max() - grid.altitude_min()) / vertical_cells_;
    LatticePath best;
    bool found = false;
    for (int level = 0; level <= levels_ && context.next_iteration_allowed(); ++level) {
      std::vector<std::vector<Node>> layers;
      {
        const Evaluator::CostClock validity_tests(evaluator);  // each node asks valid()
        layers = level_layers(grid, level, best, dl, dz, out_of_time);
      }
      if (layers.empty()) break;  // the time ran out while the level's nodes were tested
      std::int64_t nodes = 0;
      for (const auto& layer : layers) nodes += static_cast<std::int64_t>(layer.size());
      // The slopes bound the steps, but a level may always move by one of its cells.
      const StepBounds bounds{std::max(lateral_slope_ * grid.spacing(), dl),
                              std::max(vertical_slope_ * grid.spacing(), dz)};
      LatticePath path;
      bool searched = false;
      {
        // Timed as one batch of the problem's work: the search is its segment and vertex
        // costs, beside which its comparisons (a few ns per segment) are not worth two clock
        // reads each.
        const Evaluator::CostClock segment_costs(evaluator);
        searched =
            find_path(form, layers, from, to, bounds, evaluator.pool(), charge, out_of_time, path);
      }
      if (!searched) break;
      if (!found || path.cost <= best.cost) best = std::move(path);
      found = true;
      evaluator.evaluate(decision_of(form, best));
      context.end_iteration(nodes, "level " + std::to_string(level));
      dl /= 2;
      dz /= 2;
    }
    if (!found) evaluator.evaluate(decision_of(form, straight_line(grid)));
    return context.finish(StopReason::finished);
  }

 private:
  static double altitude_of(const StationGrid& grid, const Vector& p) {
    return grid.has_altitude() ? p[2] : 0.0;
  }

  // The memory of the largest level, before any is built: each node (two coordinates and a
  // point of its own, some 40 + 8 D bytes) is held up to four times (the valid and all nodes of
  // a station, the layers, the search's copy), with its best cost, parent and segment count.
  double level_bytes(const StationGrid& grid, const PathForm& form) const {
    const double per_node = 4 * (40.0 + 8.0 * static_cast<double>(form.start().size())) + 20;
    const double altitudes = grid.has_altitude() ? 1.0 : 0.0;
    const double first = (lateral_cells_ + 1.0) * (altitudes * vertical_cells_ + 1.0);
    const double window = (2.0 * band_ + 1) * (altitudes * 2.0 * band_ + 1);
    const double nodes = std::max(first, levels_ > 0 ? window : 0.0);
    return per_node * nodes * grid.stations();
  }

  // The valid nodes of every station: the whole grid at level 0, then windows around the best
  // path. Empty when out_of_time() said so before a station.
  std::vector<std::vector<Node>> level_layers(const StationGrid& grid, int level,
                                              const LatticePath& best, double dl, double dz,
                                              const std::function<bool()>& out_of_time) const {
    std::vector<std::vector<Node>> layers;
    for (int s = 1; s <= grid.stations(); ++s) {
      if (out_of_time()) return {};
      layers.push_back(
          level == 0 ? grid.nodes(s, grid.lateral_min(), dl, lateral_cells_ + 1,
                                  grid.altitude_min(), dz, vertical_cells_ + 1)
                     : window(grid, best.waypoints[static_cast<std::size_t>(s - 1)], s, dl, dz));
    }
    return layers;
  }

  std::vector<Node> window(const StationGrid& grid, const Node& centre, int station, double dl,
                           double dz) const {
    return grid.nodes(station, centre.lateral - band_ * dl, dl, 2 * band_ + 1,
                      centre.altitude - band_ * dz, dz, 2 * band_ + 1);
  }

  static LatticePath straight_line(const StationGrid& grid) {
    LatticePath path;
    const double t_start = grid.has_altitude() ? grid.point(0, 0, 0)[2] : 0.0;
    for (int s = 1; s <= grid.stations(); ++s)
      path.waypoints.push_back({0.0, t_start, grid.point(s, 0.0, t_start)});
    return path;
  }

  static Vector decision_of(const PathForm& form, const LatticePath& path) {
    std::vector<Vector> points;
    for (const Node& node : path.waypoints) points.push_back(node.point);
    return form.waypoints_to_decision(points);
  }

  int lateral_cells_, vertical_cells_, levels_, band_;
  double lateral_slope_, vertical_slope_;
};

}  // namespace
}  // namespace columba::lattice

COLUMBA_PLUGIN(columba::solver_component<columba::lattice::Lattice>(
    "lattice", "1.0.0",
    "exact dynamic programme over a station lattice of waypoints, refined coarse to fine "
    "(needs a path form with a decomposed cost)"))
