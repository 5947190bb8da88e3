// The page of `columba view` in a real browser: pages made from a run, a small campaign and a
// raster scenario are opened in headless Chromium with software GL (page_probe.mjs, over the
// DevTools protocol), which reports the page's testing hook and the pixels of its 3-D scene.
// Names and descriptions holding markup stay text; a malformed results line is a usage error.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_test_support.hpp"
#include "view/page.hpp"

namespace columba::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

bool chromium_installed() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

#define SKIP_WITHOUT_CHROMIUM()                                                            \
  if (!chromium_installed())                                                               \
  GTEST_SKIP() << "chromium is not installed (./make.sh installs Debian's chromium); the " \
                  "page is not opened in a browser"

// What page_probe.mjs found in the page; `arguments` as the probe takes them after the file.
nlohmann::json probe(const std::filesystem::path& page, const std::string& arguments = "") {
  const CommandResult r = run_command(
      std::string(COLUMBA_NODE) + " --no-warnings --experimental-websocket " +
      shell_quoted(COLUMBA_PAGE_PROBE) + " " + shell_quoted(page.string()) + " " + arguments);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto last_line = lines_of(r.out).empty() ? std::string("{}") : lines_of(r.out).back();
  return nlohmann::json::parse(last_line);
}

void expect_hook(const nlohmann::json& found, int paths, int threats) {
  ASSERT_TRUE(found.value("ready", false)) << found.dump();
  EXPECT_EQ(found["dataset"].value("paths", ""), std::to_string(paths)) << found.dump();
  EXPECT_EQ(found["dataset"].value("threats", ""), std::to_string(threats)) << found.dump();
}

// The scene is not blank and not one flat colour: terrain in many shades, and the first
// pipeline's path in its own colour.
void expect_terrain_and_path(const nlohmann::json& found) {
  ASSERT_TRUE(found.contains("pixels")) << found.dump();
  const auto& pixels = found["pixels"];
  EXPECT_LT(pixels["background_share"].get<double>(), 0.9) << pixels.dump();
  EXPECT_GT(pixels["distinct_colours"].get<int>(), 500) << pixels.dump();
  const std::string colour = found["colours"][0];
  EXPECT_GT(pixels["near"][colour].get<int>(), 100) << pixels.dump();
}

