#include "engine/environment/wave_spectrum.hpp"

#include <cmath>
#include <numbers>

namespace floatsweep::engine::environment {

namespace {
constexpr double kDnvSigmaBelowPeak = 0.07;       // DNV-RP-C205 3.5.5.1, omega <= omega_p
constexpr double kDnvSigmaAbovePeak = 0.09;       // DNV-RP-C205 3.5.5.1, omega > omega_p
constexpr double kDnvNormalisationSlope = 0.287;  // DNV-RP-C205 3.5.5.2: A = 1 - 0.287 ln g
}  // namespace

double jonswap(double omega_rad_s, double hs_m, double tp_s, double gamma) {
  if (!(omega_rad_s > 0.0)) return 0.0;
  const double wp = 2.0 * std::numbers::pi / tp_s;
  const double r = wp / omega_rad_s;
  const double r4 = (r * r) * (r * r);
  // Pierson-Moskowitz, written with (wp/w)^4 so that small omega underflows cleanly to 0.
  const double pm = (5.0 / 16.0) * hs_m * hs_m * r4 / omega_rad_s * std::exp(-1.25 * r4);
  if (gamma == 1.0) return pm;
  const double sigma = omega_rad_s <= wp ? kDnvSigmaBelowPeak : kDnvSigmaAbovePeak;
  const double d = (omega_rad_s - wp) / (sigma * wp);
  const double a_gamma = 1.0 - kDnvNormalisationSlope * std::log(gamma);
  return a_gamma * pm * std::pow(gamma, std::exp(-0.5 * d * d));
}

double pierson_moskowitz(double omega_rad_s, double hs_m, double tp_s) {
  return jonswap(omega_rad_s, hs_m, tp_s, 1.0);
}

}  // namespace floatsweep::engine::environment
