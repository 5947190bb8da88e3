#include "least_squares.hpp"

#include <algorithm>
#include <cmath>

#include "cost.hpp"
#include "path.hpp"
#include "segment_peaks.hpp"
#include "workspace.hpp"

namespace columba::uav {

namespace {

// Writes rows in order and, with a Jacobian, their derivatives by check point or vertex.
class RowWriter {
 public:
  RowWriter(const Model& m, const Workspace& ws, double* r, double* jacobian)
      : m_(m), ws_(ws), r_(r), jacobian_(jacobian) {}

  // Starts the next row with value `value`; returns its Jacobian row (or null).
  double* next(double value) {
    double* row = jacobian_ == nullptr ? nullptr : jacobian_ + row_ * m_.dimension();
    r_[row_++] = value;
    return row;
  }

  // Adds the derivative with respect to check point j (a vertex, or a sample split between the
  // ends of its segment) to the Jacobian row.
  void add_point(double* row, int j, double gx, double gy, double gz) const {
    if (j < m_.vertex_count()) {
      add_vertex_adjoint(m_, ws_, j, gx, gy, gz, row);
      return;
    }
    const int local = j - m_.vertex_count();
    const int i = local / kSamplesPerSegment + 1;
    const double s = kSampleFractions[static_cast<std::size_t>(local % kSamplesPerSegment)];
    add_vertex_adjoint(m_, ws_, i - 1, (1 - s) * gx, (1 - s) * gy, (1 - s) * gz, row);
    add_vertex_adjoint(m_, ws_, i, s * gx, s * gy, s * gz, row);
  }
  // Adds the derivative with respect to the point at fraction t of segment i.
  void add_on_segment(double* row, int i, double t, double gx, double gy, double gz) const {
    add_vertex_adjoint(m_, ws_, i - 1, (1 - t) * gx, (1 - t) * gy, (1 - t) * gz, row);
    add_vertex_adjoint(m_, ws_, i, t * gx, t * gy, t * gz, row);
  }
  // Adds g·(P_i − P_{i−1})/l_i, the derivative through segment i's length.
  void add_length(double* row, int i, double g) const {
    const double len = ws_.seg_len[i - 1];
    if (len <= 0) return;
    const double f = g / len;
    const double ux = f * ws_.seg_dx[i - 1], uy = f * ws_.seg_dy[i - 1], uz = f * ws_.seg_dz[i - 1];
    add_vertex_adjoint(m_, ws_, i, ux, uy, uz, row);
    add_vertex_adjoint(m_, ws_, i - 1, -ux, -uy, -uz, row);
  }

