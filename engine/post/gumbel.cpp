#include "engine/post/gumbel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace floatsweep::engine::post {

namespace {

/// beta - mean(d) + sum d e^(-d/beta) / sum e^(-d/beta) for deviations d from the mean:
/// zero at the MLE beta; shifted by the mean and by the largest exponent so that it neither
/// overflows nor loses digits.
double scale_equation(const std::vector<double>& d, double beta) {
  double lowest = d[0];
  for (const double v : d) lowest = std::min(lowest, v);
  double s = 0.0, sx = 0.0;
  for (const double v : d) {
    const double w = std::exp(-(v - lowest) / beta);
    s += w;
    sx += v * w;
  }
  return beta + sx / s;  // mean(d) is 0
}

}  // namespace

GumbelFit fit_gumbel(std::span<const double> maxima) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (maxima.size() < 2) return {kNaN, kNaN};
  double mean = 0.0;
  for (const double v : maxima) mean += v;
  mean /= static_cast<double>(maxima.size());
  std::vector<double> d;
  double var = 0.0;
  for (const double v : maxima) {
    d.push_back(v - mean);
    var += (v - mean) * (v - mean);
  }
  var /= static_cast<double>(maxima.size() - 1);
  if (!(var > 0.0)) return {kNaN, kNaN};
  // The moments' beta (sqrt(6) s / pi) brackets the root within a factor of 100 either way;
  // the equation runs from min(d) < 0 at beta -> 0 to beta > 0 for large beta.
  const double beta0 = std::sqrt(6.0 * var) / std::numbers::pi;
  double lo = beta0 / 100.0, hi = beta0 * 100.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (scale_equation(d, mid) < 0.0 ? lo : hi) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  double lowest = d[0];
  for (const double v : d) lowest = std::min(lowest, v);
  double s = 0.0;
  for (const double v : d) s += std::exp(-(v - lowest) / beta);
  const double mu = mean + lowest - beta * std::log(s / static_cast<double>(d.size()));
  return {mu, beta};
}

double gumbel_expected(const GumbelFit& fit) {
  return fit.location + kEulerGamma * fit.scale;
}

double gumbel_quantile(const GumbelFit& fit, double p) {
  return fit.location - fit.scale * std::log(-std::log(p));
}

}  // namespace floatsweep::engine::post
