#include "constraints.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cost.hpp"
#include "gradient.hpp"
#include "path.hpp"
#include "workspace.hpp"

namespace columba::uav {

namespace {

// A check point as a blend of at most two path vertices: weight_a·P_a + weight_b·P_b.
struct Blend {
  int a = 0, b = 0;
  double weight_a = 1, weight_b = 0;
};

Blend blend_of(const Model& m, int check) {
  if (check < m.vertex_count()) return {check, check, 1.0, 0.0};
  const int sample = check - m.vertex_count();
  const int segment = sample / kSamplesPerSegment + 1;
  const double s = kSampleFractions[static_cast<std::size_t>(sample % kSamplesPerSegment)];
  return {segment - 1, segment, 1 - s, s};
}

// Adds ∂g/∂(check point) = (gx, gy, gz) to one Jacobian row, through the vertices it blends.
void add_check_derivative(const Model& m, const Workspace& ws, int check, double gx, double gy,
                          double gz, double* row) {
  const Blend b = blend_of(m, check);
  add_vertex_adjoint(m, ws, b.a, b.weight_a * gx, b.weight_a * gy, b.weight_a * gz, row);
  if (b.weight_b != 0)
    add_vertex_adjoint(m, ws, b.b, b.weight_b * gx, b.weight_b * gy, b.weight_b * gz, row);
}

void terrain_rows(const Model& m, Workspace& ws, double* g, double* jacobian) {
  const int n = m.check_count(), d = m.dimension();
  for (int p = 0; p < m.terrain->pieces(); ++p) {
    double* z = ws.piece_z.data() + p * n;
    double* dx = ws.piece_dx.data() + p * n;
    double* dy = ws.piece_dy.data() + p * n;
    m.terrain->piece_heights(p, static_cast<std::size_t>(n), ws.x.data(), ws.y.data(), z, dx, dy);
    for (int j = 0; j < n; ++j) {
      g[p * n + j] = z[j] + m.clearance - ws.z[j];
      if (jacobian != nullptr)
        add_check_derivative(m, ws, j, dx[j], dy[j], -1.0,
                             jacobian + static_cast<std::ptrdiff_t>(p * n + j) * d);
    }
  }
}

void threat_rows(const Model& m, const Workspace& ws, double* g, double* jacobian) {
  const int n = m.check_count(), d = m.dimension();
  for (int k = 0; k < m.threat_count(); ++k) {
    for (int j = 0; j < n; ++j) {
      const double ox = ws.x[j] - m.threat_x[k], oy = ws.y[j] - m.threat_y[k];
      const double distance = std::sqrt(ox * ox + oy * oy);
      const int row = k * n + j;
      g[row] = m.threat_radius[k] - std::max(distance, kMinThreatDistance);
      if (jacobian != nullptr && distance > kMinThreatDistance)
        add_check_derivative(m, ws, j, -ox / distance, -oy / distance, 0.0,
                             jacobian + static_cast<std::ptrdiff_t>(row) * d);
    }
  }
}

void order_rows(const Model& m, const double* decision, double* g, double* jacobian) {
  const int d = m.dimension();
  for (int i = 0; i + 1 < m.waypoints; ++i) {
    g[i] = decision[i] - decision[i + 1];
    if (jacobian != nullptr) {
      jacobian[static_cast<std::ptrdiff_t>(i) * d + i] = 1.0;
      jacobian[static_cast<std::ptrdiff_t>(i) * d + i + 1] = -1.0;
    }
  }
}

}  // namespace

int constraint_count(const Model& m, bool order) {
  return (m.terrain->pieces() + m.threat_count()) * m.check_count() +
         (order ? std::max(m.waypoints - 1, 0) : 0);
}

ConstrainedValue evaluate_constrained(const Model& m, const double* decision, bool order, double* g,
                                      double* objective_gradient, double* jacobian) {
  Workspace& ws = thread_workspace(m);
  const CostTerms terms = objective_gradient != nullptr
                              ? terms_and_gradient(m, decision, 0.0, objective_gradient, ws)
                              : forward(m, decision, ws, false);
  if (jacobian != nullptr)
    std::fill_n(jacobian, static_cast<std::ptrdiff_t>(constraint_count(m, order)) * m.dimension(),
                0.0);
  const int n = m.check_count(), d = m.dimension();
  const int terrain_end = m.terrain->pieces() * n, threat_end = terrain_end + m.threat_count() * n;
  terrain_rows(m, ws, g, jacobian);
  threat_rows(
      m, ws, g + terrain_end,
      jacobian == nullptr ? nullptr : jacobian + static_cast<std::ptrdiff_t>(terrain_end) * d);
  if (order)
    order_rows(
        m, decision, g + threat_end,
        jacobian == nullptr ? nullptr : jacobian + static_cast<std::ptrdiff_t>(threat_end) * d);
  const double objective =
      m.c_length * terms.length + m.c_threat * terms.threat + m.c_altitude * terms.altitude;
  return {objective, terms.total};
}

Vector sorted_along_track(const Model& m, ConstVectorRef decision) {
  const int w = m.waypoints;
  std::vector<int> order(static_cast<std::size_t>(w));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return decision[a] < decision[b]; });
  Vector sorted(decision.size());
  for (int i = 0; i < w; ++i) {
    const int q = order[static_cast<std::size_t>(i)];
    for (int c = 0; c < 3; ++c) sorted[c * w + i] = decision[c * w + q];
  }
  return sorted;
}

}  // namespace columba::uav
