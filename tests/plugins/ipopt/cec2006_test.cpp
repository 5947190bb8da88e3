// The ipopt refiner on the constrained benchmarks (problems/constrained) with their known optima:
// from the centre of the box, IPOPT reaches f* to 1e-4 (relative) at a point that passes the
// problem's exact feasibility test, inside the bounds, with the Lagrangian's Hessian from
// differences of its gradient (dense: these problems list no sparsity) and with L-BFGS.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "refiner_problems.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

struct Case {
  std::string problem;
  double best_cost;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.problem; }

class OnConstrainedBenchmark : public ::testing::TestWithParam<std::tuple<Case, std::string>> {};

TEST_P(OnConstrainedBenchmark, ReachesTheKnownOptimumFeasibleInsideTheBounds) {
  const auto& [c, hessian] = GetParam();
  const auto problem = bundled_registry().make_problem(c.problem, nlohmann::json::object());
  const Vector start = 0.5 * (problem->bounds().lower + problem->bounds().upper);
  const Result result = refine("ipopt", {{"hessian_approximation", hessian}}, *problem, start,
                               evaluation_budget(5000));
  const nlohmann::json report = problem->report(result.best_x);
  EXPECT_TRUE(report.at("feasible").get<bool>()) << report.dump();
  EXPECT_NEAR(report.at("objective").get<double>(), c.best_cost, 1e-4 * std::abs(c.best_cost))
      << to_string(result.stop_reason);
  EXPECT_TRUE(problem->bounds().contains(result.best_x));
  EXPECT_LE(result.evaluations, 5000);
}

const auto kBenchmarks = ::testing::Values(
    Case{"cec2006_g04", -30665.53867178332}, Case{"cec2006_g06", -6961.81387558015},
    Case{"cec2006_g07", 24.30620906818}, Case{"cec2006_g09", 680.630057374402},
    Case{"cec2006_g10", 7049.24802052867}, Case{"pressure_vessel_continuous", 5885.3327736},
    Case{"welded_beam", 1.7248523086});

INSTANTIATE_TEST_SUITE_P(IpoptPlugin, OnConstrainedBenchmark,
                         ::testing::Combine(kBenchmarks,
                                            ::testing::Values("differences", "limited-memory")));

// g01's objective is concave (−5·Σ x_i² among its terms): from the centre, Newton steps on its
// exact curvature lead to a local minimum (f = −11.48), while L-BFGS's positive-definite model
// happens to run on to the global one at a vertex of the box. A local method promises no more.
INSTANTIATE_TEST_SUITE_P(IpoptPluginConcave, OnConstrainedBenchmark,
                         ::testing::Combine(::testing::Values(Case{"cec2006_g01", -15.0}),
                                            ::testing::Values("limited-memory")));

}  // namespace
}  // namespace columba::test
