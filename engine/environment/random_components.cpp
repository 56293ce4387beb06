#include "engine/environment/random_components.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "engine/core/errors.hpp"

namespace floatsweep::engine::environment {

double unit_interval(std::uint64_t bits) {
  // 52 bits plus one half: (k + 0.5) is exact below 2^52, so u is never 0 or 1.
  constexpr double kTwoToMinus52 = 1.0 / 4503599627370496.0;  // 2^-52
  return (static_cast<double>(bits >> 12) + 0.5) * kTwoToMinus52;
}

std::vector<DrawnComponent> draw_components(double lo, double hi, int count, BinSpacing spacing,
                                            std::uint64_t seed) {
  if (count < 1)
    throw core::InputError({}, "at least one frequency component", std::to_string(count));
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
    throw core::InputError({}, "a frequency range lo < hi",
                           std::to_string(lo) + " to " + std::to_string(hi));
  if (spacing == BinSpacing::logarithmic && !(lo > 0.0))
    throw core::InputError({}, "a positive lower frequency for logarithmic bins",
                           std::to_string(lo));

  std::mt19937_64 engine(seed);
  std::vector<DrawnComponent> out(static_cast<std::size_t>(count));
  const double n = static_cast<double>(count);
  for (int j = 0; j < count; ++j) {
    double edge_lo = 0.0, edge_hi = 0.0;
    if (spacing == BinSpacing::linear) {
      // Edges from the index (not accumulated) so the last edge is hi to rounding.
      edge_lo = lo + (hi - lo) * (j / n);
      edge_hi = lo + (hi - lo) * ((j + 1) / n);
    } else {
      const double log_ratio = std::log(hi / lo);
      edge_lo = lo * std::exp(log_ratio * (j / n));
      edge_hi = lo * std::exp(log_ratio * ((j + 1) / n));
    }
    const double u_frequency = unit_interval(engine());
    const double u_phase = unit_interval(engine());
    auto& c = out[static_cast<std::size_t>(j)];
    c.bin_width = edge_hi - edge_lo;
    c.frequency = edge_lo + u_frequency * c.bin_width;
    c.phase_rad = 2.0 * std::numbers::pi * u_phase;
  }
  return out;
}

}  // namespace floatsweep::engine::environment