 private:
  const Model& m_;
  const Workspace& ws_;
  double* r_;
  double* jacobian_;
  Eigen::Index row_ = 0;
};

void length_and_altitude_rows(const Model& m, const Workspace& ws, RowWriter& out) {
  const double root_c1 = std::sqrt(m.c_length);
  for (int i = 1; i <= m.segment_count(); ++i) {
    const double delta[3] = {ws.seg_dx[i - 1], ws.seg_dy[i - 1], ws.seg_dz[i - 1]};
    for (int c = 0; c < 3; ++c) {
      if (double* row = out.next(root_c1 * delta[c])) {
        const double e[3] = {c == 0 ? root_c1 : 0.0, c == 1 ? root_c1 : 0.0,
                             c == 2 ? root_c1 : 0.0};
        out.add_point(row, i, e[0], e[1], e[2]);
        out.add_point(row, i - 1, -e[0], -e[1], -e[2]);
      }
    }
  }
  for (int i = 1; i <= m.segment_count(); ++i) {
    const double r = std::sqrt(m.c_altitude * std::max((ws.z[i - 1] + ws.z[i]) / 2, 0.0));
    if (double* row = out.next(r); row != nullptr && r > 0) {
      const double g = m.c_altitude / (4 * r);  // d√(c3·(a + b)/2)/da
      out.add_point(row, i - 1, 0, 0, g);
      out.add_point(row, i, 0, 0, g);
    }
  }
}

void threat_cost_rows(const Model& m, const Workspace& ws, RowWriter& out) {
  for (int i = 1; i <= m.segment_count(); ++i) {
    const double len = ws.seg_len[i - 1];
    for (int s = 0; s < kSamplesPerSegment; ++s) {
      const int j = m.sample_index(i, s);
      for (int k = 0; k < m.threat_count(); ++k) {
        const double ox = ws.x[j] - m.threat_x[k], oy = ws.y[j] - m.threat_y[k];
        const double d2 = std::max(ox * ox + oy * oy, kMinThreatDistanceSquared);
        const double c = std::sqrt(m.c_threat * m.threat_level[k] / kSamplesPerSegment);
        const double root_len = std::sqrt(len);
        double* row = out.next(c * root_len / d2);
        if (row == nullptr) continue;
        if (ox * ox + oy * oy > kMinThreatDistanceSquared) {
          const double g = -2 * c * root_len / (d2 * d2);
          out.add_point(row, j, g * ox, g * oy, 0);
        }
        if (len > 0) out.add_length(row, i, c / (2 * root_len * d2));
      }
    }
  }
}

void penalty_rows(const Model& m, const Workspace& ws, RowWriter& out) {
  const double root_mu = std::sqrt(m.penalty);
  for (int j = 0; j < m.check_count(); ++j) {
    const double hinge = terrain_hinge(m, ws, j);
    if (double* row = out.next(root_mu * hinge); row != nullptr && hinge > 0) {
      out.add_point(row, j, root_mu * ws.ground_dx[j], root_mu * ws.ground_dy[j], -root_mu);
    }
  }
  for (int j = 0; j < m.check_count(); ++j) {
    for (int k = 0; k < m.threat_count(); ++k) {
      const double ox = ws.x[j] - m.threat_x[k], oy = ws.y[j] - m.threat_y[k];
      const double d2 = ox * ox + oy * oy;
      const double d = std::sqrt(std::max(d2, kMinThreatDistanceSquared));
      const double hinge = std::max(m.threat_radius[k] - d, 0.0);
      if (double* row = out.next(root_mu * hinge);
          row != nullptr && hinge > 0 && d2 > kMinThreatDistanceSquared) {
        out.add_point(row, j, -root_mu * ox / d, -root_mu * oy / d, 0);
      }
    }
  }
}

// The whole-segment checks' hinges, one row per peak (segment_peaks.hpp).
void peak_rows(const Model& m, const Workspace& ws, RowWriter& out) {
  const double root_mu = std::sqrt(m.penalty);
  for (int p = 0; p < m.peak_count(); ++p) {
    const double hinge = std::max(ws.peak_gap[p], 0.0);
    if (double* row = out.next(root_mu * hinge); row != nullptr && hinge > 0) {
      out.add_on_segment(row, p / m.peaks_per_segment() + 1, ws.peak_t[p], root_mu * ws.peak_gx[p],
                         root_mu * ws.peak_gy[p], root_mu * ws.peak_gz[p]);
    }
  }
}

}  // namespace

Eigen::Index residual_count(const Model& m) {
  const Eigen::Index n = m.segment_count(), k = m.threat_count(), c = m.check_count();
  return 4 * n + kSamplesPerSegment * n * k + c * (1 + k) + m.peak_count();
}

void residuals(const Model& m, const double* decision, double* r, double* jacobian) {
  Workspace& ws = thread_workspace(m);
  forward(m, decision, ws, jacobian != nullptr);
  if (jacobian != nullptr) std::fill_n(jacobian, residual_count(m) * m.dimension(), 0.0);
  RowWriter out(m, ws, r, jacobian);
  length_and_altitude_rows(m, ws, out);
  threat_cost_rows(m, ws, out);
  penalty_rows(m, ws, out);
  peak_rows(m, ws, out);
}

}  // namespace columba::uav
