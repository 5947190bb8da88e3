#include "trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "path.hpp"

namespace columba::fleet {

void place(const uav::Model& m, const double* block, Trajectory& t) {
  t.path.fit(m);
  uav::place_vertices(m, block, t.path);
  const auto segments = static_cast<std::size_t>(m.segment_count());
  t.arc.resize(segments + 1);
  t.dx.resize(segments);
  t.dy.resize(segments);
  t.dz.resize(segments);
  t.arc[0] = 0;
  for (std::size_t c = 0; c < segments; ++c) {
    const double dx = t.path.x[c + 1] - t.path.x[c], dy = t.path.y[c + 1] - t.path.y[c],
                 dz = t.path.z[c + 1] - t.path.z[c];
    const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inverse = l > 0 ? 1 / l : 0.0;
    t.dx[c] = dx * inverse;
    t.dy[c] = dy * inverse;
    t.dz[c] = dz * inverse;
    t.arc[c + 1] = t.arc[c] + l;
  }
  t.length = t.arc[segments];
  t.speed = block[m.dimension()];
  t.arrival = t.length / t.speed;
}

PathPoint point_at(const Trajectory& t, double sigma) {
  const int segments = static_cast<int>(t.dx.size());
  sigma = std::clamp(sigma, 0.0, t.length);
  // The first segment that ends at or beyond sigma; only a first segment of zero length can end
  // there too (at sigma = 0), and the point then lies at the start of the next.
  int e =
      static_cast<int>(std::lower_bound(t.arc.begin() + 1, t.arc.end(), sigma) - t.arc.begin()) - 1;
  e = std::clamp(e, 0, segments - 1);
  while (e + 1 < segments && t.arc[e + 1] == t.arc[e]) ++e;
  const double l = t.arc[e + 1] - t.arc[e];
  const double lambda = l > 0 ? std::clamp((sigma - t.arc[e]) / l, 0.0, 1.0) : 0.0;
  PathPoint p;
  p.segment = e;
  p.lambda = lambda;
  p.x = t.path.x[e] + lambda * (t.path.x[e + 1] - t.path.x[e]);
  p.y = t.path.y[e] + lambda * (t.path.y[e + 1] - t.path.y[e]);
  p.z = t.path.z[e] + lambda * (t.path.z[e + 1] - t.path.z[e]);
  return p;
}

void VertexAdjoint::reset(const uav::Model& m) {
  values.assign(static_cast<std::size_t>(3 * m.vertex_count()), 0.0);
}

namespace {

// adjoint += w·ŝ_c at vertex c + 1 and −w·ŝ_c at vertex c: w·∂l_c/∂P.
void add_segment_length(const Trajectory& t, int vertices, int c, double w, VertexAdjoint& a) {
  const auto s = static_cast<std::size_t>(c);
  double* ax = a.values.data();
  double* ay = ax + vertices;
  double* az = ay + vertices;
  ax[c + 1] += w * t.dx[s];
  ay[c + 1] += w * t.dy[s];
  az[c + 1] += w * t.dz[s];
  ax[c] -= w * t.dx[s];
  ay[c] -= w * t.dy[s];
  az[c] -= w * t.dz[s];
}

}  // namespace

double add_point_adjoint(const uav::Model& m, const Trajectory& t, const PathPoint& p, double ax,
                         double ay, double az, VertexAdjoint& a) {
  const int n = m.vertex_count(), e = p.segment;
  const auto s = static_cast<std::size_t>(e);
  const double lambda = p.lambda;
  double* vx = a.values.data();
  double* vy = vx + n;
  double* vz = vy + n;
  vx[e] += (1 - lambda) * ax;
  vy[e] += (1 - lambda) * ay;
  vz[e] += (1 - lambda) * az;
  vx[e + 1] += lambda * ax;
  vy[e + 1] += lambda * ay;
  vz[e + 1] += lambda * az;
  const double along = ax * t.dx[s] + ay * t.dy[s] + az * t.dz[s];
  if (along == 0) return 0.0;
  add_segment_length(t, n, e, -along * lambda, a);                     // −λ·dl_e
  for (int c = 0; c < e; ++c) add_segment_length(t, n, c, -along, a);  // −dL_e
  return along;
}

void add_length_adjoint(const uav::Model& m, const Trajectory& t, double beta, VertexAdjoint& a) {
  if (beta == 0) return;
  for (int c = 0; c < m.segment_count(); ++c) add_segment_length(t, m.vertex_count(), c, beta, a);
}

void add_to_block(const uav::Model& m, const Trajectory& t, const VertexAdjoint& a,
                  double* block_gradient) {
  const int n = m.vertex_count();
  const double* vx = a.values.data();
  for (int j = 1; j <= m.waypoints; ++j)
    uav::add_vertex_adjoint(m, t.path, j, vx[j], vx[n + j], vx[2 * n + j], block_gradient);
}

}  // namespace columba::fleet
