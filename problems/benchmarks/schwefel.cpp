// Schwefel 2.26: f(x) = 418.9828872724338 D - sum x_i sin(sqrt|x_i|) on [-500, 500]^D; f* = 0 at
// x* = 420.9687462275036, near the corner of the box and far from the second-best minima
// (deceptive).

#include <cmath>

#include "benchmark_problem.hpp"
#include "components.hpp"

namespace columba::benchmarks {
namespace {

struct Schwefel {
  static constexpr const char* name = "schwefel";
  static constexpr double lower = -500.0;
  static constexpr double upper = 500.0;
  static constexpr std::int64_t min_dimension = 1;
  static constexpr double optimal_coordinate = 420.9687462275036;
  static constexpr double optimal_cost_per_dimension = 0.0;
  static constexpr double offset = 418.9828872724338;

  static double cost(ConstVectorRef x) {
    return offset * static_cast<double>(x.size()) -
           (x.array() * x.array().abs().sqrt().sin()).sum();
  }

  // d/dx [x sin sqrt|x|] = sin s + (s/2) cos s with s = sqrt|x|, which is also right at x = 0.
  static double cost_and_gradient(ConstVectorRef x, VectorRef gradient) {
    const auto s = x.array().abs().sqrt();
    gradient = -(s.sin() + 0.5 * s * s.cos()).matrix();
    return cost(x);
  }
};

}  // namespace

Component schwefel() {
  return benchmark_component<Schwefel>(
      "Schwefel 2.26, best minimum far from the next best (deceptive)");
}

}  // namespace columba::benchmarks
