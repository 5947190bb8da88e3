#pragma once
// A vehicle's flight in time (docs/spec.md §5.2): the path uav_path places (P_0 = start, the
// waypoints sorted along the track, P_{W+1} = goal) flown at its constant speed v from t = 0, so
// the vehicle is at arc length σ = v·t of the path (3-D length), and lands at its goal at
// T = S / v, S the path's length.
//
// The point at arc length σ on segment e (from P_e to P_{e+1}, length l_e, starting at the arc
// length L_e) is p = P_e + λ·(P_{e+1} − P_e), λ = (σ − L_e)/l_e. Its derivatives, with ŝ_c the unit
// direction of segment c: dp = (1 − λ)·dP_e + λ·dP_{e+1} + ŝ_e·(dσ − dL_e − λ·dl_e), with
// dl_c = ŝ_c·(dP_{c+1} − dP_c) and dL_e = Σ_{c<e} dl_c; so the point depends on every vertex up
// to P_{e+1}. Zero-length segments carry no direction (their ŝ is 0) and are never the segment of
// a point.

#include <vector>

#include "model.hpp"
#include "workspace.hpp"

namespace columba::fleet {

struct Trajectory {
  uav::Workspace path;             // the placed vertices (x, y, z[0..W+1]) and their order
  std::vector<double> arc;         // L_0 = 0, L_1, ..., L_{W+1} = S: arc length at each vertex
  std::vector<double> dx, dy, dz;  // ŝ_c per segment c = 0..W (0 for a zero-length segment)
  double length = 0;               // S
  double speed = 0;                // v
  double arrival = 0;              // T = S / v
};

// Places vehicle `model`'s path from its block of the decision vector (3W entries, then v).
void place(const uav::Model& model, const double* block, Trajectory& trajectory);

struct PathPoint {
  double x = 0, y = 0, z = 0;
  int segment = 0;  // e
  double lambda = 0;
};

// The point at arc length sigma, clamped to [0, S].
PathPoint point_at(const Trajectory& trajectory, double sigma);

// Vertex adjoints ∂g/∂P_j, 3·(W + 2) entries: x of every vertex, then y, then z.
struct VertexAdjoint {
  std::vector<double> values;
  void reset(const uav::Model& model);
  double* x(int j) { return &values[static_cast<std::size_t>(j)]; }
};

// Adds the adjoint (ax, ay, az) of point p (∂g/∂p) to the vertices it depends on (above) and
// returns ∂g/∂σ = (ax, ay, az)·ŝ_e, the part that reaches σ.
double add_point_adjoint(const uav::Model& model, const Trajectory& trajectory, const PathPoint& p,
                         double ax, double ay, double az, VertexAdjoint& adjoint);

// Adds beta·∂S/∂P_j: S = Σ_c l_c.
void add_length_adjoint(const uav::Model& model, const Trajectory& trajectory, double beta,
                        VertexAdjoint& adjoint);

// Adds the vertex adjoints to the gradient of the block's 3W waypoint entries, through the frame
// (uav::add_vertex_adjoint); the fixed endpoints have none.
void add_to_block(const uav::Model& model, const Trajectory& trajectory,
                  const VertexAdjoint& adjoint, double* block_gradient);

}  // namespace columba::fleet
