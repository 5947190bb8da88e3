// The constrained plugin, loaded through the registry: each problem at its published optimum
// (value, feasibility, which constraints are active, no better feasible neighbour), ∇f and the
// Jacobian of g against central differences, the penalised cost and its gradient, the one
// feasibility rule (g <= tolerance ⇔ violation 0 ⇔ cost = f), its options, and the pressure
// vessel beside the example plugin of the same design.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/evaluator.hpp"
#include "columba/random.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// What the literature says about each problem; the plugin must agree. x* and f* are those of
// Liang et al. (2006) for the CEC problems; for the two designs, the active set solved to double
// precision (see the sources' header comments).
struct Known {
  std::string name;
  int n, m;
  double best_cost;
  std::vector<double> best_x;
  std::vector<int> active;  // constraints with g_i(x*) = 0, 0-based
};

const Known kKnown[] = {
    {"cec2006_g01", 13, 9, -15.0, {1, 1, 1, 1, 1, 1, 1, 1, 1, 3, 3, 3, 1}, {0, 1, 2, 6, 7, 8}},
    {"cec2006_g04",
     5,
     6,
     -30665.53867178332,
     {78, 33, 29.9952560256815985, 45, 36.7758129057882073},
     {0, 5}},
    {"cec2006_g06", 2, 2, -6961.81387558015, {14.09500000000000064, 0.8429607892154795668}, {0, 1}},
    {"cec2006_g07",
     10,
     8,
     24.30620906818,
     {2.17199634142692, 2.3636830416034, 8.77392573913157, 5.09598443745173, 0.990654756560493,
      1.43057392853463, 1.32164415364306, 9.82872576524495, 8.2800915887356, 8.3759266477347},
     {0, 1, 2, 3, 4, 5}},
    {"cec2006_g09",
     7,
     4,
     680.630057374402,
     {2.33049935147405174, 1.95137236847114592, -0.477541399510615805, 4.36572624923625874,
      -0.624486959100388983, 1.03813099410962173, 1.5942266780671519},
     {0, 3}},
    {"cec2006_g10",
     8,
     6,
     7049.24802052867,
     {579.306685017979589, 1359.97067807935605, 5109.97065743133317, 182.01769963061534,
      295.601173702746792, 217.982300369384632, 286.41652592786852, 395.601173702746735},
     {0, 1, 2, 3, 4, 5}},
    {"pressure_vessel_continuous",
     4,
     4,
     5885.3327736,
     {0.7781686413751053, 0.3846491626279018, 40.31961872409872, 200.0},
     {0, 1, 2}},
    {"welded_beam",
     4,
     7,
     1.7248523086,
     {0.20572963978607947, 3.4704886656280025, 9.036623910357633, 0.20572963978607947},
     {0, 1, 2, 6}},
};

std::shared_ptr<Problem> make(const std::string& name, const nlohmann::json& options = nullptr) {
  return test::bundled_registry().make_problem(name, options);
}

Vector best_x(const Known& known) { return Eigen::Map<const Vector>(known.best_x.data(), known.n); }

Vector constraints_at(const Problem& problem, const Vector& x) {
  Vector g(problem.constraint_count());
  problem.evaluate_constrained(x, g);
  return g;
}

double objective_at(const Problem& problem, const Vector& x) {
  Vector g(problem.constraint_count());
  return problem.evaluate_constrained(x, g).objective;
}

// Σ max(0, g_i − tolerance), from the problem's own g.
double violation_at(const Problem& problem, const Vector& x) {
  const Vector g = constraints_at(problem, x);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    sum += std::max(0.0, g(i) - problem.constraint_tolerance());
  }
  return sum;
}

// Points spread over the box, 1% inside it so that every central difference stays in it too.
std::vector<Vector> sample_points(const Problem& problem, int count, std::uint64_t seed = 7) {
  Random random(seed);
  std::vector<Vector> points;
  for (int k = 0; k < count; ++k) {
    Vector x(problem.dimension());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double lower = problem.bounds().lower(i), upper = problem.bounds().upper(i);
      const double margin = 0.01 * (upper - lower);
      x(i) = random.uniform(lower + margin, upper - margin);
    }
    points.push_back(x);
  }
  return points;
}

