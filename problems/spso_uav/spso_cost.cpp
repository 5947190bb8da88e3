#include "spso_cost.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>

namespace columba::spso {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDangerDistance = 10.0 * kDroneSize;
constexpr double kTurningMax = 45.0;
constexpr double kClimbMax = 45.0;

// Octave's 2-norm of a vector: a running scale and a sum of squared ratios, so it can differ from
// sqrt(sum of squares) in the last bit; that bit decides ties at the 45-degree thresholds.
double octave_norm(std::initializer_list<double> values) {
  double scale = 0.0;
  double sum = 1.0;
  for (double v : values) {
    const double t = std::abs(v);
    if (scale == t) {
      sum += 1.0;
    } else if (scale < t) {
      sum *= (scale / t) * (scale / t);
      sum += 1.0;
      scale = t;
    } else if (t != 0.0) {
      sum += (t / scale) * (t / scale);
    }
  }
  return scale * std::sqrt(sum);
}

// BLAS ddot, accumulated from +0 left to right.
double dot(double a1, double a2, double b1, double b2) {
  double sum = 0.0;
  sum += a1 * b1;
  sum += a2 * b2;
  return sum;
}

// det([a11 a12; a21 a22]) as MATLAB and Octave compute it: LAPACK's LU with partial pivoting
// (the multiplier is a reciprocal times the entry), then the product of U's diagonal.
double lu_determinant(double a11, double a12, double a21, double a22) {
  double sign = 1.0;
  if (std::abs(a21) > std::abs(a11)) {
    std::swap(a11, a21);
    std::swap(a12, a22);
    sign = -1.0;
  }
  double multiplier = a21;
  if (a11 != 0.0) multiplier = std::abs(a11) >= DBL_MIN ? a21 * (1.0 / a11) : a21 / a11;
  const double u22 = a22 - multiplier * a12;
  return (sign * a11) * u22;
}

// atan2d as Octave defines it: 180 ./ pi .* atan2(y, x).
double atan2d(double y, double x) { return 180.0 / std::numbers::pi * std::atan2(y, x); }

struct Planar {
  double x;
  double y;
};

// The xy-projection of segment j (point j to point j + 1).
Planar projection(const PathView& path, std::size_t j) {
  return {path.x(j + 1) - path.x(j), path.y(j + 1) - path.y(j)};
}

bool nonzero(const Planar& p) { return p.x != 0.0 || p.y != 0.0; }

// MyCost.m's J4 search: the last segment at or before i with a nonzero projection, or segment 0's
// (zero) projection when there is none.
Planar projection_before(const PathView& path, std::size_t i) {
  for (std::size_t j = i + 1; j-- > 0;) {
    const Planar p = projection(path, j);
    if (nonzero(p) || j == 0) return p;
  }
  return projection(path, 0);
}

// The first segment at or after i + 1 with a nonzero projection, or the last segment's.
Planar projection_after(const PathView& path, std::size_t i) {
  const std::size_t last = path.points() - 2;
  for (std::size_t j = i + 1;; ++j) {
    const Planar p = projection(path, j);
    if (nonzero(p) || j == last) return p;
  }
}

}  // namespace

double point_segment_distance(double px, double py, double ax, double ay, double bx, double by) {
  const double d_ab = octave_norm({ax - bx, ay - by});
  const double d_ax = octave_norm({ax - px, ay - py});
  const double d_bx = octave_norm({bx - px, by - py});
  if (d_ab == 0.0) return d_ax;
  if (dot(ax - bx, ay - by, px - bx, py - by) * dot(bx - ax, by - ay, px - ax, py - ay) >= 0.0) {
    return std::abs(lu_determinant(bx - ax, by - ay, px - ax, py - ay)) / d_ab;
  }
  return std::min(d_ax, d_bx);
}

double length_cost(const PathView& path) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < path.points(); ++i) {
    sum += octave_norm(
        {path.x(i + 1) - path.x(i), path.y(i + 1) - path.y(i), path.z_abs(i + 1) - path.z_abs(i)});
  }
  return sum;
}

namespace {

// J2 and J3 as MyCost.m sums them. With infeasible_is_infinite, the benchmark's terms (+inf
// through a threat's collision radius or below ground); without, the finite formula continued
// there, in the same operations, so that the two agree bit for bit wherever the first is finite.
template <bool infeasible_is_infinite>
double threat_sum(const PathView& path) {
  double sum = 0.0;
  for (const Threat& threat : path.scenario().threats) {
    for (std::size_t j = 0; j + 1 < path.points(); ++j) {
      const double d = point_segment_distance(threat.x, threat.y, path.x(j), path.y(j),
                                              path.x(j + 1), path.y(j + 1));
      if (d > threat.radius + kDroneSize + kDangerDistance) continue;
      sum += infeasible_is_infinite && d < threat.radius + kDroneSize
                 ? kInf
                 : (threat.radius + kDroneSize + kDangerDistance) - d;
    }
  }
  return sum;
}

template <bool infeasible_is_infinite>
double altitude_sum(const PathView& path) {
  const double middle = (path.scenario().z_max + path.scenario().z_min) / 2.0;
  double sum = 0.0;
  for (std::size_t k = 1; k <= path.nodes(); ++k) {
    sum += infeasible_is_infinite && path.z(k) < 0.0 ? kInf : std::abs(path.z(k) - middle);
  }
  return sum;
}

}  // namespace

double threat_cost(const PathView& path) { return threat_sum<true>(path); }

double altitude_cost(const PathView& path) { return altitude_sum<true>(path); }

double smoothness_cost(const PathView& path) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 2 < path.points(); ++i) {
    const Planar before = projection_before(path, i);
    const Planar after = projection_after(path, i);
    // The climb angles pair each segment's own rise with the run of the projection found above,
    // which is another segment's when this one is vertical.
    const double climb1 =
        atan2d(path.z_abs(i + 1) - path.z_abs(i), octave_norm({before.x, before.y}));
    const double climb2 =
        atan2d(path.z_abs(i + 2) - path.z_abs(i + 1), octave_norm({after.x, after.y}));
    const double cross = octave_norm({before.x * after.y - before.y * after.x});
    const double turning = atan2d(cross, dot(before.x, before.y, after.x, after.y));
    if (std::abs(turning) > kTurningMax) sum += std::abs(turning);
    if (std::abs(climb2 - climb1) > kClimbMax) sum += std::abs(climb2 - climb1);
  }
  return sum;
}

CostTerms cost_terms(const PathView& path) {
  return {length_cost(path), threat_cost(path), altitude_cost(path), smoothness_cost(path)};
}

CostTerms objective_terms(const PathView& path) {
  return {length_cost(path), threat_sum<false>(path), altitude_sum<false>(path),
          smoothness_cost(path)};
}

}  // namespace columba::spso
