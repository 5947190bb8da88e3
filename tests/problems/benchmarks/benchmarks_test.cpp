// The benchmarks plugin, loaded through the registry: each function at its optimum and at a
// hand-computed point, its gradient against central differences, its least-squares form, its
// report and its `dim` option.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "columba/error.hpp"
#include "columba/random.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

// What the literature says about each function; the plugin must agree.
struct Known {
  std::string name;
  double lower, upper;
  double coordinate;    // x* = (c, ..., c)
  double cost_per_dim;  // f* = D * this
  bool least_squares;
};

const Known kKnown[] = {
    {"sphere", -5.12, 5.12, 0.0, 0.0, true},
    {"rosenbrock", -5.0, 10.0, 1.0, 0.0, true},
    {"rastrigin", -5.12, 5.12, 0.0, 0.0, true},
    {"ackley", -32.768, 32.768, 0.0, 0.0, false},
    {"griewank", -600.0, 600.0, 0.0, 0.0, false},
    {"schwefel", -500.0, 500.0, 420.9687462275036, 0.0, false},
    {"styblinski_tang", -5.0, 5.0, -2.903534027771178, -39.16616570377142, false},
};

std::shared_ptr<Problem> make(const std::string& name, int dim) {
  return test::bundled_registry().make_problem(name, {{"dim", dim}});
}

double evaluate(const std::string& name, const Vector& x) {
  return make(name, static_cast<int>(x.size()))->evaluate(x);
}

// Points spread over the box but off the symmetric ones where mistakes cancel.
std::vector<Vector> sample_points(const Problem& problem, int count) {
  Random random(7);
  std::vector<Vector> points;
  for (int k = 0; k < count; ++k) {
    Vector x(problem.dimension());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      // Stay 1% inside the box so every central difference stays in it too.
      const double margin = 0.01 * (problem.bounds().upper(i) - problem.bounds().lower(i));
      x(i) = random.uniform(problem.bounds().lower(i) + margin, problem.bounds().upper(i) - margin);
    }
    points.push_back(x);
  }
  return points;
}

template <class F>
Vector central_difference(F&& f, const Vector& x, Eigen::Index i, double h) {
  Vector plus = x, minus = x;
  plus(i) += h;
  minus(i) -= h;
  return (f(plus) - f(minus)) / (2.0 * h);
}

class EveryBenchmark : public ::testing::TestWithParam<Known> {};

TEST_P(EveryBenchmark, HasItsUsualBoundsAndDefaultDimension) {
  const Known& known = GetParam();
  const auto problem = test::bundled_registry().make_problem(known.name);
  EXPECT_EQ(problem->name(), known.name);
  ASSERT_EQ(problem->dimension(), 30);
  EXPECT_TRUE((problem->bounds().lower.array() == known.lower).all());
  EXPECT_TRUE((problem->bounds().upper.array() == known.upper).all());
  EXPECT_EQ(problem->extra_info(), known.name + ", dim = 30");
  EXPECT_EQ(make(known.name, 7)->dimension(), 7);
}

TEST_P(EveryBenchmark, ReachesItsKnownOptimumAtTheOptimiser) {
  const Known& known = GetParam();
  for (const int dim : {2, 5, 30}) {
    const auto problem = make(known.name, dim);
    const Vector optimiser = Vector::Constant(dim, known.coordinate);
    ASSERT_TRUE(problem->best_known_cost().has_value());
    EXPECT_EQ(*problem->best_known_cost(), known.cost_per_dim * dim);
    EXPECT_NEAR(problem->evaluate(optimiser), known.cost_per_dim * dim, 1e-9 * dim)
        << "dim " << dim;
  }
}

TEST_P(EveryBenchmark, OptimiserBeatsItsNeighbours) {
  const Known& known = GetParam();
  const auto problem = make(known.name, 4);
  const Vector optimiser = Vector::Constant(4, known.coordinate);
  const double best = problem->evaluate(optimiser);
  for (Eigen::Index i = 0; i < 4; ++i) {
    for (const double step : {-1e-3, 1e-3}) {
      Vector neighbour = optimiser;
      neighbour(i) += step;
      EXPECT_GT(problem->evaluate(neighbour), best) << "coordinate " << i << ", step " << step;
    }
  }
}

TEST_P(EveryBenchmark, GradientMatchesCentralDifferences) {
  const auto problem = make(GetParam().name, 6);
  ASSERT_TRUE(problem->has_gradient());
  const auto f = [&](const Vector& x) { return Vector::Constant(1, problem->evaluate(x)); };
  for (const Vector& x : sample_points(*problem, 5)) {
    Vector gradient(x.size());
    EXPECT_DOUBLE_EQ(problem->evaluate_with_gradient(x, gradient), problem->evaluate(x));
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double h = 1e-6 * std::max(1.0, std::abs(x(i)));
      const double numeric = central_difference(f, x, i, h)(0);
      EXPECT_NEAR(gradient(i), numeric, 1e-5 * std::max(1.0, std::abs(numeric)))
          << "coordinate " << i << " at " << x.transpose();
    }
  }
}

