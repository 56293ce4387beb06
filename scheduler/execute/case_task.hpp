#pragma once
// One case of a campaign as the executor hands it to a worker, and running it. A worker
// needs nothing else: no campaign file, no output path, so that MPI ranks stay generic.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "engine/core/results.hpp"

namespace floatsweep::scheduler {

/// A case to run: CaseSpec plus where its relative paths resolve.
struct CaseTask {
  std::size_t index = 0;                          ///< position in the campaign's design order
  std::string id;                                 ///< "c-" + 12 hex digits
  std::map<std::string, std::string> parameters;  ///< name -> canonical value text
  std::string yaml;                               ///< the expanded case file
  std::string label;     ///< names the case in messages: "BASE.yaml as c-..."
  std::string base_dir;  ///< relative paths in `yaml` resolve here
  double cost = 0.0;     ///< estimate_cost: steps x unknowns (1), for ordering and ETA
};

/// Thrown out of run_task when TaskOptions::cancel is set: not a std::exception, so that
/// nothing on the way mistakes it for a failure of the case.
struct TaskCancelled {};

struct TaskOptions {
  /// When set and true, the run stops at its next progress report (every 256 steps) by
  /// throwing TaskCancelled.
  const std::atomic<bool>* cancel = nullptr;
  /// OpenMP threads of each run (omp_set_num_threads in the thread that runs it); 0 leaves
  /// OpenMP's default (OMP_NUM_THREADS, else every core).
  int threads = 0;
};

/// Parses and runs the case. Never throws for the case's own problems: input the engine
/// refuses (core::InputError), no static equilibrium (core::NumericalError), a missing
/// table (core::FileError) or any other std::exception give a result with status failed,
/// the error message and no time series; a failure during the time integration keeps the
/// results up to it, marked failed, as run_case does. The result carries the task's id and
/// parameters and its wall time (s).
core::CaseResults run_task(const CaseTask& task, const TaskOptions& options);

/// Cost estimate of a case (1, relative): time steps x unknowns (free body DOFs plus three
/// per line node), 1 x unknowns for a static analysis. 0 when the case cannot be read (it
/// will fail fast).
double estimate_cost(const CaseTask& task);

}  // namespace floatsweep::scheduler
