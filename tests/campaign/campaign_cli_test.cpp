// `columba bench`, `table` and `plot` end to end, on fast PSO campaigns over benchmark problems.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "test_support.hpp"

extern char** environ;

namespace columba::test {
namespace {

std::string campaign(int runs, int iterations) {
  return R"({"name": "cli", "runs": )" + std::to_string(runs) + R"(, "seed": 11,
    "problems": [{"label": "sphere5", "problem": "sphere", "options": {"dim": 5}},
                 {"label": "rastrigin", "problem": "rastrigin", "options": {"dim": 30}}],
    "pipelines": [{"label": "PSO", "solver": "pso", "options": {"population": 40, "iterations": )" +
         std::to_string(iterations) + R"(}},
                  {"label": "PSO-small", "solver": "pso", "options": {"population": 10, "iterations": 30}}]})";
}

std::vector<nlohmann::json> lines_of(const std::filesystem::path& file) {
  std::vector<nlohmann::json> records;
  std::istringstream text(read_file(file));
  for (std::string line; std::getline(text, line);) records.push_back(nlohmann::json::parse(line));
  return records;
}

// identity -> best cost; fails on a duplicated run.
std::map<std::string, double> costs_by_run(const std::vector<nlohmann::json>& records) {
  std::map<std::string, double> costs;
  for (const auto& r : records) {
    const auto id = r["problem_label"].get<std::string>() + "/" +
                    r["pipeline_label"].get<std::string>() + "/" +
                    std::to_string(r["run"].get<int>());
    EXPECT_TRUE(costs.emplace(id, r["best_cost"].get<double>()).second) << "duplicated run " << id;
  }
  return costs;
}

CommandResult bench(const std::filesystem::path& campaign_file, const std::filesystem::path& out,
                    const std::string& extra = "") {
  return run_command(cli() + " bench " + campaign_file.string() + " --out " + out.string() +
                     " --threads 1 " + extra);
}

TEST(BenchCli, WritesEveryRunOnceAndSkipsThemOnRerun) {
  TempDir dir("bench_rerun");
  write_file(dir / "c.json", campaign(3, 20));
  const auto first = bench(dir / "c.json", dir / "out");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  // Runs go side by side, so the last to finish may be any of them.
  EXPECT_NE(first.err.find("[12/12] "), std::string::npos) << first.err;
  const auto records = lines_of(dir / "out" / "results.jsonl");
  ASSERT_EQ(records.size(), 12u);
  EXPECT_EQ(records[0]["campaign"]["name"], "cli");
  EXPECT_TRUE(records[0].contains("trace"));
  EXPECT_EQ(costs_by_run(records).size(), 12u);
  const auto again = bench(dir / "c.json", dir / "out");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("(0 new"), std::string::npos) << again.out;
  EXPECT_EQ(lines_of(dir / "out" / "results.jsonl").size(), 12u);
  // Raising "runs" adds the new runs only.
  write_file(dir / "c.json", campaign(4, 20));
  const auto more = bench(dir / "c.json", dir / "out");
  ASSERT_EQ(more.exit_code, 0) << more.err;
  EXPECT_NE(more.out.find("(4 new"), std::string::npos) << more.out;
  EXPECT_EQ(costs_by_run(lines_of(dir / "out" / "results.jsonl")).size(), 16u);
}

TEST(BenchCli, ChangedCampaignIsRefusedNamingTheChange) {
  TempDir dir("bench_changed");
  write_file(dir / "c.json", campaign(1, 20));
  ASSERT_EQ(bench(dir / "c.json", dir / "out").exit_code, 0);
  write_file(dir / "c.json", campaign(1, 25));
  const auto refused = bench(dir / "c.json", dir / "out");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("pipelines[0].options.iterations: 20 \u2192 25"), std::string::npos)
      << refused.err;
  const auto fresh = bench(dir / "c.json", dir / "out", "--fresh");
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  EXPECT_EQ(lines_of(dir / "out" / "results.jsonl").size(), 4u);
}

