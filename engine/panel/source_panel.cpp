#include "engine/panel/source_panel.hpp"

#include <algorithm>
#include <cmath>

namespace floatsweep::engine::panel {

SourceInfluence source_influence(const std::array<core::Vec3, 4>& c, const core::Vec3& x) {
  const core::Vec3 centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  double size = 0.0;
  for (const auto& v : c) size = std::max(size, (v - centre).norm());
  const double dist = (x - centre).norm();
  // near the panel the exact flat-panel formulas; far from it 2 x 2 Gauss points, whose
  // error falls as (size / distance)^4 (2e-4 of the panel's share at kExactWithin sizes)
  if (dist < kExactWithin * size) return exact_influence(c, x);
  const PanelMap map(c);
  SourceInfluence out;
  for (double u : kGauss2) {
    for (double v : kGauss2) {
      const double ds = 0.25 * map.area_vector(u, v).norm();
      const core::Vec3 d = x - map.point(u, v);
      const double r2 = d.squaredNorm(), r = std::sqrt(r2);
      out.potential += ds / r;
      out.velocity -= (ds / (r2 * r)) * d;
    }
  }
  return out;
}

SourceInfluence exact_influence(const std::array<core::Vec3, 4>& c, const core::Vec3& x) {
  // The panel projected on its mean plane (centre p0, unit normal n), x at height z over it.
  core::Vec3 p0 = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  core::Vec3 n = (c[2] - c[0]).cross(c[3] - c[1]);
  const double nn = n.norm();
  SourceInfluence out;
  if (!(nn > 0)) return out;
  n /= nn;
  std::array<core::Vec3, 4> v;
  for (int k = 0; k < 4; ++k) v[k] = c[k] - n.dot(c[k] - p0) * n;
  const double z = n.dot(x - p0);
  core::Vec3 in_plane = core::Vec3::Zero();
  double edge_sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    const core::Vec3 &a = v[k], &b = v[(k + 1) % 4];
    const double l = (b - a).norm();
    if (!(l > 0)) continue;  // a triangle's repeated corner
    const core::Vec3 t = (b - a) / l, outward = t.cross(n);
    const double ra = (x - a).norm(), rb = (x - b).norm();
    // int_edge dl / r = ln((ra + rb + l) / (ra + rb - l))
    const double line = std::log1p(2.0 * l / std::max(ra + rb - l, 1e-300));
    in_plane -= line * outward;             // -oint nu / r dl
    edge_sum += outward.dot(a - x) * line;  // oint (rho . nu) / r dl
  }
  // solid angle z int dS / r^3 (the sign of z), over the fan of triangles from v[0]
  // (van Oosterom and Strackee 1983)
  double omega = 0.0;
  for (int k = 1; k + 1 < 4; ++k) {
    const core::Vec3 a = v[0] - x, b = v[k] - x, cc = v[k + 1] - x;
    const double la = a.norm(), lb = b.norm(), lc = cc.norm();
    const double num = a.dot(b.cross(cc));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(cc) * lb + b.dot(cc) * la;
    omega -= 2.0 * std::atan2(num, den);
  }
  out.velocity = in_plane - omega * n;
  out.potential = edge_sum - z * omega;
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

SourceInfluence rankine_with_image(const std::array<core::Vec3, 4>& c, const core::Vec3& x,
                                   double image_sign, const PanelGeometry* own) {
  SourceInfluence out = own != nullptr ? self_influence(c, *own) : source_influence(c, x);
  const SourceInfluence mirrored = source_influence(c, core::Vec3(x.x(), x.y(), -x.z()));
  out.potential += image_sign * mirrored.potential;
  out.velocity +=
      image_sign * core::Vec3(mirrored.velocity.x(), mirrored.velocity.y(), -mirrored.velocity.z());
  return out;
}

}  // namespace floatsweep::engine::panel
