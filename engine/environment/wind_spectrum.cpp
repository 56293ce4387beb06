#include "engine/environment/wind_spectrum.hpp"

#include <cmath>
#include <limits>

namespace floatsweep::engine::environment {

namespace {
constexpr double kApiIntensityAt20m = 0.15;            // API RP 2A-WSD 2.3.2, I(z_s)
constexpr double kApiSurfaceLayerM = 20.0;             // API RP 2A-WSD 2.3.2, z_s
constexpr double kApiIntensityExponentBelow = -0.125;  // API RP 2A-WSD 2.3.2, z <= z_s
constexpr double kApiIntensityExponentAbove = -0.275;  // API RP 2A-WSD 2.3.2, z > z_s
constexpr double kApiProfileExponent = 0.125;          // API RP 2A-WSD 2.3.2, 1-hour mean
constexpr double kReferenceHeightM = 10.0;             // both standards: U0 at 10 m

constexpr double kNpdProfileC0 = 0.0573;  // ISO 19901-1 / NPD: C = 0.0573 sqrt(1 + 0.148 U0)
constexpr double kNpdProfileC1 = 0.148;
constexpr double kNpdSpectrumLevel = 320.0;  // ISO 19901-1 / NPD: m^2/s^2/Hz at f = 0
constexpr double kNpdHeightExponent = 0.45;
constexpr double kNpdFrequencyScale = 172.0;  // s (multiplies f)
constexpr double kNpdFrequencyHeightExponent = 2.0 / 3.0;
constexpr double kNpdFrequencySpeedExponent = -0.75;
constexpr double kNpdShape = 0.468;        // n
constexpr double kNpdSpeedScaleMS = 10.0;  // the 10 in (U0/10), m/s

double npd_c(double u0_m_s) {
  return kNpdProfileC0 * std::sqrt(1.0 + kNpdProfileC1 * u0_m_s);
}
}  // namespace

double api_turbulence_intensity(double z_m) {
  const double exponent =
      z_m <= kApiSurfaceLayerM ? kApiIntensityExponentBelow : kApiIntensityExponentAbove;
  return kApiIntensityAt20m * std::pow(z_m / kApiSurfaceLayerM, exponent);
}

double api_mean_speed(double u10_m_s, double z_m) {
  return u10_m_s * std::pow(z_m / kReferenceHeightM, kApiProfileExponent);
}

double api_spectrum(double f_hz, double mean_speed_m_s, double z_m, double peak_factor) {
  if (!(f_hz > 0.0) || !(mean_speed_m_s > 0.0)) return 0.0;
  const double sigma = api_turbulence_intensity(z_m) * mean_speed_m_s;
  const double fp = peak_factor * mean_speed_m_s / z_m;
  // S = sigma^2 / f_p / (1 + 1.5 x)^(5/3): the f in f S(f) cancels against x = f/f_p.
  const double x = f_hz / fp;
  return sigma * sigma / fp / std::pow(1.0 + 1.5 * x, 5.0 / 3.0);
}

double npd_mean_speed(double u0_m_s, double z_m) {
  return u0_m_s * (1.0 + npd_c(u0_m_s) * std::log(z_m / kReferenceHeightM));
}

double npd_u0_from_mean_speed(double mean_speed_m_s, double z_m) {
  const double l = std::log(z_m / kReferenceHeightM);
  if (l == 0.0 || mean_speed_m_s == 0.0) return mean_speed_m_s;
  // g(U0) = U0 (1 + C(U0) L) - U is smooth and monotone for the heights of interest.
  double u0 = mean_speed_m_s;
  for (int i = 0; i < 60; ++i) {
    const double c = npd_c(u0);
    const double g = u0 * (1.0 + c * l) - mean_speed_m_s;
    const double dc = 0.5 * kNpdProfileC0 * kNpdProfileC1 / std::sqrt(1.0 + kNpdProfileC1 * u0);
    const double dg = 1.0 + l * (c + u0 * dc);
    const double du = g / dg;
    u0 -= du;
    if (std::abs(du) <= 2.0 * std::numeric_limits<double>::epsilon() * std::abs(u0)) break;
  }
  return u0;
}

double npd_spectrum(double f_hz, double u0_m_s, double z_m) {
  if (f_hz < 0.0) return 0.0;
  const double zr = z_m / kReferenceHeightM;
  const double ur = u0_m_s / kNpdSpeedScaleMS;
  const double level = kNpdSpectrumLevel * ur * ur * std::pow(zr, kNpdHeightExponent);
  if (f_hz == 0.0) return level;
  const double f_tilde = kNpdFrequencyScale * f_hz * std::pow(zr, kNpdFrequencyHeightExponent) *
                         std::pow(ur, kNpdFrequencySpeedExponent);
  return level / std::pow(1.0 + std::pow(f_tilde, kNpdShape), 5.0 / (3.0 * kNpdShape));
}

}  // namespace floatsweep::engine::environment
