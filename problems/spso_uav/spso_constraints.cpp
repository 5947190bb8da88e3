#include "spso_constraints.hpp"

#include <cmath>
#include <limits>

#include "spso_cost.hpp"

namespace columba::spso {

IndexRange index_range(std::size_t cells) {
  const double edge = static_cast<double>(cells) + 0.5;
  return {0.5, std::nextafter(edge, -std::numeric_limits<double>::infinity())};
}

std::size_t constraint_count(const Scenario& scenario, std::size_t nodes) {
  return scenario.threats.size() * (nodes + 1) + 5 * nodes;
}

// Each g is a difference a − b of the two numbers the cost compares (d < R + 1, z < 0, the
// rounded index against the grid), and the sign of a floating-point difference is exact: g <= 0
// is the benchmark's test itself, not an approximation of it.
void path_constraints(const PathView& path, VectorRef g) {
  Eigen::Index i = 0;
  for (const Threat& threat : path.scenario().threats) {
    for (std::size_t j = 0; j + 1 < path.points(); ++j) {
      const double d = point_segment_distance(threat.x, threat.y, path.x(j), path.y(j),
                                              path.x(j + 1), path.y(j + 1));
      g(i++) = (threat.radius + kDroneSize) - d;
    }
  }
  for (std::size_t k = 1; k <= path.nodes(); ++k) g(i++) = -path.z(k);
  const IndexRange columns = index_range(path.terrain().columns());
  const IndexRange rows = index_range(path.terrain().rows());
  for (std::size_t k = 1; k <= path.nodes(); ++k) {
    g(i++) = columns.lower - path.x(k);
    g(i++) = path.x(k) - columns.upper;
    g(i++) = rows.lower - path.y(k);
    g(i++) = path.y(k) - rows.upper;
  }
}

}  // namespace columba::spso
