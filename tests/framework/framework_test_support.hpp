#pragma once
// What the framework tests share: a problem made of a lambda (so each test states its cost in one
// line), the folders of the test-only plugins, and a helper that runs code expected to throw a
// columba::Error and returns it for the message to be checked.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <string>
#include <utility>

#include "columba/error.hpp"
#include "columba/evaluator.hpp"
#include "columba/problem.hpp"
#include "test_plugin_dirs.hpp"

namespace columba::test {

// A problem whose cost is a function, on [lower, upper]^dimension, counting its calls.
class FunctionProblem final : public Problem {
 public:
  using Cost = std::function<double(ConstVectorRef)>;

  FunctionProblem(std::string name, Eigen::Index dimension, Cost cost, double lower = -1.0,
                  double upper = 1.0, bool may_return_infinity = false)
      : name_(std::move(name)),
        bounds_{Vector::Constant(dimension, lower), Vector::Constant(dimension, upper)},
        cost_(std::move(cost)),
        infinity_(may_return_infinity) {}

  std::string name() const override { return name_; }
  const Bounds& bounds() const override { return bounds_; }
  bool may_return_infinity() const override { return infinity_; }
  double evaluate(ConstVectorRef x) const override {
    calls_.fetch_add(1, std::memory_order_relaxed);
    return cost_(x);
  }
  long calls() const { return calls_.load(); }

 private:
  std::string name_;
  Bounds bounds_;
  Cost cost_;
  bool infinity_;
  mutable std::atomic<long> calls_{0};
};

inline double sum_of_squares(ConstVectorRef x) { return x.squaredNorm(); }

// One point through the evaluator. An Eigen expression (Vector::Constant(...)) converts to a
// point, a Vector and a one-column population alike, so evaluate(expression) is ambiguous.
inline double evaluate_one(Evaluator& evaluator, const Vector& x) {
  return evaluator.evaluate(ConstVectorRef(x));
}

// Runs `action`, which must throw a columba::Error; returns it (a default failure otherwise).
template <class Action>
Error expect_error(Action&& action) {
  try {
    action();
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a non-columba exception: " << e.what();
    return Error(e.what());
  }
  ADD_FAILURE() << "did not throw";
  return Error("(nothing thrown)");
}

}  // namespace columba::test
