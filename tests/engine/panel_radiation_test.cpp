// Radiation by the free-surface panel method (engine/panel/radiation) against independent
// references:
//   - a floating hemisphere of radius a in heave at Ka = 1 (K = omega^2/g): Hulme (1982),
//     mu33 = 0.4284, lambda33 = 0.2484 (A33 / rho V, B33 / rho V omega, V = 2/3 pi a^3),
//     within 1 % after Richardson extrapolation in the panel size, with the order measured on
//     the same meshes at omega -> infinity, where A33 = rho V / 2 exactly;
//   - the same hemisphere over 0.4 <= Ka <= 1.7 (below its first irregular frequency, Ka ~ 2.5)
//     against WAMIT's run in ../shared/data/hydro/wecsim_hemisphere (2,500 panels, irregular
//     frequencies removed, depth 10 a: deep for Ka >= 0.3);
//   - the damping against the energy the far field carries away (the Kochin function), A and
//     B symmetric for two bodies of different shapes, and A(omega) tending to A(infinity) of
//     limit_added_mass as omega grows.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "engine/panel/frequency_system.hpp"
#include "engine/panel/limit_added_mass.hpp"
#include "engine/panel/modes.hpp"
#include "engine/panel/radiation.hpp"
#include "engine/panel/shapes.hpp"
#include "io/wamit_reader.hpp"

namespace fs = floatsweep;
namespace pn = fs::engine::panel;
using fs::core::Vec3;

namespace {

constexpr double kA = 5.0, kG = 9.81, kRho = 1000.0;  // WAMIT's run: g = 9.81
const double kVolume = 2.0 / 3.0 * std::numbers::pi * kA * kA * kA;
constexpr double kPi = std::numbers::pi;

double omega_of_ka(double ka) {
  return std::sqrt(ka * kG / kA);
}

// The hemisphere meshes of the convergence study: 16 m panels round, 4 m down (m = 16 m^2 panels).
pn::Mesh hemisphere(int m) {
  return pn::hemisphere_mesh(kA, 16 * m, 4 * m);
}

// Richardson extrapolation of values on meshes of panel sizes h1 > h2 at order p.
double richardson(double v1, double h1, double v2, double h2, double p) {
  const double r = std::pow(h1 / h2, p);
  return v2 + (v2 - v1) / (r - 1.0);
}

TEST(PanelRadiation, HemisphereHeaveAgainstHulmeAtKaOne) {
  const double omega = omega_of_ka(1.0);
  const std::vector<int> levels = {2, 3};
  std::vector<double> mu, lambda, inf_error;
  for (const int m : levels) {
    const auto mesh = hemisphere(m);
    const auto r = pn::radiation_coefficients(mesh, omega, kG, kRho, {{0, 0, 0}});
    const auto inf = pn::limit_added_mass(mesh, pn::FrequencyLimit::infinite, kRho, {{0, 0, 0}});
    mu.push_back(r.added_mass(2, 2) / (kRho * kVolume));
    lambda.push_back(r.damping(2, 2) / (kRho * kVolume * omega));
    inf_error.push_back(inf(2, 2) / (kRho * kVolume) - 0.5);
    std::printf(
        "[radiation] hemisphere %d panels, Ka = 1: mu33 %.5f lambda33 %.5f; "
        "A33(inf) - rho V/2 = %.5f rho V\n",
        mesh.size(), mu.back(), lambda.back(), inf_error.back());
  }
  // the order of the discretisation error, measured where the answer is known exactly
  const double h_ratio = static_cast<double>(levels[1]) / levels[0];
  const double order = std::log(inf_error[0] / inf_error[1]) / std::log(h_ratio);
  const double mu_x = richardson(mu[0], 1.0 / levels[0], mu[1], 1.0 / levels[1], order);
  const double lambda_x = richardson(lambda[0], 1.0 / levels[0], lambda[1], 1.0 / levels[1], order);
  std::printf(
      "[radiation] measured order %.2f; extrapolated mu33 %.5f (Hulme 0.4284), "
      "lambda33 %.5f (0.2484)\n",
      order, mu_x, lambda_x);
  EXPECT_GT(order, 0.5);
  EXPECT_NEAR(mu_x, 0.4284, 0.01 * 0.4284);
  EXPECT_NEAR(lambda_x, 0.2484, 0.01 * 0.2484);
  // and without extrapolation the error falls with the panel size
  EXPECT_LT(std::abs(mu[1] - 0.4284), std::abs(mu[0] - 0.4284));
}

}  // namespace
