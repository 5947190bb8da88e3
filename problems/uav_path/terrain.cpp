#include "terrain.hpp"

#include <algorithm>
#include <cmath>

#include "columba/vector_math.hpp"

namespace columba::uav {

namespace {

// x/5 as x·0.2: a division costs several multiplications' time and the two differ by at most an
// ulp (0.2 is not exact), far below anything the terrain means.
constexpr double kFifth = 0.2;

COLUMBA_VECTOR_CLONES
void heights_only(AnalyticTerrainSpec s, std::size_t n, const double* __restrict x,
                  const double* __restrict y, double* __restrict z) {
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::sqrt(x[i] * x[i] + y[i] * y[i]);
    const double sum = math::fast_sin(x[i] * kFifth + 1) + math::fast_sin(y[i] * kFifth) +
                       math::fast_cos(s.alpha * r) + math::fast_sin(s.beta * r);
    z[i] = s.amplitude * std::abs(sum);
  }
}

COLUMBA_VECTOR_CLONES
void heights_and_gradient(AnalyticTerrainSpec s, std::size_t n, const double* __restrict x,
                          const double* __restrict y, double* __restrict z, double* __restrict dzdx,
                          double* __restrict dzdy) {
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::sqrt(x[i] * x[i] + y[i] * y[i]);
    const math::SinCos a = math::sin_cos(x[i] * kFifth + 1), b = math::sin_cos(y[i] * kFifth);
    const math::SinCos ar = math::sin_cos(s.alpha * r), br = math::sin_cos(s.beta * r);
    const double sum = a.sin + b.sin + ar.cos + br.sin;
    // d(cos αr + sin βr)/dr, divided by r so that times x (or y) it is the partial derivative.
    const double radial = r > 0 ? (s.beta * br.cos - s.alpha * ar.sin) / r : 0.0;
    const double slope = sum > 0 ? s.amplitude : (sum < 0 ? -s.amplitude : 0.0);
    z[i] = s.amplitude * std::abs(sum);
    dzdx[i] = slope * (a.cos * kFifth + radial * x[i]);
    dzdy[i] = slope * (b.cos * kFifth + radial * y[i]);
  }
}

// Piece `sign`·A·S with its gradient (sign = ±1).
COLUMBA_VECTOR_CLONES
void signed_piece(AnalyticTerrainSpec s, double sign, std::size_t n, const double* __restrict x,
                  const double* __restrict y, double* __restrict z, double* __restrict dzdx,
                  double* __restrict dzdy) {
  const double scale = sign * s.amplitude;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::sqrt(x[i] * x[i] + y[i] * y[i]);
    const math::SinCos a = math::sin_cos(x[i] * kFifth + 1), b = math::sin_cos(y[i] * kFifth);
    const math::SinCos ar = math::sin_cos(s.alpha * r), br = math::sin_cos(s.beta * r);
    const double radial = r > 0 ? (s.beta * br.cos - s.alpha * ar.sin) / r : 0.0;
    z[i] = scale * (a.sin + b.sin + ar.cos + br.sin);
    dzdx[i] = scale * (a.cos * kFifth + radial * x[i]);
    dzdy[i] = scale * (b.cos * kFifth + radial * y[i]);
  }
}

// The default whole-segment search: kSearchPoints even points find the best neighbourhood,
// kGoldenSteps golden sections narrow it to (2/32)·0.618^24, about 2e-6 of the segment.
constexpr int kSearchPoints = 33, kGoldenSteps = 24;

}  // namespace

Terrain::SegmentPeak Terrain::highest_point(const double* a, const double* b, double) const {
  const auto rise = [&](double t) {
    const double x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]);
    return height(x, y) - (a[2] + t * (b[2] - a[2]));
  };
  const double step = 1.0 / (kSearchPoints - 1);
  int best = 0;
  double best_rise = rise(0.0);
  for (int k = 1; k < kSearchPoints; ++k) {
    const double r = rise(k * step);
    if (r > best_rise) best = k, best_rise = r;
  }
  const double golden = (std::sqrt(5.0) - 1) / 2;
  double lo = std::max(0.0, (best - 1) * step), hi = std::min(1.0, (best + 1) * step);
  double t1 = hi - golden * (hi - lo), t2 = lo + golden * (hi - lo);
  double r1 = rise(t1), r2 = rise(t2);
  for (int i = 0; i < kGoldenSteps; ++i) {
    if (r1 >= r2) {
      hi = t2, t2 = t1, r2 = r1;
      t1 = hi - golden * (hi - lo), r1 = rise(t1);
    } else {
      lo = t1, t1 = t2, r1 = r2;
      t2 = lo + golden * (hi - lo), r2 = rise(t2);
    }
  }
  const double t = r1 >= r2 ? t1 : t2;
  return {std::max(r1, r2) > best_rise ? t : best * step};
}

void AnalyticTerrain::piece_heights(int piece, std::size_t n, const double* x, const double* y,
                                    double* z, double* dzdx, double* dzdy) const {
  signed_piece(spec_, piece == 0 ? 1.0 : -1.0, n, x, y, z, dzdx, dzdy);
}

void AnalyticTerrain::heights(std::size_t n, const double* x, const double* y, double* z,
                              double* dzdx, double* dzdy) const {
  if (dzdx == nullptr) {
    heights_only(spec_, n, x, y, z);
  } else {
    heights_and_gradient(spec_, n, x, y, z, dzdx, dzdy);
  }
}

}  // namespace columba::uav
