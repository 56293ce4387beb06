// Dispersion relation. References: the deep- and shallow-water limits and an independent
// bisection on omega^2 = g k tanh(k h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/core/errors.hpp"
#include "engine/environment/dispersion.hpp"

namespace fe = floatsweep::engine::environment;

namespace {

constexpr double kG = 9.80665;

double bisection_wavenumber(double omega, double h) {
  double lo = 0.0, hi = omega * omega / kG + omega / std::sqrt(kG * h);  // above the root
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (kG * mid * std::tanh(mid * h) < omega * omega ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Dispersion, DeepWaterLimit) {
  for (double omega : {0.3, 1.0, 2.5}) {
    const double k = fe::wavenumber(omega, 3000.0, kG);
    EXPECT_NEAR(k, omega * omega / kG, 1e-15 * k);
    EXPECT_EQ(fe::wavenumber(omega, std::numeric_limits<double>::infinity(), kG),
              omega * omega / kG);
  }
}

TEST(Dispersion, ShallowWaterLimit) {
  // k h = 0.01: k = omega / sqrt(g h) (1 + (k h)^2 / 6 + ...), so the limit holds to 2e-5.
  const double h = 10.0, omega = 0.01 * std::sqrt(kG * h) / h;
  const double k = fe::wavenumber(omega, h, kG);
  const double k0 = omega / std::sqrt(kG * h);
  EXPECT_NEAR(k / k0, 1.0, 3e-5);
  EXPECT_NEAR(k / (k0 * (1.0 + (k0 * h) * (k0 * h) / 6.0)), 1.0, 1e-9);
}

TEST(Dispersion, IntermediateDepthMatchesBisectionToMachinePrecision) {
  for (double h : {20.0, 50.0, 320.0}) {
    for (double omega : {0.2, 0.45, 0.8, 1.5}) {
      const double k = fe::wavenumber(omega, h, kG);
      EXPECT_NEAR(k, bisection_wavenumber(omega, h), 4e-15 * k) << h << " " << omega;
      EXPECT_NEAR(kG * k * std::tanh(k * h), omega * omega, 4e-15 * omega * omega);
    }
  }
  // Tabulated values, from 300 bisection steps in Python (double precision), outside this code.
  struct Row {
    double omega, h, k;
  };
  for (const Row& r : {Row{0.8, 50.0, 0.06544971265956004}, Row{0.45, 320.0, 0.020649328559231662},
                       Row{0.2, 20.0, 0.014477965354850596}})
    EXPECT_NEAR(fe::wavenumber(r.omega, r.h, kG), r.k, 4e-15 * r.k) << r.omega << " " << r.h;
}

TEST(Dispersion, EdgeCases) {
  EXPECT_EQ(fe::wavenumber(0.0, 100.0, kG), 0.0);
  EXPECT_THROW(fe::wavenumber(-1.0, 100.0, kG), floatsweep::core::InputError);
  EXPECT_THROW(fe::wavenumber(1.0, 0.0, kG), floatsweep::core::InputError);
}

}  // namespace
