#pragma once
// Linear (Airy) dispersion relation in finite depth.

namespace floatsweep::engine::environment {

/// Wavenumber k (rad/m) with omega^2 = g k tanh(k h), solved by Newton to machine precision.
/// Deep water (k h large, or an infinite depth) gives k = omega^2 / g exactly.
/// @param omega_rad_s angular frequency, rad/s (>= 0; 0 gives 0)
/// @param water_depth_m h, m (> 0; +infinity allowed)
/// @param g_m_s2 gravitational acceleration, m/s^2
/// @return k, rad/m. Throws core::InputError for a negative omega or a non-positive depth.
double wavenumber(double omega_rad_s, double water_depth_m, double g_m_s2);

}  // namespace floatsweep::engine::environment
