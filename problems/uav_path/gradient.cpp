#include "gradient.hpp"

#include <algorithm>
#include <cmath>

#include "cost.hpp"
#include "path.hpp"
#include "workspace.hpp"

namespace columba::uav {

namespace {

// Penalty adjoints at every check point: μ·∇ of the terrain and threat hinges.
void penalty_adjoints(const Model& m, Workspace& ws) {
  for (int j = 0; j < m.check_count(); ++j) {
    const bool below = terrain_hinge(m, ws, j) > 0;
    ws.adj_x[j] = below ? m.penalty * ws.ground_dx[j] : 0.0;
    ws.adj_y[j] = below ? m.penalty * ws.ground_dy[j] : 0.0;
    ws.adj_z[j] = below ? -m.penalty : 0.0;
  }
  for (int k = 0; k < m.threat_count(); ++k) {
    const double cx = m.threat_x[k], cy = m.threat_y[k], radius = m.threat_radius[k];
    for (int j = 0; j < m.check_count(); ++j) {
      const double ox = ws.x[j] - cx, oy = ws.y[j] - cy;
      const double d2 = ox * ox + oy * oy;
      if (d2 <= kMinThreatDistanceSquared || d2 >= radius * radius) continue;
      const double scale = m.penalty / std::sqrt(d2);
      ws.adj_x[j] -= scale * ox;
      ws.adj_y[j] -= scale * oy;
    }
  }
}

// Adjoints of the samples from c2·(l_i/5)·Σ_k t_k/d⁴: ∂(1/d⁴)/∂p = −4·(p − c)/d⁶.
void threat_cost_adjoints(const Model& m, Workspace& ws) {
  for (int k = 0; k < m.threat_count(); ++k) {
    const double cx = m.threat_x[k], cy = m.threat_y[k];
    const double weight = m.c_threat * m.threat_level[k] / kSamplesPerSegment;
    for (int i = 1; i <= m.segment_count(); ++i) {
      const double scale = -4.0 * weight * ws.seg_len[i - 1];
      for (int s = 0; s < kSamplesPerSegment; ++s) {
        const int j = m.sample_index(i, s);
        const double ox = ws.x[j] - cx, oy = ws.y[j] - cy;
        const double d2 = ox * ox + oy * oy;
        if (d2 <= kMinThreatDistanceSquared) continue;
        const double f = scale / (d2 * d2 * d2);
        ws.adj_x[j] += f * ox;
        ws.adj_y[j] += f * oy;
      }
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

double cost_and_gradient(const Model& m, const double* decision, double* gradient) {
  Workspace& ws = thread_workspace(m);
  const CostTerms terms = forward(m, decision, ws, true);
  penalty_adjoints(m, ws);
  threat_cost_adjoints(m, ws);
  segment_adjoints(m, ws);
  std::fill_n(gradient, m.dimension(), 0.0);
  for (int j = 1; j <= m.waypoints; ++j) {
    add_vertex_adjoint(m, ws, j, ws.adj_x[j], ws.adj_y[j], ws.adj_z[j], gradient);
  }
  return terms.total;
}

}  // namespace columba::uav
