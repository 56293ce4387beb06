// Tests of post/spectrum: references are analytic spectra (white noise, a synthesised Gaussian
// bell, a sine's variance A^2/2) or variances computed here directly from the samples.

#include "engine/post/spectrum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace floatsweep::engine::post {
namespace {

constexpr double kPi = std::numbers::pi;

double trapezoid(const core::Spectrum& s) {
  double sum = 0.0;
  for (std::size_t i = 1; i < s.density.size(); ++i)
    sum += 0.5 * (s.density[i] + s.density[i - 1]) * (s.omega_rad_s[i] - s.omega_rad_s[i - 1]);
  return sum;
}

double population_variance(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(x.size());
}

std::vector<double> white_noise(std::size_t n, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = normal(rng);
  return x;
}

// Reference: white noise of variance sigma^2 sampled at dt has the flat one-sided density
// sigma^2 dt / pi in rad/s. With 2^20 samples (7 automatic segments, 131073 bins) the mean level
// has a sampling error ~0.1 %, allowed 2 %; each of 16 bands (8192 bins, ~5500 independent
// estimates after Hann/overlap correlation, relative error ~0.5 %) is allowed 3 %. The trapezoid
// integral must equal the sample variance computed here within 1 %.
TEST(WelchSpectrum, WhiteNoiseIsFlatAndIntegratesToVariance) {
  const double sigma = 1.7, dt = 0.1;
  const std::vector<double> x = white_noise(std::size_t{1} << 20, sigma, 42);
  const core::Spectrum s = welch_spectrum(x, dt);
  ASSERT_GT(s.density.size(), 1000u);
  ASSERT_EQ(s.omega_rad_s.size(), s.density.size());
  EXPECT_EQ(s.omega_rad_s.front(), 0.0);
  EXPECT_NEAR(s.omega_rad_s.back(), kPi / dt, 1e-12 * kPi / dt);

  const double level = sigma * sigma * dt / kPi;
  const std::size_t bins = s.density.size();
  double mean = 0.0;
  for (std::size_t i = 1; i + 1 < bins; ++i) mean += s.density[i];
  mean /= static_cast<double>(bins - 2);
  EXPECT_NEAR(mean, level, 0.02 * level);

  const std::size_t bands = 16, width = (bins - 1) / bands;
  for (std::size_t b = 0; b < bands; ++b) {
    double band = 0.0;
    for (std::size_t i = b * width + 1; i <= (b + 1) * width; ++i) band += s.density[i];
    EXPECT_NEAR(band / static_cast<double>(width), level, 0.03 * level) << "band " << b;
  }
  EXPECT_NEAR(trapezoid(s), population_variance(x), 0.01 * population_variance(x));
}

// Reference: a Gaussian bell S(w) = V / (sqrt(2 pi) s) exp(-(w - wp)^2 / (2 s^2)), synthesised
// here as 400 cosines with random phases, random frequencies inside 400 cells covering wp +- 6 s
// and amplitudes sqrt(2 * integral of S over the cell) (erf), so the process variance is V.
// Tolerances: the sample variance of a record T of a process of bandwidth s has relative error
// ~sqrt(sqrt(pi) / (s T)) = 0.9 %, allowed 4 %. With 4096-sample segments (255 of them) each bin
// has ~6.5 % error and the window bias at the peak is ~0.5 (0.58 dw / s)^2 = 0.02 %; the ratio
// estimate / S averaged over the 53 bins within wp +- s (~35 independent) has ~1.1 % error,
// allowed 5 %. The spectral centroid must be wp within 1 %.
TEST(WelchSpectrum, SynthesisedBellSpectrumIsRecovered) {
  const double variance = 1.0, wp = 0.6, width = 0.08, dt = 0.5;
  const auto bell = [&](double w) {
    return variance / (std::sqrt(2.0 * kPi) * width) *
           std::exp(-(w - wp) * (w - wp) / (2.0 * width * width));
  };
  const auto cumulative = [&](double w) {
    return 0.5 * variance * std::erf((w - wp) / (std::sqrt(2.0) * width));
  };

  const std::size_t n = std::size_t{1} << 19, components = 400;
  const double lo = wp - 6.0 * width, cell = 12.0 * width / components;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> x(n, 0.0);
  double target_variance = 0.0;
  for (std::size_t j = 0; j < components; ++j) {
    const double a = lo + j * cell;
    const double power = cumulative(a + cell) - cumulative(a);
    target_variance += power;
    const double amplitude = std::sqrt(2.0 * power);
    const double omega = a + unit(rng) * cell;
    // Rotating phasor instead of cos() per sample: exact to ~n * eps, and fast.
    std::complex<double> z = std::polar(amplitude, 2.0 * kPi * unit(rng));
    const std::complex<double> rotate = std::polar(1.0, omega * dt);
    for (double& v : x) {
      v += z.real();
      z *= rotate;
    }
  }
  const double sample_variance = population_variance(x);
  EXPECT_NEAR(sample_variance, target_variance, 0.04 * target_variance);

  const core::Spectrum s = welch_spectrum(x, dt, {.segment_length = 4096, .overlap = 0.5});
  EXPECT_NEAR(trapezoid(s), sample_variance, 0.01 * sample_variance);

  double ratio = 0.0, moment0 = 0.0, moment1 = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.density.size(); ++i) {
    const double w = s.omega_rad_s[i];
    if (std::abs(w - wp) <= width) {
      ratio += s.density[i] / bell(w);
      ++count;
    }
    if (std::abs(w - wp) <= 4.0 * width) {
      moment0 += s.density[i];
      moment1 += w * s.density[i];
    }
  }
  ASSERT_GT(count, 40u);
  EXPECT_NEAR(ratio / static_cast<double>(count), 1.0, 0.05);
  EXPECT_NEAR(moment1 / moment0, wp, 0.01 * wp);
}

