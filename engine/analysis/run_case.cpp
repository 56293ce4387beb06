#include "engine/analysis/run_case.hpp"

#include <chrono>

#include "engine/analysis/decay.hpp"
#include "engine/analysis/recorder.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
#include "engine/post/channels.hpp"

namespace floatsweep::engine::analysis {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

RunOutcome run_case(const model::Case& c, const hydro::HydroLibrary& hydro, const std::string& id,
                    const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome out;
  out.results.id = id;
  out.results.input_yaml = c.source_text;

  build::System sys = build::build_system(c, hydro);
  StaticOptions sopt;
  sopt.tolerance = std::min(1e-10, c.analysis.newton_tolerance);
  if (c.analysis.newton_solver == model::NewtonSolver::sparse_lu)
    sopt.solver = solve::SolverKind::sparse_lu;
  out.statics = solve_statics(sys, sys.initial_q(), sopt);
  out.timing.statics_s = seconds_since(t0);

  Recorder recorder(sys);
  if (c.environment.waves.spectrum != model::WaveSpectrum::none) {
    recorder.record_wave_elevation(environment::make_wave_field(c.environment));
  }
  double dt_out = 1.0;
  if (c.analysis.type == model::AnalysisType::statics) {
    recorder.record(0.0, out.statics.q, core::VecX::Zero(sys.size()));
  } else {
    const auto t1 = std::chrono::steady_clock::now();
    const core::VecX start = c.analysis.type == model::AnalysisType::decay
                                 ? decay_start_held(sys, c, out.statics.q, sopt).q
                                 : out.statics.q;
    const auto td = run_time_domain(sys, c.analysis, start, recorder, options.progress);
    out.timing.integration_s = seconds_since(t1);
    out.timing.steps = td.steps;
    out.timing.newton_iterations = td.newton_iterations;
    out.timing.factorisations = td.factorisations;
    out.timing.line_factorisations = td.line_factorisations;
    out.timing.assembly_s = td.assembly_s;
    out.timing.solve_s = td.solve_s;
    dt_out = model::output_interval_s(c.analysis);
    if (td.failure) {
      out.results.status = core::CaseStatus::failed;
      out.results.error = td.failure->what();
    }
  }
  const auto t2 = std::chrono::steady_clock::now();
  out.results.time_s = recorder.time_s();
  out.results.datasets = recorder.datasets();
  out.results.channels = post::summarise_channels(out.results.datasets, dt_out);
  out.timing.post_s = seconds_since(t2);
  out.timing.total_s = seconds_since(t0);
  out.results.wall_time_s = out.timing.total_s;
  return out;
}

}  // namespace floatsweep::engine::analysis
