#pragma once
// What every panel solve needs per panel: its geometry, its body and its six generalised
// normals n_1..3 = n, n_4..6 = (x - x_ref) x n about its body's reference point (n into the
// fluid), the right-hand sides of the radiation problems and the weights of the pressure
// integrals.

#include <vector>

#include "engine/core/types.hpp"
#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

struct PanelModes {
  std::vector<PanelGeometry> geometry;  ///< per panel
  std::vector<int> body;                ///< per panel
  core::MatX normals;                   ///< panels x 6 N: column 6 b + k, zero off body b
};

/// Throws std::invalid_argument unless there is one reference point (m) per body and every
/// panel belongs to a body.
PanelModes panel_modes(const Mesh& mesh, const std::vector<core::Vec3>& reference_points_m);

}  // namespace floatsweep::engine::panel
