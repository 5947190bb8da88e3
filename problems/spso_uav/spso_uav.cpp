#include "spso_uav.hpp"

#include <cmath>
#include <limits>

#include "columba/error.hpp"
#include "columba/plugin.hpp"
#include "spso_constraints.hpp"

namespace columba::spso {
namespace {

std::filesystem::path terrain_file(const Options& options) {
  const std::string given = options.text("terrain");
  return given.empty() ? bundled_terrain() : std::filesystem::path(given);
}

void require_indexable(const Terrain& terrain, double x, double y, const char* what) {
  if (!terrain.indexable(x, y)) {
    throw usage_error("problem 'spso_uav': the " + std::string(what) + " (" + std::to_string(x) +
                      ", " + std::to_string(y) + ") lies outside terrain '" +
                      terrain.file().string() + "' (" + std::to_string(terrain.columns()) + " x " +
                      std::to_string(terrain.rows()) + " cells)");
  }
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

OptionSet SpsoUavProblem::options() {
  return OptionSet()
      .integer("nodes", 10, 1, kMaxNodes, "path nodes between start and goal (the benchmark's n)")
      .text("terrain", "",
            "elevation raster to fly over (any GDAL format); empty: the bundled "
            "ChrismasTerrain.tif")
      .choice("heights", "single", {"single", "double", "octave_imread"},
              "how z + H is computed: single (MATLAB with the float32 grid), double, or "
              "octave_imread (unmodified Octave: a flat grid of uint16 65535)")
      .choice("encoding", "cartesian", {"cartesian", "spherical"},
              "decision vector: cartesian [x.., y.., z..] nodes, or spherical [r.., psi.., phi..] "
              "steps from node to node (the benchmark's own search space)");
}

SpsoUavProblem::SpsoUavProblem(const Options& options)
    : terrain_(std::make_shared<const Terrain>(terrain_file(options),
                                               parse_height_arithmetic(options.text("heights")))),
      heights_(options.text("heights")),
      encoding_(parse_encoding(options.text("encoding"))) {
  require_indexable(*terrain_, scenario_.start_x, scenario_.start_y, "start");
  require_indexable(*terrain_, scenario_.goal_x, scenario_.goal_y, "goal");
  bounds_ =
      encoding_bounds(encoding_, scenario_, static_cast<std::size_t>(options.integer("nodes")),
                      terrain_->columns(), terrain_->rows());
  path_form_ = std::make_unique<SpsoPathForm>(scenario_, *terrain_, encoding_,
                                              static_cast<int>(options.integer("nodes")));
}

std::string SpsoUavProblem::extra_info() const {
  return "spso_uav, " + std::to_string(dimension() / 3) + " nodes over " +
         terrain_->file().filename().string() + " (" + std::to_string(terrain_->columns()) + " x " +
         std::to_string(terrain_->rows()) + "), heights " + heights_ +
         (encoding_ == Encoding::spherical ? ", spherical encoding" : "");
}

std::size_t SpsoUavProblem::first_outside(const PathView& path) const {
  for (std::size_t k = 0; k < path.points(); ++k) {
    if (!path.indexable(k)) return k;
  }
  return path.points();
}

double SpsoUavProblem::evaluate(ConstVectorRef x) const {
  return with_nodes(x, [this](ConstVectorRef nodes) { return cost(nodes); });
}

nlohmann::json SpsoUavProblem::report(ConstVectorRef x) const {
  return with_nodes(x, [this](ConstVectorRef nodes) { return path_report(nodes); });
}

Eigen::Index SpsoUavProblem::constraint_count() const {
  return static_cast<Eigen::Index>(
      spso::constraint_count(scenario_, static_cast<std::size_t>(dimension() / 3)));
}

ConstrainedValue SpsoUavProblem::evaluate_constrained(ConstVectorRef x,
                                                      VectorRef constraints) const {
  return with_nodes(x, [&](ConstVectorRef nodes) { return constrained(nodes, constraints); });
}

// One pass for f and g, then the benchmark's cost without a second one: it is +inf exactly where
// some g_i > 0, and f bit for bit elsewhere (objective_terms()); the tests hold it to evaluate().
ConstrainedValue SpsoUavProblem::constrained(ConstVectorRef nodes, VectorRef constraints) const {
  path_constraints(PathView(scenario_, *terrain_, nodes), constraints);
  const double f = objective(nodes);
  const bool feasible = (constraints.array() <= 0.0).all();
  return {f, feasible ? f : std::numeric_limits<double>::infinity()};
}

double SpsoUavProblem::objective(ConstVectorRef nodes) const {
  const PathView path(scenario_, *terrain_, nodes);
  if (first_outside(path) == path.points()) return objective_terms(path).total();
  const auto n = static_cast<Eigen::Index>(path.nodes());
  const IndexRange columns = index_range(terrain_->columns());
  const IndexRange rows = index_range(terrain_->rows());
  NodeBuffer on_grid = nodes;
  on_grid.head(n) = on_grid.head(n).cwiseMax(columns.lower).cwiseMin(columns.upper);
  on_grid.segment(n, n) = on_grid.segment(n, n).cwiseMax(rows.lower).cwiseMin(rows.upper);
  return objective_terms(PathView(scenario_, *terrain_, on_grid)).total();
}

double SpsoUavProblem::cost(ConstVectorRef nodes) const {
  const PathView path(scenario_, *terrain_, nodes);
  if (first_outside(path) != path.points()) return std::numeric_limits<double>::infinity();
  return cost_terms(path).total();
}

nlohmann::json SpsoUavProblem::path_report(ConstVectorRef nodes) const {
  const PathView path(scenario_, *terrain_, nodes);
  Vector g(constraint_count());
  const double f = constrained(nodes, g).objective;
  const double violation = g.cwiseMax(0.0).sum();
  const std::size_t outside = first_outside(path);
  if (outside != path.points()) {
    return {{"cost", nullptr},
            {"feasible", false},
            {"objective", f},
            {"violation", violation},
            {"outside_terrain",
             "node " + std::to_string(outside) + " at (" + std::to_string(path.x(outside)) + ", " +
                 std::to_string(path.y(outside)) + ") is outside the terrain grid"}};
  }
  const CostTerms terms = cost_terms(path);
  nlohmann::json vertices = nlohmann::json::array();
  for (std::size_t k = 0; k < path.points(); ++k) {
    vertices.push_back({path.x(k), path.y(k), path.z_abs(k)});
  }
  return {{"cost", finite_or_null(terms.total())},
          {"length_cost", terms.length},
          {"threat_cost", finite_or_null(terms.threat)},
          {"altitude_cost", finite_or_null(terms.altitude)},
          {"smoothness_cost", terms.smoothness},
          {"feasible", std::isfinite(terms.total())},
          {"objective", f},
          {"violation", violation},
          {"path_length", terms.length},
          {"path", vertices}};
}

}  // namespace columba::spso

COLUMBA_PLUGIN(columba::problem_component<columba::spso::SpsoUavProblem>(
    "spso_uav", "1.0.0",
    "SPSO benchmark (Phung & Ha 2021): n nodes over a real elevation grid, cost of MyCost.m"))
