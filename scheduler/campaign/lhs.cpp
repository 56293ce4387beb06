#include "scheduler/campaign/lhs.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace floatsweep::scheduler {

double unit_interval(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  // 2^64 - threshold is a multiple of n, so r % n is uniform over the accepted draws.
  const std::uint64_t threshold = (0 - n) % n;
  std::uint64_t r = rng();
  while (r < threshold) r = rng();
  return r % n;
}

std::vector<std::vector<double>> latin_hypercube(std::size_t samples, std::size_t dimensions,
                                                 std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> points(samples, std::vector<double>(dimensions));
  const double n = static_cast<double>(samples);
  std::vector<std::size_t> strata(samples);
  for (std::size_t d = 0; d < dimensions; ++d) {
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    for (std::size_t i = samples; i-- > 1;) std::swap(strata[i], strata[uniform_below(rng, i + 1)]);
    for (std::size_t k = 0; k < samples; ++k) {
      const double x = (static_cast<double>(strata[k]) + unit_interval(rng())) / n;
      // Rounding could land on the upper edge; keep the point inside its stratum.
      const double upper = static_cast<double>(strata[k] + 1) / n;
      points[k][d] = x < upper ? x : std::nextafter(upper, 0.0);
    }
  }
  return points;
}

}  // namespace floatsweep::scheduler
