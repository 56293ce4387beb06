#include "scheduler/execute/mpi_workers.hpp"

// The C API only: OpenMPI's mpi.h would otherwise pull in the long-deprecated C++
// bindings, which need a library we do not link.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "scheduler/execute/wire.hpp"

namespace floatsweep::scheduler {
namespace {

enum Tag : int { kTask = 1, kStop = 2, kResult = 3 };

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI error in ") + what);
}

void send_bytes(const std::string& bytes, int to, int tag) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("message of " + std::to_string(bytes.size()) +
                             " bytes is over MPI's 2 GiB limit");
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD),
        "MPI_Send");
}

std::string receive_bytes(const MPI_Status& probed) {
  int count = 0;
  check(MPI_Get_count(&probed, MPI_BYTE, &count), "MPI_Get_count");
  std::string bytes(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  return bytes;
}

}  // namespace

bool launched_under_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

MpiSession::MpiSession() {
  if (!launched_under_mpi()) return;
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_FUNNELED && size_ > 1) {
    if (rank_ == 0)
      std::fprintf(stderr, "floatsweep: error: this MPI library gives no MPI_THREAD_FUNNELED\n");
    abort(4);
  }
}

MpiSession::~MpiSession() {
  if (active_) MPI_Finalize();
}

void MpiSession::abort(int code) const {
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] honest
}

MpiWorkers::MpiWorkers(const MpiSession& session)
    : count_(session.size() - 1),
      contacted_(static_cast<std::size_t>(count_), false),
      busy_(static_cast<std::size_t>(count_), false) {}

bool MpiWorkers::any_busy() const {
  for (bool b : busy_)
    if (b) return true;
  return false;
}

void MpiWorkers::send_task(int worker, const CaseTask& task) {
  contacted_.at(static_cast<std::size_t>(worker)) = true;
  busy_.at(static_cast<std::size_t>(worker)) = true;
  send_bytes(wire::encode(task), worker + 1, kTask);
}

void MpiWorkers::send_stop(int worker) {
  contacted_.at(static_cast<std::size_t>(worker)) = true;
  check(MPI_Send(nullptr, 0, MPI_BYTE, worker + 1, kStop, MPI_COMM_WORLD), "MPI_Send");
}

void MpiWorkers::stop_unstarted() {
  for (int w = 0; w < count_; ++w)
    if (!contacted_[static_cast<std::size_t>(w)]) send_stop(w);
}

std::optional<std::pair<int, core::CaseResults>> MpiWorkers::poll() {
  int flag = 0;
  MPI_Status status;
  check(MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return std::nullopt;
  const std::string bytes = receive_bytes(status);
  busy_.at(static_cast<std::size_t>(status.MPI_SOURCE - 1)) = false;
  return std::make_pair(status.MPI_SOURCE - 1, wire::decode_results(bytes));
}

int worker_loop(const TaskOptions& options) {
  while (true) {
    MPI_Status status;
    check(MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "MPI_Probe");
    const std::string bytes = receive_bytes(status);
    if (status.MPI_TAG == kStop) return 0;
    const CaseTask task = wire::decode_task(bytes);
    core::CaseResults results = run_task(task, options);
    std::string reply = wire::encode(results);
    if (reply.size() > static_cast<std::size_t>(INT_MAX)) {
      // Too large for one message: report it as the case's failure rather than lose it.
      core::CaseResults failed;
      failed.id = results.id;
      failed.status = core::CaseStatus::failed;
      failed.error = "results of " + std::to_string(reply.size()) +
                     " bytes exceed the 2 GiB of one MPI message; run the case alone";
      failed.wall_time_s = results.wall_time_s;
      failed.parameters = results.parameters;
      failed.input_yaml = results.input_yaml;
      reply = wire::encode(failed);
    }
    results = {};
    send_bytes(reply, 0, kResult);
  }
}

}  // namespace floatsweep::scheduler
