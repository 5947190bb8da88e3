// Rosenbrock: f(x) = sum_{i<D} 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2 on [-5, 10]^D; f* = 0 at
// x* = 1. Its least-squares form has two residuals per term, 10 (x_{i+1} - x_i^2) and 1 - x_i.

#include "benchmark_problem.hpp"
#include "components.hpp"

namespace columba::benchmarks {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Rosenbrock {
  static constexpr const char* name = "rosenbrock";
  static constexpr double lower = -5.0;
  static constexpr double upper = 10.0;
  static constexpr std::int64_t min_dimension = 2;
  static constexpr double optimal_coordinate = 1.0;
  static constexpr double optimal_cost_per_dimension = 0.0;

  static double cost(ConstVectorRef x) {
    const Eigen::Index n = x.size() - 1;
    const auto valley = x.tail(n).array() - x.head(n).array().square();
    const auto slope = 1.0 - x.head(n).array();
    return (100.0 * valley.square() + slope.square()).sum();
  }

  static double cost_and_gradient(ConstVectorRef x, VectorRef gradient) {
    gradient.setZero();
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
      const double valley = x(i + 1) - x(i) * x(i);
      gradient(i) += -400.0 * x(i) * valley - 2.0 * (1.0 - x(i));
      gradient(i + 1) += 200.0 * valley;
    }
    return cost(x);
  }

  static Eigen::Index residual_count(Eigen::Index dimension) { return 2 * (dimension - 1); }

  static void residuals(ConstVectorRef x, VectorRef r, double* jacobian) {
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
      r(2 * i) = 10.0 * (x(i + 1) - x(i) * x(i));
      r(2 * i + 1) = 1.0 - x(i);
    }
    if (jacobian == nullptr) return;
    Eigen::Map<RowMajorMatrix> j(jacobian, r.size(), x.size());
    j.setZero();
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
      j(2 * i, i) = -20.0 * x(i);
      j(2 * i, i + 1) = 10.0;
      j(2 * i + 1, i) = -1.0;
    }
  }
};

}  // namespace

Component rosenbrock() {
  return benchmark_component<Rosenbrock>("Rosenbrock's banana valley (unimodal, ill-conditioned)");
}

}  // namespace columba::benchmarks
