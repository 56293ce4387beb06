// The hemisphere's convergence study behind docs/validation.md (too long for ctest: about a
// minute on two threads). Run it with
//   build/tests/test_engine --gtest_also_run_disabled_tests (on one line with)
//     --gtest_filter='PanelConvergence.DISABLED_*'
// It prints, for 64 to 2,304 panels, mu33 and lambda33 at Ka = 1 (Hulme 1982: 0.4284,
// 0.2484), the error of A33(inf) (exactly rho V / 2), the order it shows between successive
// meshes, and mu33, lambda33 extrapolated at that order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "engine/panel/limit_added_mass.hpp"
#include "engine/panel/radiation.hpp"
#include "engine/panel/shapes.hpp"

namespace pn = floatsweep::engine::panel;

namespace {

TEST(PanelConvergence, DISABLED_HemisphereHeaveAtKaOne) {
  const double a = 5.0, g = 9.81, rho = 1000.0;
  const double volume = 2.0 / 3.0 * std::numbers::pi * a * a * a;
  const double omega = std::sqrt(g / a);
  double mu_prev = 0, lambda_prev = 0, e_prev = 0;
  for (int m = 1; m <= 6; ++m) {
    const auto mesh = pn::hemisphere_mesh(a, 16 * m, 4 * m);
    const auto r = pn::radiation_coefficients(mesh, omega, g, rho, {{0, 0, 0}});
    const auto inf = pn::limit_added_mass(mesh, pn::FrequencyLimit::infinite, rho, {{0, 0, 0}});
    const double mu = r.added_mass(2, 2) / (rho * volume);
    const double lambda = r.damping(2, 2) / (rho * volume * omega);
    const double e = inf(2, 2) / (rho * volume) - 0.5;
    std::printf("[convergence] %4d panels: mu33 %.5f lambda33 %.5f  A33(inf) error %.5f",
                mesh.size(), mu, lambda, e);
    if (m > 1) {
      const double h = static_cast<double>(m) / (m - 1);  // h_{m-1} / h_m
      const double p = std::log(e_prev / e) / std::log(h);
      const double rp = std::pow(h, p);
      std::printf("  order %.2f: extrapolated mu33 %.5f lambda33 %.5f", p,
                  mu + (mu - mu_prev) / (rp - 1), lambda + (lambda - lambda_prev) / (rp - 1));
    }
    std::printf("\n");
    mu_prev = mu;
    lambda_prev = lambda;
    e_prev = e;
  }
}

}  // namespace
