// The time budget as a property of every solver family: a run given --budget-seconds S ends
// within S + 10 % + 0.5 s whatever its options, here each family's setting that makes one unit
// of its work largest (a population's batch, a lattice level, a planner's batch of samples, a
// refiner with no tolerance left). Measured loosely, so that a loaded machine does not make the
// bound a benchmark: the child's processor time (at one thread it never exceeds its wall time,
// and waiting for a core is not the run's doing), less its start-up (a one-evaluation run on the
// same problem). S is 1 s to keep the suite fast.

#include <sys/resource.h>

#include <filesystem>

#include "cli_test_support.hpp"

namespace columba {
namespace {

constexpr double kSeconds = 1.0;

struct ExtremeSetting {
  std::string name;
  std::string library;  // the plugin that must be built
  std::string solver;   // --solver and its --solver-opt flags
};

std::vector<ExtremeSetting> settings() {
  return {
      {"PsoLargePopulation", "pso", "pso --solver-opt population=20000"},
      {"AoqpioLargeChaoticPool", "pio",
       "aoqpio --solver-opt population=100 --solver-opt chaotic_pool=1000"},
      {"NloptWithoutTolerances", "nlopt",
       "'pso -> nlopt:LN_BOBYQA' --solver-opt 1.population=4 --solver-opt 1.iterations=1 "
       "--solver-opt 2.xtol_rel=0 --solver-opt 2.ftol_rel=0"},
      {"CeresWithoutTolerances", "ceres",
       "'pso -> ceres:lbfgs' --solver-opt 1.population=4 --solver-opt 1.iterations=1 "
       "--solver-opt 2.max_iterations=10000000 --solver-opt 2.function_tolerance=0 "
       "--solver-opt 2.gradient_tolerance=0 --solver-opt 2.parameter_tolerance=0"},
      {"LatticeFineFirstLevel", "lattice", "lattice --solver-opt lateral_cells=10000"},
      {"OmplLargestBatch", "ompl", "ompl:BITstar --solver-opt samples_per_batch=100000"},
      {"PagmoLargePopulation", "pagmo", "pagmo:de --solver-opt population=20000"},
  };
}

// The processor time (user and system) of the child that runs `arguments`.
double seconds_of(const std::string& arguments, test::CommandResult& result) {
  const auto children = [] {
    rusage usage{};
    getrusage(RUSAGE_CHILDREN, &usage);
    const auto seconds = [](const timeval& t) {
      return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
  };
  const double before = children();
  result = test::columba(arguments);
  return children() - before;
}

class BudgetSeconds : public ::testing::TestWithParam<ExtremeSetting> {};

TEST_P(BudgetSeconds, EndWithinTheBudgetAndItsSlack) {
  const ExtremeSetting& s = GetParam();
  for (const std::string& library : {s.library, std::string("uav_path")})
    if (!std::filesystem::exists(test::plugin_dir() / ("columba_" + library + ".so")))
      GTEST_SKIP() << "columba_" << library << ".so is not built";
  const std::string problem = "run --threads 1 --seed 1 --problem uav_path ";
  test::CommandResult start_up, run;
  const double baseline =
      seconds_of(problem + "--solver pso --solver-opt population=2 --budget-evals 1", start_up);
  ASSERT_EQ(start_up.exit_code, 0) << start_up.err;
  const double spent = seconds_of(
      problem + "--solver " + s.solver + " --budget-seconds " + std::to_string(kSeconds), run);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_LE(spent - baseline, 1.1 * kSeconds + 0.5) << "start-up " << baseline << " s";
}

INSTANTIATE_TEST_SUITE_P(EverySolverFamily, BudgetSeconds, ::testing::ValuesIn(settings()),
                         [](const auto& info) { return info.param.name; });

// AUGLAG checks its maxeval only between subproblems; the subproblem's own limit keeps a
// maxeval of 1 at one evaluation, with a gradient method and a derivative-free one alike.
TEST(NloptBudget, AuglagSpendsNoMoreThanItsMaxeval) {
  for (const char* library : {"nlopt", "constrained"})
    if (!std::filesystem::exists(test::plugin_dir() / (std::string("columba_") + library + ".so")))
      GTEST_SKIP() << "columba_" << library << ".so is not built";
  const test::TempDir dir("budget_auglag");
  for (const std::string local : {"LD_LBFGS", "LN_BOBYQA"}) {
    const auto json = dir / (local + ".json");
    const auto r = test::columba(
        "run --threads 1 --seed 1 --problem cec2006_g04 --solver 'pso -> nlopt:AUGLAG+" + local +
        "' --solver-opt 1.population=10 --solver-opt 1.iterations=1 --solver-opt 2.maxeval=1 "
        "--json " +
        json.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto record = nlohmann::json::parse(test::read_file(json));
    EXPECT_EQ(record["stages"][1]["evaluations"], 1) << local;
  }
}

}  // namespace
}  // namespace columba
