#include "columba/campaign/cluster.hpp"

#include <cstdlib>
#include <list>

#include "columba/error.hpp"

#ifdef COLUMBA_WITH_MPI
// Only MPI's C interface: the deprecated C++ bindings do not compile warning-free.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace columba::campaign {

namespace {

constexpr int kRecordTag = 1;

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

}  // namespace

#ifdef COLUMBA_WITH_MPI

struct Cluster::Sends {
  struct Pending {
    std::string buffer;
    MPI_Request request;
  };
  std::list<Pending> pending;  // a list: buffers must not move while their send is in flight
};

Cluster::Cluster() : sends_(std::make_unique<Sends>()) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &local_size_);
  MPI_Comm_free(&node);
}

Cluster::~Cluster() {
  if (initialised_) MPI_Finalize();
}

std::vector<long long> Cluster::broadcast(std::vector<long long> values) const {
  if (size_ == 1) return values;
  long long count = static_cast<long long>(values.size());
  MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  values.resize(static_cast<std::size_t>(count));
  MPI_Bcast(values.data(), static_cast<int>(count), MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  return values;
}

void Cluster::post(const std::string& text, int tag) {
  auto& sent = sends_->pending.emplace_back(Sends::Pending{text, MPI_REQUEST_NULL});
  MPI_Isend(sent.buffer.data(), static_cast<int>(sent.buffer.size()), MPI_CHAR, 0, tag,
            MPI_COMM_WORLD, &sent.request);
}

void Cluster::send_record(const std::string& record) { post(record, kRecordTag); }

void Cluster::wait_for_sends() {
  for (auto& sent : sends_->pending) MPI_Wait(&sent.request, MPI_STATUS_IGNORE);
  sends_->pending.clear();
}

namespace {

void receive_one(const MPI_Status& probed, const std::function<void(const std::string&)>& sink) {
  int length = 0;
  MPI_Get_count(&probed, MPI_CHAR, &length);
  std::string text(static_cast<std::size_t>(length), '\0');
  MPI_Recv(text.data(), length, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  sink(text);
}

}  // namespace

void Cluster::poll(const std::function<void(const std::string&)>& sink) {
  if (size_ == 1) return;
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) return;
    receive_one(status, sink);
  }
}

void Cluster::receive(std::size_t count, const std::function<void(const std::string&)>& sink) {
  for (std::size_t i = 0; i < count; ++i) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    receive_one(status, sink);
  }
}

void Cluster::abort(int code) const {
  if (initialised_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#else  // built without MPI: always one process

struct Cluster::Sends {};

Cluster::Cluster() {
  if (launched_by_mpi())
    throw usage_error(
        "this columba was built without MPI (COLUMBA_WITH_MPI=OFF), so mpirun "
        "would run the whole campaign once per rank; run it without mpirun");
}

Cluster::~Cluster() = default;

std::vector<long long> Cluster::broadcast(std::vector<long long> values) const { return values; }

void Cluster::post(const std::string&, int) { throw Error("a send to rank 0 without MPI"); }
void Cluster::send_record(const std::string& record) { post(record, kRecordTag); }
void Cluster::wait_for_sends() {}
void Cluster::poll(const std::function<void(const std::string&)>&) {}
void Cluster::receive(std::size_t count, const std::function<void(const std::string&)>&) {
  if (count > 0) throw Error("receive without MPI");
}
void Cluster::abort(int code) const { std::exit(code); }

#endif

}  // namespace columba::campaign