std::string run_on_uav(const std::string& problem_options, const std::filesystem::path& page) {
  const CommandResult r = columba("run --problem uav_path " + problem_options +
                                  " --solver pso --solver-opt population=30 --budget-iters 15 "
                                  "--view-out " +
                                  shell_quoted(page.string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

TEST(ViewerPage, RunPageDrawsTerrainThreatsAndPath) {
  SKIP_WITHOUT_CHROMIUM();
  TempDir dir("viewer_run");
  run_on_uav("", dir / "run.html");
  const auto found =
      probe(dir / "run.html", "--screenshot " + shell_quoted((dir / "run.png").string()));
  expect_hook(found, 1, 3);
  expect_terrain_and_path(found);
  EXPECT_EQ(found["dataset"].value("vehicles", ""), "0") << found.dump();  // no fleet
  EXPECT_FALSE(found["dataset"].contains("markers")) << found.dump();
}

// Two pipelines x two runs: a best path per pipeline, every run's path on request, a table row
// per pipeline.
TEST(ViewerPage, CampaignPageDrawsBestPathsAndEveryRun) {
  SKIP_WITHOUT_CHROMIUM();
  TempDir dir("viewer_campaign");
  write_file(dir / "campaign.json", R"({
    "name": "viewer", "runs": 2, "seed": 3,
    "problems": [{"label": "map1", "problem": "uav_path", "options": {"map": "map1"}}],
    "pipelines": [
      {"label": "PSO", "solver": "pso", "options": {"population": 20, "iterations": 10}},
      {"label": "PSO-wide", "solver": "pso", "options": {"population": 30, "iterations": 10}}]})");
  const auto bench = columba("bench " + shell_quoted((dir / "campaign.json").string()) + " --out " +
                             shell_quoted((dir / "results").string()));
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const auto view = columba("view " + shell_quoted((dir / "results").string()) + " --out " +
                            shell_quoted((dir / "campaign.html").string()));
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const auto found = probe(dir / "campaign.html", "--fragment all-runs");
  expect_hook(found, 2 + 4, 3);
  EXPECT_EQ(found.value("table_rows", 0), 2) << found.dump();
  EXPECT_EQ(found.value("title", ""), "Campaign viewer — Columba");
}

TEST(ViewerPage, RasterScenarioPageDrawsItsTerrain) {
  SKIP_WITHOUT_CHROMIUM();
  TempDir dir("viewer_raster");
  const auto scenario = source_dir() / "campaigns/scenarios/christmas.json";
  run_on_uav("--problem-opt scenario=" + shell_quoted(scenario.string()), dir / "raster.html");
  const auto found =
      probe(dir / "raster.html", "--screenshot " + shell_quoted((dir / "raster.png").string()));
  expect_hook(found, 1, 6);
  expect_terrain_and_path(found);
  EXPECT_THAT(found.value("subtitle", ""), HasSubstr("christmas"));
}

// A scenario whose name and description hold markup: the page shows them as text and runs
// neither (each payload would mark <body> with data-pwned).
TEST(ViewerPage, MarkupInNamesIsShownAsTextNeverRun) {
  SKIP_WITHOUT_CHROMIUM();
  TempDir dir("viewer_markup");
  auto scenario =
      nlohmann::json::parse(read_file(source_dir() / "problems/uav_path/maps/map1.json"));
  const std::string name = "</script><script>document.body.dataset.pwned='script'</script>";
  const std::string description = "<img src=x onerror=\"document.body.dataset.pwned='img'\">";
  scenario["name"] = name;
  scenario["description"] = description;
  write_file(dir / "scenario.json", scenario.dump());
  run_on_uav("--problem-opt scenario=" + shell_quoted((dir / "scenario.json").string()),
             dir / "markup.html");
  const std::string page = read_file(dir / "markup.html");
  EXPECT_THAT(page, Not(HasSubstr("<img src=x")));
  EXPECT_THAT(page, Not(HasSubstr("</script><script>document")));
  const auto found = probe(dir / "markup.html");
  expect_hook(found, 1, 3);
  EXPECT_FALSE(found["dataset"].contains("pwned")) << found.dump();
  EXPECT_THAT(found.value("subtitle", ""), HasSubstr(name));
  EXPECT_THAT(found.value("subtitle", ""), HasSubstr(description));
}

// Where a vehicle is at time t, computed here from its report (docs/spec.md §5.2): it leaves
// its start at t = 0 and flies start, waypoints, goal at its speed along the 3-D arc length, and
// stays at its goal once it has landed.
std::array<double, 3> vehicle_at(const nlohmann::json& vehicle, double t) {
  std::vector<std::array<double, 3>> path;
  path.push_back(vehicle["start"].get<std::array<double, 3>>());
  for (const auto& w : vehicle["waypoints"]) path.push_back(w.get<std::array<double, 3>>());
  path.push_back(vehicle["goal"].get<std::array<double, 3>>());
  double to_fly = vehicle["speed"].get<double>() * t;
  for (std::size_t e = 0; e + 1 < path.size(); ++e) {
    const auto &a = path[e], &b = path[e + 1];
    const double length = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    if (to_fly <= length && length > 0) {
      const double f = to_fly / length;
      return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
    }
    to_fly -= length;
  }
  return path.back();
}

// The least distance at time t between two vehicles both in the air (t up to their arrival).
double least_separation(const nlohmann::json& vehicles, double t) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vehicles.size(); ++i)
    for (std::size_t j = i + 1; j < vehicles.size(); ++j) {
      if (t > vehicles[i]["arrival_time"].get<double>() ||
          t > vehicles[j]["arrival_time"].get<double>())
        continue;
      const auto p = vehicle_at(vehicles[i], t), q = vehicle_at(vehicles[j], t);
      least = std::min(least, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
    }
  return least;
}

std::string fleet_run(const std::filesystem::path& record, const std::filesystem::path& page) {
  const auto scenario = source_dir() / "examples/fleet/crossing.json";
  const CommandResult r =
      columba("run --problem uav_fleet --problem-opt scenario=" + shell_quoted(scenario.string()) +
              " --solver pso --solver-opt population=20 --budget-iters 10 --seed 4 --json " +
              shell_quoted(record.string()) + " --view-out " + shell_quoted(page.string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

// The three vehicles of examples/fleet/crossing.json, each drawn in its colour (the first in the
// palette's first, which the probe counts), and the time slider moving every marker to where
// the vehicle is at that time, with the least separation between those in the air.
TEST(ViewerPage, FleetPageFliesEveryVehicleAlongItsPath) {
  SKIP_WITHOUT_CHROMIUM();
  TempDir dir("viewer_fleet");
  fleet_run(dir / "fleet.json", dir / "fleet.html");
  const auto report = nlohmann::json::parse(read_file(dir / "fleet.json"))["report"];
  const auto& vehicles = report["vehicles"];
  ASSERT_EQ(vehicles.size(), 3u);
  double first = std::numeric_limits<double>::infinity(), last = 0;
  for (const auto& v : vehicles) {
    first = std::min(first, v["arrival_time"].get<double>());
    last = std::max(last, v["arrival_time"].get<double>());
  }
  // Before any landing, near the first, and after it (the last's arrival is the slider's end).
  const std::vector<double> times = {0, 0.31 * first, 0.87 * first, (first + last) / 2,
                                     0.999 * last};
  std::string list;
  for (const double t : times) list += (list.empty() ? "" : ",") + std::to_string(t);
  const auto found = probe(dir / "fleet.html", "--times " + list + " --screenshot " +
                                                   shell_quoted((dir / "fleet.png").string()));
  expect_hook(found, 0, 3);
  EXPECT_EQ(found["dataset"].value("vehicles", ""), "3") << found.dump();
  expect_terrain_and_path(found);
  ASSERT_EQ(found["times"].size(), times.size()) << found.dump();
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto& at = found["times"][k];
    SCOPED_TRACE("t = " + std::to_string(times[k]));
    EXPECT_NEAR(at["time"].get<double>(), times[k], 1e-9 * last);
    ASSERT_EQ(at["markers"].size(), vehicles.size());
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      const auto expected = vehicle_at(vehicles[i], times[k]);
      for (int c = 0; c < 3; ++c)  // the page's numbers have six significant digits
        EXPECT_NEAR(at["markers"][i][c].get<double>(), expected[c], 2e-3) << "vehicle " << i;
    }
    const double least = least_separation(vehicles, times[k]);
    if (std::isinf(least))
      EXPECT_TRUE(at["min_separation"].is_null()) << at.dump();
    else
      EXPECT_NEAR(at["min_separation"].get<double>(), least, 5e-3) << at.dump();
  }
  EXPECT_FALSE(found["times"][0]["min_separation"].is_null());
}

// A campaign over two fleets: each problem shows the vehicles of its own best run.
TEST(ViewerPage, FleetCampaignPageShowsEachProblemsFleet) {
  SKIP_WITHOUT_CHROMIUM();
  TempDir dir("viewer_fleet_campaign");
  const auto scenario = [](const std::string& file) {
    return nlohmann::json((source_dir() / file).string()).dump();
  };
  write_file(dir / "campaign.json",
             R"({"name": "fleets", "runs": 2, "seed": 5,
    "problems": [
      {"label": "cross2", "problem": "uav_fleet", "options": {"scenario": )" +
                 scenario("campaigns/scenarios/fleet-cross2.json") + R"(}},
      {"label": "cross3", "problem": "uav_fleet", "options": {"scenario": )" +
                 scenario("examples/fleet/crossing.json") + R"(}}],
    "pipelines": [
      {"label": "PSO", "solver": "pso", "options": {"population": 20, "iterations": 8}}]})");
  const auto bench = columba("bench " + shell_quoted((dir / "campaign.json").string()) + " --out " +
                             shell_quoted((dir / "results").string()));
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const auto view = columba("view " + shell_quoted((dir / "results").string()) + " --out " +
                            shell_quoted((dir / "fleets.html").string()));
  ASSERT_EQ(view.exit_code, 0) << view.err;
  EXPECT_EQ(probe(dir / "fleets.html")["dataset"].value("vehicles", ""), "2");
  const auto second = probe(dir / "fleets.html", "--fragment problem=1");
  EXPECT_EQ(second["dataset"].value("vehicles", ""), "3") << second.dump();
  EXPECT_THAT(second.value("subtitle", ""), HasSubstr("cross3"));
}

TEST(ViewerPage, ScriptElementTextEscapesMarkup) {
  const std::string text = cli::json_for_script_element({{"name", "</script><b>&"}});
  EXPECT_THAT(text, Not(HasSubstr("<")));
  EXPECT_THAT(text, Not(HasSubstr(">")));
  EXPECT_EQ(nlohmann::json::parse(text)["name"], "</script><b>&");
}

TEST(ViewerCommand, MalformedResultsLineIsAUsageErrorNamingFileAndLine) {
  TempDir dir("viewer_malformed");
  const auto record = dir / "run.json";
  ASSERT_EQ(columba("run --problem uav_path --solver pso --budget-iters 2 --json " +
                    shell_quoted(record.string()))
                .exit_code,
            0);
  auto line = nlohmann::json::parse(read_file(record));
  line["problem_label"] = "map1";
  line["pipeline_label"] = "PSO";
  line["run"] = 0;
  auto second = line;
  second["run"] = 1;
  const auto results = dir / "results.jsonl";
  write_file(results, line.dump() + "\n{\"best_cost\": 1,\n" + second.dump() + "\n");
  const auto r = columba("view " + shell_quoted(results.string()) + " --out " +
                         shell_quoted((dir / "page.html").string()));
  expect_usage_error(r, {results.string() + ":2"});
  EXPECT_FALSE(std::filesystem::exists(dir / "page.html"));
}

TEST(ViewerCommand, JsonThatIsNoRunRecordIsAUsageError) {
  TempDir dir("viewer_not_a_record");
  write_file(dir / "other.json", R"({"x": [1, 2]})");
  const auto r = columba("view " + shell_quoted((dir / "other.json").string()) + " --out " +
                         shell_quoted((dir / "page.html").string()));
  expect_usage_error(r, {"other.json", "not a run record"});
}

}  // namespace
}  // namespace columba::test
