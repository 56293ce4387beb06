#pragma once
// Runs one case end to end: builds the system, finds the static equilibrium, runs the
// analysis the case asks for, and gathers the results with their statistics and spectra.

#include <functional>
#include <string>
#include <vector>

#include "engine/analysis/statics.hpp"
#include "engine/core/results.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::scheduler {

struct RunOptions {
  std::function<void(double t_s, double t_end_s)> progress;  ///< may be empty
};

/// Timing of a run, for --profile and the benchmark (s of wall time).
struct RunTiming {
  double total_s = 0.0;
  double statics_s = 0.0;
  double integration_s = 0.0;
  double post_s = 0.0;
  long steps = 0;
  long newton_iterations = 0;
  long factorisations = 0;       ///< of the Newton matrix, whole or of some lines' blocks
  long line_factorisations = 0;  ///< line blocks factorised
  double assembly_s = 0.0;       ///< part of integration_s spent assembling
  double solve_s = 0.0;          ///< part of integration_s spent in the linear solver
};

struct RunOutcome {
  core::CaseResults results;  ///< status failed with the error when the analysis failed
  engine::analysis::StaticResult statics;
  RunTiming timing;
};

/// Case id of a single run: the case name with anything but [A-Za-z0-9._-] replaced by '-'.
std::string case_id_from_name(const std::string& name);

/// Throws core::InputError for input the engine refuses and core::NumericalError when the
/// static equilibrium cannot be found (nothing to keep then). A failure during the time
/// integration does not throw: the outcome keeps the results so far, marked failed.
RunOutcome run_case(const model::Case& c, const RunOptions& options = {});

/// Statistics and spectrum of every scalar channel of the datasets, sampled every dt_s.
std::vector<core::ChannelSummary> summarise_channels(const std::vector<core::Dataset>& datasets,
                                                     double dt_s);

}  // namespace floatsweep::scheduler
