// `columba plot` for fleets: the closest pair of vehicles over time (plot/separation.hpp) against
// a brute-force computation of its own, and against the fleet problem's min_separation at the
// times of docs/spec.md §5.3; the fleet's figures written for a campaign and for a run record.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "fleet_problem.hpp"
#include "plot/separation.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

using cli::FleetVehicle;
using Point = std::array<double, 3>;

// Brute force, by another route than the code's: each vertex's time of passage t_j = L_j / v,
// the segment found by scanning those times, the point interpolated in time; every pair checked
// against the landing times computed as the last passage time.
struct TimedPath {
  std::vector<double> times;
  std::vector<Point> vertices;
};

TimedPath timed(const FleetVehicle& v) {
  TimedPath path{{0.0}, v.path};
  for (std::size_t j = 1; j < v.path.size(); ++j) {
    double squared = 0;
    for (int c = 0; c < 3; ++c)
      squared += (v.path[j][c] - v.path[j - 1][c]) * (v.path[j][c] - v.path[j - 1][c]);
    path.times.push_back(path.times.back() + std::sqrt(squared) / v.speed);
  }
  return path;
}

// In the air until its landing time, give or take the rounding by which S/v and the sum of the
// segments' times differ (the curve's last time is a landing).
std::optional<Point> in_the_air(const TimedPath& path, double t) {
  if (t > path.times.back() * (1 + 1e-12)) return std::nullopt;
  std::size_t j = 1;
  while (j + 1 < path.times.size() && path.times[j] < t) ++j;
  const double span = path.times[j] - path.times[j - 1];
  const double f = span > 0 ? std::clamp((t - path.times[j - 1]) / span, 0.0, 1.0) : 1.0;
  Point p;
  for (int c = 0; c < 3; ++c)
    p[c] = path.vertices[j - 1][c] + f * (path.vertices[j][c] - path.vertices[j - 1][c]);
  return p;
}

double brute_force_closest(const std::vector<TimedPath>& paths, double t) {
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      const auto a = in_the_air(paths[i], t), b = in_the_air(paths[j], t);
      if (!a || !b) continue;
      closest =
          std::min(closest, std::hypot((*a)[0] - (*b)[0], (*a)[1] - (*b)[1], (*a)[2] - (*b)[2]));
    }
  return closest;
}

std::vector<FleetVehicle> random_fleet(std::mt19937_64& engine, int vehicles, int waypoints) {
  std::uniform_real_distribution<double> xy(0, 100), z(0, 10), speed(0.03, 0.08);
  std::vector<FleetVehicle> fleet;
  for (int k = 0; k < vehicles; ++k) {
    FleetVehicle v{"v" + std::to_string(k), speed(engine), {}};
    for (int j = 0; j < waypoints + 2; ++j) v.path.push_back({xy(engine), xy(engine), z(engine)});
    fleet.push_back(std::move(v));
  }
  return fleet;
}

TEST(FleetSeparation, TheClosestPairOverTimeIsTheBruteForceOne) {
  std::mt19937_64 engine(7);
  for (int trial = 0; trial < 20; ++trial) {
    const auto fleet = random_fleet(engine, 2 + trial % 4, 1 + trial % 6);
    std::vector<TimedPath> paths;
    std::vector<double> landings;
    for (const auto& v : fleet) {
      paths.push_back(timed(v));
      landings.push_back(paths.back().times.back());
    }
    std::sort(landings.begin(), landings.end());
    const cli::SeparationCurve curve = cli::separation_over_time(fleet, 500);
    ASSERT_EQ(curve.time.size(), 501u);
    EXPECT_EQ(curve.time.front(), 0);
    // The curve ends when the second-last vehicle lands: the last time two share the air.
    EXPECT_NEAR(curve.time.back(), landings[landings.size() - 2], 1e-9 * landings.back());
    for (std::size_t n = 0; n < curve.time.size(); ++n) {
      EXPECT_NEAR(curve.time[n], curve.time.back() * n / 500, 1e-9 * curve.time.back());
      EXPECT_NEAR(curve.distance[n], brute_force_closest(paths, curve.time[n]), 1e-9)
          << "trial " << trial << ", t = " << curve.time[n];
    }
  }
  EXPECT_TRUE(cli::separation_over_time(random_fleet(engine, 1, 3), 10).time.empty());
}

