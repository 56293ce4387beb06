#include "engine/post/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace floatsweep::engine::post {

namespace {

/// Mean with a second, correcting pass: cheap, and keeps the deviations used for the higher
/// moments (and the up-crossing level) accurate for signals with a large offset.
double accurate_mean(std::span<const double> x) {
  const double n = static_cast<double>(x.size());
  double sum = 0.0;
  for (double v : x) sum += v;
  const double m = sum / n;
  double correction = 0.0;
  for (double v : x) correction += v - m;
  return m + correction / n;
}

/// Zero-up-crossing period of x about `level` (s); NaN if fewer than 2 up-crossings.
double upcrossing_period(std::span<const double> x, double level, double dt_s) {
  std::size_t count = 0;
  double first = 0.0;
  double last = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    if (x[i] < level && x[i + 1] >= level) {
      // Linear interpolation: the crossing instant, not the sample after it, so the period is
      // not quantised to dt.
      const double t = (static_cast<double>(i) + (level - x[i]) / (x[i + 1] - x[i])) * dt_s;
      if (count == 0) first = t;
      last = t;
      ++count;
    }
  }
  if (count < 2) return std::numeric_limits<double>::quiet_NaN();
  return (last - first) / static_cast<double>(count - 1);
}

}  // namespace

core::Statistics compute_statistics(std::span<const double> x, double dt_s) {
  if (x.empty()) throw std::invalid_argument("compute_statistics: empty signal");
  if (!std::isfinite(dt_s) || dt_s <= 0.0)
    throw std::invalid_argument("compute_statistics: dt_s must be finite and > 0, got " +
                                std::to_string(dt_s));

  core::Statistics s;
  s.samples = x.size();
  s.min = x[0];
  s.max = x[0];
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw std::invalid_argument("compute_statistics: non-finite sample at index " +
                                  std::to_string(i));
    s.min = std::min(s.min, x[i]);
    s.max = std::max(s.max, x[i]);
  }

  if (s.min == s.max) {  // constant: the moment ratios are 0/0, defined as 0 (see header)
    s.mean = s.min;
    s.zero_upcrossing_period_s = std::numeric_limits<double>::quiet_NaN();
    return s;
  }

  s.mean = accurate_mean(x);
  double m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (double v : x) {
    const double d = v - s.mean;
    const double d2 = d * d;
    m2 += d2;
    m3 += d2 * d;
    m4 += d2 * d2;
  }
  const double n = static_cast<double>(x.size());
  m2 /= n;
  m3 /= n;
  m4 /= n;
  s.std = std::sqrt(m2);
  s.skewness = m3 / (m2 * s.std);
  s.kurtosis = m4 / (m2 * m2);
  s.zero_upcrossing_period_s = upcrossing_period(x, s.mean, dt_s);
  return s;
}

double rayleigh_mpm(const core::Statistics& s, double duration_s) {
  const double tz = s.zero_upcrossing_period_s;
  if (!std::isfinite(tz) || tz <= 0.0 || !std::isfinite(duration_s) || duration_s < tz) return 0.0;
  return s.mean + s.std * std::sqrt(2.0 * std::log(duration_s / tz));
}

}  // namespace floatsweep::engine::post
