#pragma once
// Runs of one campaign in one process: each problem is made once and shared by its runs (problems
// are pure and thread-safe), and every record is labelled with the campaign, the problem and
// pipeline labels and the run index. run() may be called from several threads at once, each with
// its own thread pool (see parallel_runs.hpp): a run's result depends on its key alone.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/campaign/spec.hpp"
#include "columba/observer.hpp"
#include "columba/problem.hpp"
#include "columba/registry.hpp"
#include "columba/thread_pool.hpp"

namespace columba::campaign {

class CampaignRunner {
 public:
  CampaignRunner(const Campaign& campaign, const Registry& registry);

  const Campaign& campaign() const { return campaign_; }

  // The record of one run, evaluated on `pool` (null: on the calling thread): make_run_record's
  // keys plus problem_label, pipeline_label, run and campaign {name, hash}. The observer (may be
  // null) sees every iteration.
  nlohmann::json run(const RunKey& key, ThreadPool* pool, Observer* observer) const;

 private:
  const Campaign& campaign_;
  const Registry& registry_;
  std::vector<std::shared_ptr<Problem>> problems_;
};

// The identity of a run, "problem label / pipeline label / run", from a record or a key. A record
// without the labels is a usage error naming `where`.
std::string run_identity(const nlohmann::json& record, const std::string& where);
std::string run_identity(const Campaign& campaign, const RunKey& key);

}  // namespace columba::campaign
