#pragma once
// The Gumbel (type I extreme value) distribution of maxima, F(x) = exp(-exp(-(x - mu) /
// beta)), fitted to the maxima of several realisations (seeds) of one sea state.

#include <span>

namespace floatsweep::engine::post {

/// Euler-Mascheroni constant: the mean of the standard Gumbel distribution.
inline constexpr double kEulerGamma = 0.57721566490153286;

struct GumbelFit {
  double location = 0.0;  ///< mu, units of the samples (also the mode: the MPM)
  double scale = 0.0;     ///< beta > 0, units of the samples
};

/// Maximum-likelihood fit (Gumbel 1958): beta solves beta = mean(x) - sum x e^(-x/beta) /
/// sum e^(-x/beta), then mu = -beta ln(mean e^(-x/beta)). NaN parameters for fewer than two
/// samples or samples all equal.
GumbelFit fit_gumbel(std::span<const double> maxima);

/// The expected maximum mu + gamma beta.
double gumbel_expected(const GumbelFit& fit);

/// The value not exceeded with probability p in (0, 1): mu - beta ln(-ln p).
double gumbel_quantile(const GumbelFit& fit, double p);

}  // namespace floatsweep::engine::post
