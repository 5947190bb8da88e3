// Rastrigin: f(x) = 10 D + sum x_i^2 - 10 cos(2 pi x_i) on [-5.12, 5.12]^D; f* = 0 at x* = 0.
// Since 10 (1 - cos 2t) = 20 sin^2 t, f = sum x_i^2 + (sqrt(20) sin(pi x_i))^2: a least-squares
// form with two residuals per coordinate.

#include <cmath>
#include <numbers>

#include "benchmark_problem.hpp"
#include "components.hpp"

namespace columba::benchmarks {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr double kPi = std::numbers::pi;

struct Rastrigin {
  static constexpr const char* name = "rastrigin";
  static constexpr double lower = -5.12;
  static constexpr double upper = 5.12;
  static constexpr std::int64_t min_dimension = 1;
  static constexpr double optimal_coordinate = 0.0;
  static constexpr double optimal_cost_per_dimension = 0.0;

  static double cost(ConstVectorRef x) {
    return 10.0 * static_cast<double>(x.size()) +
           (x.array().square() - 10.0 * (2.0 * kPi * x.array()).cos()).sum();
  }

  static double cost_and_gradient(ConstVectorRef x, VectorRef gradient) {
    gradient = (2.0 * x.array() + 20.0 * kPi * (2.0 * kPi * x.array()).sin()).matrix();
    return cost(x);
  }

  static Eigen::Index residual_count(Eigen::Index dimension) { return 2 * dimension; }

  static void residuals(ConstVectorRef x, VectorRef r, double* jacobian) {
    const double scale = std::sqrt(20.0);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      r(2 * i) = x(i);
      r(2 * i + 1) = scale * std::sin(kPi * x(i));
    }
    if (jacobian == nullptr) return;
    Eigen::Map<RowMajorMatrix> j(jacobian, r.size(), x.size());
    j.setZero();
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      j(2 * i, i) = 1.0;
      j(2 * i + 1, i) = scale * kPi * std::cos(kPi * x(i));
    }
  }
};

}  // namespace

Component rastrigin() {
  return benchmark_component<Rastrigin>("Rastrigin, a regular grid of local minima (multimodal)");
}

}  // namespace columba::benchmarks
