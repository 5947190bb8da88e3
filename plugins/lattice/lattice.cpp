// lattice: an exact dynamic programme over a lattice of waypoints, refined coarse to fine, in
// several corridors.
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
// The first level sees every passage: a fine scan of each station's cross-section adds a node to
// every free run the grid misses (passages.hpp), so a gap narrower than a cell is searched too.
// And it keeps several corridors: the cheapest path of each of the `corridors` cheapest corridors
// (distinct in which side of each obstacle and which gap they take, corridors.hpp) is refined on
// its own. The best refined path is the result; the others, those within `corridor_slack` of it,
// are the result's candidates, which a multi-start stage polishes too
// (`lattice -> nlopt:LD_SLSQP[starts=4]`): the corridor whose lattice path is cheapest is not
// always the one whose polished path is.
//
// What it leaves to a local refiner: the waypoints stay on their stations (evenly spaced along
// the track) and on the finest grid; `lattice -> nlopt:LD_SLSQP` polishes both.
//
// Budget: one evaluation is W + 1 segment costs (a whole path's worth), charged as the search
// goes, keeping one per path still to be scored in reserve; each level's path is then scored
// through the evaluator (one evaluation), which also writes the trace row. When the budget runs
// out during a level, the best path of the levels before it is the result (the straight line, if
// the first level could not finish). The time budget is read before each station's nodes are
// built and before each node is relaxed, so a level too large for the time left ends the same
// way; the memory of the largest level is estimated before the first is built (a lattice beyond
// the machine is a usage error). Deterministic: no random numbers, and the search does not depend
// on the thread count.
//
// Timing the cost (RunSettings::time_cost): each level's validity tests and its search are
// timed as two batches of the problem's work (evaluator.hpp's CostClock).

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>

#include "columba/error.hpp"
#include "columba/evaluator.hpp"
#include "columba/memory.hpp"
#include "columba/plugin.hpp"
#include "corridors.hpp"
#include "passages.hpp"
#include "search.hpp"
#include "station_grid.hpp"

namespace columba::lattice {
namespace {

// Scan lines from one station to the next: at 4, a wall of obstacles thinner than the station
// spacing still lies across some line.
constexpr int kLinesPerStation = 4;

// What one run keeps as it goes: the grid, the search's control, its evaluator.
struct Run {
  const PathForm& form;
  const StationGrid& grid;
  Evaluator& evaluator;
  SearchControl control;
  Node from, to;
  std::int64_t reserve = 1;  // evaluations kept back for paths still to be scored
  bool refused = false;      // a charge went beyond the evaluation budget
};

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
        .real("lateral_slope", 1.5, Range::above(0.0),
              "largest lateral change between stations, per unit of station spacing")
        .real("vertical_slope", 1.5, Range::above(0.0),
              "largest altitude change between stations, per unit of station spacing")
        .integer("scan_cells", 768, 0, 100000,
                 "first level: scan cells across the lateral extent, to find passages narrower "
                 "than a lattice cell (0: no scan, and one corridor)")
        .integer("scan_rows", 7, 1, 1000,
                 "altitudes of the scan, over the workspace's range (3-D workspaces)")
        .integer("corridors", 4, 1, 64, "distinct corridors refined, cheapest first")
        .real("corridor_spread", 4.0, Range::above(0.0),
              "first-level cells: two paths of one open space are distinct corridors when, on "
              "average over the stations, half this apart laterally or in altitude")
        .real("corridor_slack", 0.2, Range::at_least(0.0),
              "a refined corridor becomes a candidate when its cost is within this fraction of "
              "the best");
  }

  explicit Lattice(const Options& o)
      : lateral_cells_(static_cast<int>(o.integer("lateral_cells"))),
        vertical_cells_(static_cast<int>(o.integer("vertical_cells"))),
        levels_(static_cast<int>(o.integer("levels"))),
        band_(static_cast<int>(o.integer("band"))),
        scan_cells_(static_cast<int>(o.integer("scan_cells"))),
        scan_rows_(static_cast<int>(o.integer("scan_rows"))),
        corridors_(static_cast<int>(o.integer("corridors"))),
        lateral_slope_(o.real("lateral_slope")),
        vertical_slope_(o.real("vertical_slope")),
        corridor_spread_(o.real("corridor_spread")),
        corridor_slack_(o.real("corridor_slack")) {}

