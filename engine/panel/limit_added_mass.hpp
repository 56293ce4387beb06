#pragma once
// Added mass in the two frequency limits, by a constant-panel source method with the Rankine
// kernel and its image in the free surface z = 0:
//   omega -> 0:        G = 1/r + 1/r'  (d phi / dz = 0 on z = 0, a rigid lid)
//   omega -> infinity: G = 1/r - 1/r'  (phi = 0 on z = 0)
// r' the distance to the image point (x, y, -z); infinite depth. The source density sigma on
// the panels meets the body condition d phi_k / dn = n_k at each centroid,
//   -2 pi sigma_i + sum_j sigma_j n_i . int_Sj grad G dS = n_k(i),
// (n into the fluid, n_4..6 = (x - x_ref) x n about each body's reference point), and
//   A_jk = -rho int_S phi_k n_j dS,  phi_k(x_i) = sum_j sigma_j int_Sj G dS.
// A(infinity) is what the radiation memory needs beside the damping (Cummins); A(0) the
// low-frequency limit. Dense real system, factorised once for the 6 N right-hand sides.

#include <vector>

#include "engine/core/types.hpp"
#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

enum class FrequencyLimit { zero, infinite };

/// The 6 N x 6 N added mass (kg, kg m, kg m^2) of the mesh's bodies (mesh.bodies), rotations
/// about reference_points_m[b] (one per body), in water of density rho (kg/m^3).
core::MatX limit_added_mass(const Mesh& mesh, FrequencyLimit limit, double rho_kg_m3,
                            const std::vector<core::Vec3>& reference_points_m);

}  // namespace floatsweep::engine::panel
