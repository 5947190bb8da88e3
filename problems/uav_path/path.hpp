#pragma once
// The decision vector and the path it encodes (docs/spec.md §2.2).
//
// x = (u_1..u_W, v_1..v_W, h_1..h_W): waypoint i sits at start + u_i·ê + v_i·n̂ in xy and at
// altitude z = h_i. Waypoints are visited in increasing u; equal u keep their index order (a
// stable sort), so the path never doubles back along the track.

#include "model.hpp"
#include "workspace.hpp"

namespace columba::uav {

// How the waypoints are put in order of u. automatic (what place_vertices uses): counting for
// W ≤ 64, where its W² comparisons vectorise; beyond, insertion sort, linear on nearly sorted u,
// which hands over to a merge sort, O(W log W), once it has moved 8W entries. All give the stable
// order, so the cost is the same whichever runs; the others are there for the tests.
enum class SortMethod { automatic, counting, insertion_or_merge, merge };

// Writes into order[0..count) the indices 0..count−1 in increasing u, ties in index order.
// scratch: count ints of working space (not read by counting).
void sort_along_track(const double* u, int count, int* order, int* scratch,
                      SortMethod method = SortMethod::automatic);

// Sorts the waypoints into ws.order and writes the vertices P_0..P_{W+1} into ws.x/y/z[0..W+1].
void place_vertices(const Model& model, const double* decision, Workspace& ws);

// World xy of the frame point (u, v).
void frame_to_world(const Model& model, double u, double v, double& x, double& y);
// The inverse: u = (p − start)·ê, v = (p − start)·n̂.
void world_to_frame(const Model& model, double x, double y, double& u, double& v);

// Adds the adjoint of vertex P_j (j = 1..W; the fixed endpoints are skipped) to the gradient
// with respect to the decision vector, through ∂P/∂u = ê, ∂P/∂v = n̂, ∂z/∂h = 1.
inline void add_vertex_adjoint(const Model& m, const Workspace& ws, int j, double ax, double ay,
                               double az, double* gradient) {
  if (j < 1 || j > m.waypoints) return;
  const int q = ws.order[static_cast<std::size_t>(j - 1)];
  gradient[q] += ax * m.ex + ay * m.ey;
  gradient[m.waypoints + q] += ax * m.nx + ay * m.ny;
  gradient[2 * m.waypoints + q] += az;
}

}  // namespace columba::uav
