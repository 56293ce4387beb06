#include "engine/environment/dispersion.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "engine/core/errors.hpp"

namespace floatsweep::engine::environment {

namespace {
// tanh(x) == 1 in double for x > 19.1, so x tanh x = y is solved by x = y from here on.
constexpr double kDeepWaterKh = 20.0;
constexpr int kMaxNewtonIterations = 60;
}  // namespace

double wavenumber(double omega_rad_s, double water_depth_m, double g_m_s2) {
  if (!(omega_rad_s >= 0.0))
    throw core::InputError({}, "a non-negative angular frequency", std::to_string(omega_rad_s));
  if (!(water_depth_m > 0.0))
    throw core::InputError({}, "a positive water depth", std::to_string(water_depth_m));
  const double k_deep = omega_rad_s * omega_rad_s / g_m_s2;
  if (omega_rad_s == 0.0) return 0.0;
  if (std::isinf(water_depth_m)) return k_deep;

  // Non-dimensional form x tanh x = y, x = k h, y = omega^2 h / g.
  const double h = water_depth_m;
  const double y = k_deep * h;
  if (y >= kDeepWaterKh) return k_deep;
  // Eckart's (1952) approximation, within about 5 %, as the starting point.
  double x = y / std::sqrt(std::tanh(y));
  for (int i = 0; i < kMaxNewtonIterations; ++i) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double df = t + x * (1.0 - t * t);
    const double dx = f / df;
    x -= dx;
    if (std::abs(dx) <= 2.0 * std::numeric_limits<double>::epsilon() * x) break;
  }
  return x / h;
}

}  // namespace floatsweep::engine::environment
