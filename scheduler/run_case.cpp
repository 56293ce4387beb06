#include "scheduler/run_case.hpp"

#include <chrono>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/post/spectrum.hpp"
#include "engine/post/statistics.hpp"
#include "engine/system/system.hpp"
#include "scheduler/load_hydro.hpp"

namespace floatsweep::scheduler {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Channel name of a column: a multi-column dataset `bodies/fpso/motion` gives
// `bodies/fpso/surge` ...; a single column keeps the dataset's path.
std::string channel_name(const core::Dataset& d, std::size_t col) {
  if (d.columns() == 1) return d.path;
  const auto slash = d.path.rfind('/');
  return d.path.substr(0, slash + 1) + d.column_names[col];
}

}  // namespace

std::string case_id_from_name(const std::string& name) {
  std::string id = name;
  for (char& ch : id) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-';
    if (!ok) ch = '-';
  }
  return id.empty() ? std::string("case") : id;
}

std::vector<core::ChannelSummary> summarise_channels(const std::vector<core::Dataset>& datasets,
                                                     double dt_s) {
  std::vector<core::ChannelSummary> out;
  for (const auto& d : datasets) {
    const std::size_t nc = d.columns();
    const std::size_t nt = nc ? d.values.size() / nc : 0;
    if (nt == 0 || !d.summarise) continue;
    for (std::size_t c = 0; c < nc; ++c) {
      std::vector<double> x(nt);
      for (std::size_t i = 0; i < nt; ++i) x[i] = d.values[i * nc + c];
      core::ChannelSummary s;
      s.name = channel_name(d, c);
      s.units = d.column_units[c];
      s.statistics = post::compute_statistics(x, dt_s);
      s.spectrum = post::welch_spectrum(x, dt_s);
      out.push_back(std::move(s));
    }
  }
  return out;
}

RunOutcome run_case(const model::Case& c, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome out;
  out.results.id = case_id_from_name(c.name);
  out.results.input_yaml = c.source_text;

  engine::system::System sys = build_case_system(c);
  engine::analysis::StaticOptions sopt;
  sopt.tolerance = std::min(1e-10, c.analysis.newton_tolerance);
  if (c.analysis.newton_solver == model::NewtonSolver::sparse_lu)
    sopt.solver = engine::solve::SolverKind::sparse_lu;
  out.statics = engine::analysis::solve_statics(sys, sys.initial_q(), sopt);
  out.timing.statics_s = seconds_since(t0);

  engine::analysis::Recorder recorder(sys);
  if (c.environment.waves.spectrum != model::WaveSpectrum::none) {
    recorder.record_wave_elevation(engine::environment::make_wave_field(c.environment));
  }
  double dt_out = 1.0;
  if (c.analysis.type == model::AnalysisType::statics) {
    recorder.record(0.0, out.statics.q, core::VecX::Zero(sys.size()));
  } else {
    const auto t1 = std::chrono::steady_clock::now();
    const core::VecX start = c.analysis.type == model::AnalysisType::decay
                                 ? engine::analysis::decay_start(c, out.statics.q)
                                 : out.statics.q;
    const auto td =
        engine::analysis::run_time_domain(sys, c.analysis, start, recorder, options.progress);
    out.timing.integration_s = seconds_since(t1);
    out.timing.steps = td.steps;
    out.timing.newton_iterations = td.newton_iterations;
    out.timing.factorisations = td.factorisations;
    out.timing.line_factorisations = td.line_factorisations;
    out.timing.assembly_s = td.assembly_s;
    out.timing.solve_s = td.solve_s;
    dt_out =
        c.analysis.output_interval_s > 0.0 ? c.analysis.output_interval_s : c.analysis.time_step_s;
    if (td.failure) {
      out.results.status = core::CaseStatus::failed;
      out.results.error = td.failure->what();
    }
  }
  const auto t2 = std::chrono::steady_clock::now();
  out.results.time_s = recorder.time_s();
  out.results.datasets = recorder.datasets();
  out.results.channels = summarise_channels(out.results.datasets, dt_out);
  out.timing.post_s = seconds_since(t2);
  out.timing.total_s = seconds_since(t0);
  out.results.wall_time_s = out.timing.total_s;
  return out;
}

}  // namespace floatsweep::scheduler
