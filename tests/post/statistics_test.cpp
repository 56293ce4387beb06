// Tests of post/statistics: every reference is analytic (moments of a sine, of a Gaussian) or
// published (the Rayleigh factor), never a number taken from the code.

#include "engine/post/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace floatsweep::engine::post {
namespace {

// Reference: a sine A sin(2 pi t / T + phi) sampled uniformly over whole periods has exactly
// mean 0, variance A^2/2, third moment 0 and fourth moment 3A^4/8 (kurtosis 1.5), extremes +-A
// (to within cos(pi / samples-per-period)) and one up-crossing per period T.
TEST(Statistics, SineOfManyWholePeriods) {
  const double amplitude = 2.5, period = 12.5, dt = 0.05;
  const int per_period = 250, periods = 400;  // dt * per_period == period
  std::vector<double> x(per_period * periods);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = amplitude * std::sin(2.0 * std::numbers::pi * i * dt / period + 0.3);

  const core::Statistics s = compute_statistics(x, dt);
  EXPECT_EQ(s.samples, x.size());
  EXPECT_NEAR(s.mean, 0.0, 1e-3 * amplitude);
  EXPECT_NEAR(s.std, amplitude / std::sqrt(2.0), 1e-3 * amplitude / std::sqrt(2.0));
  EXPECT_NEAR(s.min, -amplitude, 1e-3 * amplitude);
  EXPECT_NEAR(s.max, amplitude, 1e-3 * amplitude);
  EXPECT_NEAR(s.skewness, 0.0, 1e-3);
  EXPECT_NEAR(s.kurtosis, 1.5, 1.5e-3);
  EXPECT_NEAR(s.zero_upcrossing_period_s, period, 1e-3 * period);
}

// Reference: for N independent Gaussian samples of variance sigma^2 the sample mean, variance,
// skewness and kurtosis have standard errors sigma/sqrt(N), sigma^2 sqrt(2/N), sqrt(6/N) and
// sqrt(24/N); each check allows 4 standard errors (a 6e-5 chance of failing for a random seed).
// The period reference is the up-crossing probability of independent samples (below).
TEST(Statistics, GaussianWhiteNoiseMoments) {
  const double sigma = 1.7;
  const std::size_t n = 1 << 20;
  std::mt19937_64 rng(20240607);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = normal(rng);

  const core::Statistics s = compute_statistics(x, 0.1);
  const double nd = static_cast<double>(n);
  EXPECT_NEAR(s.mean, 0.0, 4.0 * sigma / std::sqrt(nd));
  EXPECT_NEAR(s.std * s.std, sigma * sigma, 4.0 * sigma * sigma * std::sqrt(2.0 / nd));
  EXPECT_NEAR(s.skewness, 0.0, 4.0 * std::sqrt(6.0 / nd));
  EXPECT_NEAR(s.kurtosis, 3.0, 4.0 * std::sqrt(24.0 / nd));
  // Independent samples: P(x[i] < mean <= x[i+1]) = 1/4, so Tz = 4 dt; ~262000 up-crossings
  // give a relative sampling error ~0.2 %, allowed 1 %.
  EXPECT_NEAR(s.zero_upcrossing_period_s, 0.4, 0.004);
}

// Reference: the definition in the header (constant signal: std, skewness, kurtosis 0, period
// NaN), with a value (0.1) that is not exactly representable, so a naive mean would not be exact.
TEST(Statistics, ConstantSignal) {
  const std::vector<double> x(1000, 0.1);
  const core::Statistics s = compute_statistics(x, 0.5);
  EXPECT_EQ(s.mean, 0.1);
  EXPECT_EQ(s.min, 0.1);
  EXPECT_EQ(s.max, 0.1);
  EXPECT_EQ(s.std, 0.0);
  EXPECT_EQ(s.skewness, 0.0);
  EXPECT_EQ(s.kurtosis, 0.0);
  EXPECT_TRUE(std::isnan(s.zero_upcrossing_period_s));
  EXPECT_EQ(s.samples, 1000u);
}

// Reference: a monotonic ramp crosses its mean once, a single sample not at all; both have
// fewer than 2 up-crossings, so the period is NaN.
TEST(Statistics, FewerThanTwoUpcrossingsGivesNaNPeriod) {
  std::vector<double> ramp(101);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = -1.0 + 0.02 * i;
  EXPECT_TRUE(std::isnan(compute_statistics(ramp, 0.1).zero_upcrossing_period_s));
  const std::vector<double> one{3.0};
  const core::Statistics s = compute_statistics(one, 0.1);
  EXPECT_EQ(s.mean, 3.0);
  EXPECT_TRUE(std::isnan(s.zero_upcrossing_period_s));
}

TEST(Statistics, InvalidInputThrows) {
  const std::vector<double> empty;
  EXPECT_THROW(compute_statistics(empty, 0.1), std::invalid_argument);
  const std::vector<double> x{1.0, 2.0, 3.0};
  EXPECT_THROW(compute_statistics(x, 0.0), std::invalid_argument);
  EXPECT_THROW(compute_statistics(x, -0.1), std::invalid_argument);
  EXPECT_THROW(compute_statistics(x, std::nan("")), std::invalid_argument);
  const std::vector<double> with_nan{1.0, std::nan(""), 3.0};
  EXPECT_THROW(compute_statistics(with_nan, 0.1), std::invalid_argument);
}

// Reference: the Rayleigh factor for a 3 h storm with Tz = 10 s (1080 cycles),
// sqrt(2 ln 1080) = sqrt(2 * 6.98472) = 3.7376, evaluated by hand, not by the code.
TEST(RayleighMpm, ThreeHourStormFactor) {
  core::Statistics s;
  s.mean = 0.0;
  s.std = 1.0;
  s.zero_upcrossing_period_s = 10.0;
  EXPECT_NEAR(rayleigh_mpm(s, 3.0 * 3600.0), 3.7376, 5e-5);
  s.mean = 2.0;
  s.std = 0.5;
  EXPECT_NEAR(rayleigh_mpm(s, 3.0 * 3600.0), 2.0 + 0.5 * 3.7376, 5e-5);
}

// Reference: the documented convention, 0 where the formula is undefined.
TEST(RayleighMpm, UndefinedGivesZero) {
  core::Statistics s;
  s.mean = 1.0;
  s.std = 1.0;
  s.zero_upcrossing_period_s = std::nan("");
  EXPECT_EQ(rayleigh_mpm(s, 10800.0), 0.0);
  s.zero_upcrossing_period_s = 10.0;
  EXPECT_EQ(rayleigh_mpm(s, 5.0), 0.0);  // shorter than one cycle: ln < 0
  s.zero_upcrossing_period_s = 0.0;
  EXPECT_EQ(rayleigh_mpm(s, 10800.0), 0.0);
}

}  // namespace
}  // namespace floatsweep::engine::post
