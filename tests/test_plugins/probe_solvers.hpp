#pragma once
// Small, fully predictable solvers for the framework and CLI tests, where pso's own behaviour would
// get in the way of checking the framework's.
//
// RandomSearch: every iteration draws `batch` points uniformly in the bounds (column by column,
// coordinate by coordinate, from the run's engine) and evaluates them as one batch, for at most
// `iterations` iterations or until a budget stops it. A start point, when given, is evaluated
// first. Its first point is therefore lower + u * (upper - lower) for the first draws u of
// Random(seed), which is how the tests see the seed a run was given.
//
// FarCorner: a local method (it requires a start) that evaluates only the corner of the box
// farthest from its start: always worse than the start on a bowl such as sphere, which is how the
// tests check that a pipeline never keeps a stage that made things worse.

#include <algorithm>
#include <string>
#include <vector>

#include "columba/plugin.hpp"

namespace columba::test_plugins {

class RandomSearch final : public Solver {
 public:
  static OptionSet options() {
    return OptionSet()
        .integer("batch", 10, 1, 1e6, "points per iteration")
        .integer("iterations", 100, 1, std::nullopt, "iterations unless a budget stops earlier");
  }

  explicit RandomSearch(const Options& options)
      : batch_(options.integer("batch")), iterations_(options.integer("iterations")) {}

  std::string name() const override { return "random_search"; }

  Result solve(const Problem& problem, const std::vector<Vector>& start,
               Context& context) override {
    const Bounds& bounds = problem.bounds();
    for (const Vector& x : start) context.evaluator().evaluate(ConstVectorRef(bounds.clamp(x)));
    Population points(problem.dimension(), batch_);
    for (std::int64_t t = 0; t < iterations_ && context.next_iteration_allowed(); ++t) {
      for (Eigen::Index j = 0; j < points.cols(); ++j)
        for (Eigen::Index i = 0; i < points.rows(); ++i)
          points(i, j) = context.random().uniform(bounds.lower(i), bounds.upper(i));
      context.evaluator().evaluate(points);
      context.end_iteration(batch_);
    }
    return context.finish(StopReason::finished);
  }

 private:
  std::int64_t batch_;
  std::int64_t iterations_;
};

class FarCorner final : public Solver {
 public:
  static OptionSet options() { return OptionSet(); }
  explicit FarCorner(const Options& /*options*/) {}

  std::string name() const override { return "far_corner"; }
  Requirements requirements() const override {
    Requirements needs;
    needs.start = true;
    return needs;
  }

  Result solve(const Problem& problem, const std::vector<Vector>& start,
               Context& context) override {
    const Bounds& bounds = problem.bounds();
    const Vector middle = 0.5 * (bounds.lower + bounds.upper);
    Vector corner(problem.dimension());
    for (Eigen::Index i = 0; i < corner.size(); ++i)
      corner(i) = start.front()(i) < middle(i) ? bounds.upper(i) : bounds.lower(i);
    context.evaluator().evaluate(ConstVectorRef(corner));
    context.end_iteration(1);
    return context.finish(StopReason::converged);
  }
};

}  // namespace columba::test_plugins
