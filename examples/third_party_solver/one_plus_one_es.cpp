// (1+1)-ES with the 1/5th success rule (Rechenberg 1973; the constants of Kern et al. 2004), as a
// third-party Columba solver plugin built against the installed SDK alone.
//
// One parent; each iteration draws one child x' = clip(x + sigma * width .* N(0, I)) and keeps it
// when it is no worse. The step size grows by e^(1/3) on a success and shrinks by e^(-1/12) on a
// failure, so it is stationary at a success rate of 1/5: (1/5)(1/3) = (4/5)(1/12). It is the
// smallest useful evolution strategy and a good local refiner after a swarm ("pso -> ..."):
// given a start point it starts there instead of at a random point.

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/plugin.hpp"

namespace one_plus_one_es {

using columba::Vector;

class OnePlusOneEs final : public columba::Solver {
 public:
  static columba::OptionSet options() {
    return columba::OptionSet()
        .integer("iterations", 10000, 1, std::nullopt,
                 "iterations; the first evaluates the parent, each later one a single child")
        .real("sigma", 0.2, columba::Range{0.0, 1.0, true, false},
              "initial step size, as a fraction of each coordinate's bound width")
        .real("min_sigma", 1e-12, columba::Range{0.0, 1.0, true, false},
              "stop (converged) once the step size falls below this fraction of the width");
  }

  explicit OnePlusOneEs(const columba::Options& options)
      : iterations_(options.integer("iterations")),
        sigma0_(options.real("sigma")),
        min_sigma_(options.real("min_sigma")) {}

  std::string name() const override { return "one_plus_one_es"; }
  std::string extra_info() const override {
    std::ostringstream out;
    out << iterations_ << " iterations, sigma = " << sigma0_
        << " x width, min_sigma = " << min_sigma_;
    return out.str();
  }

  columba::Result solve(const columba::Problem& problem, const std::vector<Vector>& start,
                        columba::Context& context) override {
    if (!start.empty()) check_dimension(start.front(), problem);
    const columba::Bounds& bounds = problem.bounds();
    columba::Evaluator& evaluator = context.evaluator();
    Vector parent;
    double parent_cost = 0.0;
    double sigma = sigma0_;
    for (std::int64_t t = 1; t <= iterations_ && context.next_iteration_allowed(); ++t) {
      if (t == 1) {
        parent =
            start.empty() ? random_point(bounds, context.random()) : bounds.clamp(start.front());
        parent_cost = evaluator.evaluate(columba::ConstVectorRef(parent));
      } else {
        const Vector child = mutate(parent, sigma, bounds, context.random());
        const double cost = evaluator.evaluate(columba::ConstVectorRef(child));
        const bool success = cost <= parent_cost;
        if (success) {
          parent = child;
          parent_cost = cost;
        }
        // The step never exceeds the bounds' width: beyond it every child is clipped to a face.
        sigma = std::min(1.0, sigma * std::exp(success ? 1.0 / 3.0 : -1.0 / 12.0));
      }
      context.end_iteration(1);
      if (sigma < min_sigma_) return context.finish(columba::StopReason::converged);
    }
    return context.finish(columba::StopReason::finished);
  }

 private:
  static void check_dimension(const Vector& point, const columba::Problem& problem) {
    if (point.size() == problem.dimension()) return;
    throw columba::usage_error("solver 'one_plus_one_es': the start point has " +
                               std::to_string(point.size()) + " entries but problem '" +
                               problem.name() + "' has dimension " +
                               std::to_string(problem.dimension()));
  }

  static Vector random_point(const columba::Bounds& bounds, columba::Random& random) {
    Vector x(bounds.dimension());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] = random.uniform(bounds.lower[i], bounds.upper[i]);
    return x;
  }

  static Vector mutate(const Vector& parent, double sigma, const columba::Bounds& bounds,
                       columba::Random& random) {
    Vector child(parent.size());
    for (Eigen::Index i = 0; i < child.size(); ++i) {
      const double step = sigma * (bounds.upper[i] - bounds.lower[i]) * random.normal();
      child[i] = std::clamp(parent[i] + step, bounds.lower[i], bounds.upper[i]);
    }
    return child;
  }

  std::int64_t iterations_;
  double sigma0_;
  double min_sigma_;
};

}  // namespace one_plus_one_es

COLUMBA_PLUGIN(columba::solver_component<one_plus_one_es::OnePlusOneEs>(
    "one_plus_one_es", "1.0.0", "(1+1)-ES with the 1/5th success rule; starts from a given start"))
