#pragma once
// The incident regular wave of unit amplitude in infinite depth, for Re{phi e^{i omega t}}
// (WAMIT's convention, its manual's eq. 3.1): elevation eta = Re{e^{i(omega t - K(x cos beta
// + y sin beta))}}, potential
//   phi_I = (i g / omega) e^{K z - i K (x cos beta + y sin beta)},   K = omega^2 / g,
// beta the heading (rad) the wave travels towards, from +x towards +y.

#include <complex>

#include "engine/core/types.hpp"

namespace floatsweep::engine::panel {

struct IncidentWave {
  std::complex<double> potential;  ///< m^2/s per m of amplitude
  Eigen::Vector3cd velocity;       ///< grad phi_I, m/s per m
};

IncidentWave incident_wave(const core::Vec3& x_m, double omega_rad_s, double g_m_s2,
                           double heading_rad);

}  // namespace floatsweep::engine::panel
