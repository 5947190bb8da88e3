// The schedule rule of a campaign process (schedule.hpp): runs fill the cores first, threads go to
// a run only when there are fewer runs than cores, and what the user gives is kept.

#include "columba/campaign/schedule.hpp"

#include <gtest/gtest.h>

namespace columba::campaign {
namespace {

void expect_schedule(const Schedule& s, int jobs, int threads) {
  EXPECT_EQ(s.jobs, jobs);
  EXPECT_EQ(s.threads, threads);
}

TEST(Schedule, ManySmallRunsGetOneCoreEach) {
  expect_schedule(plan_schedule(2, 600, 0, 0), 2, 1);
  expect_schedule(plan_schedule(16, 600, 0, 0), 16, 1);
  expect_schedule(plan_schedule(1, 600, 0, 0), 1, 1);
}

TEST(Schedule, FewLargeRunsShareTheCoresAsThreads) {
  expect_schedule(plan_schedule(2, 1, 0, 0), 1, 2);
  expect_schedule(plan_schedule(16, 3, 0, 0), 3, 5);  // 16 / 3 rounded down
  expect_schedule(plan_schedule(8, 0, 0, 0), 1, 8);   // nothing to do: one job, never zero
}

TEST(Schedule, GivenJobsTakeTheCoresLeftAsThreads) {
  expect_schedule(plan_schedule(8, 600, 2, 0), 2, 4);
  expect_schedule(plan_schedule(2, 600, 4, 0), 4, 1);  // oversubscribed on request: at least 1
}

TEST(Schedule, GivenThreadsTakeTheCoresLeftAsJobs) {
  expect_schedule(plan_schedule(8, 600, 0, 2), 4, 2);
  expect_schedule(plan_schedule(8, 3, 0, 1), 3, 1);  // no more jobs than runs
  expect_schedule(plan_schedule(2, 600, 0, 4), 1, 4);
}

TEST(Schedule, BothGivenAreKept) { expect_schedule(plan_schedule(2, 600, 3, 5), 3, 5); }

TEST(Schedule, NoCoresCountAsOne) { expect_schedule(plan_schedule(0, 5, 0, 0), 1, 1); }

}  // namespace
}  // namespace columba::campaign
