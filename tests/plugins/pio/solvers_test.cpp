// PIO, QPIO and AOQPIO as a user runs them: quality on four benchmark functions, the evaluation
// count the schedule implies, budgets, determinism across thread counts and the pipeline start.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "columba/error.hpp"
#include "columba/run.hpp"
#include "columba/thread_pool.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

// One run, described fluently: Job("aoqpio").on("rastrigin").seeded(3).
struct Job {
  explicit Job(std::string name) : solver(std::move(name)) {}
  Job& with(nlohmann::json value) {
    options = std::move(value);
    return *this;
  }
  Job& on(std::string name) {
    problem = std::move(name);
    return *this;
  }
  Job& seeded(std::uint64_t value) {
    seed = value;
    return *this;
  }
  Job& limited(Budget value) {
    budget = value;
    return *this;
  }
  Job& threaded(int value) {
    threads = value;
    return *this;
  }
  Job& from(Vector point) {
    start.push_back(std::move(point));
    return *this;
  }

  std::string solver;
  nlohmann::json options = nlohmann::json::object();
  std::string problem = "sphere";
  std::uint64_t seed = 7;
  Budget budget;
  int threads = 1;
  std::vector<Vector> start;
};

Budget evaluations(std::int64_t n) {
  Budget b;
  b.evaluations = n;
  return b;
}
Budget iterations(std::int64_t n) {
  Budget b;
  b.iterations = n;
  return b;
}
Budget seconds(double s) {
  Budget b;
  b.seconds = s;
  return b;
}
Budget target(double cost) {
  Budget b;
  b.target = cost;
  return b;
}

// Sum of (x_i - c_i)^2 around c_i = 1.5 + 0.1 i on [-5.12, 5.12]^D: the registry's sphere,
// rastrigin and ackley have their optimum at the origin, where an update that drifts towards 0 (a
// sign error in Eq. 10, say) lands by accident and looks like convergence. Here it cannot.
class ShiftedSphere final : public Problem {
 public:
  explicit ShiftedSphere(Eigen::Index dimension)
      : bounds_{Vector::Constant(dimension, -5.12), Vector::Constant(dimension, 5.12)},
        center_(Vector::LinSpaced(dimension, 1.5, 1.5 + 0.1 * static_cast<double>(dimension - 1))) {
  }
  std::string name() const override { return "shifted_sphere"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return (x - center_).squaredNorm(); }

 private:
  Bounds bounds_;
  Vector center_;
};

std::shared_ptr<const Problem> problem_named(const std::string& name) {
  if (name == "shifted_sphere") return std::make_shared<ShiftedSphere>(30);
  return test::bundled_registry().make_problem(name, {{"dim", 30}});
}

Result run(const Job& job) {
  const auto problem = problem_named(job.problem);
  const auto solver = test::bundled_registry().make_solver(job.solver, job.options);
  ThreadPool pool(job.threads);
  RunSettings settings;
  settings.seed = job.seed;
  settings.budget = job.budget;
  settings.pool = &pool;
  return run_solver(*problem, *solver, job.start, settings);
}

void expect_identical(const Result& a, const Result& b) {
  EXPECT_EQ(a.best_cost, b.best_cost);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.evaluations, b.evaluations);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i)
    EXPECT_EQ(a.trace[i].best_cost, b.trace[i].best_cost) << "iteration " << i + 1;
}

// --- Quality: each threshold is ~1.5x the cost this seed reaches with the current random engine
// (the negative ones get ~5%; where a seed is unusually lucky, the threshold is taken from the
// worst of seeds 1-8 instead: pio styblinski_tang, whose seeds reach -738 to -805), far
// below what the initial population alone gives, so that a wrong sign in an update fails. The
// "early landmark" runs start the landmark at t = 2, while the swarm is still spread: at the
// paper's settings the map-and-compass phase has collapsed the swarm by t = Nc1 and the landmark
// has nothing left to move. shifted_sphere guards against updates that drift to the origin. ---

struct Quality {
  const char* solver;
  const char* problem;
  double worst_accepted;
  const char* options = "{}";  // JSON
  const char* label = "";
};

class PioQuality : public testing::TestWithParam<Quality> {};

TEST_P(PioQuality, ReachesTheMeasuredCost) {
  const Quality& q = GetParam();
  const Result result = run(Job(q.solver).on(q.problem).with(nlohmann::json::parse(q.options)));
  EXPECT_LE(result.best_cost, q.worst_accepted) << q.solver << " on " << q.problem;
  EXPECT_EQ(result.stop_reason, StopReason::finished);
}

