#pragma once
// A finished case as the campaign index (OUT.h5) lists it: status, error, wall time and a
// few statistics per channel. Made from a case's results in memory or read back from its
// per-case file (resume); both give the same numbers, bit for bit.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/results.hpp"
#include "io/campaign_index.hpp"
#include "io/results_writer.hpp"

namespace floatsweep::scheduler {

/// One value per io::kTableStatistics entry, in that order.
using TableValues = std::array<double, io::kTableStatistics.size()>;

struct ChannelValues {
  std::string name;   ///< e.g. "connections/hawser/tension"
  std::string units;  ///< the channel's units
  TableValues values{};
};

struct CaseRow {
  bool done = false;
  std::string error;  ///< "" when done
  double wall_time_s = 0.0;
  /// Empty for a failed case: statistics of a run cut short would mislead a plot.
  std::vector<ChannelValues> channels;
};

CaseRow row_from_results(const core::CaseResults& results);

/// A per-case file as resume sees it.
struct StoredCase {
  CaseRow row;
  std::string parameters_json;  ///< the /cases/<id> `parameters` attribute
  std::string input;            ///< the case YAML it was run with
};

/// Reads OUT.h5.d/<id>.h5. Nothing when it is missing, not a complete FloatSweep results
/// file, or does not hold exactly case `id` with a status; `why` then says what is wrong
/// (empty for a missing file).
std::optional<StoredCase> read_stored_case(const std::string& file, const std::string& id,
                                           std::string& why);

/// The `parameters` attribute the results writer stores for these parameters (JSON):
/// resume compares it with a stored case's.
using io::parameters_json;

}  // namespace floatsweep::scheduler
