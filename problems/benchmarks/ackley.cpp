// Ackley: f(x) = -20 exp(-0.2 rms(x)) - exp(mean cos(2 pi x_i)) + 20 + e on [-32.768, 32.768]^D,
// rms(x) = sqrt(sum x_i^2 / D); f* = 0 at x* = 0.

#include <cmath>
#include <numbers>

#include "benchmark_problem.hpp"
#include "components.hpp"

namespace columba::benchmarks {
namespace {

constexpr double kPi = std::numbers::pi;

struct Ackley {
  static constexpr const char* name = "ackley";
  static constexpr double lower = -32.768;
  static constexpr double upper = 32.768;
  static constexpr std::int64_t min_dimension = 1;
  static constexpr double optimal_coordinate = 0.0;
  static constexpr double optimal_cost_per_dimension = 0.0;

  static double rms(ConstVectorRef x) {
    return std::sqrt(x.squaredNorm() / static_cast<double>(x.size()));
  }
  static double mean_cos(ConstVectorRef x) {
    return (2.0 * kPi * x.array()).cos().sum() / static_cast<double>(x.size());
  }

  static double cost(ConstVectorRef x) {
    return -20.0 * std::exp(-0.2 * rms(x)) - std::exp(mean_cos(x)) + 20.0 + std::numbers::e;
  }

  // The rms term is a cone at the origin, where f has no gradient; there we return its
  // subgradient 0 (the origin is the minimiser, so 0 is the honest answer for a local method).
  static double cost_and_gradient(ConstVectorRef x, VectorRef gradient) {
    const double d = static_cast<double>(x.size());
    const double r = rms(x);
    const double cone = r > 0.0 ? 4.0 * std::exp(-0.2 * r) / (d * r) : 0.0;
    const double wave = 2.0 * kPi / d * std::exp(mean_cos(x));
    gradient = (cone * x.array() + wave * (2.0 * kPi * x.array()).sin()).matrix();
    return cost(x);
  }
};

}  // namespace

Component ackley() {
  return benchmark_component<Ackley>("Ackley, a funnel under a ripple (multimodal)");
}

}  // namespace columba::benchmarks
