#pragma once
// One-number summaries of a recorded channel: moments, extremes, zero-up-crossing period and the
// Rayleigh most probable maximum built from them.

#include <cstddef>
#include <span>

#include "engine/core/results.hpp"

namespace floatsweep::engine::post {

/// Statistics of a uniformly sampled signal `x` (any units; sample interval `dt_s` in s).
///
/// - mean, min, max in the units of `x`; std is the population standard deviation (divides by N).
/// - skewness = m3 / m2^1.5 and kurtosis = m4 / m2^2 from central moments (kurtosis is not excess:
///   3 for a Gaussian, 1.5 for a sine).
/// - zero_upcrossing_period_s (s): an up-crossing of the mean is x[i] < mean <= x[i+1], timed by
///   linear interpolation between the samples; the period is the time between the first and the
///   last up-crossing divided by (number of up-crossings - 1); NaN if there are fewer than 2.
/// - A constant signal (min == max) has std 0 and, by definition here, skewness 0 and kurtosis 0
///   (the ratios are 0/0); its period is NaN.
///
/// Throws std::invalid_argument for an empty signal, a non-finite sample, or dt_s not finite and >
/// 0.
core::Statistics compute_statistics(std::span<const double> x, double dt_s);

/// Rayleigh most probable maximum over `duration_s` (s): mean + std * sqrt(2 ln(duration_s / Tz)),
/// in the units of the signal, with Tz = s.zero_upcrossing_period_s.
/// Returns 0 when it is undefined: Tz not finite or <= 0, or duration_s not finite or < Tz.
double rayleigh_mpm(const core::Statistics& s, double duration_s);

}  // namespace floatsweep::engine::post