TEST(BenchCli, TornLastLineIsDroppedAndTheRunRedone) {
  TempDir dir("bench_torn");
  write_file(dir / "c.json", campaign(2, 20));
  ASSERT_EQ(bench(dir / "c.json", dir / "out").exit_code, 0);
  const auto file = dir / "out" / "results.jsonl";
  const auto complete = costs_by_run(lines_of(file));
  std::string text = read_file(file);
  text.resize(text.size() - 40);  // the last record loses its end and its newline
  write_file(file, text);
  const auto repaired = bench(dir / "c.json", dir / "out");
  ASSERT_EQ(repaired.exit_code, 0) << repaired.err;
  EXPECT_NE(repaired.err.find("line 8 has no newline"), std::string::npos) << repaired.err;
  EXPECT_NE(repaired.out.find("(1 new"), std::string::npos) << repaired.out;
  EXPECT_EQ(costs_by_run(lines_of(file)), complete);  // the same seed gives the same run
}

pid_t spawn_bench(const std::filesystem::path& campaign_file, const std::filesystem::path& out,
                  const std::string& jobs) {
  std::vector<std::string> words{cli(),   "bench",      campaign_file.string(),
                                 "--out", out.string(), "--threads",
                                 "1",     "--jobs",     jobs};
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// One run at a time and two side by side (one writer thread taking the workers' records).
class BenchKill : public ::testing::TestWithParam<std::string> {};

TEST_P(BenchKill, ResumesAfterSigkillWithoutLosingOrDuplicatingRuns) {
  TempDir dir("bench_kill_" + GetParam());
  write_file(dir / "c.json", campaign(6, 2500));
  const auto file = dir / "out" / "results.jsonl";
  const pid_t pid = spawn_bench(dir / "c.json", dir / "out", GetParam());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto finished_runs = [&] {
    const std::string text = read_file(file);
    return std::count(text.begin(), text.end(), '\n');
  };
  while (std::chrono::steady_clock::now() < deadline && finished_runs() < 3)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign finished before it could be killed";
  const auto resumed = bench(dir / "c.json", dir / "out");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto costs = costs_by_run(lines_of(file));
  EXPECT_EQ(costs.size(), 24u);
  // Identical to an uninterrupted campaign.
  ASSERT_EQ(bench(dir / "c.json", dir / "whole").exit_code, 0);
  EXPECT_EQ(costs, costs_by_run(lines_of(dir / "whole" / "results.jsonl")));
}

INSTANTIATE_TEST_SUITE_P(Jobs, BenchKill, ::testing::Values("1", "2"));

// `columba table --format csv` without its time column.
std::string table_without_times(const std::filesystem::path& results) {
  const auto table =
      run_command(cli() + " table " + results.string() + " --reference PSO --format csv");
  EXPECT_EQ(table.exit_code, 0) << table.err;
  std::istringstream lines(table.out);
  std::string header;
  std::getline(lines, header);
  std::vector<bool> keep;
  std::string out;
  auto filtered = [&](const std::string& line, bool is_header) {
    std::istringstream cells(line);
    std::string cell, kept;
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i) {
      if (is_header) keep.push_back(cell.find("time") == std::string::npos);
      if (i < keep.size() && keep[i]) kept += cell + ",";
    }
    return kept + "\n";
  };
  out += filtered(header, true);
  for (std::string line; std::getline(lines, line);) out += filtered(line, false);
  return out;
}

TEST(BenchCli, RunsSideBySideGiveTheRecordsAndTableOfOneCore) {
  TempDir dir("bench_jobs");
  write_file(dir / "c.json", campaign(4, 40));
  const auto one = run_command(cli() + " bench " + (dir / "c.json").string() + " --out " +
                               (dir / "one").string() + " --jobs 1 --threads 1");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_NE(one.out.find("1 process x 1 job x 1 thread)"), std::string::npos) << one.out;
  for (const std::string jobs : {"2", "3"}) {
    SCOPED_TRACE("jobs " + jobs);
    const auto out = dir / ("jobs" + jobs);
    const auto many = run_command(cli() + " bench " + (dir / "c.json").string() + " --out " +
                                  out.string() + " --jobs " + jobs);
    ASSERT_EQ(many.exit_code, 0) << many.err;
    EXPECT_NE(many.out.find("x " + jobs + " jobs"), std::string::npos) << many.out;
    EXPECT_EQ(records_without_times(dir / "one" / "results.jsonl"),
              records_without_times(out / "results.jsonl"));
    EXPECT_EQ(table_without_times(dir / "one" / "results.jsonl"),
              table_without_times(out / "results.jsonl"));
  }
}

