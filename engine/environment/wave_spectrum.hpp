#pragma once
// Parametric wave spectra, one-sided in angular frequency: integral over omega of S equals
// the variance of the surface elevation (m^2). Units of S: m^2 s/rad.

#include "engine/model/model.hpp"

namespace floatsweep::engine::environment {

/// JONSWAP in the DNV-RP-C205 (2010) 3.5.5 form, with a normalisation factor A:
///   S(w) = A (5/16) Hs^2 wp^4 w^-5 exp(-(5/4)(w/wp)^-4) gamma^exp(-(w-wp)^2 / (2 s^2 wp^2)),
/// wp = 2 pi / Tp, s = 0.07 for w <= wp and 0.09 above. A depends on gamma only:
/// - model::WaveNormalisation::exact: A = jonswap_exact_normalisation(gamma), so that the
///   integral of S over (0, infinity) is Hs^2/16 (to about 1e-14 relative);
/// - model::WaveNormalisation::dnv: A = 1 - 0.287 ln gamma (DNV-RP-C205 3.5.5.2, a fit: the
///   variance is 0.2 % off for gamma <= 5, 1.75 % low at gamma = 7, 6.9 % at 10).
/// gamma = 1 is Pierson-Moskowitz, A = 1 in both. A is computed once, in the constructor;
/// evaluating S costs what the DNV formula costs.
class JonswapSpectrum {
 public:
  /// @param hs_m significant wave height, m
  /// @param tp_s peak period, s (> 0)
  /// @param gamma peak enhancement factor (-), >= 1
  /// @param normalisation how A is chosen (above)
  JonswapSpectrum(double hs_m, double tp_s, double gamma, model::WaveNormalisation normalisation);

  /// Spectral density, m^2 s/rad; 0 for omega <= 0 (and underflows cleanly to 0 near it).
  double operator()(double omega_rad_s) const;

  /// The normalisation factor A (-).
  double normalisation_factor() const { return factor_; }
  /// The peak frequency 2 pi / Tp, rad/s.
  double omega_p_rad_s() const { return wp_; }

 private:
  double hs_m_;
  double wp_;
  double gamma_;
  double factor_;
};

/// DNV-RP-C205 3.5.5.2: A = 1 - 0.287 ln gamma.
double jonswap_dnv_normalisation(double gamma);

/// The A that makes the JONSWAP variance exactly Hs^2/16:
///   A = 1 / (1 + 5 int_0^inf x^-5 exp(-(5/4) x^-4) (gamma^exp(-(x-1)^2 / (2 s^2)) - 1) dx),
/// x = w / wp (the Pierson-Moskowitz part integrates to 1/5 in closed form; the remaining
/// peak term vanishes outside 1 -+ 14 s). Adaptive Gauss-Kronrod (7, 15) on each side of the
/// peak, to an absolute error estimate of 1e-14 on the bracket. Exactly 1 for gamma = 1.
double jonswap_exact_normalisation(double gamma);

/// Pierson-Moskowitz (DNV-RP-C205 3.5.1), the JONSWAP form with gamma = 1.
/// @return spectral density, m^2 s/rad
double pierson_moskowitz(double omega_rad_s, double hs_m, double tp_s);

}  // namespace floatsweep::engine::environment
