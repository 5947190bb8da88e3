// The OMPL planners: the planner table against OMPL's own parameters, the arc-length resampling,
// and the plugin through the registry: every planner plans on uav_path map1 within a short time
// budget, the same seed gives the same bits inside one process (under an evaluation budget),
// budgets are honoured, OMPL prints nothing, a 2-D workspace plans too, FMT plans on the raster
// scenario that crashed OMPL's own FMT, BIT* then SLSQP on spso_uav (no decomposition) gives a
// feasible path, and a problem without a path form (or without a decomposed cost, for
// objective=segments) is refused before the run.

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "columba/error.hpp"
#include "columba/path.hpp"
#include "columba/pipeline.hpp"
#include "columba/run.hpp"
#include "planners.hpp"
#include "resample.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

using ompl::planners;
using ompl::resample;

// --- The planner table ---

TEST(OmplPlanners, DeclareOmplsOwnParametersWithOmplsDefaults) {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);  // BIT*'s obsolete getters warn
  auto space = std::make_shared<::ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<::ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker([](const ::ompl::base::State*) { return true; });
  si->setup();
  const std::set<std::string> obsolete = {"delay_rewiring_to_first_solution",
                                          "use_strict_queue_ordering"};
  for (const auto& planner : planners()) {
    std::map<std::string, std::string> own;
    planner.allocate(si)->params().getParams(own);
    std::set<std::string> declared;
    for (const auto& p : planner.parameters) {
      declared.insert(p.name);
      ASSERT_TRUE(own.count(p.name)) << planner.name << " has no parameter " << p.name;
      EXPECT_DOUBLE_EQ(std::stod(own[p.name]), p.default_value) << planner.name << "." << p.name;
    }
    for (const auto& [name, value] : own)
      EXPECT_TRUE(declared.count(name) || obsolete.count(name))
          << planner.name << "'s " << name << " (= " << value << ") is not an option";
  }
}

TEST(OmplPlanners, OfferAtLeastTheIssuesPlannersWithTheirDocumentation) {
  for (const std::string name : {"RRTstar", "InformedRRTstar", "BITstar", "ABITstar", "AITstar",
                                 "PRMstar", "FMT", "LBTRRT"}) {
    const ComponentInfo& component = bundled_registry().find(ComponentKind::solver, "ompl:" + name);
    EXPECT_NE(component.summary.find("https://ompl.kavrakilab.org/"), std::string::npos)
        << component.summary;
  }
}

// --- Resampling ---

TEST(OmplResample, PlacesWWaypointsEvenlyByArcLengthBetweenStartAndGoal) {
  // An L: 3 along x, then 1 along y; length 4, so 3 waypoints sit at arc lengths 1, 2, 3.
  const std::vector<Vector> polyline = {Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 0),
                                        Eigen::Vector2d(3, 1)};
  const std::vector<Vector> points = resample(polyline, 3);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_TRUE(points[0].isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(points[1].isApprox(Eigen::Vector2d(2, 0)));
  EXPECT_TRUE(points[2].isApprox(Eigen::Vector2d(3, 0)));
  // Many vertices to few waypoints and back, a repeated vertex, and a path of length zero.
  std::vector<Vector> dense;
  for (int i = 0; i <= 100; ++i) dense.push_back(Eigen::Vector3d(0.1 * i, 0, 1));
  dense.insert(dense.begin() + 50, dense[50]);
  const std::vector<Vector> four = resample(dense, 4);
  ASSERT_EQ(four.size(), 4u);
  for (int j = 0; j < 4; ++j)
    EXPECT_NEAR(four[static_cast<std::size_t>(j)][0], 2.0 * (j + 1), 1e-12);
  EXPECT_EQ(resample({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)}, 30).size(), 30u);
  for (const Vector& p : resample({Eigen::Vector2d(2, 2), Eigen::Vector2d(2, 2)}, 3))
    EXPECT_EQ(p, Eigen::Vector2d(2, 2));
}

// --- The plugin on uav_path ---

std::shared_ptr<Problem> uav(const std::string& map) {
  return bundled_registry().make_problem("uav_path", {{"map", map}});
}

