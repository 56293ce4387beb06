// `floatsweep campaign` and the campaign form of `floatsweep summary`.

#include <malloc.h>
#include <sys/resource.h>

#include <cstdio>
#include <iostream>
#include <optional>

#include "io/json_writer.hpp"
#include "scheduler/campaign/campaign_reader.hpp"
#include "scheduler/campaign/expand.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"
#include "scheduler/execute/campaign_summary.hpp"
#include "scheduler/execute/executor.hpp"
#include "scheduler/execute/mpi_workers.hpp"
#include "scheduler/execute/output_folder.hpp"

namespace floatsweep::scheduler::cli {
namespace {

long peak_rss_kib() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

void print_profile(const CampaignOutcome& o, int ranks) {
  const MasterReport& m = o.master;
  io::JsonWriter j;
  j.begin_object();
  j.key("ranks").integer(ranks);
  j.key("cases").integer(static_cast<std::int64_t>(o.total));
  j.key("cases_run").integer(static_cast<std::int64_t>(m.cases_run));
  j.key("cases_restored").integer(static_cast<std::int64_t>(o.restored));
  j.key("cases_failed").integer(static_cast<std::int64_t>(o.failed));
  j.key("wall_s").number(m.wall_s);
  j.key("compute_s").number(m.compute_s);
  j.key("master_busy_s").number(m.busy_s);
  j.key("master_cpu_s").number(o.main_cpu_s);
  j.key("local_cases").integer(static_cast<std::int64_t>(m.local_cases));
  j.key("local_compute_cpu_s").number(m.local_compute_cpu_s);
  j.key("case_write_s").number(o.case_write_s);
  j.key("index_write_s").number(o.index_write_s);
  j.key("index_rebuilds").integer(static_cast<std::int64_t>(o.index_rebuilds));
  j.key("peak_rss_kib").integer(peak_rss_kib());
  j.end_object();
  std::cout << j.str() << '\n';
}

int campaign_master(const CampaignArgs& args, MpiWorkers* remote, int ranks) {
  if (!args.list && args.output_path.empty()) {
    std::cerr << "floatsweep: error: campaign: -o OUT.h5 is required (or --list)\n";
    return kBadInput;
  }
  const CampaignSpec spec = read_campaign(args.campaign_path);
  std::vector<CaseSpec> cases = expand(spec);
  if (args.list) {
    std::cout << format_case_list(cases);
    return kOk;
  }
  CampaignOptions options;
  options.output = args.output_path;
  options.resume = args.resume;
  options.quiet = args.quiet;
  options.task.threads = args.threads;
  options.program_version = version();
  options.index_interval_s = args.index_interval_s;
  const CampaignOutcome outcome = run_campaign(spec, std::move(cases), options, remote);
  if (args.profile) print_profile(outcome, ranks);
  if (outcome.failed > 0) {
    std::cerr << "floatsweep: " << outcome.failed << " of " << outcome.total
              << " cases failed; their errors are in " << args.output_path
              << " (/campaign/error)\n";
    return kAnalysisFailed;
  }
  return kOk;
}

}  // namespace

int campaign_command(const CampaignArgs& args) {
  // A campaign allocates and frees buffers of a few MiB per case (time series, HDF5's 1 MiB
  // type-conversion buffer per string write). glibc would map and unmap each one afresh,
  // paying a page fault per 4 KiB every time: a third of the master's CPU time. Keep them
  // on the heap instead (at most 64 MiB kept free).
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  std::optional<MpiSession> session;
  if (const int code = guarded([&] {
        session.emplace();
        return int{kOk};
      });
      code != kOk)
    return code;
  MpiSession& mpi = *session;
  TaskOptions task;
  task.threads = args.threads;
  if (mpi.rank() > 0) {
    // A worker that cannot go on must not leave the master waiting for its case.
    const int code = guarded([&] { return worker_loop(task); });
    if (code != kOk) mpi.abort(code);
    return code;
  }
  std::optional<MpiWorkers> remote;
  if (mpi.size() > 1) remote.emplace(mpi);
  const int code =
      guarded([&] { return campaign_master(args, remote ? &*remote : nullptr, mpi.size()); });
  if (remote) {
    // Workers in the middle of a case cannot be told to stop: end them all.
    if (remote->any_busy()) mpi.abort(code == kOk ? kInternalError : code);
    remote->stop_unstarted();
  }
  return code;
}

bool is_campaign_results(const std::string& results_path) {
  return is_campaign_index(results_path);
}

int campaign_summary_command(const std::string& results_path,
                             const std::vector<std::string>& channels,
                             const std::vector<std::string>& statistics) {
  std::cout << format_campaign_summary(results_path, channels, statistics);
  return kOk;
}

}  // namespace floatsweep::scheduler::cli
