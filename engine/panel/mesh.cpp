#include "engine/panel/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace floatsweep::engine::panel {

std::array<core::Vec3, 4> Mesh::corners(int p) const {
  const PanelIndices& ix = panels[static_cast<std::size_t>(p)];
  return {vertices[static_cast<std::size_t>(ix[0])], vertices[static_cast<std::size_t>(ix[1])],
          vertices[static_cast<std::size_t>(ix[2])], vertices[static_cast<std::size_t>(ix[3])]};
}

void Mesh::append_body(const Mesh& other) {
  const int base = static_cast<int>(vertices.size());
  const int first = size();
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (PanelIndices ix : other.panels) {
    for (int& i : ix) i += base;
    panels.push_back(ix);
  }
  bodies.emplace_back(first, size());
}

// r(u, v) = (1-u)(1-v) c0 + u (1-v) c1 + u v c2 + (1-u) v c3
core::Vec3 PanelMap::point(double u, double v) const {
  return (1 - u) * (1 - v) * c_[0] + u * (1 - v) * c_[1] + u * v * c_[2] + (1 - u) * v * c_[3];
}

core::Vec3 PanelMap::area_vector(double u, double v) const {
  const core::Vec3 ru = (1 - v) * (c_[1] - c_[0]) + v * (c_[2] - c_[3]);
  const core::Vec3 rv = (1 - u) * (c_[3] - c_[0]) + u * (c_[2] - c_[1]);
  return ru.cross(rv);
}

PanelGeometry panel_geometry(const Mesh& mesh, int p) {
  const auto c = mesh.corners(p);
  const PanelMap map(c);
  // 2 x 2 Gauss on the bilinear map: exact for its area and first moments
  const auto& g = kGauss2;
  PanelGeometry out;
  core::Vec3 area = core::Vec3::Zero(), moment = core::Vec3::Zero();
  double da_sum = 0.0;
  for (double u : g) {
    for (double v : g) {
      const core::Vec3 da = 0.25 * map.area_vector(u, v);
      area += da;
      da_sum += da.norm();
      moment += da.norm() * map.point(u, v);
    }
  }
  out.area_m2 = da_sum;
  out.centroid =
      da_sum > 0 ? core::Vec3(moment / da_sum) : core::Vec3(0.25 * (c[0] + c[1] + c[2] + c[3]));
  out.normal = area.norm() > 0 ? core::Vec3(area.normalized()) : core::Vec3::Zero();
  for (const auto& x : c) out.radius_m = std::max(out.radius_m, (x - out.centroid).norm());
  return out;
}

VertexKey vertex_key(const core::Vec3& x, double tol) {
  return {std::llround(x.x() / tol), std::llround(x.y() / tol), std::llround(x.z() / tol)};
}

MeshQuality mesh_quality(const Mesh& mesh, double tolerance_m) {
  MeshQuality q;
  q.panels = mesh.size();
  q.smallest_area_m2 = mesh.size() ? 1e300 : 0.0;
  std::map<std::pair<VertexKey, VertexKey>, int> edges;
  std::map<std::pair<VertexKey, VertexKey>, std::pair<core::Vec3, core::Vec3>> ends;
  for (int p = 0; p < mesh.size(); ++p) {
    const auto c = mesh.corners(p);
    const bool tri =
        mesh.panels[static_cast<std::size_t>(p)][3] == mesh.panels[static_cast<std::size_t>(p)][2];
    q.triangles += tri ? 1 : 0;
    const PanelGeometry geo = panel_geometry(mesh, p);
    if (geo.area_m2 <= tolerance_m * tolerance_m) ++q.degenerate;
    q.smallest_area_m2 = std::min(q.smallest_area_m2, geo.area_m2);
    q.largest_area_m2 = std::max(q.largest_area_m2, geo.area_m2);
    if (geo.centroid.z() > tolerance_m) ++q.above_free_surface;
    double longest = 0.0, shortest = 1e300;
    for (int k = 0; k < 4; ++k) {
      const core::Vec3 &a = c[static_cast<std::size_t>(k)],
                       &b = c[static_cast<std::size_t>((k + 1) % 4)];
      const double len = (b - a).norm();
      if (len <= tolerance_m) continue;
      longest = std::max(longest, len);
      shortest = std::min(shortest, len);
      VertexKey ka = vertex_key(a, tolerance_m), kb = vertex_key(b, tolerance_m);
      if (kb < ka) std::swap(ka, kb);
      ++edges[{ka, kb}];
      ends[{ka, kb}] = {a, b};
    }
    if (longest > 0) q.largest_aspect_ratio = std::max(q.largest_aspect_ratio, longest / shortest);
    if (!tri) {
      // warp: the distance of the fourth corner from the plane of the first three
      const core::Vec3 n = (c[1] - c[0]).cross(c[2] - c[0]);
      const double diag = std::max((c[2] - c[0]).norm(), (c[3] - c[1]).norm());
      if (n.norm() > 0 && diag > 0)
        q.largest_warp = std::max(q.largest_warp, std::abs(n.normalized().dot(c[3] - c[0])) / diag);
    }
  }
  for (const auto& [k, count] : edges) {
    if (count != 1) continue;
    const auto& [a, b] = ends[k];
    if (std::abs(a.z()) <= tolerance_m && std::abs(b.z()) <= tolerance_m) {
      q.waterline_length_m += (b - a).norm();
    } else {
      ++q.open_edges_below_waterline;
    }
  }
  return q;
}

}  // namespace floatsweep::engine::panel