// The fleet problem's min_separation is the closest distance at the §5.3 samples t_m = (m/M)·T_a
// of every pair: the curve's kinematics, from the report alone, give the same.
TEST(FleetSeparation, AtTheProblemsSampleTimesItIsTheReportsMinSeparation) {
  const auto file = source_dir() / "examples/fleet/crossing.json";
  const auto model = std::make_shared<const fleet::FleetModel>(
      fleet::build_fleet_model(fleet::load_fleet_scenario_file(file), std::nullopt, 40));
  const fleet::FleetProblem problem(model, fleet::Selection{}, Vector());
  std::mt19937_64 engine(3);
  for (int trial = 0; trial < 5; ++trial) {
    Vector x = problem.bounds().lower;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] += std::uniform_real_distribution<double>(0.3, 0.7)(engine) *
              (problem.bounds().upper[i] - problem.bounds().lower[i]);
    const nlohmann::json report = problem.report(x);
    std::vector<FleetVehicle> fleet;
    for (const auto& v : report["vehicles"]) {
      FleetVehicle vehicle{v["name"].get<std::string>(), v["speed"].get<double>(), {}};
      vehicle.path.push_back(v["start"].get<Point>());
      for (const auto& p : v["waypoints"]) vehicle.path.push_back(p.get<Point>());
      vehicle.path.push_back(v["goal"].get<Point>());
      EXPECT_NEAR(cli::arrival_time(vehicle), v["arrival_time"].get<double>(),
                  1e-9 * v["arrival_time"].get<double>());
      fleet.push_back(std::move(vehicle));
    }
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < fleet.size(); ++i)
      for (std::size_t j = i + 1; j < fleet.size(); ++j) {
        const double first = std::min(cli::arrival_time(fleet[i]), cli::arrival_time(fleet[j]));
        for (int m = 1; m <= model->time_samples; ++m) {
          const double t = first * m / model->time_samples;
          const Point a = cli::position_at(fleet[i], t), b = cli::position_at(fleet[j], t);
          closest = std::min(closest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
        }
      }
    EXPECT_NEAR(closest, report["min_separation"].get<double>(), 1e-9) << "trial " << trial;
    EXPECT_EQ(report["separation"].get<double>(), 1.0);  // the scenario's d
  }
}

void expect_figure(const std::filesystem::path& stem) {
  for (const char* extension : {".png", ".svg"}) {
    const auto file = stem.string() + extension;
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    EXPECT_GT(std::filesystem::file_size(file), 1000u) << file;
  }
}

std::string fleet_campaign() {
  return R"({"name": "fleet-plot", "runs": 2, "seed": 5,
    "problems": [{"label": "cross3", "problem": "uav_fleet",
                  "options": {"scenario": ")" +
         (source_dir() / "examples/fleet/crossing.json").string() + R"("}}],
    "pipelines": [{"label": "PSO", "solver": "pso", "options": {"population": 20}},
                  {"label": "PSO-small", "solver": "pso", "options": {"population": 8}}],
    "budget": {"evaluations": 400}})";
}

TEST(PlotCli, AFleetCampaignGetsEveryVehiclesPathAndTheSeparationOverTime) {
  TempDir dir("plot_fleet");
  write_file(dir / "c.json", fleet_campaign());
  const auto bench = run_command(cli() + " bench " + (dir / "c.json").string() + " --out " +
                                 (dir / "out").string() + " --threads 1");
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const auto plot = run_command(cli() + " plot " + (dir / "out").string());
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  const auto figures = dir / "out" / "figures";
  expect_figure(figures / "convergence_cross3");
  expect_figure(figures / "separation_cross3");
  for (const char* pipeline : {"PSO", "PSO-small"})
    for (const char* kind : {"topview_", "view3d_", "altitude_"})
      expect_figure(figures / (std::string(kind) + "cross3__" + pipeline));
  // Each vehicle its own colour and legend entry; d drawn as a line.
  const std::string top = read_file(figures / "gnuplot" / "topview_cross3__PSO.gp");
  for (const char* vehicle : {"'alpha (", "'bravo (", "'charlie ("})
    EXPECT_NE(top.find(vehicle), std::string::npos) << vehicle;
  EXPECT_NE(read_file(figures / "gnuplot" / "separation_cross3.gp").find("separation d = 1 km"),
            std::string::npos);

  // A run's record (run --json) is plotted as a campaign of one run.
  const auto record = dir / "run.json";
  const auto run = run_command(cli() + " run --problem uav_fleet --problem-opt scenario=" +
                               (source_dir() / "examples/fleet/crossing.json").string() +
                               " --solver pso --budget-evals 300 --threads 1 --seed 2 --json " +
                               record.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto one =
      run_command(cli() + " plot " + record.string() + " --out " + (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  expect_figure(dir / "one" / "separation_uav_fleet");
  expect_figure(dir / "one" / "topview_uav_fleet__pso");
}

}  // namespace
}  // namespace columba::test
