#include "cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "columba/vector_math.hpp"
#include "path.hpp"
#include "segment_peaks.hpp"

namespace columba::uav {

namespace {

// The segment vectors and lengths: one vectorised pass over the segments.
COLUMBA_VECTOR_CLONES
void place_segments(int segments, const double* __restrict x, const double* __restrict y,
                    const double* __restrict z, double* __restrict dx, double* __restrict dy,
                    double* __restrict dz, double* __restrict len) {
  for (int i = 0; i < segments; ++i) {
    dx[i] = x[i + 1] - x[i];
    dy[i] = y[i + 1] - y[i];
    dz[i] = z[i + 1] - z[i];
    len[i] = std::sqrt(dx[i] * dx[i] + dy[i] * dy[i] + dz[i] * dz[i]);
  }
}

void place_samples(const Model& m, Workspace& ws) {
  double* __restrict x = ws.x.data();
  double* __restrict y = ws.y.data();
  double* __restrict z = ws.z.data();
  for (int i = 1; i <= m.segment_count(); ++i) {
    const double dx = ws.seg_dx[i - 1], dy = ws.seg_dy[i - 1], dz = ws.seg_dz[i - 1];
    const int first = m.sample_index(i, 0);
    for (int k = 0; k < kSamplesPerSegment; ++k) {
      const double s = kSampleFractions[static_cast<std::size_t>(k)];
      x[first + k] = x[i - 1] + s * dx;
      y[first + k] = y[i - 1] + s * dy;
      z[first + k] = z[i - 1] + s * dz;
    }
  }
}

// Per sample, Σ_k t_k / d⁴: one pass over the samples per threat keeps the inner loop free of
// dependencies, so it vectorises.
COLUMBA_VECTOR_CLONES
void add_threat_densities(const Model& m, const double* __restrict x, const double* __restrict y,
                          double* __restrict density) {
  const int samples = m.sample_count();
  x += m.vertex_count();
  y += m.vertex_count();
  for (int k = 0; k < m.threat_count(); ++k) {
    const double cx = m.threat_x[k], cy = m.threat_y[k], level = m.threat_level[k];
    for (int j = 0; j < samples; ++j) {
      const double d2 = std::max((x[j] - cx) * (x[j] - cx) + (y[j] - cy) * (y[j] - cy),
                                 kMinThreatDistanceSquared);
      const double inverse = 1.0 / d2;
      density[j] += level * inverse * inverse;
    }
  }
}

// GCC's generic vectors: a block of kBlock check points, lowered to whatever the clone's
// instruction set offers (one AVX-512 register, two AVX2 ones, four SSE2 ones).
constexpr int kBlock = 8;
using Block = double __attribute__((vector_size(kBlock * sizeof(double))));
using BlockMask = long long __attribute__((vector_size(kBlock * sizeof(long long))));
using HalfMask = long long __attribute__((vector_size(kBlock / 2 * sizeof(long long))));
using QuarterMask = long long __attribute__((vector_size(kBlock / 4 * sizeof(long long))));

// Per check point, Σ_k max(0, r_k − d). Most points lie outside every cylinder, where the hinge is
// 0 whatever d is: squared distances are compared first, a block at a time, and the square roots
// are taken only in a block with a point inside. Each point's sum is the one a plain loop over
// every point would give, bit for bit (a skipped block would only have added +0).
COLUMBA_VECTOR_CLONES
void add_threat_hinges(const Model& m, const double* __restrict x, const double* __restrict y,
                       double* __restrict hinge) {
  const int checks = m.check_count(), blocked = checks - checks % kBlock;
  for (int k = 0; k < m.threat_count(); ++k) {
    const double cx = m.threat_x[k], cy = m.threat_y[k], radius = m.threat_radius[k];
    const double r2 = radius * radius;
    for (int b = 0; b < blocked; b += kBlock) {
      Block bx, by, sum;  // memcpy: x, y and hinge need not be aligned to a whole block
      std::memcpy(&bx, x + b, sizeof bx);
      std::memcpy(&by, y + b, sizeof by);
      const Block ox = bx - cx, oy = by - cy;
      const Block d2 = ox * ox + oy * oy;
      // Any lane inside: OR the halves of the mask together, 8 → 4 → 2 → 1.
      const BlockMask inside = d2 < r2;
      const HalfMask half = __builtin_shufflevector(inside, inside, 0, 1, 2, 3) |
                            __builtin_shufflevector(inside, inside, 4, 5, 6, 7);
      const QuarterMask quarter =
          __builtin_shufflevector(half, half, 0, 1) | __builtin_shufflevector(half, half, 2, 3);
      if ((quarter[0] | quarter[1]) == 0) continue;
      const Block floored = d2 > kMinThreatDistanceSquared ? d2 : kMinThreatDistanceSquared;
      Block distance;
      for (int l = 0; l < kBlock; ++l) distance[l] = std::sqrt(floored[l]);
      const Block gap = radius - distance;
      std::memcpy(&sum, hinge + b, sizeof sum);
      sum += gap > 0.0 ? gap : 0.0;
      std::memcpy(hinge + b, &sum, sizeof sum);
    }
    for (int j = blocked; j < checks; ++j) {
      const double d2 = std::max((x[j] - cx) * (x[j] - cx) + (y[j] - cy) * (y[j] - cy),
                                 kMinThreatDistanceSquared);
      hinge[j] += std::max(radius - std::sqrt(d2), 0.0);
    }
  }
}

void threat_sums(const Model& m, Workspace& ws) {
  std::fill_n(ws.threat_hinge.begin(), m.check_count(), 0.0);
  std::fill_n(ws.threat_density.begin(), m.sample_count(), 0.0);
  add_threat_hinges(m, ws.x.data(), ws.y.data(), ws.threat_hinge.data());
  add_threat_densities(m, ws.x.data(), ws.y.data(), ws.threat_density.data());
}

// Σ_j over the check points of the terrain hinge plus the threat hinges. A single running sum is
// a chain of dependent additions, one point at a time; kSumLanes partial sums, each over the same
// points in the same order every time, break the chain and let the loop vectorise without
// reassociating anything, so every clone gives the same bits.
constexpr int kSumLanes = 8;

COLUMBA_VECTOR_CLONES
double violation_sum(int n, double clearance, const double* __restrict z,
                     const double* __restrict ground, const double* __restrict threat_hinge) {
  double lanes[kSumLanes] = {};
  const int blocked = n - n % kSumLanes;
  for (int b = 0; b < blocked; b += kSumLanes) {
    for (int l = 0; l < kSumLanes; ++l) {
      const double gap = ground[b + l] + clearance - z[b + l];
      lanes[l] += (gap > 0 ? gap : 0.0) + threat_hinge[b + l];
    }
  }
  double sum = 0;
  for (int j = blocked; j < n; ++j) {
    const double gap = ground[j] + clearance - z[j];
    sum += (gap > 0 ? gap : 0.0) + threat_hinge[j];
  }
  for (const double lane : lanes) sum += lane;
  return sum;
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
  t.violation = violation_sum(m.check_count(), m.clearance, ws.z.data(), ws.ground.data(),
                              ws.threat_hinge.data()) +
                peak_violation(m, ws);
  t.total = m.c_length * t.length + m.c_threat * t.threat + m.c_altitude * t.altitude +
            m.penalty * t.violation;
  return t;
}

}  // namespace

CostTerms forward(const Model& m, const double* decision, Workspace& ws, bool ground_gradient) {
  place_vertices(m, decision, ws);
  place_segments(m.segment_count(), ws.x.data(), ws.y.data(), ws.z.data(), ws.seg_dx.data(),
                 ws.seg_dy.data(), ws.seg_dz.data(), ws.seg_len.data());
  place_samples(m, ws);
  const auto n = static_cast<std::size_t>(m.check_count());
  m.terrain->heights(n, ws.x.data(), ws.y.data(), ws.ground.data(),
                     ground_gradient ? ws.ground_dx.data() : nullptr,
                     ground_gradient ? ws.ground_dy.data() : nullptr);
  threat_sums(m, ws);
  place_peaks(m, ws);
  return sum_terms(m, ws);
}

double cost(const Model& m, const double* decision) {
  return forward(m, decision, thread_workspace(m), false).total;
}

}  // namespace columba::uav
