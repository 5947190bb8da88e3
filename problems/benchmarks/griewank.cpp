// Griewank: f(x) = 1 + sum x_i^2 / 4000 - prod cos(x_i / sqrt(i)) (i from 1) on [-600, 600]^D;
// f* = 0 at x* = 0.

#include <cmath>

#include "benchmark_problem.hpp"
#include "components.hpp"

namespace columba::benchmarks {
namespace {

double scale(Eigen::Index i) { return std::sqrt(static_cast<double>(i + 1)); }

struct Griewank {
  static constexpr const char* name = "griewank";
  static constexpr double lower = -600.0;
  static constexpr double upper = 600.0;
  static constexpr std::int64_t min_dimension = 1;
  static constexpr double optimal_coordinate = 0.0;
  static constexpr double optimal_cost_per_dimension = 0.0;

  static double cost(ConstVectorRef x) {
    double product = 1.0;
    for (Eigen::Index i = 0; i < x.size(); ++i) product *= std::cos(x(i) / scale(i));
    return 1.0 + x.squaredNorm() / 4000.0 - product;
  }

  // d/dx_i of the product needs the product of every other factor. Prefix and suffix products
  // give it without dividing by a cosine that may be 0: gradient(i) holds the prefix until the
  // backward pass multiplies in the suffix.
  static double cost_and_gradient(ConstVectorRef x, VectorRef gradient) {
    double prefix = 1.0;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      gradient(i) = prefix;
      prefix *= std::cos(x(i) / scale(i));
    }
    double suffix = 1.0;
    for (Eigen::Index i = x.size() - 1; i >= 0; --i) {
      const double s = scale(i);
      gradient(i) = x(i) / 2000.0 + gradient(i) * suffix * std::sin(x(i) / s) / s;
      suffix *= std::cos(x(i) / s);
    }
    return 1.0 + x.squaredNorm() / 4000.0 - prefix;
  }
};

}  // namespace

Component griewank() {
  return benchmark_component<Griewank>("Griewank, many shallow minima on a wide bowl (multimodal)");
}

}  // namespace columba::benchmarks
