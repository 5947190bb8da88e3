#include "columba/campaign/schedule.hpp"

#include <algorithm>

namespace columba::campaign {

Schedule plan_schedule(int cores, std::size_t runs, int jobs, int threads) {
  cores = std::max(cores, 1);
  const int run_count = static_cast<int>(
      std::min<std::size_t>(std::max<std::size_t>(runs, 1), static_cast<std::size_t>(cores)));
  Schedule schedule;
  if (jobs > 0 && threads > 0) {
    schedule = {jobs, threads};
  } else if (jobs > 0) {
    schedule = {jobs, std::max(1, cores / jobs)};
  } else if (threads > 0) {
    schedule = {std::max(1, std::min(run_count, cores / threads)), threads};
  } else {
    schedule = {run_count, std::max(1, cores / run_count)};
  }
  return schedule;
}

}  // namespace columba::campaign
