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

// The centre of the spherical encoding's phi range: atan2(dy, dx) of the start-goal vector.
double phi_centre(const Scenario& scenario);

// SphericalToCart.m: writes the Cartesian vector [x.., y.., z..] of the spherical vector
// `spherical` into `cartesian` (same size).
void spherical_to_cartesian(const Scenario& scenario, std::size_t columns, std::size_t rows,
                            ConstVectorRef spherical, VectorRef cartesian);

// The inverse without the clipping: the steps [r.., psi.., phi..] from node to node of the
// Cartesian vector `cartesian` (r the step's length, psi its climb, phi its heading from the
// y-axis, taken within pi of phi_centre() and set to it where the step has no horizontal part).
// spherical_to_cartesian() gives the nodes back, to rounding, whenever they are on the map; a
// step that leaves the encoding's bounds comes back outside them.
void cartesian_to_spherical(const Scenario& scenario, ConstVectorRef cartesian,
                            VectorRef spherical);

}  // namespace columba::spso
