#include "terrain.hpp"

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

}  // namespace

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
