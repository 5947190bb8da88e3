#pragma once
// The processes a campaign runs on: the ranks of an MPI job, or this process alone.
//
// MPI is initialised only when the program was built with it (COLUMBA_WITH_MPI) and launched by
// an MPI launcher (mpirun sets OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK); a plain
// `columba bench` never touches MPI. Rank 0 owns the results directory: it decides which runs are
// pending, every rank runs its share, and the other ranks send each finished record to rank 0,
// which writes it. The sends do not block, so a rank never waits for rank 0 to finish a run. Only
// the thread that made the Cluster calls MPI (MPI_THREAD_FUNNELED): a rank's local workers hand
// their records to it (parallel_runs.hpp).

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace columba::campaign {

class Cluster {
 public:
  Cluster();
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  // The ranks on this rank's node (MPI_COMM_TYPE_SHARED), which share its cores; 1 without MPI.
  int local_size() const { return local_size_; }

  // Rank 0's values, on every rank.
  std::vector<long long> broadcast(std::vector<long long> values) const;

  // A worker hands a finished record to rank 0. (A worker whose run fails prints the error and
  // aborts the job: the runs already written stay, and a rerun resumes.)
  void send_record(const std::string& record);
  // Worker: waits until rank 0 has taken every record sent.
  void wait_for_sends();

  // Rank 0: passes each record that has arrived to `sink` without waiting.
  void poll(const std::function<void(const std::string&)>& sink);
  // Rank 0: waits for `count` records and passes each to `sink`.
  void receive(std::size_t count, const std::function<void(const std::string&)>& sink);

  // Ends every rank after an error on one (the others may be waiting for it).
  [[noreturn]] void abort(int code) const;

 private:
  struct Sends;
  void post(const std::string& text, int tag);

  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
  bool initialised_ = false;
  std::unique_ptr<Sends> sends_;
};

}  // namespace columba::campaign