// Reference: linear detrending removes any constant and any linear ramp from each segment
// exactly, so a sine plus offset plus ramp must give the sine's own spectrum (to round-off), and
// its integral must be the sine's variance A^2 / 2 (within 2 %: detrending removes the sine's
// small projection on a line over a 12.8-period segment).
TEST(WelchSpectrum, OffsetAndRampAreRemoved) {
  const double amplitude = 1.3, period = 8.0, dt = 0.1;
  const std::size_t n = 8192;
  std::vector<double> sine(n), contaminated(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = i * dt;
    sine[i] = amplitude * std::sin(2.0 * kPi * t / period);
    contaminated[i] = sine[i] + 5.0 + 0.003 * t;
  }
  const WelchOptions options{.segment_length = 1024, .overlap = 0.5};
  const core::Spectrum clean = welch_spectrum(sine, dt, options);
  const core::Spectrum dirty = welch_spectrum(contaminated, dt, options);
  ASSERT_EQ(clean.density.size(), dirty.density.size());

  const auto peak = [](const core::Spectrum& s) {
    return std::max_element(s.density.begin(), s.density.end()) - s.density.begin();
  };
  ASSERT_EQ(peak(clean), peak(dirty));
  const double peak_value = clean.density[peak(clean)];
  EXPECT_NEAR(dirty.density[peak(dirty)], peak_value, 1e-9 * peak_value);
  const double d_omega = clean.omega_rad_s[1] - clean.omega_rad_s[0];
  EXPECT_NEAR(dirty.omega_rad_s[peak(dirty)], 2.0 * kPi / period, d_omega);
  for (std::size_t i = 0; i < 5; ++i)  // the low bins an undetrended ramp would flood
    EXPECT_NEAR(dirty.density[i], clean.density[i], 1e-9 * peak_value) << "bin " << i;
  const double sine_variance = amplitude * amplitude / 2.0;
  EXPECT_NEAR(trapezoid(dirty), sine_variance, 0.02 * sine_variance);
}