// Points within `radius` (relative to the box) of x, kept in the box: near an optimum they fall
// on both sides of its active constraints.
std::vector<Vector> around(const Problem& problem, const Vector& x, double radius, int count,
                           std::uint64_t seed = 11) {
  Random random(seed);
  std::vector<Vector> points;
  for (int k = 0; k < count; ++k) {
    Vector y = x;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      const double width = problem.bounds().upper(i) - problem.bounds().lower(i);
      y(i) += radius * width * random.uniform(-1.0, 1.0);
    }
    points.push_back(problem.bounds().clamp(y));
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

double step(double x) { return 1e-6 * std::max(1.0, std::abs(x)); }

// How far a central difference of a function of size `scale` may be from the derivative: a
// relative 1e-6, plus the rounding of the two values it subtracts, which dominates where the
// function is large (g09's 10 x5^6, g10's bilinear constraints).
double difference_tolerance(double numeric, double scale, double h) {
  return 1e-6 * std::max(1.0, std::abs(numeric)) + 1e-15 * std::max(1.0, std::abs(scale)) / h;
}

class EveryConstrainedProblem : public ::testing::TestWithParam<Known> {};

TEST_P(EveryConstrainedProblem, DeclaresItsConstrainedForm) {
  const Known& known = GetParam();
  const auto problem = make(known.name);
  EXPECT_EQ(problem->name(), known.name);
  EXPECT_EQ(problem->dimension(), known.n);
  EXPECT_TRUE(problem->has_constraints());
  EXPECT_EQ(problem->constraint_count(), known.m);
  EXPECT_EQ(problem->constraint_tolerance(), 1e-8);
  EXPECT_TRUE(problem->has_constraint_derivatives());
  EXPECT_TRUE(problem->has_gradient());
  EXPECT_FALSE(problem->may_return_infinity());
  ASSERT_TRUE(problem->best_known_cost().has_value());
  EXPECT_EQ(*problem->best_known_cost(), known.best_cost);
  EXPECT_TRUE(problem->bounds().contains(best_x(known)));
  EXPECT_NE(problem->extra_info().find("penalty 1e+06"), std::string::npos)
      << problem->extra_info();
}

TEST_P(EveryConstrainedProblem, ReachesTheKnownOptimumAtThePublishedOptimiser) {
  const Known& known = GetParam();
  const auto problem = make(known.name);
  const Vector x = best_x(known);
  const nlohmann::json report = problem->report(x);
  const double f = report.at("objective").get<double>();
  EXPECT_NEAR(f, known.best_cost, 1e-4 * std::abs(known.best_cost));
  // Every published optimum here is feasible to 1e-8 despite its rounding; the value is in fact
  // the published f* to about 1e-12.
  EXPECT_NEAR(f, known.best_cost, 1e-11 * std::max(1.0, std::abs(known.best_cost)));
  EXPECT_TRUE(report.at("feasible").get<bool>()) << report.dump();
  EXPECT_EQ(report.at("violation").get<double>(), 0.0);
  EXPECT_EQ(problem->evaluate(x), f);
  EXPECT_EQ(report.at("cost").get<double>(), f);
  EXPECT_NEAR(report.at("distance_to_best_known").get<double>(), 0.0, 1e-12);
}

TEST_P(EveryConstrainedProblem, HasThePublishedActiveSetAtTheOptimum) {
  const Known& known = GetParam();
  const auto problem = make(known.name);
  const Vector g = constraints_at(*problem, best_x(known));
  for (int i = 0; i < known.m; ++i) {
    const bool active =
        std::find(known.active.begin(), known.active.end(), i) != known.active.end();
    if (active) {
      EXPECT_LE(std::abs(g(i)), 1e-8) << "g" << i + 1;
    } else {
      EXPECT_LT(g(i), -1e-3) << "g" << i + 1;
    }
  }
}

// No feasible point near x* is better, with feasibility taken strictly (tolerance 0: with a slack
// the penalised problem may legitimately dip below f* by the multipliers times the slack).
TEST_P(EveryConstrainedProblem, OptimumBeatsItsFeasibleNeighbours) {
  const Known& known = GetParam();
  const auto problem = make(known.name, {{"tolerance", 0.0}});
  const Vector x = best_x(known);
  const double best = objective_at(*problem, x);
  for (const double radius : {1e-6, 1e-4, 1e-2}) {
    for (const Vector& y : around(*problem, x, radius, 500)) {
      if (violation_at(*problem, y) > 0.0) continue;
      EXPECT_GE(objective_at(*problem, y), best - 1e-9 * std::max(1.0, std::abs(best)))
          << "radius " << radius << " at " << y.transpose();
    }
  }
}

TEST_P(EveryConstrainedProblem, DerivativesMatchCentralDifferences) {
  const Known& known = GetParam();
  const auto problem = make(known.name);
  const Eigen::Index n = known.n, m = known.m;
  const auto f = [&](const Vector& x) { return Vector::Constant(1, objective_at(*problem, x)); };
  const auto g = [&](const Vector& x) { return constraints_at(*problem, x); };
  std::vector<Vector> points = sample_points(*problem, 6);
  points.push_back(best_x(known));
  for (const Vector& x : points) {
    Vector constraints(m), gradient(n);
    RowMajorMatrix jacobian(m, n);
    const ConstrainedValue value =
        problem->evaluate_constrained_with_derivatives(x, constraints, gradient, jacobian.data());
    Vector plain(m);
    const ConstrainedValue expected = problem->evaluate_constrained(x, plain);
    EXPECT_EQ(value.objective, expected.objective);
    EXPECT_EQ(value.cost, expected.cost);
    EXPECT_EQ(constraints, plain);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double h = step(x(i));
      const double numeric = central_difference(f, x, i, h)(0);
      EXPECT_NEAR(gradient(i), numeric, difference_tolerance(numeric, value.objective, h))
          << "df/dx" << i + 1 << " at " << x.transpose();
      const Vector column = central_difference(g, x, i, h);
      for (Eigen::Index r = 0; r < m; ++r) {
        EXPECT_NEAR(jacobian(r, i), column(r), difference_tolerance(column(r), constraints(r), h))
            << "dg" << r + 1 << "/dx" << i + 1 << " at " << x.transpose();
      }
    }
  }
}

