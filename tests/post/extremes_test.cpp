// Tests of post/extremes and post/gumbel against closed forms: the Rayleigh MPM of a long
// narrow-band Gaussian record, sigma sqrt(2 ln N); Weibull and Gumbel fits recovering the
// parameters of samples drawn from known distributions within their sampling error (the
// asymptotic variances of the maximum-likelihood estimators).

#include "engine/post/extremes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/post/gumbel.hpp"
#include "narrow_band.hpp"

namespace floatsweep::engine::post {
namespace {

// A narrow-band Gaussian with known sigma: N up-crossings in T are about nu0 T with nu0 =
// sqrt(m2 / m0) / 2 pi, and the Rayleigh MPM is sigma sqrt(2 ln N) above the mean.
TEST(Extremes, RayleighMpmOfALongGaussianRecord) {
  const double sigma = 2.0, w0 = 1.0, dt = 2.0 * std::numbers::pi / 30.0;
  const auto r = test::narrow_band(sigma, w0, 0.05, dt, 1'500'000, 11);
  const double duration = dt * static_cast<double>(r.x.size() - 1);
  const double expected_n = std::sqrt(r.m2 / r.m0) / (2.0 * std::numbers::pi) * duration;
  const ChannelExtremes e = channel_extremes(r.x);
  EXPECT_NEAR(static_cast<double>(e.upcrossings), expected_n, 0.01 * expected_n);
  EXPECT_NEAR(e.std, sigma, 0.02 * sigma);
  const double reference = sigma * std::sqrt(2.0 * std::log(expected_n));
  EXPECT_NEAR(e.rayleigh_mpm - e.mean, reference, 0.02 * reference);
  // the peaks of a narrow-band Gaussian are Rayleigh: a Weibull of shape 2, scale sqrt(2) sigma
  EXPECT_NEAR(e.weibull.shape, 2.0, 0.05);
  EXPECT_NEAR(e.weibull.scale, std::sqrt(2.0) * sigma, 0.03 * sigma);
  EXPECT_NEAR(e.weibull_mpm - e.mean, reference, 0.03 * reference);
}

// Weibull MLE: var(shape) ~ 0.608 k^2 / n, var(scale) ~ 1.109 lambda^2 / (k^2 n).
TEST(Extremes, WeibullFitRecoversKnownParameters) {
  const double k = 1.4, lambda = 3.0;
  const std::size_t n = 5000;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = lambda * std::pow(-std::log(1.0 - u(rng)), 1.0 / k);
  const WeibullFit f = fit_weibull(x);
  EXPECT_NEAR(f.shape, k, 4.0 * std::sqrt(0.608 / n) * k);
  EXPECT_NEAR(f.scale, lambda, 4.0 * std::sqrt(1.109 / n) * lambda / k);
  // the value exceeded with probability 1/n: 1 - F(x) = 1/n
  const double x_n = weibull_mpm(WeibullFit{k, lambda}, n);
  EXPECT_NEAR(std::exp(-std::pow(x_n / lambda, k)), 1.0 / n, 1e-12);
}

// Gumbel MLE: var(mu) ~ 1.1087 beta^2 / n, var(beta) ~ 0.6079 beta^2 / n.
TEST(Gumbel, FitRecoversKnownParameters) {
  const double mu = 8.0e6, beta = 4.0e5;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const std::size_t n : {20u, 200u, 5000u}) {
    std::vector<double> x(n);
    for (double& v : x) v = mu - beta * std::log(-std::log(u(rng)));
    const GumbelFit f = fit_gumbel(x);
    EXPECT_NEAR(f.location, mu, 4.0 * std::sqrt(1.1087 / n) * beta) << n;
    EXPECT_NEAR(f.scale, beta, 4.0 * std::sqrt(0.6079 / n) * beta) << n;
  }
}

// The closed forms: the CDF at the p-quantile is p; the mean is mu + gamma beta (checked by
// the mean of many draws).
TEST(Gumbel, QuantileAndExpectedMaximum) {
  const GumbelFit f{5.0, 2.0};
  for (double p : {0.5, 0.9, 0.99}) {
    const double x = gumbel_quantile(f, p);
    EXPECT_NEAR(std::exp(-std::exp(-(x - f.location) / f.scale)), p, 1e-14);
  }
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 400000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += f.location - f.scale * std::log(-std::log(u(rng)));
  // the Gumbel's standard deviation is pi beta / sqrt(6)
  EXPECT_NEAR(gumbel_expected(f), sum / n, 4.0 * std::numbers::pi * f.scale / std::sqrt(6.0 * n));
}

TEST(Gumbel, TooFewOrEqualSamplesGiveNaN) {
  EXPECT_TRUE(std::isnan(fit_gumbel(std::vector<double>{1.0}).location));
  EXPECT_TRUE(std::isnan(fit_gumbel(std::vector<double>{2.0, 2.0, 2.0}).scale));
}

}  // namespace
}  // namespace floatsweep::engine::post
