#include "scheduler/execute/resume.hpp"

namespace floatsweep::scheduler {

ResumeScan scan_finished_cases(const std::vector<CaseTask>& tasks, CampaignStore& store) {
  ResumeScan scan;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const CaseTask& t = tasks[i];
    const std::string file = store.paths().case_file(t.id);
    std::string why;
    const auto stored = read_stored_case(file, t.id, why);
    if (stored && stored->parameters_json != parameters_json(t.parameters)) {
      why = "was run with other parameters";
    } else if (stored && stored->input != t.yaml) {
      why = "was run from a different case file (the base case changed?)";
    } else if (stored) {
      store.restore(i, stored->row);
      ++scan.restored;
      continue;
    }
    if (!why.empty()) scan.warnings.push_back(file + ": " + why + "; running the case again");
    scan.to_run.push_back(i);
  }
  return scan;
}

}  // namespace floatsweep::scheduler
