// floatsweep hydro mesh: a wetted-surface mesh (engine/panel) from principal dimensions or a
// GDF file, its quality and hydrostatics, written as GDF (io/gdf).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

#include "engine/panel/hydrostatics.hpp"
#include "engine/panel/shapes.hpp"
#include "io/gdf.hpp"
#include "io/json_writer.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"

namespace floatsweep::scheduler::cli {

namespace {

int bad(const std::string& option, const std::string& expected, const std::string& found) {
  std::cerr << "floatsweep: error: hydro mesh " << option << ": expected " << expected << ", found "
            << found << '\n';
  return kBadInput;
}

std::string list(const std::vector<double>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? " " : "") << v[i];
  return s.str();
}

int panels_for(double length_m, double size_m) {
  return std::max(1, static_cast<int>(std::ceil(length_m / size_m - 1e-9)));
}

}  // namespace

int hydro_mesh_command(const HydroMeshArgs& a) {
  namespace pn = engine::panel;
  pn::Mesh mesh;
  std::string what;
  auto positive = [](const std::vector<double>& v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (!(v[i] > 0) || !std::isfinite(v[i])) return false;
    return true;
  };
  if (!a.box.empty()) {
    if (!positive(a.box, 3)) return bad("--box", "L B T > 0 (m)", list(a.box));
    const double size = a.size_m > 0 ? a.size_m : std::min({a.box[0], a.box[1], a.box[2]}) / 8;
    mesh = pn::box_mesh(a.box[0], a.box[1], a.box[2], size);
    what = "box " + list(a.box) + " m";
  } else if (!a.cylinder.empty()) {
    if (!positive(a.cylinder, 2)) return bad("--cylinder", "R T > 0 (m)", list(a.cylinder));
    const double r = a.cylinder[0];
    const int around =
        a.size_m > 0 ? std::max(3, panels_for(2 * std::numbers::pi * r, a.size_m)) : 48;
    mesh = pn::cylinder_mesh(r, a.cylinder[1], around);
    what = "vertical cylinder R T " + list(a.cylinder) + " m";
  } else if (!a.hemisphere.empty()) {
    if (!positive(a.hemisphere, 1)) return bad("--hemisphere", "R > 0 (m)", list(a.hemisphere));
    const double r = a.hemisphere[0];
    const int around =
        a.size_m > 0 ? std::max(3, panels_for(2 * std::numbers::pi * r, a.size_m)) : 64;
    mesh = pn::hemisphere_mesh(r, around, std::max(1, around / 4));
    what = "hemisphere R " + list(a.hemisphere) + " m";
  } else if (!a.ship.empty()) {
    const pn::ShipParticulars s{a.ship[0], a.ship[1], a.ship[2], a.ship[3], a.ship[4]};
    if (!positive(a.ship, 5) || !(s.c_m <= 1) || !(s.c_b < s.c_m))
      return bad("--ship", "L_pp B T > 0 (m) and 0 < C_b < C_m <= 1", list(a.ship));
    if (!(pn::ship_bilge_radius(s) <= std::min(s.b_m / 2, s.t_m)))
      return bad("--ship", "C_m large enough for a bilge radius within B/2 and T", list(a.ship));
    const double size = a.size_m > 0 ? a.size_m : s.t_m / 4;
    mesh = pn::ship_mesh(s, std::max(2, panels_for(s.l_pp_m, size)),
                         std::max(3, panels_for(s.b_m / 2 + s.t_m, size)));
    what = "ship L_pp B T C_b C_m " + list(a.ship);
  } else {
    mesh = io::read_gdf(a.gdf).mesh;
    what = a.gdf;
  }
  if (!a.output_path.empty()) io::write_gdf(a.output_path, mesh, "floatsweep hydro mesh: " + what);

  const auto q = pn::mesh_quality(mesh);
  const auto h = pn::mesh_hydrostatics(mesh, 0, mesh.size());
  const core::Vec3 cog =
      a.cog_m.size() == 3 ? core::Vec3(a.cog_m[0], a.cog_m[1], a.cog_m[2]) : core::Vec3::Zero();
  const core::Mat6 c = pn::restoring_matrix(h, a.rho_kg_m3, a.g_m_s2, a.mass_kg, cog);
  if (a.json) {
    io::JsonWriter j;
    j.begin_object();
    j.key("mesh").string(what);
    j.key("panels").integer(q.panels);
    j.key("triangles").integer(q.triangles);
    j.key("degenerate").integer(q.degenerate);
    j.key("largest_aspect_ratio").number(q.largest_aspect_ratio);
    j.key("largest_warp").number(q.largest_warp);
    j.key("above_free_surface").integer(q.above_free_surface);
    j.key("waterline_length_m").number(q.waterline_length_m);
    j.key("open_edges_below_waterline").integer(q.open_edges_below_waterline);
    j.key("volume_m3").number(h.volume_m3);
    j.key("centre_of_buoyancy_m").begin_array();
    for (int k = 0; k < 3; ++k) j.number(h.centre_of_buoyancy_m(k));
    j.end_array();
    j.key("waterplane_area_m2").number(h.waterplane_area_m2);
    j.key("restoring").begin_array();
    for (int r = 0; r < 6; ++r) {
      j.begin_array();
      for (int k = 0; k < 6; ++k) j.number(c(r, k));
      j.end_array();
    }
    j.end_array();
    j.end_object();
    std::cout << j.str() << '\n';
    return kOk;
  }
  std::printf("mesh: %s\n", what.c_str());
  std::printf("  panels %d (%d triangles, %d degenerate), areas %.4g to %.4g m^2\n", q.panels,
              q.triangles, q.degenerate, q.smallest_area_m2, q.largest_area_m2);
  std::printf("  largest aspect ratio %.3g, largest warp %.3g, panels above the water %d\n",
              q.largest_aspect_ratio, q.largest_warp, q.above_free_surface);
  std::printf("  waterline %.6g m, open edges below it %d%s\n", q.waterline_length_m,
              q.open_edges_below_waterline,
              q.open_edges_below_waterline ? " (holes: the surface is not closed)" : "");
  std::printf("hydrostatics (rho %.6g kg/m^3, g %.6g m/s^2):\n", a.rho_kg_m3, a.g_m_s2);
  std::printf("  volume %.8g m^3, centre of buoyancy (%.6g, %.6g, %.6g) m\n", h.volume_m3,
              h.centre_of_buoyancy_m.x(), h.centre_of_buoyancy_m.y(), h.centre_of_buoyancy_m.z());
  std::printf("  water plane %.8g m^2, centroid (%.6g, %.6g) m\n", h.waterplane_area_m2,
              h.waterplane_x_m, h.waterplane_y_m);
  std::printf("  C33 %.6g N/m, C44 %.6g N m/rad, C55 %.6g N m/rad, C35 %.6g N\n", c(2, 2), c(3, 3),
              c(4, 4), c(2, 4));
  if (!a.output_path.empty()) std::printf("written: %s\n", a.output_path.c_str());
  return kOk;
}

}  // namespace floatsweep::scheduler::cli