// The sparse Jacobian through the Problem defaults: every entry, row-major, with the dense
// evaluation's values bit for bit, so a sparse solver runs on these problems unchanged.
TEST_P(EveryConstrainedProblem, SparseJacobianDefaultsToTheDenseEntries) {
  const Known& known = GetParam();
  const auto problem = make(known.name);
  const Eigen::Index n = known.n, m = known.m;
  EXPECT_FALSE(problem->has_sparse_constraint_jacobian());
  const std::vector<JacobianEntry> structure = problem->constraint_jacobian_structure();
  ASSERT_EQ(structure.size(), static_cast<std::size_t>(m * n));
  EXPECT_NO_THROW(check_jacobian_structure(*problem, structure));
  for (const Vector& x : sample_points(*problem, 5, 13)) {
    Vector constraints(m), gradient(n), values(m * n);
    const ConstrainedValue sparse =
        problem->evaluate_constrained_with_sparse_jacobian(x, constraints, gradient, values);
    Vector dense_constraints(m), dense_gradient(n);
    RowMajorMatrix jacobian(m, n);
    const ConstrainedValue dense = problem->evaluate_constrained_with_derivatives(
        x, dense_constraints, dense_gradient, jacobian.data());
    EXPECT_EQ(sparse.objective, dense.objective);
    EXPECT_EQ(sparse.cost, dense.cost);
    EXPECT_EQ(constraints, dense_constraints);
    EXPECT_EQ(gradient, dense_gradient);
    for (std::size_t k = 0; k < structure.size(); ++k)
      EXPECT_EQ(values(static_cast<Eigen::Index>(k)),
                jacobian(structure[k].row, structure[k].column));
  }
}

// Away from the kinks (random points are), the penalised cost's gradient is ∇f + penalty Σ ∇g_i
// over the violated constraints. A small weight keeps the differences well conditioned.
TEST_P(EveryConstrainedProblem, PenalisedGradientMatchesCentralDifferences) {
  const Known& known = GetParam();
  const auto problem = make(known.name, {{"penalty", 100.0}});
  const auto cost = [&](const Vector& x) { return Vector::Constant(1, problem->evaluate(x)); };
  int violated = 0;
  for (const Vector& x : sample_points(*problem, 8, 3)) {
    if (violation_at(*problem, x) > 0.0) ++violated;
    Vector gradient(known.n);
    const double value = problem->evaluate_with_gradient(x, gradient);
    EXPECT_EQ(value, problem->evaluate(x));
    for (Eigen::Index i = 0; i < known.n; ++i) {
      const double h = step(x(i));
      const double numeric = central_difference(cost, x, i, h)(0);
      EXPECT_NEAR(gradient(i), numeric, difference_tolerance(numeric, value, h))
          << "coordinate " << i << " at " << x.transpose();
    }
  }
  EXPECT_GT(violated, 0) << "no random point violates a constraint: the penalty went untested";
}

