#pragma once
// The influence of a constant source density on one panel at a field point x, for the
// Rankine kernel 1/|x - xi|:
//   potential  P(x) = int_S 1 / |x - xi| dS(xi)        (m)
//   velocity   V(x) = int_S grad_x 1 / |x - xi| dS(xi)  (-)
// exactly for the panel projected on its mean plane where x is within kExactWithin panel sizes
// (radius about the centre) of it, by 2 x 2 Gauss points on its bilinear map farther away;
// for x at the panel's own centroid the principal value: V's normal part is zero on a flat
// panel and P is the exact flat-polygon integral (Hess and Smith 1964).

#include "engine/core/types.hpp"
#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

/// Distance (in panel radii) within which the exact formulas are used.
inline constexpr double kExactWithin = 8.0;

struct SourceInfluence {
  double potential = 0.0;                    ///< P, m
  core::Vec3 velocity = core::Vec3::Zero();  ///< V, -
};

/// At x, off the panel's edges.
SourceInfluence source_influence(const std::array<core::Vec3, 4>& corners, const core::Vec3& x);

/// Exact for the panel projected on its mean plane, at any x off its edges: the in-plane
/// velocity from the edges' line integrals of 1/r (the divergence theorem in the plane), the
/// normal one from the solid angle (van Oosterom and Strackee 1983), the potential from both,
/// int dS / r = oint (rho . nu) / r dl - z^2 int dS / r^3.
SourceInfluence exact_influence(const std::array<core::Vec3, 4>& corners, const core::Vec3& x);

/// At the panel's own centroid: P exact for the panel projected on its mean plane, and V's
/// normal part zero (the principal value; the jump -2 pi sigma is the caller's).
SourceInfluence self_influence(const std::array<core::Vec3, 4>& corners, const PanelGeometry& g);

/// The panel's influence at x for the Rankine kernel with its image in z = 0,
/// 1/r + image_sign / r' (r' = |x - xi'|, xi' = (xi_x, xi_y, -xi_z)): the image of the panel
/// seen from x is the panel seen from x's image, z reversed, exactly where it is near (at a
/// waterline panel, 1/r' is as near-singular as 1/r). `own` when x is the panel's centroid g.
SourceInfluence rankine_with_image(const std::array<core::Vec3, 4>& corners, const core::Vec3& x,
                                   double image_sign, const PanelGeometry* own = nullptr);

}  // namespace floatsweep::engine::panel
