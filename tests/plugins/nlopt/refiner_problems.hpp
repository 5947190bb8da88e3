#pragma once
// Test problems for the local refiners (the nlopt and ceres suites share this header):
// a shifted sphere whose optimum can be put outside a narrowed box, with switchable capabilities
// and a count of the points evaluated outside the box; and a faulty problem that throws or
// returns NaN after a number of healthy evaluations; a small problem with two constraints (the
// ipopt suite uses it too). Rosenbrock itself comes from the benchmarks
// plugin through the registry, like any user would get it.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "columba/budget.hpp"
#include "columba/error.hpp"
#include "columba/problem.hpp"
#include "columba/run.hpp"
#include "test_support.hpp"

namespace columba::test {

struct Capabilities {
  bool gradient = true;
  bool least_squares = true;
};

// f(x) = sum (x_i - centre_i)^2 on [lower, upper]^D, residuals x_i - centre_i.
class ShiftedSphere : public Problem {
 public:
  ShiftedSphere(Vector centre, double lower, double upper, Capabilities capabilities = {})
      : centre_(std::move(centre)),
        bounds_{Vector::Constant(centre_.size(), lower), Vector::Constant(centre_.size(), upper)},
        capabilities_(capabilities) {}

  std::string name() const override { return "shifted_sphere"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    count(x);
    return (x - centre_).squaredNorm();
  }
  bool has_gradient() const override { return capabilities_.gradient; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override {
    gradient = 2.0 * (x - centre_);
    return evaluate(x);
  }
  bool has_least_squares() const override { return capabilities_.least_squares; }
  Eigen::Index residual_count() const override { return centre_.size(); }
  void residuals(ConstVectorRef x, VectorRef r, double* jacobian) const override {
    count(x);
    r = x - centre_;
    if (jacobian != nullptr)
      Eigen::Map<Eigen::MatrixXd>(jacobian, x.size(), x.size()).setIdentity();
  }

  int evaluations() const { return evaluations_; }
  int outside() const { return outside_; }

 private:
  void count(ConstVectorRef x) const {
    ++evaluations_;
    if (!bounds_.contains(x)) ++outside_;
  }

  Vector centre_;
  Bounds bounds_;
  Capabilities capabilities_;
  mutable std::atomic<int> evaluations_{0};
  mutable std::atomic<int> outside_{0};
};

enum class Fault { exception, nan };

// A sphere on [-5, 5]^D that fails (throws "sensor offline" or returns NaN) from call
// `healthy + 1` on, whichever entry point Ceres or NLopt uses.
class FaultyProblem : public Problem {
 public:
  FaultyProblem(Eigen::Index dimension, Fault fault, int healthy)
      : bounds_{Vector::Constant(dimension, -5.0), Vector::Constant(dimension, 5.0)},
        fault_(fault),
        healthy_(healthy) {}

