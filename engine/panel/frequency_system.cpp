#include "engine/panel/frequency_system.hpp"

#include <numbers>

#include "engine/panel/free_surface_panel.hpp"

namespace floatsweep::engine::panel {

FrequencySystem::FrequencySystem(const Mesh& mesh, const PanelModes& modes, double k) : k_(k) {
  const int n = mesh.size();
  Eigen::MatrixXcd normal_velocity(n, n);
  potential_.resize(n, n);
  prepare_wave_table();
  std::vector<std::array<core::Vec3, 4>> corners(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) corners[static_cast<std::size_t>(j)] = mesh.corners(j);
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < n; ++i) {
    const PanelGeometry& gi = modes.geometry[static_cast<std::size_t>(i)];
    const Vec3c normal = gi.normal.cast<Complex>();
    for (int j = 0; j < n; ++j) {
      const auto ij = static_cast<std::size_t>(j);
      const FreeSurfaceInfluence f =
          free_surface_influence(corners[ij], modes.geometry[ij], gi.centroid, k, i == j);
      normal_velocity(i, j) = normal.dot(f.velocity);  // dot() conjugates its left side: real
      potential_(i, j) = f.potential;
    }
    normal_velocity(i, i) -= 2.0 * std::numbers::pi;
  }
  normal_velocity_lu_.compute(normal_velocity);
}

Eigen::MatrixXcd FrequencySystem::sources(const Eigen::MatrixXcd& normal_velocity) const {
  return normal_velocity_lu_.solve(normal_velocity);
}

}  // namespace floatsweep::engine::panel
