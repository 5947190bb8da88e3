#include "constraints.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cost.hpp"
#include "gradient.hpp"
#include "path.hpp"
#include "segment_peaks.hpp"
#include "workspace.hpp"

namespace columba::uav {

namespace {

// A point a row is on, as a blend of one path vertex or of the two ends of a segment:
// weight_a·P_a + weight_b·P_b. A segment's point reaches both ends even where a weight is 0 (a
// peak at an end of its segment), so that a row's entries do not depend on where it lies.
struct Blend {
  int a = 0, b = 0;
  double weight_a = 1, weight_b = 0;
  bool on_segment = false;
};

Blend on_segment(int segment, double t) { return {segment - 1, segment, 1 - t, t, true}; }

Blend blend_of(const Model& m, int check) {
  if (check < m.vertex_count()) return {check, check, 1.0, 0.0, false};
  const int sample = check - m.vertex_count();
  const double s = kSampleFractions[static_cast<std::size_t>(sample % kSamplesPerSegment)];
  return on_segment(sample / kSamplesPerSegment + 1, s);
}

// Adds ∂g/∂(point) = (gx, gy, gz) to one Jacobian row, through the vertices it blends.
void add_blend_derivative(const Model& m, const Workspace& ws, const Blend& b, double gx, double gy,
                          double gz, double* row) {
  add_vertex_adjoint(m, ws, b.a, b.weight_a * gx, b.weight_a * gy, b.weight_a * gz, row);
  if (b.on_segment)
    add_vertex_adjoint(m, ws, b.b, b.weight_b * gx, b.weight_b * gy, b.weight_b * gz, row);
}

// Calls emit(column, weight, coordinate) for the band entries of a row on point b that
// ∂g/∂(point) reaches through its first `coordinates` of (u, v, h): in column order, which is
// coordinate-major, then waypoint. Vertex P_j is waypoint j − 1 of a sorted vector; the fixed
// endpoints have no column.
template <class Emit>
void for_each_band_entry(const Model& m, const Blend& b, int coordinates, Emit&& emit) {
  const bool has_a = b.a >= 1 && b.a <= m.waypoints;
  const bool has_b = b.on_segment && b.b >= 1 && b.b <= m.waypoints;
  for (int c = 0; c < coordinates; ++c) {
    if (has_a) emit(c * m.waypoints + b.a - 1, b.weight_a, c);
    if (has_b) emit(c * m.waypoints + b.b - 1, b.weight_b, c);
  }
}

// Terrain rows depend on (u, v, h) of their check point, threat rows on (u, v) only.
constexpr int kTerrainCoordinates = 3, kThreatCoordinates = 2;

// Where the derivatives of the terrain and threat rows go: the dense row-major Jacobian.
struct DenseRows {
  double* jacobian;
  int dimension;
  void add(const Model& m, const Workspace& ws, int row, const Blend& b, double gx, double gy,
           double gz, int) const {
    add_blend_derivative(m, ws, b, gx, gy, gz,
                         jacobian + static_cast<std::ptrdiff_t>(row) * dimension);
  }
  void skip(const Model&, const Blend&, int) const {}
  void order_row(int row, int i) const {
    jacobian[static_cast<std::ptrdiff_t>(row) * dimension + i] = 1.0;
    jacobian[static_cast<std::ptrdiff_t>(row) * dimension + i + 1] = -1.0;
  }
};

// ... or the band's values, in the order of jacobian_structure(), written as the rows come.
// Each term is formed as add_vertex_adjoint forms it, so a sorted vector gets the dense bits.
struct BandValues {
  double* values;
  std::ptrdiff_t next = 0;
  void add(const Model& m, const Workspace&, int, const Blend& b, double gx, double gy, double gz,
           int coordinates) {
    for_each_band_entry(m, b, coordinates, [&](int, double w, int c) {
      const double ax = w * gx, ay = w * gy;
      values[next++] = c == 0 ? ax * m.ex + ay * m.ey : c == 1 ? ax * m.nx + ay * m.ny : w * gz;
    });
  }
  void skip(const Model& m, const Blend& b, int coordinates) {
    for_each_band_entry(m, b, coordinates, [&](int, double, int) { values[next++] = 0.0; });
  }
  void order_row(int, int) {
    values[next++] = 1.0;
    values[next++] = -1.0;
  }
};

template <class Rows>
void terrain_rows(const Model& m, Workspace& ws, double* g, Rows* rows) {
  const int n = m.check_count();
  for (int p = 0; p < m.terrain->pieces(); ++p) {
    double* z = ws.piece_z.data() + p * n;
    double* dx = ws.piece_dx.data() + p * n;
    double* dy = ws.piece_dy.data() + p * n;
    m.terrain->piece_heights(p, static_cast<std::size_t>(n), ws.x.data(), ws.y.data(), z, dx, dy);
    for (int j = 0; j < n; ++j) {
      g[p * n + j] = z[j] + m.clearance - ws.z[j];
      if (rows != nullptr)
        rows->add(m, ws, p * n + j, blend_of(m, j), dx[j], dy[j], -1.0, kTerrainCoordinates);
    }
  }
}

template <class Rows>
void threat_rows(const Model& m, const Workspace& ws, int first_row, double* g, Rows* rows) {
  const int n = m.check_count();
  for (int k = 0; k < m.threat_count(); ++k) {
    for (int j = 0; j < n; ++j) {
      const double ox = ws.x[j] - m.threat_x[k], oy = ws.y[j] - m.threat_y[k];
      const double distance = std::sqrt(ox * ox + oy * oy);
      const int row = k * n + j;
      g[row] = m.threat_radius[k] - std::max(distance, kMinThreatDistance);
      if (rows == nullptr) continue;
      if (distance > kMinThreatDistance)
        rows->add(m, ws, first_row + row, blend_of(m, j), -ox / distance, -oy / distance, 0.0,
                  kThreatCoordinates);
      else
        rows->skip(m, blend_of(m, j), kThreatCoordinates);
    }
  }
}

// A peak's row: the terrain's on (u, v, h), a threat's on (u, v) (segment_peaks.hpp).
int peak_coordinates(const Model& m, int peak) {
  return peak % m.peaks_per_segment() == 0 ? kTerrainCoordinates : kThreatCoordinates;
}

Blend peak_blend(const Model& m, const Workspace& ws, int peak) {
  return on_segment(peak / m.peaks_per_segment() + 1, ws.peak_t[peak]);
}

template <class Rows>
void peak_rows(const Model& m, const Workspace& ws, int first_row, double* g, Rows* rows) {
  for (int p = 0; p < m.peak_count(); ++p) {
    g[p] = ws.peak_gap[p];
    if (rows != nullptr)
      rows->add(m, ws, first_row + p, peak_blend(m, ws, p), ws.peak_gx[p], ws.peak_gy[p],
                ws.peak_gz[p], peak_coordinates(m, p));
  }
}

// g_i = u_i − u_{i+1}, whose entries are (i, i) = 1 and (i, i + 1) = −1.
template <class Rows>
void order_rows(const Model& m, const double* decision, int first_row, double* g, Rows* rows) {
  for (int i = 0; i + 1 < m.waypoints; ++i) {
    g[i] = decision[i] - decision[i + 1];
    if (rows != nullptr) rows->order_row(first_row + i, i);
  }
}

// f, J and every row of g, with the terrain and threat derivatives into `rows` when not null.
template <class Rows>
ConstrainedValue evaluate_rows(const Model& m, const double* decision, bool order, double* g,
                               double* objective_gradient, Rows* rows) {
  Workspace& ws = thread_workspace(m);
  const CostTerms terms = objective_gradient != nullptr
                              ? terms_and_gradient(m, decision, 0.0, objective_gradient, ws)
                              : forward(m, decision, ws, false);
  const int n = m.check_count();
  const int terrain_end = m.terrain->pieces() * n, threat_end = terrain_end + m.threat_count() * n;
  const int peak_end = threat_end + m.peak_count();
  terrain_rows(m, ws, g, rows);
  threat_rows(m, ws, terrain_end, g + terrain_end, rows);
  peak_rows(m, ws, threat_end, g + threat_end, rows);
  if (order) order_rows(m, decision, peak_end, g + peak_end, rows);
  const double objective =
      m.c_length * terms.length + m.c_threat * terms.threat + m.c_altitude * terms.altitude;
  return {objective, terms.total};
}

}  // namespace

int constraint_count(const Model& m, bool order) {
  return (m.terrain->pieces() + m.threat_count()) * m.check_count() + m.peak_count() +
         (order ? std::max(m.waypoints - 1, 0) : 0);
}

ConstrainedValue evaluate_constrained(const Model& m, const double* decision, bool order, double* g,
                                      double* objective_gradient, double* jacobian) {
  if (jacobian == nullptr)
    return evaluate_rows<DenseRows>(m, decision, order, g, objective_gradient, nullptr);
  std::fill_n(jacobian, static_cast<std::ptrdiff_t>(constraint_count(m, order)) * m.dimension(),
              0.0);
  DenseRows rows{jacobian, m.dimension()};
  return evaluate_rows(m, decision, order, g, objective_gradient, &rows);
}

std::vector<JacobianEntry> jacobian_structure(const Model& m, bool order) {
  std::vector<JacobianEntry> structure;
  Eigen::Index row = 0;
  const auto band_row = [&](const Blend& b, int coordinates) {
    for_each_band_entry(m, b, coordinates, [&](int column, double, int) {
      structure.push_back({row, column});
    });
    ++row;
  };
  const int n = m.check_count();
  for (int p = 0; p < m.terrain->pieces(); ++p)
    for (int j = 0; j < n; ++j) band_row(blend_of(m, j), kTerrainCoordinates);
  for (int k = 0; k < m.threat_count(); ++k)
    for (int j = 0; j < n; ++j) band_row(blend_of(m, j), kThreatCoordinates);
  for (int p = 0; p < m.peak_count(); ++p)
    band_row(on_segment(p / m.peaks_per_segment() + 1, 0.5), peak_coordinates(m, p));
  if (order)
    for (int i = 0; i + 1 < m.waypoints; ++i, ++row) {
      structure.push_back({row, i});
      structure.push_back({row, i + 1});
    }
  return structure;
}

std::vector<JacobianEntry> lagrangian_hessian_structure(const Model& m) {
  // Every term of f and every row of g involves one segment, so waypoints i and i' interact
  // when |i − i'| <= 1, in all three coordinates: 3×3 blocks on three block diagonals.
  const int w = m.waypoints;
  std::vector<JacobianEntry> structure;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < w; ++i)
      for (int c2 = 0; c2 <= c; ++c2)
        for (int i2 = std::max(0, i - 1); i2 <= std::min(w - 1, i + 1); ++i2)
          if (c2 < c || i2 <= i) structure.push_back({c * w + i, c2 * w + i2});
  return structure;
}

ConstrainedValue evaluate_constrained_sparse(const Model& m, const double* decision, bool order,
                                             double* g, double* objective_gradient,
                                             double* values) {
  BandValues rows{values};
  return evaluate_rows(m, decision, order, g, objective_gradient, &rows);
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
