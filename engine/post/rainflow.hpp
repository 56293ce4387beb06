#pragma once
// Rainflow counting of a load history as ASTM E1049-85 (reapproved 2017), "Standard
// Practices for Cycle Counting in Fatigue Analysis", section 5.4.4, defines it: the history
// reduced to its reversals, ranges counted by the three-point rule with the starting point
// kept, so that a range holding the start counts as a half cycle, and every range left over
// at the end (the residue) counted as a half cycle (step 6 of the standard).

#include <cstddef>
#include <span>
#include <vector>

namespace floatsweep::engine::post {

/// One counted range.
struct RainflowCycle {
  double range = 0.0;  ///< |peak - valley|, units of the history
  double mean = 0.0;   ///< (peak + valley) / 2, units of the history
  double count = 0.0;  ///< 1 (a full cycle) or 0.5 (a half cycle)
};

/// The peaks and valleys of x in order: the first and last samples, and every sample where
/// the slope changes sign; a plateau (equal neighbours) is one reversal. Non-finite samples
/// throw std::invalid_argument.
std::vector<double> reversals(std::span<const double> x);

/// The rainflow count of x (ASTM E1049-85 5.4.4), cycles in the order the standard counts
/// them: full and half cycles as they close, then the residue's half cycles from the start.
std::vector<RainflowCycle> rainflow(std::span<const double> x);

/// The same, from a history already reduced to reversals (reversals(x)).
std::vector<RainflowCycle> rainflow_of_reversals(std::span<const double> peaks_and_valleys);

/// A histogram of the counted ranges: `bins` equal bins from 0 to the largest range.
struct RangeHistogram {
  std::vector<double> range_lower;  ///< lower edge of each bin, units of the history
  std::vector<double> range_upper;  ///< upper edge of each bin
  std::vector<double> cycles;       ///< cycles counted in it (half cycles as 0.5)
};

/// Ranges on a bin's upper edge count in that bin; an empty count gives empty bins.
RangeHistogram range_histogram(std::span<const RainflowCycle> cycles, std::size_t bins);

}  // namespace floatsweep::engine::post