TEST(BenchCli, ThreadAndJobCountsBeyondTheLimitAreUsageErrors) {
  TempDir dir("bench_limits");
  write_file(dir / "c.json", campaign(1, 5));
  for (const std::string option : {"--jobs", "--threads"}) {
    const auto refused = run_command(cli() + " bench " + (dir / "c.json").string() + " --out " +
                                     (dir / "out").string() + " " + option + " 100000");
    EXPECT_EQ(refused.exit_code, 2) << refused.err;
    EXPECT_NE(refused.err.find(option), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("256"), std::string::npos) << refused.err;
  }
}

TEST(TableCli, FormatsAndReference) {
  TempDir dir("table_cli");
  write_file(dir / "c.json", campaign(3, 20));
  ASSERT_EQ(bench(dir / "c.json", dir / "out").exit_code, 0);
  const auto results = (dir / "out" / "results.jsonl").string();
  const auto md = run_command(cli() + " table " + results + " --reference PSO --format md");
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_NE(md.out.find("| problem | pipeline | runs |"), std::string::npos) << md.out;
  EXPECT_NE(md.out.find("| rastrigin | PSO-small | 3 |"), std::string::npos) << md.out;
  const auto csv = run_command(cli() + " table " + results + " --format csv --layout paper");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
            "pipeline,path length sphere5,path length rastrigin,cost sphere5,cost rastrigin,"
            "time (ms) sphere5,time (ms) rastrigin");
  const auto bad = run_command(cli() + " table " + results + " --reference AOQPIO");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("known: PSO, PSO-small"), std::string::npos) << bad.err;
  const auto picked = run_command(cli() + " table " + results +
                                  " --format csv --columns 'pipeline,p (Holm),mean cost'");
  ASSERT_EQ(picked.exit_code, 0) << picked.err;
  EXPECT_EQ(picked.out.substr(0, picked.out.find('\n')), "pipeline,p (Holm),mean cost");
  const auto unknown = run_command(cli() + " table " + results + " --columns 'pipeline,speed'");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("no column 'speed'; columns: problem, pipeline, runs"),
            std::string::npos)
      << unknown.err;
}

