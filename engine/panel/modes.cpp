#include "engine/panel/modes.hpp"

#include <stdexcept>

namespace floatsweep::engine::panel {

PanelModes panel_modes(const Mesh& mesh, const std::vector<core::Vec3>& refs) {
  const int n = mesh.size();
  const auto nb = static_cast<int>(mesh.bodies.size());
  if (nb == 0 || static_cast<int>(refs.size()) != nb)
    throw std::invalid_argument("panel method: one reference point per body");
  PanelModes m;
  m.geometry.resize(static_cast<std::size_t>(n));
  m.body.assign(static_cast<std::size_t>(n), -1);
  for (int b = 0; b < nb; ++b)
    for (int p = mesh.bodies[static_cast<std::size_t>(b)].first;
         p < mesh.bodies[static_cast<std::size_t>(b)].second; ++p)
      m.body[static_cast<std::size_t>(p)] = b;
  m.normals = core::MatX::Zero(n, 6 * nb);
  for (int p = 0; p < n; ++p) {
    const auto ip = static_cast<std::size_t>(p);
    m.geometry[ip] = panel_geometry(mesh, p);
    const int b = m.body[ip];
    if (b < 0) throw std::invalid_argument("panel method: a panel outside every body");
    const PanelGeometry& g = m.geometry[ip];
    const core::Vec3 moment = (g.centroid - refs[static_cast<std::size_t>(b)]).cross(g.normal);
    for (int k = 0; k < 3; ++k) {
      m.normals(p, 6 * b + k) = g.normal(k);
      m.normals(p, 6 * b + 3 + k) = moment(k);
    }
  }
  return m;
}

}  // namespace floatsweep::engine::panel