Result plan(const Problem& problem, const std::string& planner, Budget budget,
            std::uint64_t seed = 1, nlohmann::json options = nlohmann::json::object()) {
  auto solver = bundled_registry().make_solver("ompl:" + planner, options);
  RunSettings settings;
  settings.seed = seed;
  settings.budget = budget;
  return run_solver(problem, *solver, {}, settings);
}

Budget seconds(double s) {
  Budget budget;
  budget.seconds = s;
  return budget;
}
Budget evaluations(std::int64_t n) {
  Budget budget;
  budget.evaluations = n;
  return budget;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& planner : planners()) names.push_back(planner.name);
  return names;
}

TEST(OmplPlugin, EveryPlannerReturnsAScoredInBoundsPathOnMap1In0_3Seconds) {
  const auto problem = uav("map1");
  const PathForm& form = *problem->path_form();
  int feasible = 0;
  for (const std::string& name : planner_names()) {
    const Result result = plan(*problem, name, seconds(0.3 * kWallTimeScale));
    ASSERT_EQ(result.best_x.size(), problem->dimension()) << name;
    EXPECT_TRUE(problem->bounds().contains(result.best_x)) << name;
    EXPECT_TRUE(std::isfinite(result.best_cost)) << name;
    EXPECT_EQ(result.best_cost, problem->evaluate(result.best_x)) << name;
    EXPECT_EQ(form.decision_to_waypoints(result.best_x).size(),
              static_cast<std::size_t>(form.waypoint_count()));
    ASSERT_EQ(result.trace.size(), 1u) << name;
    EXPECT_EQ(result.trace[0].phase, "exact solution") << name;
    const bool ok = problem->report(result.best_x)["feasible"].get<bool>();
    feasible += ok ? 1 : 0;
    std::cout << "  ompl:" << name << ": J/J_best "
              << result.best_cost / *problem->best_known_cost() << (ok ? "" : ", infeasible")
              << ", " << result.evaluations << " evaluations\n";
  }
  // Exact solutions whose resampled chords cut a corner by a few metres may break the clearance;
  // most planners' paths are feasible as they are.
  EXPECT_GE(feasible, static_cast<int>(planner_names().size()) / 2);
}

// PRM* is the exception, by OMPL's design (session.hpp, planners.hpp): its roadmap alternates
// growing and expanding on a wall-clock schedule and a helper thread picks the solution up when
// it looks; its runs are still isolated, so they do not disturb the others' seeds.
TEST(OmplPlugin, TheSameSeedGivesTheSameBitsInOneProcessAndAnotherSeedAnotherPath) {
  const auto problem = uav("map1");
  for (const std::string& name : planner_names()) {
    if (name == "PRMstar") continue;
    // FMT plans once, on its batch of samples, and needs the budget to march over all of it.
    const Budget budget = evaluations(name == "FMT" ? 8000 : 1000);
    const Result first = plan(*problem, name, budget, 7);
    (void)plan(*problem, "PRMstar", evaluations(300), 7);  // another planner in between
    const Result other = plan(*problem, name, budget, 8);
    const Result again = plan(*problem, name, budget, 7);
    EXPECT_EQ(first.trace.at(0).phase, "exact solution") << name;
    EXPECT_EQ(first.best_x, again.best_x) << name;
    EXPECT_EQ(first.evaluations, again.evaluations) << name;
    EXPECT_NE(first.best_x, other.best_x) << name;
  }
}

TEST(OmplPlugin, HonoursEvaluationAndTimeBudgets) {
  const auto problem = uav("map1");
  for (const std::string name : {"RRTstar", "BITstar", "PRMstar"}) {
    const Result counted = plan(*problem, name, evaluations(800));
    EXPECT_LE(counted.evaluations, 800) << name;
    EXPECT_GE(counted.evaluations, 790) << name << ": the planner should spend what it has";
    EXPECT_EQ(counted.stop_reason, StopReason::evaluations) << name;
    EXPECT_EQ(counted.best_x.size(), problem->dimension()) << name;

    const Result timed = plan(*problem, name, seconds(0.2));
    EXPECT_LT(timed.seconds, 0.2 + 0.1) << name;
    EXPECT_EQ(timed.stop_reason, StopReason::seconds) << name;
  }
  Budget none;
  const Result default_time = plan(*problem, "RRTstar", none, 1, {{"default_seconds", 0.15}});
  EXPECT_GE(default_time.seconds, 0.15);
  EXPECT_LT(default_time.seconds, 0.15 + 0.1);
}

