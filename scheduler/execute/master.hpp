#pragma once
// The master of a campaign: a dynamic queue of cases (longest first), handed out to the
// remote workers (other MPI ranks) and to one compute thread of its own, while its main
// thread writes every finished case and rebuilds the index. So with 1 rank the master is
// also the worker, and with N ranks all N compute: on a 2-core machine 2 ranks give 2
// computing cores, and writing overlaps computing instead of stalling it.
//
// Only the main thread calls MPI (MPI_THREAD_FUNNELED) and HDF5; the compute thread only
// runs cases.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "engine/core/results.hpp"
#include "scheduler/execute/campaign_progress.hpp"
#include "scheduler/execute/campaign_store.hpp"
#include "scheduler/execute/case_task.hpp"

namespace floatsweep::scheduler {

/// CPU time (s) the calling thread has used.
double thread_cpu_seconds();

/// The other ranks as the master sees them.
class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  virtual int count() const = 0;
  virtual void send_task(int worker, const CaseTask& task) = 0;
  virtual void send_stop(int worker) = 0;
  /// A finished case from some worker if one has arrived; never blocks.
  virtual std::optional<std::pair<int, core::CaseResults>> poll() = 0;
};

struct MasterReport {
  std::size_t cases_run = 0;
  double wall_s = 0.0;
  double busy_s = 0.0;     ///< main thread not idle: writing, indexing, messages (overhead)
  double compute_s = 0.0;  ///< sum of the cases' own wall times
  /// CPU time (s) of the main thread: all the scheduling, messaging and HDF5 overhead,
  /// without the time it waited for a core (wall times above include that).
  double master_cpu_s = 0.0;
  double local_compute_cpu_s = 0.0;  ///< CPU time of the master's own compute thread (s)
  std::size_t local_cases = 0;       ///< cases that thread ran
};

class Master {
 public:
  /// `tasks`: the cases to run, in the order to hand them out. `remote` may be null.
  Master(CampaignStore& store, std::vector<CaseTask> tasks, RemoteWorkers* remote,
         TaskOptions options, CampaignProgress& progress);
  ~Master();
  Master(const Master&) = delete;
  Master& operator=(const Master&) = delete;

  /// Runs every task and rebuilds the index at the end. On an error (a file that cannot
  /// be written) stops its own compute thread and rethrows; remote workers still busy are
  /// then the caller's to stop (MPI_Abort).
  MasterReport run();
  /// Workers that were never sent a stop (after an error): the caller may abort them.
  int remote_busy() const { return remote_busy_; }

 private:
  struct Finished {
    std::size_t index;
    core::CaseResults results;
  };
  std::optional<CaseTask> next_task();
  void compute_loop();
  void finish(std::size_t index, core::CaseResults results);
  void handle_remote();
  CampaignCounts counts() const;

  CampaignStore& store_;
  RemoteWorkers* remote_;
  TaskOptions options_;
  CampaignProgress& progress_;
  std::vector<double> cost_;  ///< by case index
  std::size_t to_run_ = 0;
  double cost_left_ = 0.0, cost_done_ = 0.0;
  std::vector<std::size_t> assigned_;  ///< per remote worker, its case index
  int remote_busy_ = 0;
  std::size_t finished_here_ = 0;
  MasterReport report_;

  std::mutex mutex_;  // guards queue_ and done_
  std::condition_variable wake_;
  std::deque<CaseTask> queue_;
  std::deque<Finished> done_;
  std::atomic<bool> local_running_{false};
  std::atomic<bool> cancel_{false};
};

}  // namespace floatsweep::scheduler
