// The pagmo:* solvers, loaded through the registry and run with run_solver(): each algorithm's
// convergence on sphere-10, budget exactness (counted at the problem itself), bit-for-bit
// reproducibility on one and two threads, faults (NaN, a throwing problem) reported as the
// evaluator reports them, the constrained wrapping (native and self-adaptive) on CEC 2006
// problems with known optima, the trace, pipeline starts and option errors.
//
// pagmo:cmaes is among the algorithms of every test: Debian's libpagmo is built for baseline
// x86-64, and a plugin built with other instruction-set flags mismatches the Eigen members of its
// cmaes, which then crashes; these runs are the check.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/run.hpp"
#include "columba/thread_pool.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

const std::vector<std::string> kAlgorithms = {"cmaes",
                                              "xnes",
                                              "sade",
                                              "de1220",
                                              "de",
                                              "pso",
                                              "pso_gen",
                                              "gaco",
                                              "sea",
                                              "sga",
                                              "bee_colony",
                                              "ihs",
                                              "simulated_annealing",
                                              "compass_search"};

Result run(const Problem& problem, const std::string& algorithm,
           const nlohmann::json& options = nlohmann::json::object(), std::uint64_t seed = 1,
           Budget budget = {}, ThreadPool* pool = nullptr, const std::vector<Vector>& start = {}) {
  const auto solver = test::bundled_registry().make_solver("pagmo:" + algorithm, options);
  RunSettings settings;
  settings.seed = seed;
  settings.budget = budget;
  settings.pool = pool;
  return run_solver(problem, *solver, start, settings);
}

Budget evaluations(std::int64_t n) {
  Budget budget;
  budget.evaluations = n;
  return budget;
}

std::shared_ptr<Problem> benchmark(const std::string& name, int dim) {
  return test::bundled_registry().make_problem(name, {{"dim", dim}});
}

// A population of 20 for the quick runs; gaco's solution archive (63 by default) must fit in it.
nlohmann::json small(const std::string& algorithm) {
  nlohmann::json options = {{"population", 20}};
  if (algorithm == "gaco") options["ker"] = 10;
  return options;
}

std::string usage_error_of(const std::string& algorithm, const nlohmann::json& options) {
  try {
    test::bundled_registry().make_solver("pagmo:" + algorithm, options);
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "options accepted: " << options.dump();
  return {};
}

// The sphere on [-1, 1]^dim, counting every call into evaluate() (an atomic: the evaluator calls
// from the pool's threads) and misbehaving, on request, where x[0] > 0.5.
class TestSphere final : public Problem {
 public:
  enum class Fault { none, nan, throws };
  explicit TestSphere(int dim, Fault fault = Fault::none)
      : bounds_{Vector::Constant(dim, -1.0), Vector::Constant(dim, 1.0)}, fault_(fault) {}
  std::string name() const override { return "test_sphere"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    calls_.fetch_add(1);
    if (x(0) > 0.5 && fault_ == Fault::nan) return std::numeric_limits<double>::quiet_NaN();
    if (x(0) > 0.5 && fault_ == Fault::throws)
      throw std::runtime_error("deliberate failure in evaluate");
    return x.squaredNorm();
  }
  std::int64_t calls() const { return calls_.load(); }

 private:
  Bounds bounds_;
  Fault fault_;
  mutable std::atomic<std::int64_t> calls_{0};
};

// min x0 + x1 on [0, 1]^2 subject to 0.5 - x0 <= 0: optimum (0.5, 0), f = 0.5. Its cost carries no
// penalty on purpose, so that only a solver that sees the constraint avoids (0, 0).
class HalfPlane final : public Problem {
 public:
  std::string name() const override { return "half_plane"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return x(0) + x(1); }
  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override { return 1; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef g) const override {
    g(0) = 0.5 - x(0);
    return {evaluate(x), evaluate(x)};
  }

 private:
  Bounds bounds_{Vector::Zero(2), Vector::Ones(2)};
};

// --- Convergence: each algorithm on sphere-10 (optimum 0) within 20 000 evaluations ---
// The tolerances are ten times the worst best cost measured over seeds 1 to 5 at pagmo's defaults
// (N = 150, 1 for the single-point methods), rounded up: honest for each method, from CMA-ES's
// 1e-7 to simulated annealing's 0.2 (its default schedule cools too fast for ten dimensions).
// cmaes and xnes, which clip their samples to the box by default here, meet the same ones.
// compass_search stops at its stop_range (0.01 by default, 550 evaluations), so it is given 1e-9.
struct Expected {
  std::string algorithm;
  double tolerance;
  nlohmann::json options = nlohmann::json::object();
};

TEST(Pagmo, EveryAlgorithmReachesSphere10sOptimumWithin20000Evaluations) {
  const std::vector<Expected> expected = {{"cmaes", 1e-6},
                                          {"xnes", 1.0},
                                          {"sade", 1e-3},
                                          {"de1220", 1e-5},
                                          {"de", 0.5},
                                          {"pso", 5e-3},
                                          {"pso_gen", 1e-2},
                                          {"gaco", 5e-2},
                                          {"sea", 1e-2},
                                          {"sga", 0.1},
                                          {"bee_colony", 1e-2},
                                          {"ihs", 1e-2},
                                          {"simulated_annealing", 2.0},
                                          {"compass_search", 1e-12, {{"stop_range", 1e-9}}}};
  ASSERT_EQ(expected.size(), kAlgorithms.size());
  const auto sphere = benchmark("sphere", 10);
  for (const Expected& e : expected) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Result r = run(*sphere, e.algorithm, e.options, seed, evaluations(20000));
      EXPECT_LT(r.best_cost, e.tolerance) << e.algorithm << ", seed " << seed;
      EXPECT_LE(r.evaluations, 20000) << e.algorithm;
    }
  }
}

