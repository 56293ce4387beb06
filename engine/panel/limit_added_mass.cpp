#include "engine/panel/limit_added_mass.hpp"

#include <Eigen/LU>
#include <numbers>
#include <stdexcept>

#include "engine/panel/source_panel.hpp"

namespace floatsweep::engine::panel {

core::MatX limit_added_mass(const Mesh& mesh, FrequencyLimit limit, double rho,
                            const std::vector<core::Vec3>& refs) {
  const int n = mesh.size();
  const auto nb = static_cast<int>(mesh.bodies.size());
  if (nb == 0 || static_cast<int>(refs.size()) != nb)
    throw std::invalid_argument("limit_added_mass: one reference point per body");
  const double image = limit == FrequencyLimit::zero ? 1.0 : -1.0;
  std::vector<PanelGeometry> geo(static_cast<std::size_t>(n));
  std::vector<int> body_of(static_cast<std::size_t>(n), -1);
  for (int b = 0; b < nb; ++b)
    for (int p = mesh.bodies[static_cast<std::size_t>(b)].first;
         p < mesh.bodies[static_cast<std::size_t>(b)].second; ++p)
      body_of[static_cast<std::size_t>(p)] = b;
  for (int p = 0; p < n; ++p) geo[static_cast<std::size_t>(p)] = panel_geometry(mesh, p);

  // influence matrices: velocity (normal part) and potential of panel j at centroid i
  core::MatX normal_velocity(n, n), potential(n, n);
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    const PanelGeometry& gi = geo[static_cast<std::size_t>(i)];
    const core::Vec3 xi_image(gi.centroid.x(), gi.centroid.y(), -gi.centroid.z());
    for (int j = 0; j < n; ++j) {
      const auto c = mesh.corners(j);
      const SourceInfluence direct =
          i == j ? self_influence(c, gi) : source_influence(c, gi.centroid);
      // the image of panel j seen from x_i is panel j seen from x_i's image, z reversed
      const SourceInfluence mirrored = source_influence(c, xi_image);
      core::Vec3 v_image = mirrored.velocity;
      v_image.z() = -v_image.z();
      normal_velocity(i, j) = gi.normal.dot(direct.velocity + image * v_image);
      potential(i, j) = direct.potential + image * mirrored.potential;
    }
    normal_velocity(i, i) -= 2.0 * std::numbers::pi;
  }
  // right-hand sides: the generalised normals of every body's six modes
  const int modes = 6 * nb;
  core::MatX normals = core::MatX::Zero(n, modes);
  for (int p = 0; p < n; ++p) {
    const PanelGeometry& g = geo[static_cast<std::size_t>(p)];
    const int b = body_of[static_cast<std::size_t>(p)];
    if (b < 0) throw std::invalid_argument("limit_added_mass: a panel outside every body");
    const core::Vec3 moment = (g.centroid - refs[static_cast<std::size_t>(b)]).cross(g.normal);
    for (int k = 0; k < 3; ++k) {
      normals(p, 6 * b + k) = g.normal(k);
      normals(p, 6 * b + 3 + k) = moment(k);
    }
  }
  const core::MatX sigma = normal_velocity.partialPivLu().solve(normals);
  const core::MatX phi = potential * sigma;  // n x modes
  core::MatX weighted = normals;
  for (int p = 0; p < n; ++p) weighted.row(p) *= geo[static_cast<std::size_t>(p)].area_m2;
  core::MatX a = -rho * weighted.transpose() * phi;  // A_jk = -rho sum_p n_j phi_k dS
  return a;
}

}  // namespace floatsweep::engine::panel