  std::string name() const override { return "faulty_problem"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return checked(x.squaredNorm()); }
  bool has_gradient() const override { return true; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override {
    gradient = 2.0 * x;
    return evaluate(x);
  }
  bool has_least_squares() const override { return true; }
  Eigen::Index residual_count() const override { return dimension(); }
  void residuals(ConstVectorRef x, VectorRef r, double* jacobian) const override {
    r = x;
    r[0] = checked(r[0]);
    if (jacobian != nullptr)
      Eigen::Map<Eigen::MatrixXd>(jacobian, x.size(), x.size()).setIdentity();
  }

 private:
  double checked(double value) const {
    if (++calls_ <= healthy_) return value;
    if (fault_ == Fault::exception) throw std::runtime_error("sensor offline");
    return std::numeric_limits<double>::quiet_NaN();
  }

  Bounds bounds_;
  Fault fault_;
  int healthy_;
  mutable std::atomic<int> calls_{0};
};

// One refiner run from `start` through the registry, as a pipeline stage would make it.
inline Result refine(const std::string& solver, const nlohmann::json& options,
                     const Problem& problem, const Vector& start, Budget budget = {}) {
  auto refiner = bundled_registry().make_solver(solver, options);
  RunSettings settings;
  settings.budget = budget;
  return run_solver(problem, *refiner, {start}, settings);
}

inline Budget evaluation_budget(std::int64_t evaluations) {
  Budget budget;
  budget.evaluations = evaluations;
  return budget;
}

// Runs `action`, which must throw a columba::Error of the given kind (usage or failure); returns
// its message so the caller can check what it names.
template <class Action>
std::string error_message(Action&& action, Error::Kind kind) {
  try {
    action();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected a columba::Error";
  return {};
}

// The check both suites make of a fault in the objective: a failure naming the problem and what
// went wrong.
inline void expect_objective_fault(const std::string& solver, const nlohmann::json& options,
                                   const Problem& problem, const std::string& expected) {
  const std::string message = error_message(
      [&] { (void)refine(solver, options, problem, Vector::Constant(problem.dimension(), 2.0)); },
      Error::Kind::failure);
  EXPECT_NE(message.find(problem.name()), std::string::npos) << message;
  EXPECT_NE(message.find(expected), std::string::npos) << message;
}

}  // namespace columba::test

namespace columba::test {

// A fixed start on a bundled UAV map: the W waypoints evenly spaced along the start-goal line at
// mid altitude (decision layout u_1..u_W, v_1..v_W, h_1..h_W, docs/spec.md §2.2).
inline Vector straight_uav_start(const Problem& uav) {
  const Bounds& b = uav.bounds();
  const Eigen::Index w = uav.dimension() / 3;
  Vector x(uav.dimension());
  for (Eigen::Index i = 0; i < w; ++i) {
    x[i] = b.upper[i] * static_cast<double>(i + 1) / static_cast<double>(w + 1);
    x[w + i] = 0.0;
    x[2 * w + i] = 0.5 * (b.lower[2 * w + i] + b.upper[2 * w + i]);
  }
  return x;
}

}  // namespace columba::test

namespace columba::test {

// min (x0 − 2)² + (x1 − 1)²  s.t.  x0² − x1 <= 0,  x0 + x1 − 2 <= 0  on [−3, 3]²: both
// constraints are active at the optimum (1, 1), f* = 1 (multipliers 2/3 and 2/3 > 0). With
// sparse = true the problem lists its Jacobian's entries itself. calls() counts every point the
// constrained form is asked for; dense_calls() and sparse_calls() each kind of derivative call.
class TwoConstraints final : public Problem {
 public:
  explicit TwoConstraints(bool sparse = false) : sparse_(sparse) {}
  std::string name() const override { return "two_constraints"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    Vector g(2);
    return values(x, g).cost;
  }
  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override { return 2; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef g) const override {
    calls_.fetch_add(1);
    return values(x, g);
  }
  bool has_constraint_derivatives() const override { return true; }
  ConstrainedValue evaluate_constrained_with_derivatives(ConstVectorRef x, VectorRef g,
                                                         VectorRef gradient,
                                                         double* jacobian) const override {
    calls_.fetch_add(1);
    dense_calls_.fetch_add(1);
    gradient << 2 * (x[0] - 2), 2 * (x[1] - 1);
    const double rows[4] = {2 * x[0], -1, 1, 1};
    std::copy_n(rows, 4, jacobian);
    return values(x, g);
  }
  bool has_sparse_constraint_jacobian() const override { return sparse_; }
  std::vector<JacobianEntry> constraint_jacobian_structure() const override {
    if (!sparse_) return Problem::constraint_jacobian_structure();
    return {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  }
  ConstrainedValue evaluate_constrained_with_sparse_jacobian(ConstVectorRef x, VectorRef g,
                                                             VectorRef gradient,
                                                             VectorRef jacobian) const override {
    if (!sparse_)
      return Problem::evaluate_constrained_with_sparse_jacobian(x, g, gradient, jacobian);
    calls_.fetch_add(1);
    sparse_calls_.fetch_add(1);
    gradient << 2 * (x[0] - 2), 2 * (x[1] - 1);
    jacobian << 2 * x[0], -1, 1, 1;
    return values(x, g);
  }
  long calls() const { return calls_.load(); }
  long dense_calls() const { return dense_calls_.load(); }
  long sparse_calls() const { return sparse_calls_.load(); }

 private:
  static ConstrainedValue values(ConstVectorRef x, VectorRef g) {
    g << x[0] * x[0] - x[1], x[0] + x[1] - 2;
    const double f = (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1);
    return {f, f + 1e3 * g.cwiseMax(0.0).sum()};
  }
  bool sparse_;
  Bounds bounds_{Vector::Constant(2, -3.0), Vector::Constant(2, 3.0)};
  mutable std::atomic<long> calls_{0}, dense_calls_{0}, sparse_calls_{0};
};

}  // namespace columba::test
