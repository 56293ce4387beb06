#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "engine/analysis/run_case.hpp"
#include "engine/core/errors.hpp"
#include "io/case_reader.hpp"
#include "io/hydro_library.hpp"
#include "io/json_writer.hpp"
#include "io/results_writer.hpp"
#include "scheduler/campaign/case_id.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"
#include "scheduler/cli/progress.hpp"

namespace floatsweep::scheduler::cli {
namespace {

long peak_rss_kib() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

void print_profile(const model::Case& c, const engine::analysis::RunTiming& t, double write_s) {
  io::JsonWriter j;
  j.begin_object();
  j.key("case").string(c.name);
  j.key("simulated_s").number(model::has_time(c.analysis) ? c.analysis.duration_s : 0.0);
  j.key("wall_s").number(t.total_s + write_s);
  j.key("statics_s").number(t.statics_s);
  j.key("integration_s").number(t.integration_s);
  j.key("post_s").number(t.post_s);
  j.key("write_s").number(write_s);
  j.key("steps").integer(t.steps);
  j.key("newton_iterations").integer(t.newton_iterations);
  j.key("factorisations").integer(t.factorisations);
  j.key("line_factorisations").integer(t.line_factorisations);
  j.key("body_refreshes").integer(t.body_refreshes);
  j.key("assembly_s").number(t.assembly_s);
  j.key("solve_s").number(t.solve_s);
  j.key("kinematics_s").number(t.kinematics_s);
  j.key("peak_rss_kib").integer(peak_rss_kib());
  j.end_object();
  std::cout << j.str() << '\n';
}

}  // namespace

int run_command(const RunArgs& args) {
  const model::Case c = io::read_case(args.case_path);
  ProgressMeter meter(c.name, args.quiet);
  engine::analysis::RunOptions options;
  options.progress = [&](double t, double t_end) { meter.update(t, t_end); };
  engine::analysis::RunOutcome outcome =
      engine::analysis::run_case(c, io::load_hydro(c), case_id_from_name(c.name), options);
  for (const auto& n : outcome.statics.neutral) {
    if (!args.quiet)
      std::cerr << "floatsweep: note: " << n << " has no restoring; held at "
                << "its initial value in the static equilibrium\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    io::write_results_file(args.output_path, {outcome.results}, io::ProgramInfo{version()});
  } catch (const core::FileError& e) {
    std::cerr << "floatsweep: error: " << e.what() << '\n';
    return kOutputError;
  }
  const double write_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.profile) print_profile(c, outcome.timing, write_s);
  if (outcome.results.status == core::CaseStatus::failed) {
    std::cerr << "floatsweep: error: " << outcome.results.error << "\n"
              << "floatsweep: the results up to the failure are in " << args.output_path
              << ", marked failed\n";
    return kAnalysisFailed;
  }
  return kOk;
}

}  // namespace floatsweep::scheduler::cli