  std::string name() const override { return "lattice"; }
  std::string extra_info() const override {
    std::ostringstream out;
    // Said before the workspace is known, so the altitude settings are marked as 3-D only.
    out << lateral_cells_ << " lateral cells, " << levels_ << " refinement levels (band " << band_
        << "), lateral slope " << lateral_slope_ << ", " << corridors_ << " corridors, "
        << scan_cells_ << " scan cells; in 3-D also " << vertical_cells_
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
    require_memory(level_bytes(grid, form), memory_settings(grid));

    Run run{form, grid, evaluator, {}, {}, {}, corridors_, false};
    run.from = {0.0, altitude_of(grid, form.start()), form.start()};
    run.to = {grid.lateral_of(form.goal()), altitude_of(grid, form.goal()), form.goal()};
    run.control = control_of(run);
    const double dl = (grid.lateral_max() - grid.lateral_min()) / lateral_cells_;
    const double dz = (grid.altitude_max() - grid.altitude_min()) / vertical_cells_;
    std::optional<Passages> passages;
    if (scan_cells_ > 0) {
      const Evaluator::CostClock validity_tests(evaluator);
      passages.emplace(grid, Scan{scan_cells_, scan_rows_, kLinesPerStation}, evaluator.pool(),
                       run.control.out_of_time);
    }
    const Spread spread{corridor_spread_ * dl, corridor_spread_ * dz};
    std::vector<CorridorPath> corridors;
    std::int64_t nodes = 0;
    if (context.next_iteration_allowed())
      corridors = first_level(run, passages, dl, dz, spread, nodes);
    run.reserve = 1;
    std::vector<double> costs;
    for (const CorridorPath& c : corridors)
      costs.push_back(evaluator.evaluate(decision_of(form, c.path)));
    if (!corridors.empty()) context.end_iteration(nodes, "level 0");
    for (std::size_t i = 0; i < corridors.size(); ++i) {
      costs[i] = refine(run, corridors[i].path, costs[i], dl, dz, context);
      if (passages)
        corridors[i].signature = passages->signature(corridors[i].path, run.from, run.to);
    }
    if (corridors.empty()) {
      // The evaluation budget stopped the first level: what it kept back for its paths is
      // spent with it.
      if (run.refused) evaluator.charge(std::max<std::int64_t>(evaluator.remaining() - 1, 0));
      evaluator.evaluate(decision_of(form, straight_line(grid)));
    }
    keep_corridors(run, corridors, costs, spread, context);
    return context.finish(StopReason::finished);
  }

 private:
  static double altitude_of(const StationGrid& grid, const Vector& p) {
    return grid.has_altitude() ? p[2] : 0.0;
  }
  int altitude_count(const StationGrid& grid) const {
    return grid.has_altitude() ? vertical_cells_ + 1 : 1;
  }

  // One evaluation is W + 1 segment costs; `reserve` evaluations stay back so that the paths
  // found can always be scored.
  static SearchControl control_of(Run& run) {
    SearchControl control;
    control.pool = run.evaluator.pool();
    control.out_of_time = [&run] { return run.evaluator.time_up(); };
    auto unpaid = std::make_shared<std::int64_t>(0);  // segment costs not yet charged
    control.charge = [&run, unpaid](std::int64_t segments) {
      *unpaid += segments;
      const std::int64_t per_evaluation = run.form.waypoint_count() + 1;
      const std::int64_t due = *unpaid / per_evaluation;
      const std::int64_t affordable =
          std::max<std::int64_t>(run.evaluator.remaining() - run.reserve, 0);
      *unpaid %= per_evaluation;
      run.evaluator.charge(std::min(due, affordable));
      if (due > affordable) run.refused = true;
      return !run.refused && !run.evaluator.time_up();
    };
    return control;
  }