// "time_cost": every record carries cost_seconds, and the table its share outside the cost.
TEST(TableCli, ATimedCampaignShowsTheShareOfTimeOutsideTheCost) {
  TempDir dir("table_time_cost");
  auto timed = nlohmann::json::parse(campaign(2, 10));
  timed["time_cost"] = true;
  write_file(dir / "c.json", timed.dump());
  ASSERT_EQ(bench(dir / "c.json", dir / "out").exit_code, 0);
  for (const auto& record : lines_of(dir / "out" / "results.jsonl")) {
    ASSERT_TRUE(record.contains("cost_seconds")) << record.dump();
    EXPECT_LE(record["cost_seconds"].get<double>(), record["seconds"].get<double>());
  }
  const auto csv =
      run_command(cli() + " table " + (dir / "out" / "results.jsonl").string() + " --format csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(csv.out.find("mean time (ms),outside cost,std cost"), std::string::npos) << csv.out;
  write_file(dir / "plain.json", campaign(2, 10));
  ASSERT_EQ(bench(dir / "plain.json", dir / "plain").exit_code, 0);
  const auto plain = run_command(cli() + " table " + (dir / "plain" / "results.jsonl").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out.find("outside cost"), std::string::npos) << plain.out;
}

void expect_figure(const std::filesystem::path& stem) {
  for (const char* extension : {".png", ".svg"}) {
    const auto file = stem.string() + extension;
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    EXPECT_GT(std::filesystem::file_size(file), 1000u) << file;
  }
  EXPECT_EQ(read_file(stem.string() + ".png").substr(1, 3), "PNG");
  EXPECT_NE(read_file(stem.string() + ".svg").find("<svg"), std::string::npos);
}

TEST(PlotCli, ConvergenceFiguresForEveryProblem) {
  TempDir dir("plot_convergence");
  write_file(dir / "c.json", campaign(2, 20));
  ASSERT_EQ(bench(dir / "c.json", dir / "out").exit_code, 0);
  const auto plot = run_command(cli() + " plot " + (dir / "out" / "results.jsonl").string());
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  expect_figure(dir / "out" / "figures" / "convergence_sphere5");
  expect_figure(dir / "out" / "figures" / "convergence_rastrigin");
  EXPECT_TRUE(
      std::filesystem::exists(dir / "out" / "figures" / "gnuplot" / "convergence_sphere5.gp"));
  EXPECT_FALSE(
      std::filesystem::exists(dir / "out" / "figures" / "topview_sphere5.png"));  // no path
}

// Records of a path problem with a world in its reports, as uav_path writes them.
std::string path_records() {
  std::string text;
  for (int run = 0; run < 2; ++run) {
    nlohmann::json trace = nlohmann::json::array();
    for (int it = 1; it <= 20; ++it)
      trace.push_back({{"iteration", it},
                       {"evaluations", 10 * it},
                       {"best_cost", 100.0 / it + run},
                       {"phase", it <= 15 ? "map-compass" : "landmark"}});
    const nlohmann::json report = {
        {"start", {18, 20, 2}},
        {"goal", {90, 105, 2}},
        {"waypoints", {{40, 30, 6 + run}, {60, 70, 7}, {80, 95, 5}}},
        {"path_length", 120.0},
        {"world",
         {{"terrain_grid",
           {{"x", {0, 60, 120}}, {"y", {0, 60, 120}}, {"z", {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}}}}},
          {"threats", {{{"x", 56}, {"y", 60}, {"radius", 10}}}}}}};
    for (const char* pipeline : {"AOQPIO", "PSO"})
      text += nlohmann::json{{"problem_label", "map1"},
                             {"pipeline_label", pipeline},
                             {"run", run},
                             {"problem", "uav_path"},
                             {"best_cost", 10.0 + run},
                             {"seconds", 0.1},
                             {"evaluations", 200},
                             {"trace", trace},
                             {"report", report}}
                  .dump() +
              "\n";
  }
  return text;
}

TEST(PlotCli, PathFiguresOverTheReportedWorld) {
  TempDir dir("plot_paths");
  write_file(dir / "results.jsonl", path_records());
  const auto plot = run_command(cli() + " plot " + (dir / "results.jsonl").string() + " --out " +
                                (dir / "figures").string());
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  for (const char* figure : {"convergence_map1", "topview_map1", "view3d_map1", "altitude_map1"})
    expect_figure(dir / "figures" / figure);
  // The terrain is the reported grid, interpolated: z = (x + y) / 60 on this one, held at its
  // edges outside [0, 120].
  std::istringstream terrain(read_file(dir / "figures" / "gnuplot" / "topview_map1_terrain.dat"));
  std::size_t heights = 0;
  for (std::string line; std::getline(terrain, line);) {
    if (line.empty() || line[0] == '#') continue;
    double x = 0, y = 0, z = 0;
    std::istringstream(line) >> x >> y >> z;
    EXPECT_NEAR(z, (std::clamp(x, 0.0, 120.0) + std::clamp(y, 0.0, 120.0)) / 60, 1e-9) << line;
    ++heights;
  }
  EXPECT_EQ(heights, 161u * 161u);
  // The landmark phase is marked where it starts.
  EXPECT_NE(
      read_file(dir / "figures" / "gnuplot" / "convergence_map1.gp").find("set arrow from 16,"),
      std::string::npos);
  const auto bad =
      run_command(cli() + " plot " + (dir / "results.jsonl").string() + " --world map9=x.json");
  EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace
}  // namespace columba::test
