#include "gradient.hpp"

#include <algorithm>
#include <cmath>

#include "columba/vector_math.hpp"
#include "cost.hpp"
#include "path.hpp"
#include "segment_peaks.hpp"
#include "workspace.hpp"

namespace columba::uav {

namespace {

// Penalty adjoints at every check point: μ·∇ of the terrain hinge (this sets the adjoints), then
// of the threat hinges. Branch-free and on raw arrays, so the loops vectorise.
COLUMBA_VECTOR_CLONES
void terrain_penalty_adjoints(int n, double mu, double clearance, const double* __restrict z,
                              const double* __restrict ground, const double* __restrict ground_dx,
                              const double* __restrict ground_dy, double* __restrict ax,
                              double* __restrict ay, double* __restrict az) {
  for (int j = 0; j < n; ++j) {
    const double weight = ground[j] + clearance - z[j] > 0 ? mu : 0.0;
    ax[j] = weight * ground_dx[j];
    ay[j] = weight * ground_dy[j];
    az[j] = -weight;
  }
}

COLUMBA_VECTOR_CLONES
void threat_penalty_adjoints(const Model& m, double mu, const double* __restrict x,
                             const double* __restrict y, double* __restrict ax,
                             double* __restrict ay) {
  const int checks = m.check_count();
  for (int k = 0; k < m.threat_count(); ++k) {
    const double cx = m.threat_x[k], cy = m.threat_y[k],
                 r2 = m.threat_radius[k] * m.threat_radius[k];
    for (int j = 0; j < checks; ++j) {
      const double ox = x[j] - cx, oy = y[j] - cy;
      const double d2 = ox * ox + oy * oy;
      const bool inside = (d2 > kMinThreatDistanceSquared) & (d2 < r2);
      const double scale = inside ? mu / std::sqrt(d2) : 0.0;
      ax[j] -= scale * ox;
      ay[j] -= scale * oy;
    }
  }
}

// mu = 0 gives the adjoints of the objective alone (the constrained form's f).
void penalty_adjoints(const Model& m, double mu, Workspace& ws) {
  terrain_penalty_adjoints(m.check_count(), mu, m.clearance, ws.z.data(), ws.ground.data(),
                           ws.ground_dx.data(), ws.ground_dy.data(), ws.adj_x.data(),
                           ws.adj_y.data(), ws.adj_z.data());
  threat_penalty_adjoints(m, mu, ws.x.data(), ws.y.data(), ws.adj_x.data(), ws.adj_y.data());
}

// Per sample, the length of its segment (the forward pass does not need it).
void sample_lengths(const Model& m, Workspace& ws) {
  for (int i = 1; i <= m.segment_count(); ++i) {
    for (int k = 0; k < kSamplesPerSegment; ++k) {
      ws.sample_len[m.sample_index(i, k) - m.vertex_count()] = ws.seg_len[i - 1];
    }
  }
}

// Adjoints of the samples from c2·(l_i/5)·Σ_k t_k/d⁴: ∂(1/d⁴)/∂p = −4·(p − c)/d⁶.
COLUMBA_VECTOR_CLONES
void threat_cost_adjoints(const Model& m, Workspace& ws) {
  const int vertices = m.vertex_count(), checks = m.check_count();
  const double* __restrict x = ws.x.data();
  const double* __restrict y = ws.y.data();
  const double* __restrict len = ws.sample_len.data();
  double* __restrict ax = ws.adj_x.data();
  double* __restrict ay = ws.adj_y.data();
  for (int k = 0; k < m.threat_count(); ++k) {
    const double cx = m.threat_x[k], cy = m.threat_y[k];
    const double weight = -4.0 * m.c_threat * m.threat_level[k] / kSamplesPerSegment;
    for (int j = vertices; j < checks; ++j) {
      const double ox = x[j] - cx, oy = y[j] - cy;
      const double d2 = ox * ox + oy * oy;
      const double d2_floored = std::max(d2, kMinThreatDistanceSquared);
      const double f_free = weight * len[j - vertices] / (d2_floored * d2_floored * d2_floored);
      const double f = d2 > kMinThreatDistanceSquared ? f_free : 0.0;
      ax[j] += f * ox;
      ay[j] += f * oy;
    }
  }
}

// Pushes sample adjoints to the segment ends and adds the length and altitude terms.
void segment_adjoints(const Model& m, Workspace& ws) {
  for (int i = 1; i <= m.segment_count(); ++i) {
    double density = 0;
    for (int k = 0; k < kSamplesPerSegment; ++k) {
      const int j = m.sample_index(i, k);
      const double s = kSampleFractions[static_cast<std::size_t>(k)];
      density += ws.threat_density[j - m.vertex_count()];
      ws.adj_x[i - 1] += (1 - s) * ws.adj_x[j];
      ws.adj_y[i - 1] += (1 - s) * ws.adj_y[j];
      ws.adj_z[i - 1] += (1 - s) * ws.adj_z[j];
      ws.adj_x[i] += s * ws.adj_x[j];
      ws.adj_y[i] += s * ws.adj_y[j];
      ws.adj_z[i] += s * ws.adj_z[j];
    }
    const double len = ws.seg_len[i - 1];
    if (len > 0) {
      const double d_len = 2 * m.c_length * len + m.c_threat * density / kSamplesPerSegment;
      const double ux = d_len * ws.seg_dx[i - 1] / len, uy = d_len * ws.seg_dy[i - 1] / len;
      const double uz = d_len * ws.seg_dz[i - 1] / len;
      ws.adj_x[i] += ux;
      ws.adj_y[i] += uy;
      ws.adj_z[i] += uz;
      ws.adj_x[i - 1] -= ux;
      ws.adj_y[i - 1] -= uy;
      ws.adj_z[i - 1] -= uz;
    }
    ws.adj_z[i - 1] += m.c_altitude / 2;
    ws.adj_z[i] += m.c_altitude / 2;
  }
}

}  // namespace

CostTerms terms_and_gradient(const Model& m, const double* decision, double mu, double* gradient,
                             Workspace& ws) {
  const CostTerms terms = forward(m, decision, ws, true);
  penalty_adjoints(m, mu, ws);
  sample_lengths(m, ws);
  threat_cost_adjoints(m, ws);
  segment_adjoints(m, ws);
  if (mu != 0) add_peak_adjoints(m, mu, ws);
  std::fill_n(gradient, m.dimension(), 0.0);
  for (int j = 1; j <= m.waypoints; ++j) {
    add_vertex_adjoint(m, ws, j, ws.adj_x[j], ws.adj_y[j], ws.adj_z[j], gradient);
  }
  return terms;
}

double cost_and_gradient(const Model& m, const double* decision, double* gradient) {
  return terms_and_gradient(m, decision, m.penalty, gradient, thread_workspace(m)).total;
}

}  // namespace columba::uav
