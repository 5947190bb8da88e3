// The analytic terrain against docs/spec.md §2.1 written with std::sin, and its gradient against
// central differences (the branch-free sin/cos it uses is tested with columba/vector_math.hpp).

#include "terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace columba::uav {
namespace {

const AnalyticTerrainSpec kMapTerrain{0.21, 0.27, 2.0};

double reference_height(const AnalyticTerrainSpec& s, double x, double y) {
  const double r = std::sqrt(x * x + y * y);
  return s.amplitude * std::abs(std::sin(x / 5 + 1) + std::sin(y / 5) + std::cos(s.alpha * r) +
                                std::sin(s.beta * r));
}

TEST(Terrain, MatchesTheSpecFormula) {
  // The terrain takes x/5 as x·0.2, at most an ulp of the argument (≤ 29 here, 3.6e-15) away, in
  // each of its two linear sines, times the amplitude 2: 1.4e-14, plus the polynomials' 1e-16s.
  constexpr double kTolerance = 2e-14;
  const AnalyticTerrain terrain(kMapTerrain);
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> draw(-20, 140);
  std::vector<double> x(1000), y(1000), z(1000), zx(1000), zy(1000), z2(1000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = draw(engine);
    y[i] = draw(engine);
  }
  terrain.heights(x.size(), x.data(), y.data(), z.data(), nullptr, nullptr);
  terrain.heights(x.size(), x.data(), y.data(), z2.data(), zx.data(), zy.data());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(z[i], reference_height(kMapTerrain, x[i], y[i]), kTolerance)
        << x[i] << ", " << y[i];
    EXPECT_EQ(z[i], z2[i]);
  }
}

TEST(Terrain, GradientMatchesCentralDifferences) {
  const AnalyticTerrain terrain(kMapTerrain);
  std::mt19937_64 engine(9);
  std::uniform_real_distribution<double> draw(0, 120);
  for (int i = 0; i < 500; ++i) {
    double x = draw(engine), y = draw(engine), z = 0, zx = 0, zy = 0;
    terrain.heights(1, &x, &y, &z, &zx, &zy);
    const double h = 1e-6;
    const double fx =
        (reference_height(kMapTerrain, x + h, y) - reference_height(kMapTerrain, x - h, y)) /
        (2 * h);
    const double fy =
        (reference_height(kMapTerrain, x, y + h) - reference_height(kMapTerrain, x, y - h)) /
        (2 * h);
    if (z < 1e-4) continue;  // next to the crease of |·|, where the difference straddles the kink
    EXPECT_NEAR(zx, fx, 1e-7) << x << ", " << y;
    EXPECT_NEAR(zy, fy, 1e-7) << x << ", " << y;
  }
}

TEST(Terrain, OriginHasAFiniteGradient) {
  const AnalyticTerrain terrain(kMapTerrain);
  double x = 0, y = 0, z = 0, zx = 0, zy = 0;
  terrain.heights(1, &x, &y, &z, &zx, &zy);
  EXPECT_NEAR(z, 2 * (std::sin(1.0) + 1), 1e-15);
  EXPECT_NEAR(zx, 2 * std::cos(1.0) / 5, 1e-15);
  EXPECT_NEAR(zy, 2 * 1.0 / 5, 1e-15);
}

}  // namespace
}  // namespace columba::uav