// Reference: the documented frequency grid, 0 to pi/dt in steps of 2 pi / (L dt).
TEST(WelchSpectrum, ShortSignalsAndGrid) {
  const std::vector<double> fifteen(15, 1.0);
  EXPECT_TRUE(welch_spectrum(fifteen, 0.1).density.empty());
  EXPECT_TRUE(welch_spectrum(fifteen, 0.1).omega_rad_s.empty());
  EXPECT_TRUE(welch_spectrum(std::vector<double>{}, 0.1).density.empty());

  const std::vector<double> sixteen = white_noise(16, 1.0, 3);
  const core::Spectrum s16 = welch_spectrum(sixteen, 0.25);
  ASSERT_EQ(s16.density.size(), 9u);
  EXPECT_NEAR(s16.omega_rad_s.back(), kPi / 0.25, 1e-12);

  const std::vector<double> x = white_noise(5000, 1.0, 4);
  const core::Spectrum odd = welch_spectrum(x, 0.2, {.segment_length = 1001, .overlap = 0.5});
  ASSERT_EQ(odd.density.size(), 501u);  // 1001 reduced to 1000 samples
  EXPECT_NEAR(odd.omega_rad_s[1], 2.0 * kPi / (1000 * 0.2), 1e-12);
  EXPECT_NEAR(odd.omega_rad_s.back(), kPi / 0.2, 1e-12);
}

// Reference: a constant has no variance, so its spectrum is zero everywhere.
TEST(WelchSpectrum, ConstantSignalHasZeroSpectrum) {
  const std::vector<double> x(4096, 0.1);
  const core::Spectrum s = welch_spectrum(x, 0.1);
  ASSERT_FALSE(s.density.empty());
  for (double d : s.density) EXPECT_LE(std::abs(d), 1e-25);
}

TEST(WelchSpectrum, InvalidInputThrows) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welch_spectrum(x, 0.0), std::invalid_argument);
  EXPECT_THROW(welch_spectrum(x, -1.0), std::invalid_argument);
  EXPECT_THROW(welch_spectrum(x, 0.1, {.segment_length = 1}), std::invalid_argument);
  EXPECT_THROW(welch_spectrum(x, 0.1, {.segment_length = 0, .overlap = 1.0}),
               std::invalid_argument);
  EXPECT_THROW(welch_spectrum(x, 0.1, {.segment_length = 0, .overlap = -0.1}),
               std::invalid_argument);
  std::vector<double> with_nan(100, 1.0);
  with_nan[50] = std::nan("");
  EXPECT_THROW(welch_spectrum(with_nan, 0.1), std::invalid_argument);
}

// Reference: the same call made serially. Many threads planning FFTs of different sizes at once
// must give identical results (planning is serialised, execution is not).
TEST(WelchSpectrum, ConcurrentCallsMatchSerial) {
  const std::vector<double> x = white_noise(1 << 14, 1.0, 5);
  const std::vector<std::size_t> lengths{64, 128, 256, 512, 1024, 2048, 96, 200};
  std::vector<core::Spectrum> serial;
  for (std::size_t l : lengths) serial.push_back(welch_spectrum(x, 0.1, {.segment_length = l}));

  std::vector<core::Spectrum> parallel(lengths.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < lengths.size(); ++k)
    threads.emplace_back([&, k] {
      for (int repeat = 0; repeat < 20; ++repeat)
        parallel[k] = welch_spectrum(x, 0.1, {.segment_length = lengths[k]});
    });
  for (std::thread& t : threads) t.join();
  for (std::size_t k = 0; k < lengths.size(); ++k)
    EXPECT_EQ(parallel[k].density, serial[k].density) << "segment length " << lengths[k];
}

}  // namespace
}  // namespace floatsweep::engine::post