  // The first level: the whole grid, with the passages it misses; its cheapest path in each of
  // the cheapest corridors (one corridor without a scan). `nodes` receives the level's size.
  std::vector<CorridorPath> first_level(Run& run, const std::optional<Passages>& passages,
                                        double dl, double dz, Spread spread,
                                        std::int64_t& nodes) const {
    std::vector<std::vector<Node>> layers;
    {
      const Evaluator::CostClock validity_tests(run.evaluator);
      layers = grid_layers(run.grid, dl, dz, run.control.out_of_time);
      if (passages && passages->complete())
        for (int s = 1; s <= run.grid.stations() && !layers.empty(); ++s) {
          auto& layer = layers[static_cast<std::size_t>(s - 1)];
          const std::vector<Node> missed = passages->missed(s, 2 * dl, layer);
          layer.insert(layer.end(), missed.begin(), missed.end());
        }
    }
    if (layers.empty()) return {};
    nodes = node_count(layers);
    // Timed as one batch of the problem's work (see refine()).
    const Evaluator::CostClock segment_costs(run.evaluator);
    if (passages && passages->complete() && corridors_ > 1)
      return best_corridors(run.form, layers, run.from, run.to, bounds(run.grid, dl, dz),
                            run.control, *passages, spread, corridors_);
    CorridorPath only;
    if (!find_path(run.form, layers, run.from, run.to, bounds(run.grid, dl, dz), run.control,
                   only.path))
      return {};
    return {only};
  }

  // The refinement levels around one corridor's path, scored at `cost`; returns the cost of the
  // path it ends with.
  double refine(Run& run, LatticePath& best, double cost, double dl, double dz,
                Context& context) const {
    for (int level = 1; level <= levels_ && context.next_iteration_allowed(); ++level) {
      dl /= 2;
      dz /= 2;
      std::vector<std::vector<Node>> layers;
      {
        const Evaluator::CostClock validity_tests(run.evaluator);
        layers = window_layers(run.grid, best, dl, dz, run.control.out_of_time);
      }
      if (layers.empty()) break;  // the time ran out while the level's nodes were tested
      LatticePath path;
      bool searched = false;
      {
        // Timed as one batch of the problem's work: the search is its segment and vertex
        // costs, beside which its comparisons (a few ns per segment) are not worth two clock
        // reads each.
        const Evaluator::CostClock segment_costs(run.evaluator);
        searched = find_path(run.form, layers, run.from, run.to, bounds(run.grid, dl, dz),
                             run.control, path);
      }
      if (!searched) break;
      if (path.cost <= best.cost) best = std::move(path);
      cost = run.evaluator.evaluate(decision_of(run.form, best));
      context.end_iteration(node_count(layers), "level " + std::to_string(level));
    }
    return cost;
  }

