#include "cost.hpp"

#include <algorithm>
#include <cmath>

#include "fast_math.hpp"
#include "path.hpp"

namespace columba::uav {

namespace {

void place_segments_and_samples(const Model& m, Workspace& ws) {
  for (int i = 1; i <= m.segment_count(); ++i) {
    const double dx = ws.x[i] - ws.x[i - 1];
    const double dy = ws.y[i] - ws.y[i - 1];
    const double dz = ws.z[i] - ws.z[i - 1];
    ws.seg_dx[i - 1] = dx;
    ws.seg_dy[i - 1] = dy;
    ws.seg_dz[i - 1] = dz;
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    ws.seg_len[i - 1] = len;
    for (int k = 0; k < kSamplesPerSegment; ++k) {
      const int j = m.sample_index(i, k);
      const double s = kSampleFractions[static_cast<std::size_t>(k)];
      ws.x[j] = ws.x[i - 1] + s * dx;
      ws.y[j] = ws.y[i - 1] + s * dy;
      ws.z[j] = ws.z[i - 1] + s * dz;
      ws.sample_len[j - m.vertex_count()] = len;
    }
  }
}

// Per check point, Σ_k max(0, r_k − d); per sample, also Σ_k t_k / d⁴. One pass over the points
// per threat keeps the inner loops free of dependencies, so they vectorise.
COLUMBA_UAV_VECTOR_CLONES
void add_threats(const Model& m, const double* __restrict x, const double* __restrict y,
                 double* __restrict hinge, double* __restrict density) {
  const int vertices = m.vertex_count(), checks = m.check_count();
  for (int k = 0; k < m.threat_count(); ++k) {
    const double cx = m.threat_x[k], cy = m.threat_y[k];
    const double radius = m.threat_radius[k], level = m.threat_level[k];
    for (int j = 0; j < vertices; ++j) {
      const double d2 = std::max((x[j] - cx) * (x[j] - cx) + (y[j] - cy) * (y[j] - cy),
                                 kMinThreatDistanceSquared);
      hinge[j] += std::max(radius - std::sqrt(d2), 0.0);
    }
    for (int j = vertices; j < checks; ++j) {
      const double d2 = std::max((x[j] - cx) * (x[j] - cx) + (y[j] - cy) * (y[j] - cy),
                                 kMinThreatDistanceSquared);
      const double inverse = 1.0 / d2;
      density[j - vertices] += level * inverse * inverse;
      hinge[j] += std::max(radius - std::sqrt(d2), 0.0);
    }
  }
}

void threat_sums(const Model& m, Workspace& ws) {
  std::fill_n(ws.threat_hinge.begin(), m.check_count(), 0.0);
  std::fill_n(ws.threat_density.begin(), m.sample_count(), 0.0);
  add_threats(m, ws.x.data(), ws.y.data(), ws.threat_hinge.data(), ws.threat_density.data());
}

CostTerms sum_terms(const Model& m, const Workspace& ws) {
  CostTerms t;
  for (int i = 1; i <= m.segment_count(); ++i) {
    const double len = ws.seg_len[i - 1];
    double density = 0;
    for (int k = 0; k < kSamplesPerSegment; ++k) {
      density += ws.threat_density[m.sample_index(i, k) - m.vertex_count()];
    }
    t.length += len * len;
    t.threat += len / kSamplesPerSegment * density;
    t.altitude += (ws.z[i - 1] + ws.z[i]) / 2;
  }
  for (int j = 0; j < m.check_count(); ++j)
    t.violation += terrain_hinge(m, ws, j) + ws.threat_hinge[j];
  t.total = m.c_length * t.length + m.c_threat * t.threat + m.c_altitude * t.altitude +
            m.penalty * t.violation;
  return t;
}

}  // namespace

CostTerms forward(const Model& m, const double* decision, Workspace& ws, bool ground_gradient) {
  place_vertices(m, decision, ws);
  place_segments_and_samples(m, ws);
  const auto n = static_cast<std::size_t>(m.check_count());
  m.terrain->heights(n, ws.x.data(), ws.y.data(), ws.ground.data(),
                     ground_gradient ? ws.ground_dx.data() : nullptr,
                     ground_gradient ? ws.ground_dy.data() : nullptr);
  threat_sums(m, ws);
  return sum_terms(m, ws);
}

double cost(const Model& m, const double* decision) {
  return forward(m, decision, thread_workspace(m), false).total;
}

}  // namespace columba::uav
