#pragma once
// Wind gust spectra and mean-speed profiles, one-sided in frequency f (Hz): the integral over f
// of S equals the variance of the longitudinal wind speed (m^2/s^2). Heights z are metres
// above the mean sea surface (z > 0). See docs/environment.md for the sources.

namespace floatsweep::engine::environment {

/// API RP 2A-WSD 2.3.2: 0.01 <= a <= 0.1 in f_p = a U(z) / z; 0.025 is the typical value.
inline constexpr double kApiPeakFactorTypical = 0.025;

/// API RP 2A-WSD turbulence intensity (-): 0.15 (z/20)^-0.125 up to the 20 m surface layer,
/// 0.15 (z/20)^-0.275 above it. @param z_m height, m (> 0)
double api_turbulence_intensity(double z_m);

/// API RP 2A-WSD 1-hour mean speed profile U(z) = U10 (z/10)^0.125, m/s.
/// @param u10_m_s 1-hour mean speed at 10 m, m/s; @param z_m height, m (> 0)
double api_mean_speed(double u10_m_s, double z_m);

/// API RP 2A-WSD gust spectrum, m^2/s^2/Hz:
///   f S(f) / sigma^2 = (f/f_p) / (1 + 1.5 f/f_p)^(5/3),  f_p = a U(z)/z,  sigma = I(z) U(z).
/// Its integral over 0 < f < infinity is exactly sigma^2.
/// @param f_hz frequency, Hz (S = 0 for f <= 0)
/// @param mean_speed_m_s U(z), the 1-hour mean at height z, m/s
/// @param z_m height, m (> 0)
/// @param peak_factor a (-)
double api_spectrum(double f_hz, double mean_speed_m_s, double z_m,
                    double peak_factor = kApiPeakFactorTypical);

/// NPD / ISO 19901-1 1-hour mean speed profile U(z) = U0 [1 + C ln(z/10)],
/// C = 0.0573 sqrt(1 + 0.148 U0), m/s. @param u0_m_s 1-hour mean at 10 m, m/s
double npd_mean_speed(double u0_m_s, double z_m);

/// The inverse of npd_mean_speed: U0 (m/s) whose profile gives mean_speed_m_s at z_m
/// (Newton, to machine precision; exact at z = 10 m).
double npd_u0_from_mean_speed(double mean_speed_m_s, double z_m);

/// NPD / ISO 19901-1 gust spectrum, m^2/s^2/Hz:
///   S(f) = 320 (U0/10)^2 (z/10)^0.45 / (1 + f~^n)^(5/(3n)),
///   f~ = 172 f (z/10)^(2/3) (U0/10)^-0.75,  n = 0.468.
/// @param f_hz frequency, Hz (S(0) = 320 (U0/10)^2 (z/10)^0.45; 0 for f < 0)
/// @param u0_m_s 1-hour mean at 10 m, m/s; @param z_m height, m (> 0)
double npd_spectrum(double f_hz, double u0_m_s, double z_m);

}  // namespace floatsweep::engine::environment
