#pragma once
// Running a campaign, the master's side: prepares the output (refusing to overwrite, or
// resuming), turns the expanded cases into tasks ordered longest first, restores the
// finished ones on --resume, and runs the rest through the Master (serially with one
// rank, spread over the other ranks under MPI).

#include <cstddef>
#include <string>
#include <vector>

#include "scheduler/campaign/expand.hpp"
#include "scheduler/execute/case_task.hpp"
#include "scheduler/execute/master.hpp"

namespace floatsweep::scheduler {

struct CampaignOptions {
  std::string output;  ///< OUT.h5
  bool resume = false;
  bool quiet = false;
  TaskOptions task;
  std::string program_version;
  double index_interval_s = 1.0;  ///< rebuild OUT.h5 at most this often (s)
};

struct CampaignOutcome {
  std::size_t total = 0;     ///< cases in the campaign
  std::size_t restored = 0;  ///< found finished on resume
  std::size_t failed = 0;    ///< failed cases in OUT.h5 (this run's and restored ones)
  MasterReport master;       ///< this run's cases
  double index_write_s = 0.0, case_write_s = 0.0;
  /// CPU time (s) of the master's main thread from preparing the output to the last
  /// index: cost estimates, resume scan, messages, case files and index rebuilds.
  double main_cpu_s = 0.0;
  std::size_t index_rebuilds = 0;
};

/// The tasks of the expanded cases, in design order, with their cost estimates. Takes
/// the cases' YAML (moved, not copied: a large campaign's texts are most of its memory).
std::vector<CaseTask> make_tasks(const CampaignSpec& spec, std::vector<CaseSpec>&& cases);

/// Runs the campaign; `remote` null for a serial run. Throws core::FileError when the
/// output cannot be prepared (before anything runs) or written.
CampaignOutcome run_campaign(const CampaignSpec& spec, std::vector<CaseSpec> cases,
                             const CampaignOptions& options, RemoteWorkers* remote);

}  // namespace floatsweep::scheduler
