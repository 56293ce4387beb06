#pragma once
// Test helper: a case run as `floatsweep run` does it, in process: the system, its static
// equilibrium, and the time-domain run from it at rest, with what the recorder kept.

#include <string>
#include <vector>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"

namespace floatsweep::testing {

struct Simulation {
  explicit Simulation(const model::Case& c)
      : sys(engine::build::build_system(c)),
        statics(engine::analysis::solve_statics(sys, sys.initial_q())),
        recorder(sys),
        run(engine::analysis::run_time_domain(sys, c.analysis, statics.q, recorder)) {}
  Simulation(const Simulation&) = delete;  // the recorder refers to sys
  Simulation& operator=(const Simulation&) = delete;

  /// The recorded values (nt x columns, row-major) of the dataset at `path`; empty if absent.
  std::vector<double> values(const std::string& path) const {
    for (const auto& d : recorder.datasets())
      if (d.path == path) return d.values;
    return {};
  }
  const std::vector<double>& time_s() const { return recorder.time_s(); }

  engine::build::System sys;
  engine::analysis::StaticResult statics;
  engine::analysis::Recorder recorder;
  engine::analysis::TimeDomainResult run;
};

}  // namespace floatsweep::testing
