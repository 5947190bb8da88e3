#pragma once
// The one Problem class behind every benchmark function of this plugin.
//
// A benchmark is a struct F of static members; BenchmarkProblem<F> turns it into a full Problem
// with the `dim` option, box bounds, the known optimum, the gradient, report() and, when F has
// one, the least-squares form. A new function is a new struct, nothing else:
//
//   struct Sphere {
//     static constexpr const char* name = "sphere";
//     static constexpr double lower = -5.12, upper = 5.12;  // the same for every coordinate
//     static constexpr std::int64_t min_dimension = 1;
//     static constexpr double optimal_coordinate = 0.0;       // x* = (c, ..., c)
//     static constexpr double optimal_cost_per_dimension = 0.0;  // f(x*) = D * this
//     static double cost(ConstVectorRef x);
//     static double cost_and_gradient(ConstVectorRef x, VectorRef gradient);
//     // optional least-squares form, sum of squares == cost:
//     static Eigen::Index residual_count(Eigen::Index dimension);
//     static void residuals(ConstVectorRef x, VectorRef r, double* jacobian);  // row-major
//   };

#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "columba/options.hpp"
#include "columba/plugin.hpp"
#include "columba/problem.hpp"

namespace columba::benchmarks {

inline constexpr const char* kVersion = "1.0.0";

template <class F>
concept HasLeastSquares = requires(ConstVectorRef x, VectorRef r, double* jacobian) {
  { F::residual_count(Eigen::Index{}) } -> std::convertible_to<Eigen::Index>;
  F::residuals(x, r, jacobian);
};

template <class F>
class BenchmarkProblem final : public Problem {
 public:
  static OptionSet options() {
    // 100000: a swarm of 150 in D = 1e5 already holds ~0.5 GB; beyond it a typo (1e9) would only
    // exhaust the memory.
    return OptionSet().integer("dim", 30, static_cast<double>(F::min_dimension), 1e5,
                               "number of decision variables D");
  }

  explicit BenchmarkProblem(const Options& options)
      : bounds_{Vector::Constant(options.integer("dim"), F::lower),
                Vector::Constant(options.integer("dim"), F::upper)} {}

  std::string name() const override { return F::name; }
  std::string extra_info() const override {
    return name() + ", dim = " + std::to_string(dimension());
  }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return F::cost(x); }

  bool has_gradient() const override { return true; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override {
    return F::cost_and_gradient(x, gradient);
  }

  bool has_least_squares() const override { return HasLeastSquares<F>; }
  Eigen::Index residual_count() const override {
    if constexpr (HasLeastSquares<F>) return F::residual_count(dimension());
    return 0;
  }
  void residuals(ConstVectorRef x, VectorRef r, double* jacobian) const override {
    if constexpr (HasLeastSquares<F>) {
      F::residuals(x, r, jacobian);
    } else {
      Problem::residuals(x, r, jacobian);
    }
  }

  // The cost plus how far x is from the known optimiser, which tells a near miss in a deceptive
  // landscape (schwefel) from convergence to the right basin.
  nlohmann::json report(ConstVectorRef x) const override {
    nlohmann::json metrics = Problem::report(x);
    metrics["distance_to_optimum"] = (x.array() - F::optimal_coordinate).matrix().norm();
    return metrics;
  }
  std::optional<double> best_known_cost() const override {
    return F::optimal_cost_per_dimension * static_cast<double>(dimension());
  }

 private:
  Bounds bounds_;
};

template <class F>
Component benchmark_component(std::string summary) {
  return problem_component<BenchmarkProblem<F>>(F::name, kVersion, std::move(summary));
}

}  // namespace columba::benchmarks