TEST(Pagmo, CmaesSolvesRosenbrock10) {
  const auto rosenbrock = benchmark("rosenbrock", 10);
  const Result r = run(*rosenbrock, "cmaes", {{"population", 20}, {"ftol", 0}, {"xtol", 0}}, 1,
                       evaluations(40000));
  EXPECT_LT(r.best_cost, 1e-6);
}

// --- Budgets ---
// 1 234 is no multiple of any generation: the budget falls inside one, and the problem itself is
// called exactly that often (a single-point method that stops on its own tolerance first, as
// compass search does, stops below it).
TEST(Pagmo, NeverEvaluatesMoreThanTheBudgetAndSpendsItUnlessConverged) {
  for (const std::string& algorithm : kAlgorithms) {
    const TestSphere sphere(5);
    const Result r = run(sphere, algorithm, small(algorithm), 3, evaluations(1234));
    EXPECT_LE(sphere.calls(), 1234) << algorithm;
    EXPECT_EQ(r.evaluations, sphere.calls()) << algorithm;
    if (r.stop_reason != StopReason::converged) {
      EXPECT_EQ(r.evaluations, 1234) << algorithm;
      EXPECT_EQ(r.stop_reason, StopReason::evaluations) << algorithm;
    }
    EXPECT_FALSE(r.best_x.size() == 0) << algorithm;
  }
}

TEST(Pagmo, StopsAtTheIterationBudget) {
  const auto sphere = benchmark("sphere", 5);
  Budget budget;
  budget.iterations = 7;
  const Result r = run(*sphere, "de", {{"population", 20}}, 1, budget);
  EXPECT_EQ(r.stop_reason, StopReason::iterations);
  EXPECT_EQ(r.iterations, 7);
  EXPECT_EQ(r.evaluations, 20 + 7 * 20);
}

TEST(Pagmo, StopsAtTheTarget) {
  const auto sphere = benchmark("sphere", 5);
  Budget budget = evaluations(100000);
  budget.target = 1e-3;
  const Result r = run(*sphere, "cmaes", {{"population", 20}}, 1, budget);
  EXPECT_EQ(r.stop_reason, StopReason::target);
  EXPECT_LE(r.best_cost, 1e-3);
  EXPECT_LT(r.evaluations, 100000);
}

// Unset, gen is sized to what the budget leaves after the initial population: de with N = 20
// and 1 000 evaluations runs ceil(980 / 20) = 49 generations, exactly the budget.
TEST(Pagmo, SizesTheGenerationsToTheBudgetAndOtherwisePlans30000Evaluations) {
  const auto sphere = benchmark("sphere", 5);
  const Result sized =
      run(*sphere, "de", {{"population", 20}, {"ftol", 0}, {"xtol", 0}}, 1, evaluations(1000));
  EXPECT_EQ(sized.evaluations, 1000);
  EXPECT_EQ(sized.iterations, 49);
  const Result planned = run(*sphere, "de", {{"population", 150}, {"ftol", 0}, {"xtol", 0}});
  EXPECT_EQ(planned.evaluations, 30000);
  EXPECT_EQ(planned.stop_reason, StopReason::finished);
  const Result given = run(*sphere, "de", {{"population", 20}, {"gen", 10}});
  EXPECT_EQ(given.evaluations, 20 + 10 * 20);
}