TEST(OmplPlugin, OmplPrintsNothing) {
  const auto problem = uav("map1");
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  (void)plan(*problem, "BITstar", evaluations(300));
  (void)plan(*problem, "RRTstar", evaluations(300), 2);  // setSeed() again would complain
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

// --- A 2-D toy: a corridor with a disc in the middle ---

constexpr int kDiscWaypoints = 9;

class Disc final : public PathForm {
 public:
  explicit Disc(bool decomposes) : decomposes_(decomposes) {}
  int waypoint_count() const override { return kDiscWaypoints; }
  Vector start() const override { return Eigen::Vector2d(0, 0); }
  Vector goal() const override { return Eigen::Vector2d(10, 0); }
  const Bounds& workspace() const override { return box_; }
  bool valid(ConstVectorRef p, double* clearance) const override {
    const double margin = (p - Eigen::Vector2d(5, 0)).norm() - 2.0;
    if (clearance != nullptr) *clearance = margin;
    return box_.contains(p) && margin >= 0;
  }
  std::vector<Vector> decision_to_waypoints(ConstVectorRef x) const override {
    std::vector<Vector> points;
    for (int i = 0; i < kDiscWaypoints; ++i)
      points.push_back(Eigen::Vector2d(x[i], x[kDiscWaypoints + i]));
    return points;
  }
  Vector waypoints_to_decision(const std::vector<Vector>& w) const override {
    Vector x(2 * kDiscWaypoints);
    for (int i = 0; i < kDiscWaypoints; ++i) {
      x[i] = w[static_cast<std::size_t>(i)][0];
      x[kDiscWaypoints + i] = w[static_cast<std::size_t>(i)][1];
    }
    return x;
  }
  bool decomposes() const override { return decomposes_; }
  double vertex_cost(ConstVectorRef p) const override {
    return 100.0 * std::max(0.0, 2.0 - (p - Eigen::Vector2d(5, 0)).norm());
  }
  double segment_cost(ConstVectorRef a, ConstVectorRef b) const override {
    return (b - a).norm() + vertex_cost((a + b) / 2);
  }

 private:
  bool decomposes_;
  Bounds box_{Eigen::Vector2d(0, -5), Eigen::Vector2d(10, 5)};
};

class DiscProblem final : public Problem {
 public:
  explicit DiscProblem(bool decomposes) : form_(decomposes) {
    const int w = kDiscWaypoints;
    bounds_.lower << Vector::Zero(w), Vector::Constant(w, -5);
    bounds_.upper << Vector::Constant(w, 10), Vector::Constant(w, 5);
  }
  std::string name() const override { return "disc"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    std::vector<Vector> path = {form_.start()};
    for (const Vector& p : form_.decision_to_waypoints(x)) path.push_back(p);
    path.push_back(form_.goal());
    double cost = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      cost += form_.vertex_cost(path[i]);
      if (i > 0) cost += form_.segment_cost(path[i - 1], path[i]);
    }
    return cost;
  }
  const PathForm* path_form() const override { return &form_; }

 private:
  Disc form_;
  Bounds bounds_{Vector(2 * kDiscWaypoints), Vector(2 * kDiscWaypoints)};
};

TEST(OmplPlugin, PlansAroundTheDiscInA2DWorkspace) {
  const DiscProblem problem(true);
  const PathForm& form = *problem.path_form();
  const double straight = problem.evaluate(
      form.waypoints_to_decision(resample({form.start(), form.goal()}, kDiscWaypoints)));
  for (const std::string name : {"RRTstar", "BITstar", "FMT"}) {
    const Result result = plan(problem, name, seconds(0.3 * kWallTimeScale));
    ASSERT_EQ(result.trace.size(), 1u);
    EXPECT_EQ(result.trace[0].phase, "exact solution") << name;
    // Around the disc: longer than the line (10); the resampled chords may graze the disc
    // (optimal paths touch it), but nothing like crossing it.
    EXPECT_GT(result.best_cost, 10.0) << name;
    EXPECT_LT(result.best_cost, 0.1 * straight) << name;
    const std::vector<Vector> waypoints = form.decision_to_waypoints(result.best_x);
    EXPECT_EQ(waypoints.size(), static_cast<std::size_t>(kDiscWaypoints));
  }
}

