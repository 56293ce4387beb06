#pragma once
// Radiation of N bodies meshed together (mesh.bodies) at one frequency, in infinite depth.
// For time dependence Re{phi e^{i omega t}} and body velocities i omega xi_k, the potential is
// i omega sum_k xi_k phi_k with d phi_k / dn = n_k on the bodies (n into the fluid,
// n_4..6 = (x - x_ref) x n about each body's reference point, as limit_added_mass); the
// pressure force is (omega^2 A - i omega B) xi, so
//   A_jk - (i / omega) B_jk = -rho int_S phi_k n_j dS
// (WAMIT's relation, whose normal points out of the fluid), phi_k from FrequencySystem.

#include <vector>

#include "engine/core/types.hpp"
#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

struct RadiationCoefficients {
  core::MatX added_mass;  ///< 6 N x 6 N: kg, kg m, kg m^2
  core::MatX damping;     ///< 6 N x 6 N: kg/s, kg m/s, kg m^2/s
};

/// At angular frequency omega (rad/s) > 0, gravity g (m/s^2), water density rho (kg/m^3),
/// rotations about reference_points_m[b] (one per body).
RadiationCoefficients radiation_coefficients(const Mesh& mesh, double omega_rad_s, double g_m_s2,
                                             double rho_kg_m3,
                                             const std::vector<core::Vec3>& reference_points_m);

}  // namespace floatsweep::engine::panel
