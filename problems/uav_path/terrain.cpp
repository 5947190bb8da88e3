#include "terrain.hpp"

#include <cmath>

namespace columba::uav {

namespace {

struct Sum {
  double value;  // sin(x/5 + 1) + sin(y/5) + cos(α·r) + sin(β·r)
  double ddx, ddy;
};

inline double sum_only(const AnalyticTerrainSpec& s, double x, double y) {
  const double r = std::sqrt(x * x + y * y);
  return std::sin(x / 5 + 1) + std::sin(y / 5) + std::cos(s.alpha * r) + std::sin(s.beta * r);
}

inline Sum sum_with_gradient(const AnalyticTerrainSpec& s, double x, double y) {
  const double r = std::sqrt(x * x + y * y);
  const double a = x / 5 + 1, b = y / 5;
  const double sin_ar = std::sin(s.alpha * r), cos_ar = std::cos(s.alpha * r);
  const double sin_br = std::sin(s.beta * r), cos_br = std::cos(s.beta * r);
  const double radial = r > 0 ? (s.beta * cos_br - s.alpha * sin_ar) / r : 0.0;
  return {std::sin(a) + std::sin(b) + cos_ar + sin_br, std::cos(a) / 5 + radial * x,
          std::cos(b) / 5 + radial * y};
}

}  // namespace

void AnalyticTerrain::heights(std::size_t n, const double* x, const double* y, double* z,
                              double* dzdx, double* dzdy) const {
  const double amplitude = spec_.amplitude;
  if (dzdx == nullptr) {
    for (std::size_t i = 0; i < n; ++i) z[i] = amplitude * std::abs(sum_only(spec_, x[i], y[i]));
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Sum g = sum_with_gradient(spec_, x[i], y[i]);
    const double slope = g.value > 0 ? amplitude : (g.value < 0 ? -amplitude : 0.0);
    z[i] = amplitude * std::abs(g.value);
    dzdx[i] = slope * g.ddx;
    dzdy[i] = slope * g.ddy;
  }
}

}  // namespace columba::uav
