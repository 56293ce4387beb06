#pragma once
// Parametric wave spectra, one-sided in angular frequency: integral over omega of S equals
// the variance of the surface elevation (m^2). Units of S: m^2 s/rad.

namespace floatsweep::engine::environment {

/// JONSWAP in the DNV-RP-C205 (2010) 3.5.5 form, normalised by A_gamma = 1 - 0.287 ln gamma:
///   S(w) = A_g (5/16) Hs^2 wp^4 w^-5 exp(-(5/4)(w/wp)^-4) gamma^exp(-(w-wp)^2 / (2 s^2 wp^2)),
/// wp = 2 pi / Tp, s = 0.07 for w <= wp and 0.09 above. The variance is Hs^2/16 to within
/// about 1 % for 1 <= gamma <= 7 (A_gamma is a fit, not exact).
/// @param omega_rad_s angular frequency, rad/s (S = 0 for omega <= 0)
/// @param hs_m significant wave height, m
/// @param tp_s peak period, s
/// @param gamma peak enhancement factor (-), >= 1; gamma = 1 is Pierson-Moskowitz
/// @return spectral density, m^2 s/rad
double jonswap(double omega_rad_s, double hs_m, double tp_s, double gamma);

/// Pierson-Moskowitz (DNV-RP-C205 3.5.1), the JONSWAP form with gamma = 1.
/// @return spectral density, m^2 s/rad
double pierson_moskowitz(double omega_rad_s, double hs_m, double tp_s);

}  // namespace floatsweep::engine::environment
