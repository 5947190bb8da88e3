// `columba bench CAMPAIGN.json`: every run of a campaign, appended to DIR/results.jsonl, resumable,
// optionally spread over the ranks of an MPI job.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <set>

#include "cli_support.hpp"
#include "columba/campaign/cluster.hpp"
#include "columba/campaign/diff.hpp"
#include "columba/campaign/folder_lock.hpp"
#include "columba/campaign/parallel_runs.hpp"
#include "columba/campaign/progress.hpp"
#include "columba/campaign/results.hpp"
#include "columba/campaign/runner.hpp"
#include "columba/campaign/schedule.hpp"
#include "columba/campaign/spec.hpp"
#include "columba/error.hpp"
#include "columba/thread_pool.hpp"
#include "commands.hpp"

namespace columba::cli {

using campaign::Campaign;
using campaign::campaign_from_json;
using campaign::CampaignProgress;
using campaign::CampaignRunner;
using campaign::check_against_registry;
using campaign::check_resumable;
using campaign::Cluster;
using campaign::drop_torn_line;
using campaign::FolderLock;
using campaign::format_duration;
using campaign::ParallelRuns;
using campaign::plan_schedule;
using campaign::ResultsScan;
using campaign::ResultsWriter;
using campaign::run_identity;
using campaign::RunKey;
using campaign::scan_results;
using campaign::Schedule;

namespace {

namespace fs = std::filesystem;

struct BenchArguments {
  std::string campaign_file;
  std::string out;
  int jobs = 0;     // runs at once per process; 0: automatic (schedule.hpp)
  int threads = 0;  // evaluation threads per run; 0: automatic
  bool fresh = false;

