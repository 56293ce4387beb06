#pragma once
// `floatsweep summary OUT.h5` for a campaign index: the case table (id, status, the
// parameters, wall time, errors) and then, per channel, the chosen statistics of every
// case, read from the index's /campaign tables alone (no per-case file is opened).

#include <string>
#include <vector>

namespace floatsweep::scheduler {

/// The text `floatsweep summary` prints. `channels` and `statistics` select (empty: all);
/// statistics are among io::kTableStatistics. Throws core::InputError naming an unknown
/// channel or statistic with the ones there are, core::FileError for an unreadable file.
std::string format_campaign_summary(const std::string& index_path,
                                    const std::vector<std::string>& channels,
                                    const std::vector<std::string>& statistics);

}  // namespace floatsweep::scheduler
