#include "scheduler/execute/case_task.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <new>

#include "engine/analysis/run_case.hpp"
#include "engine/core/errors.hpp"
#include "io/case_reader.hpp"
#include "io/hydro_library.hpp"

namespace floatsweep::scheduler {
namespace {

core::CaseResults failed(const CaseTask& task, const std::string& error) {
  core::CaseResults r;
  r.id = task.id;
  r.status = core::CaseStatus::failed;
  r.error = error;
  r.input_yaml = task.yaml;
  return r;
}

double unknowns(const model::Case& c) {
  double n = 0.0;
  for (const auto& b : c.bodies)
    n += static_cast<double>(std::count(b.fixed_dofs.begin(), b.fixed_dofs.end(), false));
  for (const auto& line : c.lines)
    for (const auto& s : line.segments) n += 3.0 * s.elements;
  return std::max(n, 1.0);
}

}  // namespace

core::CaseResults run_task(const CaseTask& task, const TaskOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const auto t0 = std::chrono::steady_clock::now();
  core::CaseResults out;
  try {
    const model::Case c = io::parse_case(task.yaml, task.label, task.base_dir);
    engine::analysis::RunOptions run_options;
    if (options.cancel) {
      run_options.progress = [cancel = options.cancel](double, double) {
        if (cancel->load()) throw TaskCancelled{};
      };
    }
    out = engine::analysis::run_case(c, io::load_hydro(c), task.id, run_options).results;
  } catch (const core::Error& e) {
    out = failed(task, e.what());
  } catch (const std::bad_alloc&) {
    out = failed(task, "out of memory");
  } catch (const std::exception& e) {
    // A bug in one case must not stop a campaign of thousands: record it and go on.
    out = failed(task, std::string("internal error: ") + e.what());
  }
  out.id = task.id;
  out.parameters = task.parameters;
  out.input_yaml = task.yaml;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

double estimate_cost(const CaseTask& task) {
  try {
    const model::Case c = io::parse_case(task.yaml, task.label, task.base_dir);
    const auto& a = c.analysis;
    const double steps = !model::has_time(a) || a.time_step_s <= 0.0
                             ? 1.0
                             : std::max(1.0, a.duration_s / a.time_step_s);
    return steps * unknowns(c);
  } catch (const std::exception&) {
    return 0.0;
  }
}

}  // namespace floatsweep::scheduler
