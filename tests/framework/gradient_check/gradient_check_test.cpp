// check_gradient against problems whose gradients are known: a right one passes, a wrong one
// fails naming the component, and bad calls are usage errors.

#include "columba/gradient_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "columba/error.hpp"

namespace columba {
namespace {

// f(x) = Σ (i + 1)·x_i² + sin(x_0·x_1): ∂f/∂x_i = 2(i + 1)·x_i, plus cos(x_0 x_1)·x_1 for i = 0
// and cos(x_0 x_1)·x_0 for i = 1. `wrong` drops the sine's term from component 1.
class Known final : public Problem {
 public:
  explicit Known(bool wrong = false, bool gradient = true)
      : wrong_(wrong),
        gradient_(gradient),
        bounds_{Vector::Constant(3, -5), Vector::Constant(3, 5)} {}
  std::string name() const override { return "known"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    double f = std::sin(x[0] * x[1]);
    for (Eigen::Index i = 0; i < x.size(); ++i) f += static_cast<double>(i + 1) * x[i] * x[i];
    return f;
  }
  bool has_gradient() const override { return gradient_; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef g) const override {
    for (Eigen::Index i = 0; i < x.size(); ++i) g[i] = 2.0 * static_cast<double>(i + 1) * x[i];
    g[0] += std::cos(x[0] * x[1]) * x[1];
    if (!wrong_) g[1] += std::cos(x[0] * x[1]) * x[0];
    return evaluate(x);
  }

 private:
  bool wrong_, gradient_;
  Bounds bounds_;
};

TEST(GradientCheck, ARightGradientPasses) {
  const Vector x = (Vector(3) << 0.7, -1.3, 2.0).finished();
  const GradientCheck check = check_gradient(Known(), x);
  EXPECT_TRUE(check.passed) << check.message;
  EXPECT_LT(check.max_error, 1e-8);
  EXPECT_NEAR(check.numeric[2], 12.0, 1e-7);
  EXPECT_EQ(check.cost, check.gradient_cost);
  EXPECT_TRUE(check.message.empty());
}

TEST(GradientCheck, AWrongComponentFailsNamingIt) {
  const Vector x = (Vector(3) << 0.7, -1.3, 2.0).finished();
  const GradientCheck check = check_gradient(Known(true), x);
  EXPECT_FALSE(check.passed);
  EXPECT_EQ(check.worst, 1);
  EXPECT_NE(check.message.find("gradient component 1"), std::string::npos) << check.message;
}

TEST(GradientCheck, NoGradientOrAWrongDimensionIsAUsageError) {
  EXPECT_THROW(check_gradient(Known(false, false), Vector::Zero(3)), Error);
  EXPECT_THROW(check_gradient(Known(), Vector::Zero(2)), Error);
  EXPECT_THROW(check_gradient(Known(), Vector::Zero(3), {.step = 0.0}), Error);
}

}  // namespace
}  // namespace columba
