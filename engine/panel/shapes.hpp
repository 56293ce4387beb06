#pragma once
// Meshes of the wetted surface of simple hulls, generated from their principal dimensions:
// a box, a vertical truncated cylinder (a spar, a column) and a ship (L_pp, B, T, C_b, C_m).
// Every mesh is closed below the free surface and open on z = 0 (the waterline); its normals
// point into the fluid. The reference point (the origin) is on the centreline at the waterline,
// amidships.

#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

/// A box of length (x) l, breadth (y) b and draft t (m), panels of about `size` m.
Mesh box_mesh(double l_m, double b_m, double t_m, double size_m);

/// A vertical cylinder of radius r and draft t (m): `around` panels round the waterline, side
/// panels of about the same height, the bottom in rings.
Mesh cylinder_mesh(double r_m, double t_m, int around);

/// A ship of length between perpendiculars l_pp, breadth b and draft t (m), block coefficient
/// c_b and midship-section coefficient c_m (-), bow towards +x (FP at x = l_pp / 2).
/// Sections: a flat bottom, a bilge of radius R = sqrt((1 - C_m) B T / (2 - pi / 2)) (which
/// gives C_m exactly) and vertical sides, scaled in breadth by f(x): 1 over a parallel
/// midbody, 1 - (d / L_e)^p over the entrance (40 % of the taper) and the run (60 %), d from
/// the midbody's end, so that the prismatic coefficient C_p = C_b / C_m is met (p = 2 and
/// the midbody's length from C_p when C_p >= 2/3; no midbody and p = C_p / (1 - C_p) below).
/// A vertical stem and stern post close the ends. `along` panels over the length, `girth`
/// over each side's girth.
struct ShipParticulars {
  double l_pp_m = 0, b_m = 0, t_m = 0, c_b = 0, c_m = 0;
};
Mesh ship_mesh(const ShipParticulars& ship, int along, int girth);

/// The breadth factor f(x) of ship_mesh at x (m, from amidships), for tests and reports.
double ship_breadth_factor(const ShipParticulars& ship, double x_m);
/// The bilge radius (m) of ship_mesh's midship section.
double ship_bilge_radius(const ShipParticulars& ship);

}  // namespace floatsweep::engine::panel
