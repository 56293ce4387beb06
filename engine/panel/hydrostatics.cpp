#include "engine/panel/hydrostatics.hpp"

#include <cmath>

namespace floatsweep::engine::panel {

MeshHydrostatics mesh_hydrostatics(const Mesh& mesh, int begin, int end) {
  // Integrands of degree <= 3 in each of u, v on a bilinear panel: 2-point Gauss is exact.
  const auto& g = kGauss2;
  double v = 0, mx = 0, my = 0, mz = 0;                     // V, int x dV, int y dV, int z dV
  double a = 0, ax = 0, ay = 0, axx = 0, ayy = 0, axy = 0;  // water-plane integrals
  for (int p = begin; p < end; ++p) {
    const PanelMap map(mesh.corners(p));
    for (double u : g) {
      for (double w : g) {
        const core::Vec3 r = map.point(u, w), n = 0.25 * map.area_vector(u, w);  // n dS
        v += r.z() * n.z();
        mx += 0.5 * r.x() * r.x() * n.x();
        my += 0.5 * r.y() * r.y() * n.y();
        mz += 0.5 * r.z() * r.z() * n.z();
        // int_lid f dA = -int_wet f n_z dS for f independent of z (div (0, 0, f) = 0)
        a -= n.z();
        ax -= r.x() * n.z();
        ay -= r.y() * n.z();
        axx -= r.x() * r.x() * n.z();
        ayy -= r.y() * r.y() * n.z();
        axy -= r.x() * r.y() * n.z();
      }
    }
  }
  MeshHydrostatics h;
  h.volume_m3 = v;
  if (v != 0) h.centre_of_buoyancy_m = core::Vec3(mx / v, my / v, mz / v);
  h.waterplane_area_m2 = a;
  if (a != 0) {
    h.waterplane_x_m = ax / a;
    h.waterplane_y_m = ay / a;
  }
  h.waterplane_xx_m4 = axx;
  h.waterplane_yy_m4 = ayy;
  h.waterplane_xy_m4 = axy;
  return h;
}

core::Mat6 restoring_matrix(const MeshHydrostatics& h, double rho, double g, double mass,
                            const core::Vec3& cog) {
  const double v = h.volume_m3, m = mass < 0 ? rho * v : mass;
  const core::Vec3& b = h.centre_of_buoyancy_m;
  const double rg = rho * g, a = h.waterplane_area_m2;
  core::Mat6 c = core::Mat6::Zero();
  c(2, 2) = rg * a;
  c(2, 3) = c(3, 2) = rg * a * h.waterplane_y_m;
  c(2, 4) = c(4, 2) = -rg * a * h.waterplane_x_m;
  c(3, 3) = rg * (h.waterplane_yy_m4 + v * b.z()) - m * g * cog.z();
  c(3, 4) = c(4, 3) = -rg * h.waterplane_xy_m4;
  c(3, 5) = -rg * v * b.x() + m * g * cog.x();
  c(4, 4) = rg * (h.waterplane_xx_m4 + v * b.z()) - m * g * cog.z();
  c(4, 5) = -rg * v * b.y() + m * g * cog.y();
  return c;
}

}  // namespace floatsweep::engine::panel
