#pragma once
// Hydrostatics of a body from its wetted-surface mesh, by the divergence theorem over the
// closed surface (the wetted panels and the water-plane lid at z = 0, whose terms vanish or
// follow from the panels'): volume V = int z n_z dS, centre of buoyancy, water-plane area
// A = -int n_z dS and its moments, all exact on the panels' bilinear surfaces (2 x 2 Gauss).
// The restoring matrix is WAMIT's (.hst, its manual's section 3.1), about the origin:
//   C33 = rho g A, C34 = rho g int y dA, C35 = -rho g int x dA,
//   C44 = rho g (int y^2 dA + V z_b) - m g z_g,  C45 = -rho g int x y dA,
//   C46 = -rho g V x_b + m g x_g,  C55 = rho g (int x^2 dA + V z_b) - m g z_g,
//   C56 = -rho g V y_b + m g y_g  (C43 = C34, C53 = C35, C54 = C45).

#include "engine/core/types.hpp"
#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

struct MeshHydrostatics {
  double volume_m3 = 0.0;
  core::Vec3 centre_of_buoyancy_m = core::Vec3::Zero();
  double waterplane_area_m2 = 0.0;
  double waterplane_x_m = 0.0, waterplane_y_m = 0.0;  ///< centroid of the water plane
  /// second moments of the water plane about the origin: int x^2, int y^2, int x y (m^4)
  double waterplane_xx_m4 = 0.0, waterplane_yy_m4 = 0.0, waterplane_xy_m4 = 0.0;
};

/// Over the panels [begin, end) of `mesh` (one body).
MeshHydrostatics mesh_hydrostatics(const Mesh& mesh, int begin, int end);

/// WAMIT's restoring matrix (N/m, N, N m/rad) for water density rho (kg/m^3), gravity g
/// (m/s^2), the body's mass m (kg) and centre of gravity (m); m = rho V when mass_kg < 0.
core::Mat6 restoring_matrix(const MeshHydrostatics& h, double rho_kg_m3, double g_m_s2,
                            double mass_kg, const core::Vec3& cog_m);

}  // namespace floatsweep::engine::panel
