#pragma once
// The two decision vectors of spso_uav: the Cartesian nodes (the default), or the benchmark's own
// search space, spherical increments from node to node (SPSO_MAIN.m, SphericalToCart.m).

#include <string>

#include "columba/problem.hpp"
#include "spso_path.hpp"

namespace columba::spso {

enum class Encoding {
  // [x_1..x_n, y_1..y_n, z_1..z_n], z above ground.
  cartesian,
  // [r_1..r_n, psi_1..psi_n, phi_1..phi_n]: node k is node k-1 (the start for k = 1) plus
  // r·(cos psi·sin phi, cos psi·cos phi, sin psi), each coordinate clipped to the map after each
  // step, as SphericalToCart.m does.
  spherical,
};

Encoding parse_encoding(const std::string& name);

// The box of the encoding for n nodes over a grid of columns x rows cells.
Bounds encoding_bounds(Encoding encoding, const Scenario& scenario, std::size_t nodes,
                       std::size_t columns, std::size_t rows);

// SphericalToCart.m: writes the Cartesian vector [x.., y.., z..] of the spherical vector
// `spherical` into `cartesian` (same size).
void spherical_to_cartesian(const Scenario& scenario, std::size_t columns, std::size_t rows,
                            ConstVectorRef spherical, VectorRef cartesian);

}  // namespace columba::spso
