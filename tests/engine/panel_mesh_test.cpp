// Panel meshes and their hydrostatics (engine/panel) against closed forms:
//   - a box: volume, centre of buoyancy, water plane and its moments, WAMIT's C33..C56, exact;
//   - a vertical cylinder: the inscribed prism's volume and water plane exactly, and the
//     circle's (pi R^2 T, pi R^2) at second order in the panel count;
//   - a ship from L_pp, B, T, C_b, C_m: the breadth factor's mean is C_p (integrated here by
//     Simpson's rule), the mesh's volume and water plane converge to C_b L B T and C_p L B at
//     second order, the hull is symmetric and its bow at +x;
//   - every mesh closed below the water (no open edge but the waterline), normals out.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/panel/hydrostatics.hpp"
#include "engine/panel/mesh.hpp"
#include "engine/panel/shapes.hpp"

namespace fs = floatsweep;
namespace pn = fs::engine::panel;
using fs::core::Vec3;

namespace {

constexpr double kRho = 1025.0, kG = 9.80665;
const double kPi = std::numbers::pi;

// int n dS over the wetted panels (2 x 2 Gauss on each bilinear map, exact): minus the lid's,
// -A_wp e_z, for a surface closed below the water
Vec3 normal_sum(const pn::Mesh& m) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  Vec3 s = Vec3::Zero();
  for (int p = 0; p < m.size(); ++p) {
    const pn::PanelMap map(m.corners(p));
    for (double u : g)
      for (double v : g) s += 0.25 * map.area_vector(u, v);
  }
  return s;
}

TEST(PanelMesh, BoxHydrostaticsAreExact) {
  const double l = 10, b = 6, t = 4;
  const auto m = pn::box_mesh(l, b, t, 0.7);
  const auto q = pn::mesh_quality(m);
  EXPECT_EQ(q.open_edges_below_waterline, 0);
  EXPECT_EQ(q.above_free_surface, 0);
  EXPECT_NEAR(q.waterline_length_m, 2 * (l + b), 1e-9);
  const auto h = pn::mesh_hydrostatics(m, 0, m.size());
  EXPECT_NEAR(h.volume_m3, l * b * t, 1e-9);
  EXPECT_NEAR((h.centre_of_buoyancy_m - Vec3(0, 0, -t / 2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(h.waterplane_area_m2, l * b, 1e-10);
  EXPECT_NEAR(h.waterplane_xx_m4, b * l * l * l / 12, 1e-9);
  EXPECT_NEAR(h.waterplane_yy_m4, l * b * b * b / 12, 1e-9);
  EXPECT_NEAR(h.waterplane_xy_m4, 0.0, 1e-9);
  EXPECT_NEAR((normal_sum(m) - Vec3(0, 0, -l * b)).norm(), 0.0, 1e-9);
  // a free-floating box with its cog 1 m below the waterline: GM_t = I_y / V + z_b - z_g
  const Vec3 cog(0, 0, -1);
  const auto c = pn::restoring_matrix(h, kRho, kG, -1, cog);
  const double v = l * b * t, w = kRho * kG * v;
  EXPECT_NEAR(c(2, 2), kRho * kG * l * b, 1e-6);
  EXPECT_NEAR(c(3, 3), w * (b * b / (12 * t) - t / 2 + 1), 1e-6 * w);
  EXPECT_NEAR(c(4, 4), w * (l * l / (12 * t) - t / 2 + 1), 1e-6 * w);
  EXPECT_NEAR(c(2, 4), 0.0, 1e-6 * w);
  EXPECT_NEAR(c(3, 5), 0.0, 1e-6 * w);
}

TEST(PanelMesh, CylinderConvergesToTheCircleAtSecondOrder) {
  const double r = 5, t = 10;
  double previous = 0;
  for (const int n : {16, 32, 64}) {
    const auto m = pn::cylinder_mesh(r, t, n);
    const auto q = pn::mesh_quality(m);
    EXPECT_EQ(q.open_edges_below_waterline, 0) << n;
    const auto h = pn::mesh_hydrostatics(m, 0, m.size());
    // the inscribed regular n-gon prism, exactly
    const double polygon = 0.5 * n * r * r * std::sin(2 * kPi / n);
    EXPECT_NEAR(h.volume_m3, polygon * t, 1e-9 * polygon * t) << n;
    EXPECT_NEAR(h.waterplane_area_m2, polygon, 1e-9 * polygon) << n;
    EXPECT_NEAR(h.centre_of_buoyancy_m.z(), -t / 2, 1e-9) << n;
    EXPECT_NEAR(q.waterline_length_m, 2 * n * r * std::sin(kPi / n), 1e-9) << n;
    const double error = kPi * r * r * t - h.volume_m3;
    if (previous > 0) {
      EXPECT_NEAR(std::log2(previous / error), 2.0, 0.02) << n;
    }
    previous = error;
  }
}

TEST(PanelMesh, ShipMeetsItsCoefficients) {
  // the dissertation's FPSO (../shared/docs/fpso-6000ft.md): C_wp 0.9164 and C_b 0.85 give
  // C_m = C_b / C_wp in this family of hulls (its water plane is C_p L B)
  const pn::ShipParticulars s{310.0, 47.17, 18.09, 0.85, 0.85 / 0.9164};
  const double cp = s.c_b / s.c_m;
  // the breadth factor's mean, by Simpson's rule on 20,000 intervals
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = s.l_pp_m * (double(i) / n - 0.5);
    sum += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * pn::ship_breadth_factor(s, x);
  }
  EXPECT_NEAR(sum / (3.0 * n), cp, 1e-7);
  EXPECT_NEAR(pn::ship_breadth_factor(s, s.l_pp_m / 2), 0.0, 1e-12);
  EXPECT_NEAR(pn::ship_breadth_factor(s, -s.l_pp_m / 2), 0.0, 1e-12);
  EXPECT_NEAR(pn::ship_breadth_factor(s, 0.0), 1.0, 1e-12);
  const double r = pn::ship_bilge_radius(s);
  EXPECT_NEAR(1 - 2 * (1 - kPi / 4) * r * r / (s.b_m * s.t_m), s.c_m, 1e-12);

  const double v_exact = s.c_b * s.l_pp_m * s.b_m * s.t_m, a_exact = cp * s.l_pp_m * s.b_m;
  double previous_v = 0;
  for (const int k : {1, 2, 4}) {
    const auto m = pn::ship_mesh(s, 40 * k, 8 * k);
    const auto q = pn::mesh_quality(m, 1e-7);
    EXPECT_EQ(q.open_edges_below_waterline, 0) << k;
    EXPECT_EQ(q.above_free_surface, 0) << k;
    const auto h = pn::mesh_hydrostatics(m, 0, m.size());
    const double ev = std::abs(h.volume_m3 - v_exact) / v_exact;
    const double ea = std::abs(h.waterplane_area_m2 - a_exact) / a_exact;
    std::printf("[panel] ship %d x %d panels a side: volume error %.3e, water plane %.3e\n", 40 * k,
                8 * k, ev, ea);
    EXPECT_LT(ev, 0.01) << k;
    EXPECT_LT(ea, 0.01) << k;
    EXPECT_NEAR(h.centre_of_buoyancy_m.y(), 0.0, 1e-9 * s.b_m) << "symmetric";
    EXPECT_NEAR((normal_sum(m) - Vec3(0, 0, -h.waterplane_area_m2)).norm(), 0.0, 1e-9 * a_exact)
        << "closed";
    if (previous_v > 0) {
      EXPECT_GT(std::log2(previous_v / ev), 1.8) << k;
    }
    previous_v = ev;
  }
}

}  // namespace
