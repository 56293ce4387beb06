#include "engine/panel/lid.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace floatsweep::engine::panel {

Mesh waterplane_lid(const Mesh& mesh, double size) {
  if (!(size > 0.0)) throw std::invalid_argument("waterplane_lid: size must be positive");
  const double tol = 1e-6;
  Mesh lid;
  for (const auto& [begin, end] : mesh.bodies) {
    // edges met once, as the panels run them (a -> b), keyed both ways
    std::map<std::pair<VertexKey, VertexKey>, std::pair<core::Vec3, core::Vec3>> once;
    for (int p = begin; p < end; ++p) {
      const auto c = mesh.corners(p);
      for (int k = 0; k < 4; ++k) {
        const core::Vec3 &a = c[static_cast<std::size_t>(k)],
                         &b = c[static_cast<std::size_t>((k + 1) % 4)];
        if ((a - b).norm() < tol) continue;  // a triangle's repeated corner
        const VertexKey ka = vertex_key(a, tol), kb = vertex_key(b, tol);
        const auto reverse = once.find({kb, ka});
        if (reverse != once.end()) {
          once.erase(reverse);
        } else {
          once[{ka, kb}] = {a, b};
        }
      }
    }
    std::vector<std::pair<core::Vec3, core::Vec3>> waterline;
    for (const auto& [k, e] : once)
      if (std::abs(e.first.z()) < tol && std::abs(e.second.z()) < tol) waterline.push_back(e);
    if (waterline.empty())
      throw std::invalid_argument("waterplane_lid: a body without a waterline");
    core::Vec3 centre = core::Vec3::Zero();
    double length = 0.0;
    for (const auto& [a, b] : waterline) {
      const double l = (b - a).norm();
      centre += 0.5 * l * (a + b);
      length += l;
    }
    centre /= length;
    Mesh body;
    centre.z() = 0.0;
    auto add = [&](const core::Vec3& v) {
      body.vertices.push_back(core::Vec3(v.x(), v.y(), 0.0));
      return static_cast<int>(body.vertices.size()) - 1;
    };
    for (const auto& [a, b] : waterline) {
      const double reach = (0.5 * (a + b) - centre).norm();
      const int rings = std::max(1, static_cast<int>(std::lround(reach / size)));
      // ring j between t_j = j / rings and t_{j+1} of the way out; the innermost a triangle
      for (int j = 0; j < rings; ++j) {
        const double t0 = static_cast<double>(j) / rings, t1 = static_cast<double>(j + 1) / rings;
        const core::Vec3 a0 = centre + t0 * (a - centre), b0 = centre + t0 * (b - centre);
        const core::Vec3 a1 = centre + t1 * (a - centre), b1 = centre + t1 * (b - centre);
        if (j == 0) {
          const int c = add(centre), i1 = add(a1), i2 = add(b1);
          body.panels.push_back({c, i1, i2, i2});
        } else {
          body.panels.push_back({add(a0), add(a1), add(b1), add(b0)});
        }
      }
    }
    lid.append_body(body);
  }
  return lid;
}

}  // namespace floatsweep::engine::panel
