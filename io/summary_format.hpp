#pragma once
// `floatsweep summary` output: a table for people and JSON for programs.

#include <string>
#include <vector>

#include "io/results_reader.hpp"

namespace floatsweep::io {

/// Table for humans: one block per case (id, status, wall time, error if any), then rows
/// channel | units | mean | std | min | max | Tz [s] (the core::kStatisticFields with a
/// summary heading), columns aligned across all blocks,
/// numbers in %.5g style. Blocks are separated by a blank line; ends with a newline.
std::string format_summary_table(const std::vector<CaseSummary>& cases);

/// The contract's JSON, on one line without a trailing newline:
/// {"cases": {"<id>": {"status": "done", "channels": {"<channel>": {"mean": .., "std": ..,
///  "min": .., "max": .., "skewness": .., "kurtosis": .., "zero_upcrossing_period": ..}}}}}
/// (the core::kStatisticFields marked in_summary_json, in their order).
/// Failed cases also have "error" (after "status"). Numbers are shortest round-trip; NaN and
/// infinities are null.
std::string format_summary_json(const std::vector<CaseSummary>& cases);

}  // namespace floatsweep::io