TEST_P(EveryConstrainedProblem, CostIsTheObjectivePlusThePenaltyOnTheViolation) {
  const Known& known = GetParam();
  for (const double penalty : {0.0, 1.0, 1e6}) {
    const auto problem = make(known.name, {{"penalty", penalty}});
    std::vector<Vector> points = sample_points(*problem, 10);
    for (const Vector& y : around(*problem, best_x(known), 1e-6, 20)) points.push_back(y);
    for (const Vector& x : points) {
      Vector g(known.m);
      const ConstrainedValue value = problem->evaluate_constrained(x, g);
      const double expected = value.objective + penalty * violation_at(*problem, x);
      EXPECT_NEAR(problem->evaluate(x), expected, 1e-13 * std::max(1.0, std::abs(expected)));
      EXPECT_EQ(value.cost, problem->evaluate(x));
      const nlohmann::json report = problem->report(x);
      EXPECT_EQ(report.at("cost").get<double>(), value.cost);
      EXPECT_EQ(report.at("objective").get<double>(), value.objective);
      ASSERT_EQ(report.at("g").size(), static_cast<std::size_t>(known.m));
      for (int i = 0; i < known.m; ++i) EXPECT_EQ(report.at("g")[i].get<double>(), g(i));
    }
  }
}

// One rule, seen four ways: every g_i <= tolerance ⇔ the report's violation is 0 ⇔ it says
// feasible ⇔ the cost is f; and the evaluator, which applies the rule itself, agrees.
TEST_P(EveryConstrainedProblem, FeasibleExactlyWhenEveryConstraintIsWithinTheTolerance) {
  const Known& known = GetParam();
  std::vector<Vector> points = sample_points(*make(known.name), 20);
  points.push_back(best_x(known));
  for (const double radius : {1e-9, 1e-7, 1e-5}) {
    for (const Vector& y : around(*make(known.name), best_x(known), radius, 40)) {
      points.push_back(y);
    }
  }
  int feasible = 0, infeasible = 0;
  for (const double tolerance : {0.0, 1e-8, 1e-4}) {
    const auto problem = make(known.name, {{"tolerance", tolerance}});
    Evaluator evaluator(*problem, Budget{}, nullptr);
    for (const Vector& x : points) {
      const Vector g = constraints_at(*problem, x);
      const bool within = (g.array() <= tolerance).all();
      const nlohmann::json report = problem->report(x);
      EXPECT_EQ(within, report.at("violation").get<double>() == 0.0) << x.transpose();
      EXPECT_EQ(within, report.at("feasible").get<bool>()) << x.transpose();
      EXPECT_EQ(within, problem->evaluate(x) == objective_at(*problem, x)) << x.transpose();
      EXPECT_EQ(within, evaluator.violation(g) == 0.0) << x.transpose();
      ++(within ? feasible : infeasible);
    }
  }
  EXPECT_GT(feasible, 0);
  EXPECT_GT(infeasible, 0);
}

TEST_P(EveryConstrainedProblem, TheEvaluatorKeepsTheOptimumAsFeasible) {
  const Known& known = GetParam();
  const auto problem = make(known.name);
  Evaluator evaluator(*problem, Budget{}, nullptr);
  Vector g(known.m);
  const ConstrainedValue value = evaluator.evaluate_constrained(best_x(known), g);
  EXPECT_EQ(evaluator.evaluations(), 1);
  EXPECT_TRUE(evaluator.best_feasible());
  EXPECT_EQ(evaluator.best_cost(), value.cost);
  EXPECT_EQ(value.cost, value.objective);
}

