// `mpirun -n 2 columba bench` gives the same runs as one process (apart from times and order).

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

namespace columba::test {
namespace {

TEST(BenchMpi, TwoRanksGiveTheSingleProcessResults) {
  TempDir dir("bench_mpi");
  const auto campaign = (source_dir() / "campaigns" / "smoke.json").string();
  const auto single =
      run_command(cli() + " bench " + campaign + " --threads 1 --out " + (dir / "one").string());
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const auto mpi =
      run_command(std::string(COLUMBA_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 2 " +
                  cli() + " bench " + campaign + " --threads 1 --out " + (dir / "two").string());
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  EXPECT_NE(mpi.out.find("2 processes"), std::string::npos) << mpi.out;
  const auto one = records_without_times(dir / "one" / "results.jsonl");
  const auto two = records_without_times(dir / "two" / "results.jsonl");
  EXPECT_EQ(one.size(), 12u);
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace columba::test
