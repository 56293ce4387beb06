#pragma once
// The influence of a constant source density on one panel at a field point x, for the
// Rankine kernel 1/|x - xi|:
//   potential  P(x) = int_S 1 / |x - xi| dS(xi)        (m)
//   velocity   V(x) = int_S grad_x 1 / |x - xi| dS(xi)  (-)
// by Gauss points on the panel's bilinear map, subdivided where x is close to the panel
// (the subdivision grows with the panel's size over the distance, up to kMaxSubdivision),
// and, for x at the panel's own centroid, the principal value: V's normal part is zero on a
// flat panel and P is the exact flat-polygon integral (Hess and Smith 1964).

#include "engine/core/types.hpp"
#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

/// Most sub-panels per side of a panel when the field point is near it.
inline constexpr int kMaxSubdivision = 8;

struct SourceInfluence {
  double potential = 0.0;                    ///< P, m
  core::Vec3 velocity = core::Vec3::Zero();  ///< V, -
};

/// At x, off the panel (or at a distance from it no smaller than about its size / 100).
SourceInfluence source_influence(const std::array<core::Vec3, 4>& corners, const core::Vec3& x);

/// At the panel's own centroid: P exact for the panel projected on its mean plane, and V's
/// normal part zero (the principal value; the jump -2 pi sigma is the caller's).
SourceInfluence self_influence(const std::array<core::Vec3, 4>& corners, const PanelGeometry& g);

}  // namespace floatsweep::engine::panel
