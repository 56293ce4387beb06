#pragma once
// A sea state cut into harmonic components (docs/environment.md, "Irregular waves").

#include <vector>

#include "engine/environment/dispersion.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::environment {

/// One harmonic of the surface elevation, at the global origin:
/// eta_j(0, 0, t) = amplitude cos(omega t + phase) = Re{A_j e^{i omega t}}, A_j = a e^{i phase}.
struct WaveComponent {
  double omega_rad_s = 0.0;       ///< angular frequency, rad/s
  double amplitude_m = 0.0;       ///< elevation amplitude a_j, m
  double phase_rad = 0.0;         ///< phase at the origin, rad
  double wavenumber_rad_m = 0.0;  ///< k_j from omega^2 = g k tanh(k h), rad/m
};

/// The components of a model::Waves sea state:
/// - none: no components;
/// - regular: one component, amplitude height/2, omega = 2 pi / period, phase 0;
/// - jonswap, pierson_moskowitz: `components` bins of equal width over
///   [omega_min, omega_max]; in each bin a frequency drawn uniformly and a phase uniform on
///   [0, 2 pi), from std::mt19937_64(seed) in the order of random_components.hpp; amplitude
///   sqrt(2 S(omega_j) d omega), S the JonswapSpectrum of wave_spectrum.hpp with the sea
///   state's normalisation (Pierson-Moskowitz: gamma = 1). Randomised frequencies keep the
///   record from repeating after 2 pi / d omega, and since omega_j is uniform in its bin the
///   expected variance is exactly the integral of S over the range.
/// Components are in increasing frequency. Throws core::InputError on an empty range or
/// non-positive counts/periods (the case reader checks these first).
/// @param water_depth_m h, m, for the wavenumbers
/// @param g_m_s2 gravitational acceleration, m/s^2
std::vector<WaveComponent> discretise(const model::Waves& waves, double water_depth_m,
                                      double g_m_s2);

}  // namespace floatsweep::engine::environment
