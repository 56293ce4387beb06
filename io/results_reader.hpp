#pragma once
// Reads back from a FloatSweep results file what `floatsweep summary` shows: each case's
// status and its channels' statistics (not the time series); and what resume needs.

#include <string>
#include <vector>

#include "engine/core/results.hpp"

namespace floatsweep::io {

/// One channel's statistics as stored under /cases/<id>/statistics/<name>/.
struct ChannelStats {
  std::string name;   ///< e.g. "bodies/fpso/surge", "connections/hawser/tension"
  std::string units;  ///< the channel's units, e.g. "m", "kN"
  core::Statistics statistics;
};

/// One case as `floatsweep summary` reports it.
struct CaseSummary {
  std::string id;
  std::string status;  ///< "done" or "failed"
  std::string error;   ///< "" when done
  double wall_time_s = 0.0;
  std::string parameters_json;         ///< the case's campaign parameters, a JSON object
  std::vector<ChannelStats> channels;  ///< in the order they were written
  std::vector<core::Table> tables;     ///< decay cycles, offset curves ... as written
};

/// Reads every case's status and statistics, cases and channels in the order written.
/// Throws core::FileError naming the file if it cannot be opened, is not HDF5, is not a
/// FloatSweep results file (missing format attr), is of a newer format version, or lacks
/// a part of the layout it needs.
std::vector<CaseSummary> read_summaries(const std::string& path);

/// What a case was run from, beyond its summary: what resume compares and recomputes.
struct CaseInput {
  std::string yaml;            ///< /cases/<id>/input: the case YAML as it was run
  std::vector<double> time_s;  ///< /cases/<id>/time; empty when the case has none
};

/// Reads case `id` of the results file PATH. Throws core::FileError as read_summaries does,
/// and when the case or its input is missing.
CaseInput read_case_input(const std::string& path, const std::string& id);

}  // namespace floatsweep::io