// The raster scenario crashed OMPL's own FMT in ~FMT (a double free, metric_fmt.hpp): uav_path's
// motion cost there makes a state nearer to a lower neighbour than to itself. Seeds 1, 2 and 5
// crashed under this budget; the plugin's FMT finds its neighbours by distance and plans.
TEST(OmplPlugin, FmtPlansOnTheRasterScenarioWhoseCostIsNotAMetric) {
  const auto problem = bundled_registry().make_problem(
      "uav_path", {{"scenario", (source_dir() / "campaigns/scenarios/christmas.json").string()}});
  for (const std::uint64_t seed : {1, 2, 3, 5}) {
    const Result result = plan(*problem, "FMT", evaluations(3000), seed);
    ASSERT_EQ(result.trace.size(), 1u) << seed;
    EXPECT_EQ(result.trace[0].phase, "exact solution") << seed;
    EXPECT_TRUE(std::isfinite(result.best_cost)) << seed;
    EXPECT_EQ(result.best_cost, problem->evaluate(result.best_x)) << seed;
  }
}

// spso_uav's cost does not decompose (its turn-angle term spans two segments): the planner
// minimises the path length, the problem scores the path, and SLSQP (central differences on the
// benchmark's cost) polishes it. The planner's budget is evaluations, so the run is the same on a
// loaded machine.
TEST(OmplPlugin, BitStarThenSlsqpFindsAFeasiblePathOnSpsoInBothEncodings) {
  const auto solvers = bundled_registry().names(ComponentKind::solver);
  if (std::find(solvers.begin(), solvers.end(), "nlopt:LD_SLSQP") == solvers.end())
    GTEST_SKIP() << "the nlopt plugin is not built";
  PipelineSpec spec = parse_pipeline("ompl:BITstar -> nlopt:LD_SLSQP");
  spec.stages[0].budget.evaluations = 1000;
  spec.stages[1].budget.evaluations = 20000;  // SLSQP may not converge on this discontinuous cost
  for (const std::string encoding : {"cartesian", "spherical"}) {
    const auto problem = bundled_registry().make_problem("spso_uav", {{"encoding", encoding}});
    RunSettings settings;
    settings.seed = 3;
    const PipelineResult run = run_pipeline(bundled_registry(), *problem, spec, settings);
    ASSERT_EQ(run.stages.size(), 2u);
    EXPECT_TRUE(std::isfinite(run.stages[0].cost_out)) << encoding << ": BIT*'s path is feasible";
    EXPECT_LT(run.stages[1].cost_out, run.stages[0].cost_out) << encoding;
    EXPECT_TRUE(std::isfinite(run.result.best_cost)) << encoding;
    EXPECT_EQ(run.result.best_cost, problem->evaluate(run.result.best_x)) << encoding;
    EXPECT_TRUE(problem->report(run.result.best_x)["feasible"].get<bool>()) << encoding;
  }
}

void expect_refusal(const Problem& problem, const std::string& planner, nlohmann::json options,
                    const std::string& words) {
  try {
    (void)plan(problem, planner, evaluations(100), 1, std::move(options));
    FAIL() << "expected a usage error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ompl:" + planner), std::string::npos) << e.what();
  }
}

TEST(OmplPlugin, IsRefusedOnAProblemWithoutAPathFormBeforeTheRun) {
  const auto sphere = bundled_registry().make_problem("sphere", nlohmann::json::object());
  for (const std::string& name : planner_names())
    expect_refusal(*sphere, name, nlohmann::json::object(), "path form");
  const DiscProblem whole(false);
  expect_refusal(whole, "BITstar", {{"objective", "segments"}}, "decomposes");
  const auto spso = bundled_registry().make_problem("spso_uav", nlohmann::json::object());
  expect_refusal(*spso, "BITstar", {{"objective", "segments"}}, "decomposes");
  EXPECT_EQ(plan(whole, "BITstar", evaluations(500)).best_x.size(), 2 * kDiscWaypoints)
      << "objective=auto plans on the path length";
}

}  // namespace
}  // namespace columba::test
