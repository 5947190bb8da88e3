#pragma once
// The one Problem class behind every problem of the constrained plugin.
//
// A problem is a struct F of static members with fixed sizes; ConstrainedProblem<F> turns it into
// a full Problem: the constrained form (f, g <= 0, ∇f and the Jacobian of g), the penalised cost
// every other solver sees, its gradient, report() and the best known optimum. A new problem is a
// new struct, nothing else:
//
//   struct G06 {
//     static constexpr const char* name = "cec2006_g06";
//     static constexpr int n = 2, m = 2;                       // variables, constraints
//     static constexpr std::array<double, n> lower{...}, upper{...};
//     static constexpr double best_cost = ...;                 // f(x*)
//     static constexpr std::array<double, n> best_x{...};      // x*, as published
//     static double objective(const X<n>& x);
//     static void objective_gradient(const X<n>& x, X<n>& df);
//     static void constraints(const X<n>& x, G<m>& g);
//     static void jacobian(const X<n>& x, Jacobian<m, n>& j);  // dg_i/dx_k in row i
//     // optional: problem-specific quantities for report()
//     static void describe(const X<n>& x, nlohmann::json& report);
//   };
//
// The cost is the exact L1 penalty  evaluate(x) = f(x) + penalty · v(x),
// v(x) = Σ_i max(0, g_i(x) − tolerance): the evaluator's own violation, so "feasible" means the
// same everywhere (v = 0 ⇔ every g_i <= tolerance ⇔ the cost is f). With a weight above every
// Lagrange multiplier at the optimum the penalised minimum is the constrained one; the default,
// 1e6, is far above those of every problem here.

#include <array>
#include <concepts>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "columba/options.hpp"
#include "columba/plugin.hpp"
#include "columba/problem.hpp"

namespace columba::constrained {

inline constexpr const char* kVersion = "1.0.0";

template <int n>
using X = Eigen::Matrix<double, n, 1>;
template <int m>
using G = Eigen::Matrix<double, m, 1>;
template <int m, int n>
using Jacobian = Eigen::Matrix<double, m, n, Eigen::RowMajor>;

template <class F>
concept HasDescription = requires(const X<F::n>& x, nlohmann::json& report) {
  F::describe(x, report);
};

template <class F>
class ConstrainedProblem final : public Problem {
 public:
  static constexpr int n = F::n;
  static constexpr int m = F::m;

  static OptionSet options() {
    return OptionSet()
        .real("penalty", 1e6, 0.0, std::nullopt,
              "weight of the L1 penalty in the cost: f + penalty * sum max(0, g_i - tolerance)")
        .real("tolerance", 1e-8, 0.0, std::nullopt,
              "a point is feasible when every g_i <= tolerance (absolute)");
  }

  explicit ConstrainedProblem(const Options& options)
      : penalty_(options.real("penalty")),
        tolerance_(options.real("tolerance")),
        bounds_{to_vector(F::lower), to_vector(F::upper)} {}

  std::string name() const override { return F::name; }
  std::string extra_info() const override {
    std::ostringstream out;
    out << name() << ", " << n << " variables, " << m << " constraints, penalty " << penalty_
        << ", tolerance " << tolerance_;
    return out.str();
  }
  const Bounds& bounds() const override { return bounds_; }

  double evaluate(ConstVectorRef x) const override {
    const X<n> p = x;
    G<m> g;
    F::constraints(p, g);
    return F::objective(p) + penalty_ * violation(g);
  }

  // The penalty is kinked where a g_i crosses the tolerance; there the gradient is the side's
  // where g_i <= tolerance (the constraint does not count).
  bool has_gradient() const override { return true; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override {
    const X<n> p = x;
    G<m> g;
    X<n> df;
    Jacobian<m, n> j;
    F::constraints(p, g);
    F::objective_gradient(p, df);
    F::jacobian(p, j);
    for (int i = 0; i < m; ++i) {
      if (g(i) > tolerance_) df += penalty_ * j.row(i).transpose();
    }
    gradient = df;
    return F::objective(p) + penalty_ * violation(g);
  }

  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override { return m; }
  double constraint_tolerance() const override { return tolerance_; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef constraints) const override {
    const X<n> p = x;
    G<m> g;
    F::constraints(p, g);
    constraints = g;
    const double f = F::objective(p);
    return {f, f + penalty_ * violation(g)};
  }

  bool has_constraint_derivatives() const override { return true; }
  ConstrainedValue evaluate_constrained_with_derivatives(ConstVectorRef x, VectorRef constraints,
                                                         VectorRef objective_gradient,
                                                         double* jacobian) const override {
    const X<n> p = x;
    X<n> df;
    Jacobian<m, n> j;
    F::objective_gradient(p, df);
    F::jacobian(p, j);
    objective_gradient = df;
    Eigen::Map<Jacobian<m, n>> out(jacobian);
    out = j;
    return evaluate_constrained(x, constraints);
  }

  nlohmann::json report(ConstVectorRef x) const override {
    const X<n> p = x;
    G<m> g;
    F::constraints(p, g);
    const double f = F::objective(p);
    nlohmann::json metrics = {{"cost", f + penalty_ * violation(g)},
                              {"objective", f},
                              {"g", std::vector<double>(g.data(), g.data() + m)},
                              {"feasible", violation(g) == 0.0},
                              {"violation", violation(g)},
                              {"distance_to_best_known", (p - to_fixed(F::best_x)).norm()}};
    if constexpr (HasDescription<F>) F::describe(p, metrics);
    return metrics;
  }
  std::optional<double> best_known_cost() const override { return F::best_cost; }

 private:
  // Σ max(0, g_i − tolerance), as Evaluator::violation computes it.
  double violation(const G<m>& g) const { return (g.array() - tolerance_).cwiseMax(0.0).sum(); }
  static Vector to_vector(const std::array<double, n>& values) { return to_fixed(values); }
  static X<n> to_fixed(const std::array<double, n>& values) {
    return Eigen::Map<const X<n>>(values.data());
  }

  double penalty_;
  double tolerance_;
  Bounds bounds_;
};

template <class F>
Component constrained_component(std::string summary) {
  return problem_component<ConstrainedProblem<F>>(F::name, kVersion, std::move(summary));
}

}  // namespace columba::constrained