INSTANTIATE_TEST_SUITE_P(
    Benchmarks30D, PioQuality,
    testing::Values(
        Quality{"pio", "sphere", 100}, Quality{"pio", "rosenbrock", 3.8e5},
        Quality{"pio", "rastrigin", 320}, Quality{"pio", "ackley", 19},
        Quality{"qpio", "sphere", 15}, Quality{"qpio", "rosenbrock", 42000},
        Quality{"qpio", "rastrigin", 200}, Quality{"qpio", "ackley", 15},
        Quality{"aoqpio", "sphere", 0.25}, Quality{"aoqpio", "rosenbrock", 375},
        Quality{"aoqpio", "rastrigin", 105}, Quality{"aoqpio", "ackley", 5.5},
        Quality{"pio", "sphere", 33, R"({"Nc1": 1, "Nc2": 40})", "_early_landmark"},
        Quality{"qpio", "sphere", 30, R"({"Nc1": 1, "Nc2": 40})", "_early_landmark"},
        Quality{"aoqpio", "sphere", 70, R"({"Nc1": 1, "Nc2": 40})", "_early_landmark"},
        Quality{"aoqpio", "sphere", 3e-9, R"({"Nc1": 1, "Nc2": 40, "landmark_center": "paper"})",
                "_early_paper_center"},
        Quality{"pio", "shifted_sphere", 135}, Quality{"qpio", "shifted_sphere", 60},
        Quality{"aoqpio", "shifted_sphere", 0.15},
        Quality{"pio", "shifted_sphere", 245, R"({"Nc1": 1, "Nc2": 40})", "_early_landmark"},
        Quality{"aoqpio", "shifted_sphere", 280, R"({"Nc1": 1, "Nc2": 40})", "_early_landmark"},
        Quality{"pio", "styblinski_tang", -700}, Quality{"qpio", "styblinski_tang", -680},
        Quality{"aoqpio", "styblinski_tang", -880},
        Quality{"aoqpio", "styblinski_tang", -540, R"({"Nc1": 1, "Nc2": 40})", "_early_landmark"}),
    [](const testing::TestParamInfo<Quality>& info) {
      return std::string(info.param.solver) + "_" + info.param.problem + info.param.label;
    });

// --- The schedule ---

TEST(PioSchedule, AoqpioSpendsWhatTheGeometricScheduleImplies) {
  const Result result = run(Job("aoqpio"));
  // 150 initial + 150·150 map and compass + (120+96+77+62+50+40+32+26+21+17+14+12 + 38·10).
  EXPECT_EQ(result.evaluations, 150 + 22500 + 947);
  EXPECT_EQ(result.iterations, 200);
  ASSERT_EQ(result.trace.size(), 200u);
  EXPECT_EQ(result.trace[149].phase, "map-compass");
  EXPECT_EQ(result.trace[149].population, 150);
  EXPECT_EQ(result.trace[150].phase, "landmark");
  EXPECT_EQ(result.trace[150].population, 120);
  EXPECT_EQ(result.trace[199].population, 10);
  for (std::size_t i = 1; i < result.trace.size(); ++i)
    EXPECT_LE(result.trace[i].best_cost, result.trace[i - 1].best_cost);
}

TEST(PioSchedule, HalvingLandmarkAndChaoticPool) {
  // 75+38+19+10+5+3+2 then 43 steps of one pigeon.
  EXPECT_EQ(run(Job("pio")).evaluations, 150 + 22500 + 152 + 43);
  EXPECT_EQ(run(Job("qpio")).evaluations, 150 + 22500 + 152 + 43);
  EXPECT_EQ(run(Job("aoqpio").with({{"chaotic_pool", 3}})).evaluations, 450 + 22500 + 947);
  const Result literal = run(Job("aoqpio").with({{"population_schedule", "paper"}}));
  EXPECT_EQ(literal.evaluations, 150 + 22500 + 50 * 110);
  EXPECT_EQ(literal.trace.back().population, 110);
}

TEST(PioSchedule, AoqpioWithItsChangesRevertedIsQpio) {
  const nlohmann::json reverted = {
      {"init", "uniform"}, {"adaptive_r", false}, {"landmark", "halving"}};
  for (const char* problem : {"sphere", "rastrigin"})
    expect_identical(run(Job("aoqpio").with(reverted).on(problem)), run(Job("qpio").on(problem)));
}