TEST_P(EveryConstrainedProblem, RejectsANegativePenaltyNamingTheKey) {
  for (const char* key : {"penalty", "tolerance"}) {
    try {
      make(GetParam().name, {{key, -1.0}});
      FAIL() << key << " = -1 was accepted";
    } catch (const Error& e) {
      EXPECT_TRUE(e.is_usage());
      EXPECT_NE(std::string(e.what()).find(std::string("'") + key + "'"), std::string::npos)
          << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Constrained, EveryConstrainedProblem, ::testing::ValuesIn(kKnown),
                         [](const auto& info) { return info.param.name; });

TEST(Constrained, AreAllListed) {
  const auto names = test::bundled_registry().names(ComponentKind::problem);
  for (const Known& known : kKnown) {
    EXPECT_NE(std::find(names.begin(), names.end(), known.name), names.end()) << known.name;
  }
}

// x = (13, 0): f = 27 − 8000; g1 = −64 − 25 + 100, g2 = 49 + 25 − 82.81.
TEST(Constrained, G06ByHand) {
  const auto problem = make("cec2006_g06", {{"penalty", 2.0}});
  const Vector x{{13.0, 0.0}};
  const Vector g = constraints_at(*problem, x);
  EXPECT_DOUBLE_EQ(g(0), 11.0);
  EXPECT_NEAR(g(1), -8.81, 1e-12);
  EXPECT_DOUBLE_EQ(objective_at(*problem, x), -7973.0);
  EXPECT_DOUBLE_EQ(problem->evaluate(x), -7973.0 + 2.0 * (11.0 - 1e-8));
}

// The x* usually printed for the welded beam, rounded to six decimals, happens to round away
// from the active constraints: it is feasible, and 2e-6 relative above f*.
TEST(WeldedBeam, ThePrintedOptimiserIsFeasibleAndJustAboveTheOptimum) {
  const Vector printed{{0.205730, 3.470489, 9.036624, 0.205730}};
  const auto problem = make("welded_beam", {{"tolerance", 0.0}});
  EXPECT_TRUE(problem->report(printed).at("feasible").get<bool>());
  const double f = objective_at(*problem, printed);
  EXPECT_GT(f, 1.7248523086);
  EXPECT_NEAR(f, 1.7248523086, 3e-6 * 1.7248523086);
}

TEST(WeldedBeam, ReportsTheStressesAtTheirLimitsAtTheOptimum) {
  const auto problem = make("welded_beam");
  const nlohmann::json report = problem->report(best_x(kKnown[7]));
  EXPECT_NEAR(report.at("shear_stress_psi").get<double>(), 13600.0, 1e-6);
  EXPECT_NEAR(report.at("bending_stress_psi").get<double>(), 30000.0, 1e-6);
  EXPECT_NEAR(report.at("buckling_load_lb").get<double>(), 6000.0, 1e-6);
  EXPECT_LT(report.at("deflection_in").get<double>(), 0.25);
}

// Local methods may step outside the box; the formulas divide by the sizes, held at 1e-3 there.
TEST(WeldedBeam, StaysFiniteOutsideTheBox) {
  const auto problem = make("welded_beam");
  for (const Vector& x : {Vector(Vector::Zero(4)), Vector(Vector::Constant(4, -1.0))}) {
    EXPECT_TRUE(std::isfinite(problem->evaluate(x))) << x.transpose();
    Vector g(7), df(4);
    RowMajorMatrix jacobian(7, 4);
    problem->evaluate_constrained_with_derivatives(x, g, df, jacobian.data());
    EXPECT_TRUE(g.allFinite() && df.allFinite() && jacobian.allFinite()) << x.transpose();
  }
}

TEST(PressureVessel, ReportsTheVolumeAtItsMinimumAtTheOptimum) {
  const nlohmann::json report = make("pressure_vessel_continuous")->report(best_x(kKnown[6]));
  EXPECT_NEAR(report.at("volume_ft3").get<double>(), 750.0, 1e-9);
}

// The SDK test loads examples/third_party_problem (problem "pressure_vessel") beside every
// bundled plugin; this one must not take its name, and both must agree on the design.
TEST(PressureVessel, LoadsBesideTheExamplePluginAndAgreesWithIt) {
  const Registry registry({test::plugin_dir(), COLUMBA_EXAMPLE_PROBLEM_DIR});
  const auto names = registry.names(ComponentKind::problem);
  ASSERT_NE(std::find(names.begin(), names.end(), "pressure_vessel"), names.end());
  ASSERT_NE(std::find(names.begin(), names.end(), "pressure_vessel_continuous"), names.end());
  const auto example = registry.make_problem("pressure_vessel");
  const auto ours = registry.make_problem("pressure_vessel_continuous");
  const Vector x = best_x(kKnown[6]);
  EXPECT_NEAR(example->evaluate(x), ours->evaluate(x), 1e-9 * ours->evaluate(x));
  EXPECT_NEAR(*example->best_known_cost(), *ours->best_known_cost(), 1e-6);
  for (const Vector& y : sample_points(*example, 10)) {
    EXPECT_NEAR(example->report(y).at("material_cost").get<double>(), objective_at(*ours, y),
                1e-9 * objective_at(*ours, y));
  }
}

}  // namespace
}  // namespace columba
