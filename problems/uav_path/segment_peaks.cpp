#include "segment_peaks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace columba::uav {

namespace {

// The fraction of segment a → b nearest threat k's axis, horizontally.
double nearest_fraction(const Model& m, const double* a, const double* b, int k) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], d2 = dx * dx + dy * dy;
  if (d2 == 0) return 0.0;
  const double t = ((m.threat_x[k] - a[0]) * dx + (m.threat_y[k] - a[1]) * dy) / d2;
  return std::clamp(t, 0.0, 1.0);
}

// One peak: its fraction of the segment, its gap and the gap's gradient with respect to it.
struct Peak {
  double t = 0, gap = 0, gx = 0, gy = 0, gz = 0;
};

Peak threat_peak(const Model& m, const double* a, const double* b, int k) {
  Peak peak;
  peak.t = nearest_fraction(m, a, b, k);
  const double ox = a[0] + peak.t * (b[0] - a[0]) - m.threat_x[k];
  const double oy = a[1] + peak.t * (b[1] - a[1]) - m.threat_y[k];
  const double d = std::sqrt(ox * ox + oy * oy);
  peak.gap = m.threat_radius[k] - std::max(d, kMinThreatDistance);
  if (d > kMinThreatDistance) peak.gx = -ox / d, peak.gy = -oy / d;
  return peak;
}

Peak terrain_peak(const Model& m, const double* a, const double* b, double floor) {
  const Terrain::SegmentPeak highest = m.terrain->highest_point(a, b, floor);
  Peak peak;
  peak.t = highest.t;
  const double x = a[0] + peak.t * (b[0] - a[0]), y = a[1] + peak.t * (b[1] - a[1]);
  double ground = 0;
  m.terrain->heights(1, &x, &y, &ground, &peak.gx, &peak.gy);
  peak.gz = -1.0;
  peak.gap = ground + m.clearance - (a[2] + peak.t * (b[2] - a[2]));
  // On a crease n the peak moves with the segment along the crease: the gradient that sees it
  // is the one whose derivative along the segment vanishes, ∇ − (∇·Δ / n·Δ)·n (∇'s component
  // across the crease, one-sided, drops out).
  const double across = highest.crease_x * (b[0] - a[0]) + highest.crease_y * (b[1] - a[1]);
  if (across != 0) {
    const double along =
        peak.gx * (b[0] - a[0]) + peak.gy * (b[1] - a[1]) + peak.gz * (b[2] - a[2]);
    peak.gx -= along / across * highest.crease_x;
    peak.gy -= along / across * highest.crease_y;
  }
  return peak;
}

// True when the terrain's bound over the segment's rectangle lies below it with the clearance to
// spare: its terrain gap is then negative wherever its peak is.
bool clear_of_terrain(const Model& m, const double* a, const double* b) {
  const double bound = m.terrain->bound_over(std::min(a[0], b[0]), std::max(a[0], b[0]),
                                             std::min(a[1], b[1]), std::max(a[1], b[1]));
  return bound + m.clearance < std::min(a[2], b[2]);
}

}  // namespace

void place_peaks(const Model& m, Workspace& ws) {
  if (!m.whole_segments) return;
  const auto infinity = std::numeric_limits<double>::infinity();
  std::size_t p = 0;
  const auto keep = [&](const Peak& peak) {
    ws.peak_t[p] = peak.t, ws.peak_gap[p] = peak.gap;
    ws.peak_gx[p] = peak.gx, ws.peak_gy[p] = peak.gy, ws.peak_gz[p] = peak.gz;
    ++p;
  };
  for (int i = 1; i <= m.segment_count(); ++i) {
    const double a[3] = {ws.x[i - 1], ws.y[i - 1], ws.z[i - 1]};
    const double b[3] = {ws.x[i], ws.y[i], ws.z[i]};
    keep(terrain_peak(m, a, b, -infinity));
    for (int k = 0; k < m.threat_count(); ++k) keep(threat_peak(m, a, b, k));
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
  // Only a rise above −clearance is a violation: the search may stop below it, or not start.
  double sum = 0;
  if (!clear_of_terrain(m, a, b)) sum += std::max(terrain_peak(m, a, b, -m.clearance).gap, 0.0);
  for (int k = 0; k < m.threat_count(); ++k) sum += std::max(threat_peak(m, a, b, k).gap, 0.0);
  return sum;
}

}  // namespace columba::uav