// --- The trace: one row per generation, after the initial population ---
TEST(Pagmo, WritesOneTraceRowPerGenerationAndOneForAGenerationCutShort) {
  const auto sphere = benchmark("sphere", 5);
  const Result full = run(*sphere, "sade", {{"population", 20}, {"gen", 10}, {"ftol", 0}});
  ASSERT_EQ(full.trace.size(), 10u);
  for (std::size_t k = 0; k < full.trace.size(); ++k) {
    EXPECT_EQ(full.trace[k].iteration, static_cast<std::int64_t>(k) + 1);
    EXPECT_EQ(full.trace[k].evaluations, 20 + 20 * static_cast<std::int64_t>(k + 1));
    EXPECT_EQ(full.trace[k].population, 20);
    if (k > 0) {
      EXPECT_LE(full.trace[k].best_cost, full.trace[k - 1].best_cost);
    }
  }
  const Result cut = run(*sphere, "pso_gen", {{"population", 20}}, 1, evaluations(70));
  ASSERT_EQ(cut.trace.size(), 3u);  // 20 initial, two generations of 20, then 10 of the third
  EXPECT_EQ(cut.trace.back().evaluations, 70);
  EXPECT_EQ(cut.trace.back().best_cost, cut.best_cost);
}

// --- Reproducibility: same seed, same bits, on one thread or two ---
TEST(Pagmo, SameSeedGivesTheSameRunOnOneAndTwoThreads) {
  ThreadPool one(1), two(2);
  const auto rastrigin = benchmark("rastrigin", 6);
  for (const std::string& algorithm : kAlgorithms) {
    const nlohmann::json options = small(algorithm);
    const Result a = run(*rastrigin, algorithm, options, 42, evaluations(2000), &one);
    const Result b = run(*rastrigin, algorithm, options, 42, evaluations(2000), &two);
    EXPECT_TRUE(a.best_x == b.best_x) << algorithm;
    EXPECT_EQ(a.best_cost, b.best_cost) << algorithm;
    EXPECT_EQ(a.evaluations, b.evaluations) << algorithm;
    ASSERT_EQ(a.trace.size(), b.trace.size()) << algorithm;
    for (std::size_t k = 0; k < a.trace.size(); ++k)
      EXPECT_EQ(a.trace[k].best_cost, b.trace[k].best_cost) << algorithm << ", row " << k;
    const Result c = run(*rastrigin, algorithm, options, 43, evaluations(2000), &two);
    EXPECT_FALSE(a.best_x == c.best_x) << algorithm << ": another seed, the same run";
  }
}

// --- Faults: as the evaluator reports them, through pagmo's evolve() untouched ---
TEST(Pagmo, ANaNCostStopsTheRunWithTheEvaluatorsError) {
  ThreadPool two(2);
  for (const char* algorithm : {"cmaes", "pso_gen", "gaco", "simulated_annealing"}) {
    const TestSphere sphere(3, TestSphere::Fault::nan);
    try {
      run(sphere, algorithm, small(algorithm), 1, evaluations(5000), &two);
      ADD_FAILURE() << algorithm << ": no error";
    } catch (const Error& e) {
      EXPECT_FALSE(e.is_usage()) << algorithm;
      EXPECT_NE(std::string(e.what()).find("'test_sphere' returned NaN"), std::string::npos)
          << algorithm << ": " << e.what();
    }
  }
}

TEST(Pagmo, AThrowingProblemStopsTheRunNamingTheProblemAndItsMessage) {
  for (const char* algorithm : {"de", "pso_gen"}) {
    const TestSphere sphere(3, TestSphere::Fault::throws);
    try {
      run(sphere, algorithm, {{"population", 20}}, 1, evaluations(5000));
      ADD_FAILURE() << algorithm << ": no error";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("'test_sphere' failed"), std::string::npos) << what;
      EXPECT_NE(what.find("deliberate failure in evaluate"), std::string::npos) << what;
    }
  }
}

