#include "formulas.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <numbers>

namespace columba::pio {

double adaptive_tau(std::int64_t t, std::int64_t nc1) {
  return -10.0 + 20.0 * static_cast<double>(t) / static_cast<double>(nc1);
}

double adaptive_r(std::int64_t t, std::int64_t nc1, double a, double b) {
  return 1.0 / (a + b * std::exp(-adaptive_tau(t, nc1)));
}

double expansion_contraction(std::int64_t t, std::int64_t nc1, double q) {
  return 1.0 - q * static_cast<double>(t) / static_cast<double>(nc1);
}

bool near_fixed_point(double u) {
  constexpr std::array<double, 5> points = {0.0, 0.25, 0.5, 0.75, 1.0};
  return std::any_of(points.begin(), points.end(),
                     [u](double p) { return std::abs(u - p) <= 1e-3; });
}

Vector chaotic_seed(Eigen::Index dimension, const std::function<double()>& draw) {
  Vector u(dimension);
  for (Eigen::Index d = 0; d < dimension; ++d) {
    do {
      u[d] = draw();
    } while (near_fixed_point(u[d]));
  }
  return u;
}

Population logistic_sequence(const Vector& u1, Eigen::Index count, double mu) {
  Population u(u1.size(), count);
  if (count == 0) return u;
  u.col(0) = u1;
  for (Eigen::Index n = 1; n < count; ++n)
    u.col(n) = u.col(n - 1).unaryExpr([mu](double v) { return logistic(v, mu); });
  return u;
}

std::int64_t ceil_product(double x) { return static_cast<std::int64_t>(std::ceil(x - 1e-9)); }

std::int64_t halving_population(std::int64_t previous) {
  return std::max<std::int64_t>(1, (previous + 1) / 2);
}

std::int64_t geometric_population(std::int64_t previous, double w, std::int64_t n_dec) {
  return std::max(n_dec, ceil_product(w * static_cast<double>(previous)));
}

std::int64_t paper_population(std::int64_t n_max, double w, std::int64_t n_dec) {
  return ceil_product(w * static_cast<double>(n_max) - static_cast<double>(n_dec));
}

double compression_phase(std::int64_t t, std::int64_t nc1, std::int64_t nc2, double s) {
  const double step = static_cast<double>(t - nc1);
  const double length = static_cast<double>(nc2 - nc1);
  return s + (1.0 - s) * std::cos(step * std::numbers::pi / length);
}

double compression_global(std::int64_t t, std::int64_t nc2, double s) {
  return s +
         (1.0 - s) * std::cos(static_cast<double>(t) * std::numbers::pi / static_cast<double>(nc2));
}

Vector landmark_weights(const Vector& costs) {
  const double f_min = costs.minCoeff();
  const double shift = f_min < 0.0 ? -2.0 * f_min : 0.0;
  return costs.unaryExpr([shift](double f) { return 1.0 / (f + shift + DBL_EPSILON); });
}

Vector landmark_center(const Population& positions, const Vector& costs, CenterForm form) {
  const Vector weights = landmark_weights(costs);
  const double total = weights.sum();
  Vector center =
      total > 0.0 ? Vector(positions * weights / total) : Vector(positions.rowwise().mean());
  if (form == CenterForm::paper) center /= static_cast<double>(positions.cols());
  return center;
}

}  // namespace columba::pio
