#pragma once
// Power spectral density estimates of recorded channels (Welch's method, FFTW).

#include <cstddef>
#include <mutex>
#include <span>

#include "engine/core/results.hpp"

namespace floatsweep::engine::post {

/// Options of welch_spectrum.
struct WelchOptions {
  /// Samples per segment; 0 = automatic: the power of two nearest (in log2) to 2N/9, which gives
  /// about 8 segments at 50 % overlap, clamped to [16, N]. A given length is clamped to N and an
  /// odd one is reduced by one, so that the last bin is the Nyquist frequency.
  std::size_t segment_length = 0;
  double overlap = 0.5;  ///< fraction of a segment shared by neighbours, in [0, 1)
};

/// One-sided power spectral density of `x` (sample interval `dt_s`, s) by Welch's method.
///
/// Each segment is linearly detrended (least-squares line removed, so offsets and slow drifts do
/// not leak into the low bins), multiplied by a periodic Hann window and transformed with an
/// FFTW r2c plan; the periodograms are averaged. Trailing samples that do not fill a segment are
/// dropped.
///
/// omega_rad_s runs from 0 to the Nyquist frequency pi/dt_s in steps of 2 pi/(L dt_s);
/// density is in (units of x)^2 s/rad. Every bin, DC and Nyquist included, holds the one-sided
/// density (twice the two-sided one), so the TRAPEZOIDAL integral over omega equals the average
/// window-weighted variance of the detrended segments, i.e. the variance of a stationary signal.
///
/// Returns an empty spectrum for fewer than 16 samples. Throws std::invalid_argument for dt_s not
/// finite and > 0, a non-finite sample, segment_length == 1, or overlap outside [0, 1).
/// Thread-safe: plan creation and destruction lock fftw_planner_mutex().
core::Spectrum welch_spectrum(std::span<const double> x, double dt_s, WelchOptions options = {});

/// The one mutex guarding FFTW's (non-thread-safe) planner. Any code in the engine that calls
/// fftw_plan_* or fftw_destroy_plan must hold it; fftw_execute needs no lock.
std::mutex& fftw_planner_mutex();

}  // namespace floatsweep::engine::post
