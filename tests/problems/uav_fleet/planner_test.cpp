// fleet:priority on two vehicles whose straight lines cross at the same time (so separation
// binds): a feasible fleet, separated and arriving together; the same bits on 1 and 2 threads.

#include <gtest/gtest.h>

#include <filesystem>

#include "columba/error.hpp"
#include "columba/registry.hpp"
#include "columba/run.hpp"
#include "fleet_test_util.hpp"
#include "test_support.hpp"

namespace columba::fleet {
namespace {

// A coarser lattice than the default, for a test's time.
constexpr const char* kAlone =
    R"([{"solver": "lattice", "options": {"levels": 2}}, {"solver": "nlopt:LD_SLSQP"}])";

std::shared_ptr<Problem> crossing_problem(const std::string& file_name) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / file_name;
  columba::test::write_file(file, test::crossing_fleet().dump());
  return columba::test::bundled_registry().make_problem("uav_fleet", {{"scenario", file.string()}});
}

Result plan(const Problem& problem, ThreadPool* pool) {
  const auto solver =
      columba::test::bundled_registry().make_solver("fleet:priority", {{"alone", kAlone}});
  RunSettings settings;
  settings.seed = 11;
  settings.pool = pool;
  settings.budget.evaluations = 200000;
  return run_solver(problem, *solver, {}, settings);
}

TEST(PriorityPlanner, SeparatesCrossingVehiclesArrivingTogether) {
  const auto problem = crossing_problem("columba_fleet_planner.json");
  const auto alone = columba::test::bundled_registry().make_solver(
      "fleet:priority", {{"alone", kAlone}, {"against", ""}, {"polish", ""}});
  RunSettings settings;
  settings.seed = 11;
  const Result unseparated = run_solver(*problem, *alone, {}, settings);
  EXPECT_LT(problem->report(unseparated.best_x)["min_separation"].get<double>(), 2)
      << "the scenario should make the vehicles meet when each is planned alone";

  const Result one = plan(*problem, nullptr);
  const nlohmann::json report = problem->report(one.best_x);
  EXPECT_TRUE(report["feasible"].get<bool>()) << report.dump();
  EXPECT_GE(report["min_separation"].get<double>(), 2);
  EXPECT_LE(report["arrival_spread"].get<double>(), 5);
  EXPECT_LE(one.evaluations, 200000);
  EXPECT_EQ(one.iterations, 3);

  ThreadPool two(2);
  const Result parallel = plan(*problem, &two);
  EXPECT_EQ(parallel.best_x, one.best_x);
  EXPECT_EQ(parallel.best_cost, one.best_cost);
}

// Screening at reach 0 hands the later steps only the pairs already closer than d at their start:
// every other pair is seen only when an answer violates it. The fleet is still separated, and the
// same on 1 and 2 threads.
TEST(PriorityPlanner, ScreenedPairsStillSeparateTheFleet) {
  const auto problem = crossing_problem("columba_fleet_planner_screened.json");
  const auto solver = columba::test::bundled_registry().make_solver(
      "fleet:priority", {{"alone", kAlone}, {"pair_screen", 0.0}});
  RunSettings settings;
  settings.seed = 11;
  settings.budget.evaluations = 200000;
  const Result one = run_solver(*problem, *solver, {}, settings);
  const nlohmann::json report = problem->report(one.best_x);
  EXPECT_TRUE(report["feasible"].get<bool>()) << report.dump();
  EXPECT_GE(report["min_separation"].get<double>(), 2);
  ThreadPool two(2);
  settings.pool = &two;
  const Result parallel = run_solver(*problem, *solver, {}, settings);
  EXPECT_EQ(parallel.best_x, one.best_x);
}

// The polish of each vehicle against all the others (the scope beyond 500 variables) separates
// the fleet too, and costs no more than the fleet before it (the priority steps alone).
TEST(PriorityPlanner, APolishPerVehicleSeparatesTheFleet) {
  const auto problem = crossing_problem("columba_fleet_planner_per_vehicle.json");
  RunSettings settings;
  settings.seed = 11;
  settings.budget.evaluations = 200000;
  const auto unpolished = columba::test::bundled_registry().make_solver(
      "fleet:priority", {{"alone", kAlone}, {"polish", ""}});
  const auto per_vehicle = columba::test::bundled_registry().make_solver(
      "fleet:priority", {{"alone", kAlone}, {"polish_scope", "vehicle"}});
  const Result before = run_solver(*problem, *unpolished, {}, settings);
  const Result after = run_solver(*problem, *per_vehicle, {}, settings);
  const nlohmann::json report = problem->report(after.best_x);
  EXPECT_TRUE(report["feasible"].get<bool>()) << report.dump();
  EXPECT_LE(after.best_cost, before.best_cost);
}

TEST(PriorityPlanner, RefusesAnotherProblem) {
  const auto problem = columba::test::bundled_registry().make_problem("uav_path");
  const auto solver = columba::test::bundled_registry().make_solver("fleet:priority");
  RunSettings settings;
  EXPECT_THROW(
      {
        try {
          run_solver(*problem, *solver, {}, settings);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("plans the problem 'uav_fleet'"), std::string::npos)
              << e.what();
          throw;
        }
      },
      Error);
}

}  // namespace
}  // namespace columba::fleet
