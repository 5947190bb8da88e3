// `columba table --format ompl`: a campaign of OMPL planners on two maps, written as OMPL
// benchmark logs and read back by OMPL's own ompl_benchmark_statistics into SQLite, where every
// run, planner and experiment must be found; and the usage error when a campaign holds several
// problems and none is chosen.

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace columba::test {
namespace {

constexpr const char* kCampaign = R"({
  "name": "ompl-log", "runs": 2, "seed": 11,
  "problems": [{"label": "map1", "problem": "uav_path", "options": {"map": "map1"}},
               {"label": "map2", "problem": "uav_path", "options": {"map": "map2"}}],
  "pipelines": [{"label": "BITstar", "solver": "ompl:BITstar"},
                {"label": "FMT", "solver": "ompl:FMT", "options": {"num_samples": 300}}],
  "budget": {"seconds": 0.05}
})";

std::string sqlite(const std::filesystem::path& db, const std::string& query) {
  const CommandResult r = run_command("python3 -c \"import sqlite3; print(sqlite3.connect('" +
                                      db.string() + "').execute('" + query + "').fetchall())\"");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

TEST(OmplLog, OmplBenchmarkStatisticsBuildsItsDatabaseFromACampaign) {
  if (run_command("command -v ompl_benchmark_statistics").exit_code != 0)
    GTEST_SKIP() << "ompl_benchmark_statistics (Debian's ompl-demos) is not installed, so OMPL's "
                    "reader cannot be run on our log";
  const TempDir dir("ompl_log");
  write_file(dir / "campaign.json", kCampaign);
  const std::string results = (dir / "out" / "results.jsonl").string();
  const CommandResult bench = run_command(cli() + " bench " + (dir / "campaign.json").string() +
                                          " --out " + (dir / "out").string() + " --threads 1");
  ASSERT_EQ(bench.exit_code, 0) << bench.err;

  const CommandResult ambiguous = run_command(cli() + " table " + results + " --format ompl");
  EXPECT_EQ(ambiguous.exit_code, 2);
  EXPECT_NE(ambiguous.err.find("--problem (map1, map2)"), std::string::npos) << ambiguous.err;

  for (const std::string map : {"map1", "map2"}) {
    const CommandResult log =
        run_command(cli() + " table " + results + " --format ompl --problem " + map + " > " +
                    (dir / (map + ".log")).string());
    ASSERT_EQ(log.exit_code, 0) << log.err;
  }
  const std::filesystem::path db = dir / "benchmark.db";
  const CommandResult stats =
      run_command("ompl_benchmark_statistics -d " + db.string() + " " +
                  (dir / "map1.log").string() + " " + (dir / "map2.log").string());
  ASSERT_EQ(stats.exit_code, 0) << stats.out << stats.err;

  EXPECT_EQ(sqlite(db, "SELECT name, runcount, timelimit FROM experiments ORDER BY id"),
            "[('map1', 2, 0.05), ('map2', 2, 0.05)]\n");
  EXPECT_EQ(sqlite(db, "SELECT DISTINCT name FROM plannerConfigs ORDER BY name"),
            "[('BITstar',), ('FMT',)]\n");
  EXPECT_EQ(sqlite(db, "SELECT COUNT(*), SUM(time > 0), SUM(best_cost > 0) FROM runs"),
            "[(8, 8, 8)]\n");
  // The views Planner Arena reads, built from the solved and time columns.
  EXPECT_NE(sqlite(db, "SELECT COUNT(*) FROM bestPlannerConfigs"), "[(0,)]\n");
  EXPECT_EQ(sqlite(db, "SELECT description FROM enums WHERE name = \\\"status\\\" AND value = 4"),
            "[('seconds',)]\n");
}

}  // namespace
}  // namespace columba::test
