#include "engine/post/spectrum.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace floatsweep::engine::post {

namespace {

constexpr std::size_t kMinSamples = 16;

/// An r2c plan bound to its own input/output buffers; planning and destruction are serialised.
class RealFftPlan {
 public:
  explicit RealFftPlan(std::size_t n) : in_(n), out_(n / 2 + 1) {
    std::lock_guard lock(fftw_planner_mutex());
    // std::complex<double> is layout-compatible with fftw_complex (FFTW manual, section 4.1.1).
    plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(n), in_.data(),
                                 reinterpret_cast<fftw_complex*>(out_.data()), FFTW_ESTIMATE);
    if (plan_ == nullptr) throw std::runtime_error("welch_spectrum: FFTW planning failed");
  }
  ~RealFftPlan() {
    std::lock_guard lock(fftw_planner_mutex());
    fftw_destroy_plan(plan_);
  }
  RealFftPlan(const RealFftPlan&) = delete;
  RealFftPlan& operator=(const RealFftPlan&) = delete;

  std::vector<double>& input() { return in_; }
  const std::vector<std::complex<double>>& output() const { return out_; }
  void execute() { fftw_execute(plan_); }  // thread-safe in FFTW

 private:
  std::vector<double> in_;
  std::vector<std::complex<double>> out_;
  fftw_plan plan_ = nullptr;
};

std::size_t automatic_segment_length(std::size_t n) {
  // K segments of length L at 50 % overlap span (K + 1) L / 2 samples: K = 8 gives L = 2N/9.
  const double target = 2.0 * static_cast<double>(n) / 9.0;
  const double exponent = std::round(std::log2(std::max(target, 1.0)));
  const auto length = static_cast<std::size_t>(std::ldexp(1.0, static_cast<int>(exponent)));
  return std::clamp(length, kMinSamples, n);
}

/// Writes the linearly detrended, Hann-windowed segment into `out`.
void detrend_and_window(std::span<const double> seg, std::span<const double> window,
                        std::vector<double>& out) {
  const std::size_t n = seg.size();
  const double centre = 0.5 * static_cast<double>(n - 1);
  double mean = 0.0;
  for (double v : seg) mean += v;
  mean /= static_cast<double>(n);
  // Least-squares slope about the centre index, where it is uncorrelated with the mean.
  double sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) sxy += (static_cast<double>(i) - centre) * (seg[i] - mean);
  const double nd = static_cast<double>(n);
  const double sxx = nd * (nd * nd - 1.0) / 12.0;
  const double slope = sxy / sxx;
  for (std::size_t i = 0; i < n; ++i)
    out[i] = (seg[i] - mean - slope * (static_cast<double>(i) - centre)) * window[i];
}

}  // namespace

std::mutex& fftw_planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

core::Spectrum welch_spectrum(std::span<const double> x, double dt_s, WelchOptions options) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0)
    throw std::invalid_argument("welch_spectrum: dt_s must be finite and > 0, got " +
                                std::to_string(dt_s));
  if (!(options.overlap >= 0.0 && options.overlap < 1.0))
    throw std::invalid_argument("welch_spectrum: overlap must be in [0, 1), got " +
                                std::to_string(options.overlap));
  if (options.segment_length == 1)
    throw std::invalid_argument("welch_spectrum: segment_length must be 0 (automatic) or >= 2");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw std::invalid_argument("welch_spectrum: non-finite sample at index " +
                                  std::to_string(i));

  core::Spectrum result;
  const std::size_t n = x.size();
  if (n < kMinSamples) return result;

  std::size_t length = options.segment_length == 0 ? automatic_segment_length(n)
                                                   : std::min(options.segment_length, n);
  length -= length % 2;  // even: the last bin is then exactly Nyquist
  const auto shared = static_cast<std::size_t>(std::round(options.overlap * length));
  const std::size_t step = std::max<std::size_t>(1, length - shared);
  const std::size_t segments = 1 + (n - length) / step;

  std::vector<double> window(length);
  double window_power = 0.0;
  for (std::size_t i = 0; i < length; ++i) {
    // Periodic ("DFT-even") Hann: the usual choice for spectral estimation.
    window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / length);
    window_power += window[i] * window[i];
  }

  RealFftPlan plan(length);
  const std::size_t bins = length / 2 + 1;
  std::vector<double> sum(bins, 0.0);
  for (std::size_t k = 0; k < segments; ++k) {
    detrend_and_window(x.subspan(k * step, length), window, plan.input());
    plan.execute();
    for (std::size_t j = 0; j < bins; ++j) sum[j] += std::norm(plan.output()[j]);
  }

  // Two-sided density in rad/s is |X|^2 dt / (2 pi sum(w^2)); one-sided doubles it in every bin.
  const double scale = dt_s / (std::numbers::pi * window_power * static_cast<double>(segments));
  const double d_omega = 2.0 * std::numbers::pi / (static_cast<double>(length) * dt_s);
  result.omega_rad_s.resize(bins);
  result.density.resize(bins);
  for (std::size_t j = 0; j < bins; ++j) {
    result.omega_rad_s[j] = static_cast<double>(j) * d_omega;
    result.density[j] = sum[j] * scale;
  }
  return result;
}

}  // namespace floatsweep::engine::post
