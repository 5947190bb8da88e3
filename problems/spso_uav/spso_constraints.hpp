#pragma once
// The constraints g(x) <= 0 of spso_uav's constrained form: one for each way MyCost.m's cost
// becomes +inf, measuring how far the path is from leaving it, so that g <= 0 everywhere exactly
// when the cost is finite (see README.md, "Constrained form").

#include <cstddef>

#include "columba/types.hpp"
#include "spso_path.hpp"

namespace columba::spso {

// The coordinates whose MATLAB rounding indexes a grid of `cells` cells, 1..cells: round(c) >= 1
// from c = 0.5 (half rounds away from zero), and round(c) <= cells below cells + 0.5.
struct IndexRange {
  double lower;  // 0.5
  double upper;  // the largest double below cells + 0.5
};
IndexRange index_range(std::size_t cells);

// threats x segments + nodes (altitude) + 4 x nodes (grid).
std::size_t constraint_count(const Scenario& scenario, std::size_t nodes);

// Writes g (constraint_count() entries), in this order:
//   (R_t + 1) − d_tj  for threat t (outer) and segment j = 0..n (inner), d_tj the distance of
//                     DistP2S.m: > 0 through the threat's collision cylinder, where J2 is +inf;
//   −z_k              for node k = 1..n: > 0 below ground, where J3 is +inf;
//   lower − x_k, x_k − upper, lower − y_k, y_k − upper  for node k (IndexRange of the columns and
//                     rows): > 0 off the grid, where the cost is +inf.
// Needs no terrain height, so it is defined off the grid too.
void path_constraints(const PathView& path, VectorRef g);

}  // namespace columba::spso
