// Diffraction by the free-surface panel method (engine/panel/frequency_solve) against
// independent references:
//   - the Haskind relation (the exciting force from the radiation potentials and the incident
//     wave alone) for two bodies of different shapes at several headings;
//   - WAMIT's exciting forces for the hemisphere of ../shared/data/hydro/wecsim_hemisphere
//     (same phase convention, Re{X e^{i omega t}} against the wave at the origin; pitch about
//     its body origin 2 m down): heave extrapolated in the panel size as the radiation tests
//     do, within 2 %; surge and pitch on 576 panels within 1.5 %;
//   - long waves: the heave force tends to rho g A_wp - omega^2 (rho V + A33(0)) (A_wp and V of
//     the panelled hull, mesh_hydrostatics; A33(0) of limit_added_mass);
//   - an axisymmetric body: sway / surge = tan(beta), and no yaw moment.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "engine/panel/frequency_solve.hpp"
#include "engine/panel/hydrostatics.hpp"
#include "engine/panel/limit_added_mass.hpp"
#include "engine/panel/shapes.hpp"
#include "io/wamit_reader.hpp"

namespace fs = floatsweep;
namespace pn = fs::engine::panel;
using fs::core::Vec3;
using Cx = std::complex<double>;

namespace {

constexpr double kA = 5.0, kG = 9.81, kRho = 1000.0;  // WAMIT's run: g = 9.81
constexpr double kPi = std::numbers::pi;

double omega_of_ka(double ka) {
  return std::sqrt(ka * kG / kA);
}
pn::Mesh hemisphere(int m) {
  return pn::hemisphere_mesh(kA, 16 * m, 4 * m);
}

TEST(PanelDiffraction, HaskindMatchesTheDiffractionSolveForTwoBodies) {
  auto mesh = hemisphere(2);
  auto box = pn::box_mesh(8.0, 4.0, 3.0, 1.0);
  for (auto& v : box.vertices) v += Vec3(14.0, 3.0, 0.0);
  mesh.append_body(box);
  const std::vector<double> headings = {0.0, 0.5, 2.0, -2.8};
  for (const double omega : {0.9, 1.4}) {
    const auto r =
        pn::solve_frequency(mesh, omega, kG, kRho, {{0, 0, 0}, {14.0, 3.0, -1.0}}, headings);
    ASSERT_EQ(r.excitation.rows(), 12);
    ASSERT_EQ(r.excitation.cols(), 4);
    for (int h = 0; h < 4; ++h)
      for (int b = 0; b < 2; ++b) {
        // forces against the largest force, moments against the largest moment, per body
        const double force = r.excitation.col(h).segment(6 * b, 3).norm();
        const double moment = r.excitation.col(h).segment(6 * b + 3, 3).norm();
        for (int j = 0; j < 6; ++j) {
          const Cx d = r.excitation(6 * b + j, h), k = r.haskind_excitation(6 * b + j, h);
          EXPECT_LT(std::abs(d - k), 0.02 * (j < 3 ? force : moment))
              << "omega " << omega << " heading " << headings[static_cast<std::size_t>(h)]
              << " body " << b << " mode " << j + 1;
        }
      }
    const double gap = (r.excitation - r.haskind_excitation).norm() / r.excitation.norm();
    std::printf("[diffraction] two bodies, %d panels, omega %.1f: |X - X_Haskind| / |X| %.1e\n",
                mesh.size(), omega, gap);
    EXPECT_LT(gap, 5e-3);
  }
}

TEST(PanelDiffraction, HemisphereAgainstWamit) {
  const std::string root =
      std::string(FLOATSWEEP_SHARED_DATA_DIR) + "/hydro/wecsim_hemisphere/sphere";
  if (!std::filesystem::exists(root + ".3")) GTEST_SKIP() << root << ".3 absent";
  const auto db = fs::io::read_wamit(root, 1.0, kRho, kG);
  ASSERT_TRUE(db.excitation.has_value());
  const auto& ex = *db.excitation;
  const Vec3 origin(0, 0, -2);  // WAMIT's XBODY
  const auto coarse = hemisphere(2), fine = hemisphere(3);
  // the order of the discretisation error where the answer is exact (A33(inf) = rho V / 2)
  const double volume = 2.0 / 3.0 * kPi * kA * kA * kA;
  auto inf_error = [&](const pn::Mesh& m) {
    return pn::limit_added_mass(m, pn::FrequencyLimit::infinite, kRho, {origin})(2, 2) /
               (kRho * volume) -
           0.5;
  };
  const double order = std::log(inf_error(coarse) / inf_error(fine)) / std::log(1.5);
  const double r = std::pow(1.5, order);
  for (const double ka : {0.4, 1.0, 1.6}) {
    const double omega = omega_of_ka(ka);
    const auto xc = pn::solve_frequency(coarse, omega, kG, kRho, {origin}, {0.0}).excitation;
    const auto xf = pn::solve_frequency(fine, omega, kG, kRho, {origin}, {0.0}).excitation;
    const auto hi = std::upper_bound(ex.omega_rad_s.begin(), ex.omega_rad_s.end(), omega);
    const auto f = static_cast<std::size_t>(hi - ex.omega_rad_s.begin());
    const double t = (omega - ex.omega_rad_s[f - 1]) / (ex.omega_rad_s[f] - ex.omega_rad_s[f - 1]);
    for (const int mode : {0, 2, 4}) {
      const Cx w = (1 - t) * ex.x[f - 1][0](mode) + t * ex.x[f][0](mode);
      // heave, whose error is the added mass's first-order one, extrapolated; surge and pitch,
      // within 1 % on both meshes and not monotone in them, on the fine mesh
      const Cx x = mode == 2 ? xf(mode, 0) + (xf(mode, 0) - xc(mode, 0)) / (r - 1.0) : xf(mode, 0);
      std::printf("[diffraction] Ka %.1f mode %d: |X| %.5g (WAMIT %.5g), phase %.4f (%.4f) rad\n",
                  ka, mode + 1, std::abs(x), std::abs(w), std::arg(x), std::arg(w));
      EXPECT_LT(std::abs(x - w), (mode == 2 ? 0.02 : 0.015) * std::abs(w))
          << "Ka " << ka << " mode " << mode + 1;
    }
  }
}

TEST(PanelDiffraction, LongWavesHeaveTheHemisphereHydrostatically) {
  // a body small against the wave feels the undisturbed pressure and the flow's acceleration:
  // X3 = rho g A_wp - omega^2 (rho V + A33(0)) + o(K a), A33(0) the rigid-lid added mass
  const auto mesh = hemisphere(2);
  const auto hs = pn::mesh_hydrostatics(mesh, 0, mesh.size());
  const double a33_zero =
      pn::limit_added_mass(mesh, pn::FrequencyLimit::zero, kRho, {{0, 0, 0}})(2, 2);
  for (const double ka : {0.04, 0.02, 0.01}) {
    const double omega = omega_of_ka(ka);
    const auto x = pn::solve_frequency(mesh, omega, kG, kRho, {{0, 0, 0}}, {0.0});
    const double gap = std::abs(x.excitation(2, 0)) / (kRho * kG * hs.waterplane_area_m2) - 1.0;
    const double expected =
        -omega * omega * (kRho * hs.volume_m3 + a33_zero) / (kRho * kG * hs.waterplane_area_m2);
    std::printf("[diffraction] Ka %.2f: |X3| / rho g A_wp - 1 = %.5f (long-wave %.5f)\n", ka, gap,
                expected);
    EXPECT_NEAR(gap, expected, 0.05 * std::abs(expected)) << ka;
  }
}

TEST(PanelDiffraction, AxisymmetricBodyFollowsTheHeading) {
  const auto mesh = hemisphere(2);
  const std::vector<double> headings = {0.3, 1.0, 2.5};
  const auto x = pn::solve_frequency(mesh, 1.3, kG, kRho, {{0, 0, 0}}, headings).excitation;
  for (std::size_t h = 0; h < headings.size(); ++h) {
    const auto c = static_cast<Eigen::Index>(h);
    EXPECT_LT(std::abs(x(1, c) - std::tan(headings[h]) * x(0, c)), 1e-3 * std::abs(x(1, c)))
        << headings[h];
    EXPECT_LT(std::abs(x(5, c)), 1e-3 * std::abs(x(4, c))) << headings[h];
  }
}

}  // namespace
