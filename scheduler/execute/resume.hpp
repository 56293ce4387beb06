#pragma once
// --resume: which cases of a campaign are already finished. A case counts as finished
// when its file OUT.h5.d/<id>.h5 is complete (readable, holding exactly that case with a
// status) and was run from exactly this case: the same parameters and the same case YAML
// (so an edited base case reruns everything it changed). Failed cases count as finished
// too: rerunning them would fail the same way; delete their files to retry them.

#include <cstddef>
#include <string>
#include <vector>

#include "scheduler/execute/campaign_store.hpp"
#include "scheduler/execute/case_task.hpp"

namespace floatsweep::scheduler {

struct ResumeScan {
  std::vector<std::size_t> to_run;    ///< indices into the tasks, design order
  std::size_t restored = 0;           ///< cases found finished (rows restored into the store)
  std::vector<std::string> warnings;  ///< stored files that did not match and are rerun
};

/// Restores into `store` every finished case among `tasks` and lists the others.
ResumeScan scan_finished_cases(const std::vector<CaseTask>& tasks, CampaignStore& store);

}  // namespace floatsweep::scheduler
