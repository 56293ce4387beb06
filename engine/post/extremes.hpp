#pragma once
// The most probable maximum (MPM) of a recorded channel over its record: from the Rayleigh
// distribution of a narrow-band Gaussian's peaks and the number of zero-up-crossings, and
// from a two-parameter Weibull distribution fitted to the peaks.

#include <cstddef>
#include <span>
#include <vector>

namespace floatsweep::engine::post {

/// Up-crossings of `level`: x[i] < level <= x[i+1].
std::size_t upcrossings(std::span<const double> x, double level);

/// The largest excess over `level` between each two consecutive up-crossings of it (one
/// peak per cycle; the parts before the first and after the last up-crossing are left out).
std::vector<double> cycle_peaks(std::span<const double> x, double level);

/// Rayleigh MPM of N peaks: mean + std sqrt(2 ln N) (the value a Rayleigh peak exceeds
/// with probability 1/N); NaN for N < 2.
double rayleigh_mpm(double mean, double std, std::size_t n_peaks);

/// F(x) = 1 - exp(-(x / scale)^shape), x > 0.
struct WeibullFit {
  double shape = 0.0;  ///< (-)
  double scale = 0.0;  ///< units of the samples
};

/// Maximum-likelihood fit to positive samples (non-positive ones are left out). NaN
/// parameters for fewer than two positive samples or samples all equal.
WeibullFit fit_weibull(std::span<const double> samples);

/// The MPM of the largest of n Weibull samples, the value exceeded with probability 1/n:
/// scale (ln n)^(1 / shape); NaN for n < 2.
double weibull_mpm(const WeibullFit& fit, std::size_t n);

/// A channel's extremes over its record.
struct ChannelExtremes {
  double mean = 0.0, std = 0.0, max = 0.0;  ///< units of the channel
  std::size_t upcrossings = 0;              ///< of the mean
  double rayleigh_mpm = 0.0;                ///< rayleigh_mpm(mean, std, upcrossings)
  WeibullFit weibull;                       ///< of cycle_peaks(x, mean)
  double weibull_mpm = 0.0;                 ///< mean + weibull_mpm(weibull, peaks)
};

/// Throws std::invalid_argument for an empty record or a non-finite sample.
ChannelExtremes channel_extremes(std::span<const double> x);

}  // namespace floatsweep::engine::post
