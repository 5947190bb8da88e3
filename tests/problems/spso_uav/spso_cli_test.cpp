// `columba evaluate --problem spso_uav --x FILE` prints the report of one path.

#include <gtest/gtest.h>

#include <string>

#include "test_support.hpp"

namespace columba::spso::test {
namespace {

// Node 1 east of the start, node 2 north of it: clear of every threat on the flat world.
constexpr const char* kPath = "800 800\n100 700\n150 150\n";

TEST(SpsoCli, EvaluatePrintsTheReport) {
  const columba::test::TempDir dir("spso_cli");
  columba::test::write_file(dir / "x.txt", kPath);
  const auto result = columba::test::run_command(
      columba::test::cli() + " evaluate --problem spso_uav --problem-opt nodes=2 " +
      "--problem-opt heights=octave_imread --x " + (dir / "x.txt").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // Flat world: J1 = 600 + 600 + 100 (east, north, north), one right-angle turn
  // at node 1, a straight line through node 2, J3 = 0.
  for (const char* field : {"\"length_cost\": 1300.0", "\"threat_cost\": 0.0",
                            "\"altitude_cost\": 0.0", "\"feasible\": true", "\"path\""}) {
    EXPECT_NE(result.out.find(field), std::string::npos) << field << " in\n" << result.out;
  }
}

TEST(SpsoCli, AMissingTerrainIsAUsageError) {
  const columba::test::TempDir dir("spso_cli_missing");
  columba::test::write_file(dir / "x.txt", kPath);
  const auto result = columba::test::run_command(
      columba::test::cli() + " evaluate --problem spso_uav --problem-opt nodes=2 " +
      "--problem-opt terrain=" + (dir / "gone.tif").string() + " --x " + (dir / "x.txt").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("gone.tif"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace columba::spso::test
