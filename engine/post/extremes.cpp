#include "engine/post/extremes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace floatsweep::engine::post {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// d/dk of the Weibull profile log-likelihood, zero at the MLE shape k: sum y^k ln y / sum
/// y^k - 1/k - mean(ln y), increasing in k (y the samples over their largest, so y^k <= 1).
double shape_equation(std::span<const double> y, double mean_log, double k) {
  double s = 0.0, sl = 0.0;
  for (const double v : y) {
    const double p = std::pow(v, k);
    s += p;
    sl += p * std::log(v);
  }
  return sl / s - 1.0 / k - mean_log;
}

}  // namespace

std::size_t upcrossings(std::span<const double> x, double level) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) n += (x[i] < level && x[i + 1] >= level);
  return n;
}

std::vector<double> cycle_peaks(std::span<const double> x, double level) {
  std::vector<double> peaks;
  bool started = false;
  double peak = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    if (x[i] < level && x[i + 1] >= level) {
      if (started) peaks.push_back(peak - level);
      started = true;
      peak = x[i + 1];
    } else if (started) {
      peak = std::max(peak, x[i + 1]);
    }
  }
  return peaks;
}

double rayleigh_mpm(double mean, double std, std::size_t n_peaks) {
  if (n_peaks < 2) return kNaN;
  return mean + std * std::sqrt(2.0 * std::log(static_cast<double>(n_peaks)));
}

WeibullFit fit_weibull(std::span<const double> samples) {
  std::vector<double> y;
  for (const double v : samples)
    if (v > 0.0) y.push_back(v);
  if (y.size() < 2) return {kNaN, kNaN};
  const double top = *std::max_element(y.begin(), y.end());
  double mean_log = 0.0;
  for (double& v : y) {
    v /= top;
    mean_log += std::log(v);
  }
  mean_log /= static_cast<double>(y.size());
  if (mean_log == 0.0) return {kNaN, kNaN};  // all equal
  // Bracket the root (the equation rises from -inf at k -> 0 to -mean_log > 0), then bisect:
  // robust, and 100 halvings reach double precision from any bracket.
  double lo = 1e-3, hi = 1.0;
  while (shape_equation(y, mean_log, lo) > 0.0) lo /= 10.0;
  while (shape_equation(y, mean_log, hi) < 0.0) hi *= 2.0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (shape_equation(y, mean_log, mid) < 0.0 ? lo : hi) = mid;
  }
  const double k = 0.5 * (lo + hi);
  double s = 0.0;
  for (const double v : y) s += std::pow(v, k);
  return {k, top * std::pow(s / static_cast<double>(y.size()), 1.0 / k)};
}

double weibull_mpm(const WeibullFit& fit, std::size_t n) {
  if (n < 2) return kNaN;
  return fit.scale * std::pow(std::log(static_cast<double>(n)), 1.0 / fit.shape);
}

ChannelExtremes channel_extremes(std::span<const double> x) {
  if (x.empty()) throw std::invalid_argument("channel_extremes: empty record");
  ChannelExtremes e;
  double sum = 0.0;
  e.max = x[0];
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw std::invalid_argument("channel_extremes: non-finite sample at index " +
                                  std::to_string(i));
    sum += x[i];
    e.max = std::max(e.max, x[i]);
  }
  const double n = static_cast<double>(x.size());
  e.mean = sum / n;
  double m2 = 0.0;
  for (const double v : x) m2 += (v - e.mean) * (v - e.mean);
  e.std = std::sqrt(m2 / n);
  e.upcrossings = upcrossings(x, e.mean);
  e.rayleigh_mpm = rayleigh_mpm(e.mean, e.std, e.upcrossings);
  const std::vector<double> peaks = cycle_peaks(x, e.mean);
  e.weibull = fit_weibull(peaks);
  e.weibull_mpm = e.mean + weibull_mpm(e.weibull, peaks.size());
  return e;
}

}  // namespace floatsweep::engine::post
