#include "scheduler/execute/executor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scheduler/execute/campaign_store.hpp"
#include "scheduler/execute/output_folder.hpp"
#include "scheduler/execute/resume.hpp"

namespace floatsweep::scheduler {
namespace {

CampaignLayout layout_of(const CampaignSpec& spec, const std::vector<CaseSpec>& cases,
                         const std::string& program_version) {
  CampaignLayout layout;
  layout.program_version = program_version;
  layout.campaign_name = spec.name;
  layout.campaign_file = spec.file;
  for (const auto& c : cases) layout.ids.push_back(c.id);
  for (const auto& c : cases)
    if (!std::isnan(c.probability)) layout.probability.push_back(c.probability);
  for (const auto& p : spec.parameters) {
    IndexTable::Parameter column;
    column.name = p.name;
    column.path = p.path;
    // A number column when every case's value is a plain number, else text.
    column.numeric = true;
    for (const auto& c : cases) {
      const auto it = std::find_if(c.numeric.begin(), c.numeric.end(),
                                   [&](const auto& n) { return n.first == p.name; });
      if (it == c.numeric.end()) {
        column.numeric = false;
        break;
      }
      column.numbers.push_back(it->second);
    }
    if (!column.numeric) {
      column.numbers.clear();
      for (const auto& c : cases) {
        const auto it = c.parameters.find(p.name);
        column.texts.push_back(it == c.parameters.end() ? "" : it->second);
      }
    }
    layout.parameters.push_back(std::move(column));
  }
  return layout;
}

}  // namespace

std::vector<CaseTask> make_tasks(const CampaignSpec& spec, std::vector<CaseSpec>&& cases) {
  std::vector<CaseTask> tasks;
  tasks.reserve(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CaseTask t;
    t.index = i;
    t.id = cases[i].id;
    t.parameters = std::move(cases[i].parameters);
    t.yaml = std::move(cases[i].yaml);
    t.label = spec.base_file + " as " + cases[i].id;
    t.base_dir = spec.base_dir;
    t.cost = estimate_cost(t);
    tasks.push_back(std::move(t));
  }
  return tasks;
}

CampaignOutcome run_campaign(const CampaignSpec& spec, std::vector<CaseSpec> cases,
                             const CampaignOptions& options, RemoteWorkers* remote) {
  const double cpu0 = thread_cpu_seconds();
  const OutputPaths paths = OutputPaths::for_index(options.output);
  const OutputLock lock = prepare_output(paths, options.resume);
  CampaignStore store(paths, layout_of(spec, cases, options.program_version));
  std::vector<CaseTask> tasks = make_tasks(spec, std::move(cases));
  cases = {};  // their texts now live in the tasks
  store.set_min_interval(options.index_interval_s);

  CampaignOutcome outcome;
  outcome.total = tasks.size();
  std::vector<std::size_t> to_run;
  if (options.resume) {
    const ResumeScan scan = scan_finished_cases(tasks, store);
    for (const auto& w : scan.warnings)
      std::fprintf(stderr, "floatsweep: warning: %s\n", w.c_str());
    outcome.restored = scan.restored;
    to_run = scan.to_run;
    if (!options.quiet)
      std::fprintf(stderr, "floatsweep: resuming %s: %zu of %zu cases already finished\n",
                   paths.index.c_str(), scan.restored, tasks.size());
  } else {
    for (std::size_t i = 0; i < tasks.size(); ++i) to_run.push_back(i);
  }
  store.rebuild();  // OUT.h5 exists, readable, from the start

  std::vector<CaseTask> queue;
  queue.reserve(to_run.size());
  for (std::size_t i : to_run) queue.push_back(std::move(tasks[i]));
  tasks.clear();
  tasks.shrink_to_fit();
  // Longest first: the long cases start early and the short ones fill the gaps at the end.
  std::stable_sort(queue.begin(), queue.end(),
                   [](const CaseTask& a, const CaseTask& b) { return a.cost > b.cost; });

  CampaignProgress progress("campaign " + spec.name, options.quiet);
  Master master(store, std::move(queue), remote, options.task, progress);
  outcome.master = master.run();
  outcome.failed = store.failed();
  outcome.index_write_s = store.index_write_s();
  outcome.case_write_s = store.case_write_s();
  outcome.index_rebuilds = store.rebuilds();
  outcome.main_cpu_s = thread_cpu_seconds() - cpu0;
  return outcome;
}

}  // namespace floatsweep::scheduler