// Every option must reach the run: changing any one of them from its default changes the result.
TEST(PioSchedule, EveryOptionChangesTheRun) {
  // A short run with an early landmark, so that the landmark switches have a swarm to act on.
  const nlohmann::json base = {{"Nc1", 2}, {"Nc2", 30}};
  // Three seeds: with one, a switch that only acts in the landmark phase can leave the best
  // (all a trace shows) where it was, by chance.
  const auto fingerprint = [&](const char* solver, nlohmann::json change) {
    nlohmann::json options = base;
    options.update(change);
    std::vector<double> trace;
    for (const std::uint64_t seed : {7, 8, 9}) {
      const Result r = run(Job(solver).with(options).on("shifted_sphere").seeded(seed));
      trace.push_back(static_cast<double>(r.evaluations));
      for (const TraceRow& row : r.trace) trace.push_back(row.best_cost + 1e-3 * row.population);
    }
    return trace;
  };
  const std::vector<std::pair<const char*, nlohmann::json>> changes = {
      {"pio", {{"R", 0.5}}},
      {"pio", {{"landmark_center", "paper"}}},
      {"pio", {{"population", 100}}},
      {"qpio", {{"R", 0.5}}},
      {"qpio", {{"q", 0.3}}},
      {"qpio", {{"sign_draw", "paper"}}},
      {"qpio", {{"landmark_center", "paper"}}},
      {"aoqpio", {{"init", "uniform"}}},
      {"aoqpio", {{"chaotic_pool", 2}}},
      {"aoqpio", {{"mu", 3.9}}},
      {"aoqpio", {{"adaptive_r", false}}},
      {"aoqpio", {{"a", 2.0}}},
      {"aoqpio", {{"b", 50.0}}},
      {"aoqpio", {{"landmark", "halving"}}},
      {"aoqpio", {{"population_schedule", "paper"}}},
      {"aoqpio", {{"compression_clock", "global"}}},
      {"aoqpio", {{"w", 0.6}}},
      {"aoqpio", {{"s", 0.3}}},
      {"aoqpio", {{"N_dec", 5}}},
      {"aoqpio", {{"q", 0.3}}},
      {"aoqpio", {{"sign_draw", "paper"}}},
      {"aoqpio", {{"landmark_center", "paper"}}},
      {"aoqpio", {{"Nc1", 3}}},
  };
  for (const auto& [solver, change] : changes)
    EXPECT_NE(fingerprint(solver, change), fingerprint(solver, nlohmann::json::object()))
        << solver << " ignores " << change.dump();
  // R is the constant factor: AOQPIO reads it only with adaptive_r = false.
  EXPECT_NE(fingerprint("aoqpio", {{"adaptive_r", false}, {"R", 0.5}}),
            fingerprint("aoqpio", {{"adaptive_r", false}}));
}

// --- Determinism and budgets ---

TEST(PioDeterminism, SameSeedSameBitsOnOneAndTwoThreads) {
  for (const char* solver : {"pio", "qpio", "aoqpio"}) {
    SCOPED_TRACE(solver);
    const Result one = run(Job(solver).on("rastrigin").seeded(3).threaded(1));
    const Result two = run(Job(solver).on("rastrigin").seeded(3).threaded(2));
    expect_identical(one, two);
    EXPECT_NE(run(Job(solver).on("rastrigin").seeded(4)).best_cost, one.best_cost);
  }
}

TEST(PioBudget, EvaluationBudgetStopsTheRun) {
  for (const char* solver : {"pio", "qpio", "aoqpio"}) {
    const Result result = run(Job(solver).limited(evaluations(1000)));
    EXPECT_EQ(result.evaluations, 1000) << solver;
    EXPECT_EQ(result.stop_reason, StopReason::evaluations) << solver;
    EXPECT_EQ(result.iterations, 6) << solver;  // 150 + 5·150 = 900, the sixth is cut at 1000
  }
}

TEST(PioBudget, IterationBudgetStopsBetweenIterations) {
  const Result result = run(Job("aoqpio").limited(iterations(7)));
  EXPECT_EQ(result.iterations, 7);
  EXPECT_EQ(result.evaluations, 150 + 7 * 150);
  EXPECT_EQ(result.stop_reason, StopReason::iterations);
  // Into the landmark phase: 150 + 150·150 + 120 + 96.
  EXPECT_EQ(run(Job("aoqpio").limited(iterations(152))).evaluations, 22866);
}

TEST(PioBudget, TargetAndTimeStopTheRun) {
  const Result reached = run(Job("aoqpio").limited(target(1.0)));
  EXPECT_EQ(reached.stop_reason, StopReason::target);
  EXPECT_LE(reached.best_cost, 1.0);
  EXPECT_LT(reached.iterations, 200);
  const Result timed = run(Job("aoqpio").limited(seconds(0.0)));
  EXPECT_EQ(timed.stop_reason, StopReason::seconds);
  EXPECT_EQ(timed.iterations, 0);
}

// --- The pipeline start ---

TEST(PioStart, AGivenStartJoinsThePopulation) {
  for (const char* solver : {"pio", "qpio", "aoqpio"}) {
    // The optimum of the sphere as the start: nothing can beat it, and the run must keep it.
    const Result result = run(Job(solver).limited(iterations(3)).from(Vector::Zero(30)));
    EXPECT_EQ(result.best_cost, 0.0) << solver;
    EXPECT_EQ(result.evaluations, 150 + 1 + 3 * 150) << solver;
  }
}

TEST(PioStart, AStartOfTheWrongDimensionIsRefused) {
  try {
    run(Job("aoqpio").from(Vector::Zero(29)));
    FAIL() << "accepted a 29-entry start for a 30-D problem";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find("has dimension 30"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace columba
