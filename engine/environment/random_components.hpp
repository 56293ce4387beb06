#pragma once
// Frequencies and phases of a random-phase record, drawn reproducibly: one frequency inside
// each bin and one phase per component, from std::mt19937_64 (whose output sequence the C++
// standard fixes, so the same seed gives the same record on every platform).
//
// Draw order, for bins j = 0, 1, ..., N-1 in increasing frequency: two consecutive 64-bit
// outputs x1, x2 of std::mt19937_64(seed); u = ((x >> 12) + 0.5) / 2^52 maps each to the open
// interval (0, 1) (the top 52 bits; exact in double, never 0 or 1); then
//   frequency_j = lo_j + u1 (hi_j - lo_j),   phase_j = 2 pi u2.
// std::uniform_real_distribution is not used: its algorithm is implementation-defined.

#include <cstdint>
#include <vector>

namespace floatsweep::engine::environment {

/// How bins divide [lo, hi].
enum class BinSpacing {
  linear,      ///< N bins of equal width (hi - lo) / N
  logarithmic  ///< N bins of equal ratio (hi / lo)^(1/N); needs lo > 0
};

/// One drawn component: frequency (in the units of the bin edges), its bin's width, and phase.
struct DrawnComponent {
  double frequency = 0.0;  ///< inside its bin, strictly between the edges
  double bin_width = 0.0;  ///< hi_j - lo_j, same units as frequency
  double phase_rad = 0.0;  ///< in (0, 2 pi)
};

/// Maps a 64-bit integer to the open interval (0, 1), using its top 52 bits: ((bits >> 12) + 0.5) /
/// 2^52.
double unit_interval(std::uint64_t bits);

/// Draws `count` components over [lo, hi] (see the draw order above). Throws
/// core::InputError if count < 1, lo >= hi, or lo <= 0 with logarithmic spacing.
std::vector<DrawnComponent> draw_components(double lo, double hi, int count, BinSpacing spacing,
                                            std::uint64_t seed);

}  // namespace floatsweep::engine::environment
