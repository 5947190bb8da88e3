// The difference Hessian against closed forms: a tridiagonal Hessian needs three gradients
// whatever its size and matches the exact second derivatives to the accuracy of a forward
// difference; uav_path's block band needs nine at any W; without a structure every column is
// its own group; every point stays inside the box, steps turning back at the upper bound.

#include "difference_hessian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace columba::ipopt {
namespace {

// f(x) = Σ_i (x_i − x_{i+1})⁴ + Σ_i x_i³: a tridiagonal Hessian with closed-form entries.
Vector gradient_of(const Vector& x) {
  Vector g = 3 * x.array().square();
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double d3 = 4 * std::pow(x[i] - x[i + 1], 3);
    g[i] += d3;
    g[i + 1] -= d3;
  }
  return g;
}

Eigen::MatrixXd hessian_of(const Vector& x) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) h(i, i) = 6 * x[i];
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const double d2 = 12 * std::pow(x[i] - x[i + 1], 2);
    h(i, i) += d2;
    h(i + 1, i + 1) += d2;
    h(i + 1, i) -= d2;
    h(i, i + 1) -= d2;
  }
  return h;
}

std::vector<JacobianEntry> tridiagonal_lower(Eigen::Index n) {
  std::vector<JacobianEntry> lower;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i > 0) lower.push_back({i, i - 1});
    lower.push_back({i, i});
  }
  return lower;
}

Bounds box(Eigen::Index n, double width) {
  return {Vector::Constant(n, -width), Vector::Constant(n, width)};
}

// The values at hessian.entries() against the closed form; returns the points evaluated.
std::vector<Vector> expect_closed_form(const DifferenceHessian& hessian, const Vector& x,
                                       const Bounds& bounds) {
  std::vector<Vector> points;
  const auto gradient = [&](const Vector& p, Vector& out) {
    points.push_back(p);
    out = gradient_of(p);
    return true;
  };
  std::vector<double> values(hessian.entries().size());
  EXPECT_TRUE(hessian.evaluate(x, gradient_of(x), bounds, gradient, values.data()));
  const Eigen::MatrixXd exact = hessian_of(x);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const JacobianEntry& e = hessian.entries()[k];
    EXPECT_NEAR(values[k], exact(e.row, e.column), 1e-6 * (1 + std::abs(exact(e.row, e.column))))
        << "entry (" << e.row << ", " << e.column << ")";
  }
  return points;
}

TEST(DifferenceHessian, TridiagonalNeedsThreeGradientsAtAnySize) {
  for (const Eigen::Index n : {5, 40, 400}) {
    const DifferenceHessian hessian(tridiagonal_lower(n), n);
    EXPECT_EQ(hessian.group_count(), 3) << "n = " << n;
    const Vector x = Vector::LinSpaced(n, -1.3, 0.9).array().sin();
    EXPECT_EQ(expect_closed_form(hessian, x, box(n, 2)).size(), 3u);
  }
}

TEST(DifferenceHessian, WithoutAStructureEveryColumnIsItsOwnGroup) {
  const Eigen::Index n = 6;
  const DifferenceHessian hessian({}, n);
  EXPECT_EQ(hessian.group_count(), 6);
  EXPECT_EQ(hessian.entries().size(), 21u);  // the dense lower triangle
  expect_closed_form(hessian, Vector::LinSpaced(n, -0.5, 0.7), box(n, 2));
}

TEST(DifferenceHessian, ColumnsSharingNoRowAreGroupedTogether) {
  // uav_path's band: 3×3 blocks between waypoints i and i ± 1, coordinate-major columns. Columns
  // of waypoints three apart share no row, so 3 waypoints × 3 coordinates = 9 groups.
  for (const Eigen::Index w : {4, 30, 480}) {
    std::vector<JacobianEntry> lower;
    for (Eigen::Index c = 0; c < 3; ++c)
      for (Eigen::Index i = 0; i < w; ++i)
        for (Eigen::Index c2 = 0; c2 <= c; ++c2)
          for (Eigen::Index i2 = std::max<Eigen::Index>(0, i - 1); i2 <= std::min(w - 1, i + 1);
               ++i2)
            if (c2 < c || i2 <= i) lower.push_back({c * w + i, c2 * w + i2});
    EXPECT_EQ(DifferenceHessian(lower, 3 * w).group_count(), w >= 3 ? 9 : 3 * w) << "W = " << w;
  }
}

TEST(DifferenceHessian, StepsTurnBackAtTheUpperBoundAndStayInTheBox) {
  const Eigen::Index n = 8;
  const Bounds bounds = box(n, 1);
  Vector x = Vector::LinSpaced(n, -0.6, 0.6);
  x[2] = 1.0;  // on the upper bound
  x[5] = -1.0;
  const DifferenceHessian hessian(tridiagonal_lower(n), n);
  for (const Vector& p : expect_closed_form(hessian, x, bounds))
    EXPECT_TRUE(bounds.contains(p)) << p.transpose();
}

TEST(DifferenceHessian, AGradientThatFailsAbandonsTheHessian) {
  const DifferenceHessian hessian(tridiagonal_lower(4), 4);
  std::vector<double> values(hessian.entries().size());
  const Vector x = Vector::Zero(4);
  EXPECT_FALSE(hessian.evaluate(
      x, gradient_of(x), box(4, 1), [](const Vector&, Vector&) { return false; }, values.data()));
}

}  // namespace
}  // namespace columba::ipopt