TEST_P(EveryBenchmark, LeastSquaresFormSumsToTheCost) {
  const Known& known = GetParam();
  const auto problem = make(known.name, 5);
  ASSERT_EQ(problem->has_least_squares(), known.least_squares);
  if (!known.least_squares) return;
  const Eigen::Index m = problem->residual_count();
  ASSERT_GT(m, 0);
  const auto r = [&](const Vector& x) {
    Vector residuals(m);
    problem->residuals(x, residuals, nullptr);
    return residuals;
  };
  for (const Vector& x : sample_points(*problem, 5)) {
    Vector residuals(m);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(m, x.size());
    problem->residuals(x, residuals, jacobian.data());
    EXPECT_NEAR(residuals.squaredNorm(), problem->evaluate(x), 1e-12 * problem->evaluate(x));
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const Vector numeric = central_difference(r, x, i, 1e-6 * std::max(1.0, std::abs(x(i))));
      EXPECT_LT((jacobian.col(i) - numeric).norm(), 1e-5 * std::max(1.0, numeric.norm()))
          << "column " << i << " at " << x.transpose();
    }
  }
}

TEST_P(EveryBenchmark, ReportGivesTheDistanceToTheOptimiser) {
  const Known& known = GetParam();
  const auto problem = make(known.name, 3);
  Vector x = Vector::Constant(3, known.coordinate);
  EXPECT_DOUBLE_EQ(problem->report(x)["distance_to_optimum"].get<double>(), 0.0);
  x(0) += 0.3;
  x(2) -= 0.4;
  const nlohmann::json report = problem->report(x);
  EXPECT_NEAR(report["distance_to_optimum"].get<double>(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(report["cost"].get<double>(), problem->evaluate(x));
}

TEST_P(EveryBenchmark, RejectsDimensionZeroNamingTheKey) {
  const Known& known = GetParam();
  try {
    make(known.name, 0);
    FAIL() << "dim = 0 was accepted";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find("'dim'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(known.name), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Benchmarks, EveryBenchmark, ::testing::ValuesIn(kKnown),
                         [](const auto& info) { return info.param.name; });

TEST(Benchmarks, AreAllListed) {
  const auto names = test::bundled_registry().names(ComponentKind::problem);
  for (const Known& known : kKnown) {
    EXPECT_NE(std::find(names.begin(), names.end(), known.name), names.end()) << known.name;
  }
}

TEST(Rosenbrock, RejectsDimensionOne) {
  try {
    make("rosenbrock", 1);
    FAIL() << "dim = 1 was accepted";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find("'dim'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[2, 100000]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(make("rosenbrock", 2)->dimension(), 2);
}

TEST(HandComputed, Sphere) { EXPECT_DOUBLE_EQ(evaluate("sphere", Vector{{1.0, 2.0, 3.0}}), 14.0); }

TEST(HandComputed, Rosenbrock) {
  // 100 (1 - 1)^2 + (1 + 1)^2 + 100 (0 - 1)^2 + (1 - 1)^2
  EXPECT_DOUBLE_EQ(evaluate("rosenbrock", Vector{{-1.0, 1.0, 0.0}}), 104.0);
}

TEST(HandComputed, Rastrigin) {
  // 20 + (1 - 10 cos 2pi) + (0.25 - 10 cos pi)
  EXPECT_NEAR(evaluate("rastrigin", Vector{{1.0, 0.5}}), 21.25, 1e-12);
}

TEST(HandComputed, Ackley) {
  // rms = 1 and mean cos = 1, so the e terms cancel.
  EXPECT_NEAR(evaluate("ackley", Vector{{1.0, -1.0}}), 20.0 - 20.0 * std::exp(-0.2), 1e-12);
}

TEST(HandComputed, Griewank) {
  // 1 + (0 + 2 pi^2) / 4000 - cos(0) cos(pi sqrt(2) / sqrt(2))
  const double pi = std::numbers::pi;
  EXPECT_NEAR(evaluate("griewank", Vector{{0.0, pi * std::sqrt(2.0)}}), 2.0 + pi * pi / 2000.0,
              1e-12);
}

TEST(HandComputed, Schwefel) {
  EXPECT_NEAR(evaluate("schwefel", Vector{{1.0, 4.0}}),
              2.0 * 418.9828872724338 - std::sin(1.0) - 4.0 * std::sin(2.0), 1e-10);
  EXPECT_DOUBLE_EQ(evaluate("schwefel", Vector::Zero(3)), 3.0 * 418.9828872724338);
}

TEST(HandComputed, StyblinskiTang) {
  // 0.5 [(16 - 64 + 10) + (1 - 16 - 5)]
  EXPECT_DOUBLE_EQ(evaluate("styblinski_tang", Vector{{2.0, -1.0}}), -29.0);
}

TEST(Ackley, GradientAtTheOriginIsZero) {
  const auto problem = make("ackley", 3);
  Vector gradient(3);
  problem->evaluate_with_gradient(Vector::Zero(3), gradient);
  EXPECT_EQ(gradient, Vector::Zero(3));
}

}  // namespace
}  // namespace columba
