// Styblinski-Tang: f(x) = 0.5 sum x_i^4 - 16 x_i^2 + 5 x_i on [-5, 5]^D;
// f* = -39.16616570377142 D at x* = -2.903534027771178. Its optimum is negative, which is why
// solvers must not assume costs >= 0.

#include "benchmark_problem.hpp"
#include "components.hpp"

namespace columba::benchmarks {
namespace {

struct StyblinskiTang {
  static constexpr const char* name = "styblinski_tang";
  static constexpr double lower = -5.0;
  static constexpr double upper = 5.0;
  static constexpr std::int64_t min_dimension = 1;
  static constexpr double optimal_coordinate = -2.903534027771178;
  static constexpr double optimal_cost_per_dimension = -39.16616570377142;

  static double cost(ConstVectorRef x) {
    const auto a = x.array();
    return 0.5 * (a.square().square() - 16.0 * a.square() + 5.0 * a).sum();
  }

  static double cost_and_gradient(ConstVectorRef x, VectorRef gradient) {
    const auto a = x.array();
    gradient = (2.0 * a.cube() - 16.0 * a + 2.5).matrix();
    return cost(x);
  }
};

}  // namespace

Component styblinski_tang() {
  return benchmark_component<StyblinskiTang>("Styblinski-Tang, 2^D minima, negative optimum");
}

}  // namespace columba::benchmarks
