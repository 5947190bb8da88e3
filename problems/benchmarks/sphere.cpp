// Sphere: f(x) = sum x_i^2 on [-5.12, 5.12]^D; f* = 0 at x* = 0. Residuals r_i = x_i.

#include "benchmark_problem.hpp"
#include "components.hpp"

namespace columba::benchmarks {
namespace {

struct Sphere {
  static constexpr const char* name = "sphere";
  static constexpr double lower = -5.12;
  static constexpr double upper = 5.12;
  static constexpr std::int64_t min_dimension = 1;
  static constexpr double optimal_coordinate = 0.0;
  static constexpr double optimal_cost_per_dimension = 0.0;

  static double cost(ConstVectorRef x) { return x.squaredNorm(); }

  static double cost_and_gradient(ConstVectorRef x, VectorRef gradient) {
    gradient = 2.0 * x;
    return cost(x);
  }

  static Eigen::Index residual_count(Eigen::Index dimension) { return dimension; }

  static void residuals(ConstVectorRef x, VectorRef r, double* jacobian) {
    r = x;
    if (jacobian != nullptr) {
      Eigen::Map<Eigen::MatrixXd>(jacobian, x.size(), x.size()).setIdentity();
    }
  }
};

}  // namespace

Component sphere() { return benchmark_component<Sphere>("Sphere, sum of squares (unimodal)"); }

}  // namespace columba::benchmarks
