#pragma once
// A panel mesh of the wetted surface of one or more bodies, for the panel method: vertices
// (m, in the body's frame of the hydrodynamic data: z up, z = 0 the calm free surface) and
// quadrilateral panels (a triangle repeats its last vertex). Vertices run counter-clockwise
// seen from the fluid, so a panel's normal (r_u x r_v of its bilinear map) points out of the
// body into the water, as WAMIT's GDF convention has it.

#include <array>
#include <string>
#include <tuple>
#include <vector>

#include "engine/core/types.hpp"

namespace floatsweep::engine::panel {

/// The 2-point Gauss-Legendre abscissae on [0, 1] (weights 1/2 each): 2 x 2 of them on a
/// panel's bilinear map integrate exactly what is of degree <= 3 in each of u and v.
inline constexpr std::array<double, 2> kGauss2 = {0.21132486540518711775, 0.78867513459481288225};

/// One panel's four vertex indices (v[3] == v[2] for a triangle).
using PanelIndices = std::array<int, 4>;

struct Mesh {
  std::vector<core::Vec3> vertices;  ///< m
  std::vector<PanelIndices> panels;
  /// The panels of each body, by index range [begin, end), in order (one body by default).
  std::vector<std::pair<int, int>> bodies;

  int size() const { return static_cast<int>(panels.size()); }
  /// The four corners of panel p (m).
  std::array<core::Vec3, 4> corners(int p) const;
  /// Adds another mesh's panels as a new body (its vertices appended).
  void append_body(const Mesh& other);
};

/// The bilinear map of a panel, r(u, v) for u, v in [0, 1], and its area element
/// r_u x r_v (m^2 per unit u v: its norm is dS / du dv, its direction the normal).
struct PanelMap {
  explicit PanelMap(const std::array<core::Vec3, 4>& c) : c_(c) {}
  core::Vec3 point(double u, double v) const;
  core::Vec3 area_vector(double u, double v) const;

 private:
  std::array<core::Vec3, 4> c_;
};

/// The geometry the panel method takes per panel: centroid (m), unit normal into the fluid,
/// area (m^2) and the diameter of the smallest sphere about the centroid holding the panel (m).
struct PanelGeometry {
  core::Vec3 centroid;
  core::Vec3 normal;
  double area_m2 = 0.0;
  double radius_m = 0.0;
};
PanelGeometry panel_geometry(const Mesh& mesh, int p);

/// A vertex rounded to a tolerance (m), for matching edges across panels that do not share
/// vertex indices (GDF files carry none).
using VertexKey = std::tuple<long long, long long, long long>;
VertexKey vertex_key(const core::Vec3& x, double tolerance_m);

/// What a user checks before solving: counts, the largest aspect ratio and warp, panels above
/// the free surface, and the waterline's length (m) and its gaps (edges met once, not on z = 0).
struct MeshQuality {
  int panels = 0, triangles = 0, degenerate = 0;
  double largest_aspect_ratio = 0.0;   ///< longest edge / shortest non-zero edge of a panel
  double largest_warp = 0.0;           ///< out-of-plane distance / diagonal, -
  int above_free_surface = 0;          ///< panels with a centroid above z = 0
  double waterline_length_m = 0.0;     ///< open edges on z = 0
  int open_edges_below_waterline = 0;  ///< holes in the surface (should be none)
  double smallest_area_m2 = 0.0, largest_area_m2 = 0.0;
};
MeshQuality mesh_quality(const Mesh& mesh, double tolerance_m = 1e-6);

}  // namespace floatsweep::engine::panel
