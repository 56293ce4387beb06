#include "engine/panel/source_panel.hpp"

#include <algorithm>
#include <cmath>

namespace floatsweep::engine::panel {

namespace {

constexpr double kGauss[2] = {0.21132486540518711775, 0.78867513459481288225};  // 2-point

}  // namespace

SourceInfluence source_influence(const std::array<core::Vec3, 4>& c, const core::Vec3& x) {
  const PanelMap map(c);
  // size over distance sets the subdivision: a point a panel's width away gets 4 x 4
  // sub-panels, one ten widths away a single one
  const core::Vec3 centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  double size = 0.0;
  for (const auto& v : c) size = std::max(size, (v - centre).norm());
  const double dist = std::max((x - centre).norm(), 1e-300);
  const int m = std::clamp(static_cast<int>(std::ceil(4.0 * size / dist)), 1, kMaxSubdivision);
  SourceInfluence out;
  const double h = 1.0 / m;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      for (double gu : kGauss) {
        for (double gv : kGauss) {
          const double u = (i + gu) * h, v = (j + gv) * h;
          const double ds = 0.25 * h * h * map.area_vector(u, v).norm();
          const core::Vec3 d = x - map.point(u, v);
          const double r2 = d.squaredNorm(), r = std::sqrt(r2);
          out.potential += ds / r;
          out.velocity -= (ds / (r2 * r)) * d;
        }
      }
    }
  }
  return out;
}

SourceInfluence self_influence(const std::array<core::Vec3, 4>& c, const PanelGeometry& g) {
  // The potential of a uniform flat polygon at a point p of its plane (Hess and Smith):
  //   P = sum over edges a -> b of d ln((r_a + r_b + l) / (r_a + r_b - l)),
  // d the distance from p to the edge's line, positive when p is on the polygon's side.
  SourceInfluence out;
  const core::Vec3 n = g.normal, p = g.centroid;
  for (int k = 0; k < 4; ++k) {
    core::Vec3 a = c[static_cast<std::size_t>(k)], b = c[static_cast<std::size_t>((k + 1) % 4)];
    a -= n.dot(a - p) * n;  // onto the mean plane
    b -= n.dot(b - p) * n;
    const double l = (b - a).norm();
    if (l <= 1e-14 * std::max(1.0, g.radius_m)) continue;  // a triangle's repeated corner
    const double ra = (a - p).norm(), rb = (b - p).norm();
    // the edge's inward normal in the plane: n x t for counter-clockwise corners
    const core::Vec3 t = (b - a) / l, inward = n.cross(t);
    const double d = inward.dot(p - a);
    const double s = ra + rb;
    out.potential += d * std::log((s + l) / (s - l));
  }
  return out;
}

}  // namespace floatsweep::engine::panel
