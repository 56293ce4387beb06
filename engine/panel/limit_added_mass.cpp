#include "engine/panel/limit_added_mass.hpp"

#include <Eigen/LU>
#include <numbers>

#include "engine/panel/modes.hpp"
#include "engine/panel/source_panel.hpp"

namespace floatsweep::engine::panel {

core::MatX limit_added_mass(const Mesh& mesh, FrequencyLimit limit, double rho,
                            const std::vector<core::Vec3>& refs) {
  const PanelModes modes = panel_modes(mesh, refs);
  const int n = mesh.size();
  const double image = limit == FrequencyLimit::zero ? 1.0 : -1.0;
  const std::vector<PanelGeometry>& geo = modes.geometry;

  // influence matrices: velocity (normal part) and potential of panel j at centroid i
  core::MatX normal_velocity(n, n), potential(n, n);
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    const PanelGeometry& gi = geo[static_cast<std::size_t>(i)];
    for (int j = 0; j < n; ++j) {
      const SourceInfluence inf =
          rankine_with_image(mesh.corners(j), gi.centroid, image, i == j ? &gi : nullptr);
      normal_velocity(i, j) = gi.normal.dot(inf.velocity);
      potential(i, j) = inf.potential;
    }
    normal_velocity(i, i) -= 2.0 * std::numbers::pi;
  }
  const core::MatX& normals = modes.normals;
  const core::MatX sigma = normal_velocity.partialPivLu().solve(normals);
  const core::MatX phi = potential * sigma;  // n x modes
  core::MatX weighted = normals;
  for (int p = 0; p < n; ++p) weighted.row(p) *= geo[static_cast<std::size_t>(p)].area_m2;
  core::MatX a = -rho * weighted.transpose() * phi;  // A_jk = -rho sum_p n_j phi_k dS
  return a;
}

}  // namespace floatsweep::engine::panel
