// Added mass in the frequency limits (engine/panel/limit_added_mass) for a floating
// hemisphere of radius a, against closed forms and WAMIT:
//   - omega -> infinity, heave: with phi = 0 on z = 0 the hemisphere and its image are a
//     sphere in unbounded fluid translating vertically (the potential is odd in z), so
//     A33 = 1/2 of the sphere's added mass = (1/2)(1/2) rho (4/3) pi a^3 = 0.5 rho V
//     (Hulme 1982's high-frequency limit);
//   - omega -> 0, surge: with the rigid lid the double body is a sphere translating
//     horizontally (the potential even in z): A11 = 0.5 rho V;
//   - omega -> infinity, surge: WAMIT's run in ../shared/data/hydro/wecsim_hemisphere (a = 5 m,
//     2,500 panels, depth 50 m = 10 a, its rows PER = 0), approached as the panels shrink (its
//     omega -> 0 heave is printed beside ours, not compared: the finite depth changes it);
//   - A symmetric, and the error falling as the panels shrink.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "engine/panel/limit_added_mass.hpp"
#include "engine/panel/shapes.hpp"
#include "engine/panel/source_panel.hpp"

namespace fs = floatsweep;
namespace pn = fs::engine::panel;

namespace {

constexpr double kA = 5.0, kRho = 1.0;
const double kVolume = 2.0 / 3.0 * std::numbers::pi * kA * kA * kA;

// WAMIT's A(i, j) / rho (m^3 with ULEN = 1) in the row of period `per` of sphere.1
double wamit_added_mass(const std::string& file, double per, int i, int j) {
  std::ifstream f(file);
  std::string line;
  std::getline(f, line);  // header
  while (std::getline(f, line)) {
    std::istringstream s(line);
    double p, a;
    int ii, jj;
    if (s >> p >> ii >> jj >> a && p == per && ii == i && jj == j) return a;
  }
  return std::nan("");
}

TEST(PanelLimitAddedMass, HemisphereAgainstTheDoubleBodyAndWamit) {
  const std::string wamit =
      std::string(FLOATSWEEP_SHARED_DATA_DIR) + "/hydro/wecsim_hemisphere/sphere.1";
  const bool have_wamit = std::filesystem::exists(wamit);
  if (!have_wamit) std::printf("[panel] %s absent: WAMIT comparison skipped\n", wamit.c_str());
  const double w11_inf = have_wamit ? wamit_added_mass(wamit, 0.0, 1, 1) / kVolume : 0.0;
  std::vector<double> e11_zero, e33_inf, e11_inf;
  for (const int k : {1, 2, 4}) {
    const auto m = pn::hemisphere_mesh(kA, 16 * k, 4 * k);
    const auto inf = pn::limit_added_mass(m, pn::FrequencyLimit::infinite, kRho, {{0, 0, 0}});
    const auto zero = pn::limit_added_mass(m, pn::FrequencyLimit::zero, kRho, {{0, 0, 0}});
    const double mu33_inf = inf(2, 2) / (kRho * kVolume), mu11_zero = zero(0, 0) / (kRho * kVolume);
    const double mu11_inf = inf(0, 0) / (kRho * kVolume), mu33_zero = zero(2, 2) / (kRho * kVolume);
    std::printf(
        "[panel] hemisphere, %d panels: A33(inf) %.5f, A11(0) %.5f (both 0.5 exactly); "
        "A11(inf) %.5f (WAMIT %.5f), A33(0) %.5f (rho V)\n",
        m.size(), mu33_inf, mu11_zero, mu11_inf, w11_inf, mu33_zero);
    EXPECT_LT((inf - inf.transpose()).norm(), 1e-2 * inf.norm()) << m.size();
    EXPECT_LT((zero - zero.transpose()).norm(), 1e-2 * zero.norm()) << m.size();
    e11_zero.push_back(std::abs(mu11_zero - 0.5));
    e33_inf.push_back(std::abs(mu33_inf - 0.5));
    if (have_wamit) e11_inf.push_back(std::abs(mu11_inf - w11_inf) / w11_inf);
  }
  // constant panels with centroid collocation converge at about first order in the panel
  // size here (docs/validation.md): each halving at least a third off the error
  for (std::size_t i = 1; i < e11_zero.size(); ++i) {
    EXPECT_LT(e11_zero[i], e11_zero[i - 1] / 1.4) << i;
    if (have_wamit) {
      EXPECT_LT(e11_inf[i], e11_inf[i - 1] / 1.4) << i;
    }
  }
  EXPECT_LT(e11_zero.back(), 0.015);  // 1,024 panels
  EXPECT_LT(e33_inf.back(), 0.015);
  for (const double e : e33_inf) EXPECT_LT(e, 0.02);
  if (have_wamit) {
    EXPECT_LT(e11_inf.back(), 0.04);
  }
}

}  // namespace

namespace {

// The exact flat-panel influence against subdivided Gauss quadrature at points from 0.3 to
// 5 panel sizes away, on both sides, and above an edge.
TEST(PanelSourceInfluence, ExactFormulaMatchesQuadrature) {
  using fs::core::Vec3;
  const std::array<Vec3, 4> quad = {Vec3(0, 0, 0), Vec3(1.2, 0.1, 0), Vec3(1.0, 0.9, 0),
                                    Vec3(-0.1, 1.1, 0)};
  const std::array<Vec3, 4> tri = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 1, 0)};
  for (const auto* c : {&quad, &tri}) {
    for (const Vec3& x : {Vec3(0.4, 0.5, 0.3), Vec3(0.4, 0.5, -0.3), Vec3(2.0, -1.0, 0.7),
                          Vec3(0.5, -0.2, 0.4), Vec3(5.0, 3.0, -2.0), Vec3(0.3, 0.3, 1e-3)}) {
      // reference: 64 x 64 sub-panels of 2 x 2 Gauss points
      const pn::PanelMap map(*c);
      const double g[2] = {0.21132486540518711775, 0.78867513459481288225};
      double pot = 0;
      Vec3 vel = Vec3::Zero();
      const int m = 256;
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
          for (double gu : g)
            for (double gv : g) {
              const double u = (i + gu) / m, v = (j + gv) / m;
              const double ds = 0.25 * map.area_vector(u, v).norm() / (m * m);
              const Vec3 d = x - map.point(u, v);
              const double r = d.norm();
              pot += ds / r;
              vel -= ds / (r * r * r) * d;
            }
      const auto e = pn::exact_influence(*c, x);
      if (x.z() == 1e-3) {
        // just above the panel: the normal velocity tends to -2 pi (the source sheet's
        // jump), which the quadrature cannot resolve; the potential it still can
        EXPECT_NEAR(e.potential, pot, 2e-3 * std::abs(pot)) << x.transpose();
        EXPECT_NEAR(e.velocity.z(), -2 * std::numbers::pi, 0.03) << x.transpose();
        continue;
      }
      EXPECT_NEAR(e.potential, pot, 1e-9 * std::abs(pot)) << x.transpose();
      EXPECT_LT((e.velocity - vel).norm(), 1e-9 * vel.norm()) << x.transpose();
    }
  }
}

}  // namespace
