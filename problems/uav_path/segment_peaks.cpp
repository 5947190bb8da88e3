#include "segment_peaks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace columba::uav {

namespace {

// The fraction of segment a → b nearest threat k's axis, horizontally.
double nearest_fraction(const Model& m, const double* a, const double* b, int k) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], d2 = dx * dx + dy * dy;
  if (d2 == 0) return 0.0;
  const double t = ((m.threat_x[k] - a[0]) * dx + (m.threat_y[k] - a[1]) * dy) / d2;
  return std::clamp(t, 0.0, 1.0);
}

// Where one segment's peaks go: arrays of 1 + K each.
struct PeakSink {
  double *t, *gap, *gx, *gy, *gz;
};

// The threats' peaks of segment a → b, into out from index 1.
void threat_peaks(const Model& m, const double* a, const double* b, PeakSink out) {
  const auto point = [&](double t, int c) { return a[c] + t * (b[c] - a[c]); };
  for (int k = 0; k < m.threat_count(); ++k) {
    const double t = nearest_fraction(m, a, b, k);
    const double ox = point(t, 0) - m.threat_x[k], oy = point(t, 1) - m.threat_y[k];
    const double d = std::sqrt(ox * ox + oy * oy);
    const bool off_axis = d > kMinThreatDistance;
    out.t[1 + k] = t;
    out.gap[1 + k] = m.threat_radius[k] - std::max(d, kMinThreatDistance);
    out.gx[1 + k] = off_axis ? -ox / d : 0.0;
    out.gy[1 + k] = off_axis ? -oy / d : 0.0;
    out.gz[1 + k] = 0.0;
  }
}

// True when the terrain's bound over the segment's rectangle lies below it with the clearance to
// spare: its terrain gap is then negative wherever its peak is.
bool clear_of_terrain(const Model& m, const double* a, const double* b) {
  const double bound = m.terrain->bound_over(std::min(a[0], b[0]), std::max(a[0], b[0]),
                                             std::min(a[1], b[1]), std::max(a[1], b[1]));
  return bound + m.clearance < std::min(a[2], b[2]);
}

// One segment's peaks. For a violation alone (`violation_only`), only terrain peaks above the
// clearance are searched for exactly, and none where clear_of_terrain() says so: the terrain
// peak's gap is then −1 at t = 0, without its gradient.
void segment_peaks(const Model& m, const double* a, const double* b, PeakSink out,
                   bool violation_only = false) {
  const double floor = violation_only ? -m.clearance : -std::numeric_limits<double>::infinity();
  const bool clear = violation_only && clear_of_terrain(m, a, b);
  const auto point = [&](double t, int c) { return a[c] + t * (b[c] - a[c]); };
  threat_peaks(m, a, b, out);
  if (clear) {
    out.t[0] = 0, out.gap[0] = -1.0, out.gx[0] = out.gy[0] = out.gz[0] = 0.0;
    return;
  }
  const Terrain::SegmentPeak peak = m.terrain->highest_point(a, b, floor);
  const double x = point(peak.t, 0), y = point(peak.t, 1);
  double ground = 0, gx = 0, gy = 0, gz = -1.0;
  m.terrain->heights(1, &x, &y, &ground, &gx, &gy);
  // On a crease n the peak moves with the segment along the crease: the gradient that sees it
  // is the one whose derivative along the segment vanishes, ∇ − (∇·Δ / n·Δ)·n (∇'s component
  // across the crease, one-sided, drops out).
  const double across = peak.crease_x * (b[0] - a[0]) + peak.crease_y * (b[1] - a[1]);
  if (across != 0) {
    const double along = gx * (b[0] - a[0]) + gy * (b[1] - a[1]) + gz * (b[2] - a[2]);
    gx -= along / across * peak.crease_x;
    gy -= along / across * peak.crease_y;
  }
  out.t[0] = peak.t;
  out.gap[0] = ground + m.clearance - point(peak.t, 2);
  out.gx[0] = gx, out.gy[0] = gy, out.gz[0] = gz;
}

}  // namespace

void place_peaks(const Model& m, Workspace& ws) {
  if (!m.whole_segments) return;
  const int stride = m.peaks_per_segment();
  for (int i = 1; i <= m.segment_count(); ++i) {
    const double a[3] = {ws.x[i - 1], ws.y[i - 1], ws.z[i - 1]};
    const double b[3] = {ws.x[i], ws.y[i], ws.z[i]};
    const std::size_t at = static_cast<std::size_t>(stride) * (i - 1);
    segment_peaks(
        m, a, b,
        {&ws.peak_t[at], &ws.peak_gap[at], &ws.peak_gx[at], &ws.peak_gy[at], &ws.peak_gz[at]});
  }
}

double peak_violation(const Model& m, const Workspace& ws) {
  double sum = 0;
  for (int p = 0; p < m.peak_count(); ++p) sum += std::max(ws.peak_gap[p], 0.0);
  return sum;
}

void add_peak_adjoints(const Model& m, double mu, Workspace& ws) {
  const int stride = m.peaks_per_segment();
  for (int p = 0; p < m.peak_count(); ++p) {
    if (!(ws.peak_gap[p] > 0)) continue;
    const int i = p / stride + 1;
    const double t = ws.peak_t[p];
    const double gx = mu * ws.peak_gx[p], gy = mu * ws.peak_gy[p], gz = mu * ws.peak_gz[p];
    ws.adj_x[i - 1] += (1 - t) * gx;
    ws.adj_y[i - 1] += (1 - t) * gy;
    ws.adj_z[i - 1] += (1 - t) * gz;
    ws.adj_x[i] += t * gx;
    ws.adj_y[i] += t * gy;
    ws.adj_z[i] += t * gz;
  }
}

double segment_peak_violation(const Model& m, const double* a, const double* b) {
  if (!m.whole_segments) return 0.0;
  constexpr int kMaxStack = 64;
  const int n = m.peaks_per_segment();
  std::vector<double> heap;
  double stack[5 * kMaxStack];
  double* buffer = stack;
  if (n > kMaxStack) {
    heap.resize(static_cast<std::size_t>(5 * n));
    buffer = heap.data();
  }
  segment_peaks(m, a, b, {buffer, buffer + n, buffer + 2 * n, buffer + 3 * n, buffer + 4 * n},
                true);
  double sum = 0;
  for (int k = 0; k < n; ++k) sum += std::max(buffer[n + k], 0.0);
  return sum;
}

}  // namespace columba::uav