// --- The constrained form ---
TEST(Pagmo, NativeConstraintsReachPagmoAndPenaltyIgnoresThem) {
  const HalfPlane problem;
  for (const char* algorithm : {"gaco", "ihs"}) {
    nlohmann::json options = small(algorithm);
    options["constraints"] = "native";
    const Result native = run(problem, algorithm, options, 1, evaluations(5000));
    EXPECT_GE(native.best_x(0), 0.5) << algorithm;
    EXPECT_NEAR(native.best_cost, 0.5, 0.05) << algorithm;
  }
  const Result adaptive = run(problem, "de", {{"population", 20}, {"constraints", "self_adaptive"}},
                              1, evaluations(5000));
  EXPECT_GE(adaptive.best_x(0), 0.5);
  EXPECT_NEAR(adaptive.best_cost, 0.5, 0.05);
  const Result penalty = run(problem, "de", {{"population", 20}}, 1, evaluations(5000));
  EXPECT_LT(penalty.best_x(0), 0.5);  // the cost alone leads to the infeasible corner
}

// Measured over seeds 1 to 3 at 30 000 evaluations: gaco within 1.2 of g06's f* and 3.4 of g04's,
// ihs within 0.5 % of g04's, DE in cstrs_self_adaptive within 1 %; every result feasible.
TEST(Pagmo, ConstrainedAlgorithmsReachKnownOptimaFeasibly) {
  struct Case {
    std::string problem, algorithm, constraints;
    double f_star, tolerance;
  };
  const std::vector<Case> cases = {
      {"cec2006_g06", "gaco", "native", -6961.81387558015, 5.0},
      {"cec2006_g04", "gaco", "native", -30665.53867178332, 15.0},
      {"cec2006_g04", "ihs", "native", -30665.53867178332, 0.02 * 30665.5},
      {"cec2006_g04", "de", "self_adaptive", -30665.53867178332, 0.03 * 30665.5}};
  for (const Case& c : cases) {
    const auto problem = test::bundled_registry().make_problem(c.problem, {});
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Result r =
          run(*problem, c.algorithm, {{"constraints", c.constraints}}, seed, evaluations(30000));
      const nlohmann::json report = problem->report(r.best_x);
      EXPECT_TRUE(report["feasible"].get<bool>()) << c.problem << " " << c.algorithm;
      EXPECT_NEAR(report["objective"].get<double>(), c.f_star, c.tolerance)
          << c.problem << " " << c.algorithm << ", seed " << seed;
    }
  }
}

// --- Starts and options ---
TEST(Pagmo, AStartPointTakesTheWorstPlaceAndIsKept) {
  const auto sphere = benchmark("sphere", 5);
  for (const char* algorithm : {"cmaes", "sea", "compass_search"}) {
    const Result r = run(*sphere, algorithm, {{"population", 20}}, 1, evaluations(100), nullptr,
                         {Vector::Zero(5)});
    EXPECT_EQ(r.best_cost, 0.0) << algorithm;
  }
}

TEST(Pagmo, RejectsBadOptionsNamingTheKey) {
  EXPECT_NE(usage_error_of("cmaes", {{"constraints", "native"}}).find("constraints = native"),
            std::string::npos);
  EXPECT_NE(usage_error_of("gaco", {{"population", 50}}).find("'ker' = 63"), std::string::npos);
  EXPECT_NE(usage_error_of("de", {{"population", 4}}).find("population"), std::string::npos);
  EXPECT_NE(usage_error_of("simulated_annealing", {{"Ts", 1}, {"Tf", 2}}).find("pagmo refused"),
            std::string::npos);
  EXPECT_NE(usage_error_of("de1220", {{"allowed_variants", "2,x"}}).find("'allowed_variants'"),
            std::string::npos);
  EXPECT_NE(usage_error_of("pso", {{"omega", 2}}).find("omega"), std::string::npos);
}

TEST(Pagmo, ConstrainedModesNeedAProblemWithTheConstrainedForm) {
  const auto sphere = benchmark("sphere", 5);
  try {
    run(*sphere, "gaco", {{"constraints", "native"}}, 1, evaluations(1000));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
  }
}

TEST(Pagmo, EveryAlgorithmIsListedWithASummaryAndItsLink) {
  for (const std::string& algorithm : kAlgorithms) {
    const ComponentInfo& component =
        test::bundled_registry().find(ComponentKind::solver, "pagmo:" + algorithm);
    EXPECT_NE(component.summary.find("https://esa.github.io/pagmo2/docs/cpp/algorithms/"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace columba
