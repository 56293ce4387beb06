#pragma once
// MPI for campaigns: started only when the program was launched by mpirun (or another MPI
// launcher), so that a plain `floatsweep campaign` needs no MPI runtime at all. Rank 0 is
// the master (master.hpp); ranks 1..N-1 run worker_loop. Messages: the master sends a
// task or a stop; a worker answers each task with its results (wire.hpp).

#include <optional>
#include <utility>
#include <vector>

#include "scheduler/execute/case_task.hpp"
#include "scheduler/execute/master.hpp"

namespace floatsweep::scheduler {

/// Whether a launcher started this process as an MPI rank (OMPI_COMM_WORLD_SIZE, PMI_SIZE
/// or PMIX_RANK in the environment).
bool launched_under_mpi();

/// MPI_Init_thread (MPI_THREAD_FUNNELED: the master's compute thread never calls MPI)
/// when launched_under_mpi(), MPI_Finalize at the end; rank 0 of size 1 otherwise.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ends every rank at once with `code` (MPI_Abort); only when active.
  [[noreturn]] void abort(int code) const;

 private:
  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
};

/// The master's view of ranks 1..N-1.
class MpiWorkers : public RemoteWorkers {
 public:
  explicit MpiWorkers(const MpiSession& session);
  int count() const override { return count_; }
  void send_task(int worker, const CaseTask& task) override;
  void send_stop(int worker) override;
  std::optional<std::pair<int, core::CaseResults>> poll() override;
  /// Sends a stop to the workers never sent anything (a campaign refused before it ran).
  void stop_unstarted();
  /// Whether some worker is running a case whose results were not received.
  bool any_busy() const;

 private:
  int count_;
  std::vector<bool> contacted_, busy_;
};

/// A worker rank: runs the tasks the master sends until it sends a stop. Returns 0.
int worker_loop(const TaskOptions& options);

}  // namespace floatsweep::scheduler