  // The refined paths other than the best, each in a corridor distinct from every better one
  // and within the slack, become the result's candidates.
  void keep_corridors(const Run& run, const std::vector<CorridorPath>& corridors,
                      const std::vector<double>& costs, Spread spread, Context& context) const {
    if (corridors.size() < 2) return;
    std::vector<std::size_t> order(corridors.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return costs[a] < costs[b]; });
    std::vector<std::size_t> kept;
    for (std::size_t k = 1; k < order.size(); ++k) {
      const std::size_t i = order[k];
      const auto apart = [&](std::size_t j) {
        return distinct_corridors(corridors[i], corridors[j], spread);
      };
      if (costs[i] <= (1 + corridor_slack_) * costs[order.front()] && apart(order.front()) &&
          std::all_of(kept.begin(), kept.end(), apart))
        kept.push_back(i);
    }
    Population points(run.evaluator.problem().dimension(), static_cast<Eigen::Index>(kept.size()));
    Vector kept_costs(static_cast<Eigen::Index>(kept.size()));
    for (std::size_t j = 0; j < kept.size(); ++j) {
      points.col(static_cast<Eigen::Index>(j)) = decision_of(run.form, corridors[kept[j]].path);
      kept_costs[static_cast<Eigen::Index>(j)] = costs[kept[j]];
    }
    context.keep_candidates(points, kept_costs, kept.size());
  }

  // The slopes bound the steps, but a level may always move by one of its cells.
  StepBounds bounds(const StationGrid& grid, double dl, double dz) const {
    return {std::max(lateral_slope_ * grid.spacing(), dl),
            std::max(vertical_slope_ * grid.spacing(), dz)};
  }

  static std::int64_t node_count(const std::vector<std::vector<Node>>& layers) {
    std::int64_t nodes = 0;
    for (const auto& layer : layers) nodes += static_cast<std::int64_t>(layer.size());
    return nodes;
  }

  std::string memory_settings(const StationGrid& grid) const {
    return "lateral_cells = " + std::to_string(lateral_cells_) +
           ", vertical_cells = " + std::to_string(vertical_cells_) +
           ", band = " + std::to_string(band_) + " on " + std::to_string(grid.stations()) +
           " stations";
  }

  // The memory of the largest level, before any is built: each node (two coordinates and a
  // point of its own, some 40 + 8 D bytes) is held up to four times (the valid and all nodes of
  // a station, the layers, the search's copy), with its best cost, parent and segment count,
  // twice over at the first level when it keeps several corridors (both sweeps).
  double level_bytes(const StationGrid& grid, const PathForm& form) const {
    const double per_node = 4 * (40.0 + 8.0 * static_cast<double>(form.start().size())) + 20;
    const double altitudes = grid.has_altitude() ? 1.0 : 0.0;
    const double first =
        (lateral_cells_ + 1.0) * (altitudes * vertical_cells_ + 1.0) * (corridors_ > 1 ? 2.0 : 1.0);
    const double window = (2.0 * band_ + 1) * (altitudes * 2.0 * band_ + 1);
    const double nodes = std::max(first, levels_ > 0 ? window : 0.0);
    // A scan line holds at most one run per two cells and row.
    const double scan = 8.0 * scan_cells_ * scan_rows_ * kLinesPerStation;
    return per_node * nodes * grid.stations() + scan * (grid.stations() + 1.0);
  }

  // The valid nodes of every station on the whole grid; empty when out_of_time() said so
  // before a station.
  std::vector<std::vector<Node>> grid_layers(const StationGrid& grid, double dl, double dz,
                                             const std::function<bool()>& out_of_time) const {
    std::vector<std::vector<Node>> layers;
    for (int s = 1; s <= grid.stations(); ++s) {
      if (out_of_time()) return {};
      layers.push_back(grid.nodes(s, grid.lateral_min(), dl, lateral_cells_ + 1,
                                  grid.altitude_min(), dz, vertical_cells_ + 1));
    }
    return layers;
  }

  // The valid nodes of windows of ±band cells around a path, the same way.
  std::vector<std::vector<Node>> window_layers(const StationGrid& grid, const LatticePath& best,
                                               double dl, double dz,
                                               const std::function<bool()>& out_of_time) const {
    std::vector<std::vector<Node>> layers;
    for (int s = 1; s <= grid.stations(); ++s) {
      if (out_of_time()) return {};
      const Node& centre = best.waypoints[static_cast<std::size_t>(s - 1)];
      layers.push_back(grid.nodes(s, centre.lateral - band_ * dl, dl, 2 * band_ + 1,
                                  centre.altitude - band_ * dz, dz, 2 * band_ + 1));
    }
    return layers;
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

  int lateral_cells_, vertical_cells_, levels_, band_, scan_cells_, scan_rows_, corridors_;
  double lateral_slope_, vertical_slope_, corridor_spread_, corridor_slack_;
};

}  // namespace
}  // namespace columba::lattice

COLUMBA_PLUGIN(columba::solver_component<columba::lattice::Lattice>(
    "lattice", "1.1.0",
    "exact dynamic programme over a station lattice of waypoints, in several corridors, refined "
    "coarse to fine (needs a path form with a decomposed cost)"))