  fs::path directory(const Campaign& campaign) const {
    return out.empty() ? fs::path("results-" + campaign.name) : fs::path(out);
  }
};

// Rank 0: checks DIR against the campaign, stores the campaign, and returns the indices (into
// campaign.all_runs()) of the runs not yet in results.jsonl.
std::vector<long long> prepare_directory(const Campaign& campaign, const fs::path& dir,
                                         bool fresh) {
  const fs::path stored = dir / "campaign.json", results = dir / "results.jsonl";
  fs::create_directories(dir);
  if (fresh) {
    fs::remove(results);
    fs::remove(stored);
  }
  if (fs::exists(stored))
    check_resumable(read_json(stored), campaign.source, dir.string());
  else if (fs::exists(results))
    throw usage_error("'" + results.string() +
                      "' exists without the campaign.json beside it, so "
                      "it cannot be resumed safely; use --fresh or another --out");
  write_text(stored, campaign.source.dump(2) + "\n");

  const ResultsScan scan = scan_results(results);
  drop_torn_line(results, scan);
  const auto keys = campaign.all_runs();
  std::set<std::string> wanted, done;
  for (const auto& key : keys) wanted.insert(run_identity(campaign, key));
  for (std::size_t i = 0; i < scan.records.size(); ++i) {
    const auto where = results.string() + ":" + std::to_string(i + 1);
    const auto identity = run_identity(scan.records[i], where);
    if (!wanted.count(identity))
      throw usage_error(where + ": run '" + identity + "' is not part of campaign '" +
                        campaign.name + "'");
    done.insert(identity);
  }
  std::vector<long long> pending;
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (!done.count(run_identity(campaign, keys[i]))) pending.push_back(static_cast<long long>(i));
  return pending;
}

double cost_of(const nlohmann::json& record) {
  const auto& cost = record["best_cost"];
  return cost.is_number() ? cost.get<double>() : std::numeric_limits<double>::infinity();
}

// This process's runs: every cluster.size()-th pending run, from its rank on.
std::vector<RunKey> share_of(const Campaign& campaign, const Cluster& cluster,
                             const std::vector<long long>& pending) {
  const auto keys = campaign.all_runs();
  std::vector<RunKey> mine;
  for (std::size_t i = static_cast<std::size_t>(cluster.rank()); i < pending.size();
       i += static_cast<std::size_t>(cluster.size()))
    mine.push_back(keys[static_cast<std::size_t>(pending[i])]);
  return mine;
}

// How often the writer looks for records from other ranks while its own runs go.
constexpr std::chrono::milliseconds kPollInterval{50};

// Hands each of this process's records to `sink` on this thread as its run finishes, calling
// `idle` between them.
void drain(ParallelRuns& runs, const std::function<void(const nlohmann::json&)>& sink,
           const std::function<void()>& idle) {
  while (!runs.done()) {
    if (const auto record = runs.next(kPollInterval)) sink(*record);
    idle();
  }
}

// Rank 0 (or the one process): its own runs and the records the other ranks send, all written by
// this thread, the one writer of results.jsonl.
void run_as_root(const CampaignRunner& runner, Cluster& cluster, const fs::path& dir,
                 const std::vector<long long>& pending, const Schedule& schedule) {
  const Campaign& campaign = runner.campaign();
  const std::size_t total = campaign.all_runs().size();
  ResultsWriter writer(dir / "results.jsonl");
  CampaignProgress progress(std::cerr, ::isatty(2) != 0, total, total - pending.size());
  std::size_t written = 0;
  auto write = [&](const nlohmann::json& record) {
    writer.append(record);
    progress.finished(run_identity(record, "record"), cost_of(record),
                      record["seconds"].get<double>());
    ++written;
  };
  auto write_remote = [&](const std::string& text) { write(nlohmann::json::parse(text)); };
  {
    ParallelRuns runs(runner, share_of(campaign, cluster, pending), schedule, &progress);
    drain(runs, write, [&] { cluster.poll(write_remote); });
  }
  cluster.receive(pending.size() - written, write_remote);
  progress.close();
}

void run_as_worker(const CampaignRunner& runner, Cluster& cluster,
                   const std::vector<long long>& pending, const Schedule& schedule) {
  ParallelRuns runs(runner, share_of(runner.campaign(), cluster, pending), schedule, nullptr);
  drain(
      runs, [&](const nlohmann::json& record) { cluster.send_record(record.dump()); }, [] {});
  cluster.wait_for_sends();
}

void bench_on(Cluster& cluster, const BenchArguments& args) {
  const Campaign campaign = campaign_from_json(read_json(args.campaign_file), args.campaign_file);
  const Registry registry = open_registry();
  check_against_registry(campaign, registry);
  const fs::path dir = args.directory(campaign);
  std::vector<long long> pending;
  std::optional<FolderLock> lock;  // rank 0 is the folder's one writer
  if (cluster.is_root()) {
    lock.emplace(dir);
    pending = prepare_directory(campaign, dir, args.fresh);
  }
  pending = cluster.broadcast(std::move(pending));
  // The ranks on one node share its cores.
  const int cores = std::max(1, ThreadPool::hardware_threads() / cluster.local_size());
  const std::size_t share = (pending.size() + static_cast<std::size_t>(cluster.size()) - 1) /
                            static_cast<std::size_t>(cluster.size());
  const Schedule schedule = plan_schedule(cores, share, args.jobs, args.threads);
  const CampaignRunner runner(campaign, registry);
  const auto start = std::chrono::steady_clock::now();
  if (!cluster.is_root()) return run_as_worker(runner, cluster, pending, schedule);
  run_as_root(runner, cluster, dir, pending, schedule);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "campaign '" << campaign.name << "': all " << campaign.all_runs().size()
            << " runs in " << (dir / "results.jsonl").string() << " (" << pending.size() << " new, "
            << format_duration(seconds) << " wall, " << cluster.size() << " process"
            << (cluster.size() > 1 ? "es" : "") << " x " << schedule.jobs << " job"
            << (schedule.jobs > 1 ? "s" : "") << " x " << schedule.threads << " thread"
            << (schedule.threads > 1 ? "s" : "") << ")\n";
}

void bench(const BenchArguments& args) {
  Cluster cluster;
  try {
    bench_on(cluster, args);
  } catch (const std::exception& e) {
    if (cluster.size() == 1) throw;
    // The other ranks may be blocked waiting for this one: report, then end the whole job.
    std::cerr << "columba: error (MPI rank " << cluster.rank() << "): " << e.what() << std::endl;
    const auto* error = dynamic_cast<const Error*>(&e);
    cluster.abort(error != nullptr && error->is_usage() ? 2 : 1);
  }
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArguments>();
  auto* cmd = app.add_subcommand(
      "bench",
      "Run a campaign (problems x pipelines x runs) into DIR/results.jsonl, resuming "
      "where an earlier invocation stopped; under mpirun the runs are spread over the ranks");
  add_input_file_argument(*cmd, "campaign", args->campaign_file, "Campaign JSON file");
  cmd->add_option("--out", args->out, "Results directory (default: results-NAME)");
  cmd->add_option("--jobs", args->jobs,
                  "Runs at once per process (0: one per core, or as many as there are runs)")
      ->check(thread_count_check())
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "Evaluation threads per run (0: the cores left over by --jobs, at least 1)")
      ->check(thread_count_check())
      ->capture_default_str();
  cmd->add_flag("--fresh", args->fresh, "Discard the directory's results and start over");
  cmd->callback([args] { bench(*args); });
}

}  // namespace columba::cli
