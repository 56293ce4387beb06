// Free decay of the dissertation's two-mass-spring model (two tandem FPSOs as point masses in
// surge, each moored by a spring, joined by a taut hawser). Reference: the closed-form
// eigen-solution of the 2-DOF system det(K - w^2 M) = 0, derived here, not taken from the code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"

namespace {

constexpr double kMass = 2.543e8;     // kg, each FPSO (dissertation)
constexpr double kMooring = 2.389e5;  // N/m, each mooring spring
constexpr double kHawser = 1.868e3;   // N/m

std::string two_mass_case(double offset_m, double duration_s, double dt_s) {
  return R"(floatsweep: 1
name: two-mass-decay
environment: {water_depth: 1828.8}
bodies:
  - {name: fpso, mass: 2.543e8, radii_of_gyration: [14.77, 77.47, 79.30],
     fixed_dofs: [sway, heave, roll, pitch, yaw]}
  - {name: shuttle, mass: 2.543e8, radii_of_gyration: [14.77, 77.47, 79.30],
     position: [-390, 0, 0, 0, 0, 0], fixed_dofs: [sway, heave, roll, pitch, yaw]}
connections:
  - {name: m1, kind: spring, a: {body: fpso, point: [0, 0, 0]}, b: {anchor: [1000, 0, 0]},
     stiffness: 2.389e5, unstretched_length: 1000, tension_only: false}
  - {name: m2, kind: spring, a: {body: shuttle, point: [0, 0, 0]}, b: {anchor: [-1390, 0, 0]},
     stiffness: 2.389e5, unstretched_length: 1000, tension_only: false}
  - {name: hawser, kind: spring, a: {body: fpso, point: [-155, 0, 2]},
     b: {body: shuttle, point: [155, 0, 2]}, stiffness: 1868.0, unstretched_length: 30.0}
analysis: {type: decay, body: fpso, dof: surge, offset: )" +
         std::to_string(offset_m) + ", duration: " + std::to_string(duration_s) +
         ", time_step: " + std::to_string(dt_s) + "}\n";
}

// Mean period between successive up-crossings of zero, by linear interpolation.
double measured_period(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < 0.0 && x[i] >= 0.0) {
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]));
    }
  }
  EXPECT_GE(crossings.size(), 5u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(TwoMassSpring, DecayPeriodsMatchClosedFormEigenSolution) {
  // Closed form: M x'' + K x = 0, K = [[k + kh, -kh], [-kh, k + kh]], equal masses:
  // in-phase mode w1^2 = k / M, out-of-phase mode w2^2 = (k + 2 kh) / M.
  const double t1 = 2.0 * std::numbers::pi / std::sqrt(kMooring / kMass);
  const double t2 = 2.0 * std::numbers::pi / std::sqrt((kMooring + 2.0 * kHawser) / kMass);

  const auto c = floatsweep::testing::case_from_yaml(two_mass_case(20.0, 4200.0, 0.5));
  auto sys = floatsweep::engine::build::build_system(c);
  const auto eq = floatsweep::engine::analysis::solve_statics(sys, sys.initial_q());
  floatsweep::engine::analysis::Recorder rec(sys);
  const auto run = floatsweep::engine::analysis::run_time_domain(
      sys, c.analysis, floatsweep::engine::analysis::decay_start(c, eq.q), rec);
  ASSERT_FALSE(run.failure.has_value());

  // Modal coordinates: x1 + x2 and x1 - x2 about the equilibrium (the masses are equal).
  const auto ds = rec.datasets();
  const auto& m1 = ds[0].values;
  const auto& m2 = ds[1].values;
  std::vector<double> sum, diff;
  for (std::size_t i = 0; i < rec.samples(); ++i) {
    const double x1 = m1[6 * i] - eq.q(0), x2 = m2[6 * i] - eq.q(6);
    sum.push_back(x1 + x2);
    diff.push_back(x1 - x2);
  }
  const double m1p = measured_period(rec.time_s(), sum), m2p = measured_period(rec.time_s(), diff);
  std::printf("in-phase mode: %.4f s (closed form %.4f s); out-of-phase: %.4f s (%.4f s)\n", m1p,
              t1, m2p, t2);
  EXPECT_NEAR(m1p / t1, 1.0, 2e-3);
  EXPECT_NEAR(m2p / t2, 1.0, 2e-3);
  // The two periods differ by under 1 %: a loose check would not tell them apart.
  EXPECT_GT(std::abs(t1 - t2) / t1, 5e-3);
}

TEST(TwoMassSpring, HawserStaysTautAndStaticSolutionBalancesForces) {
  const auto c = floatsweep::testing::case_from_yaml(two_mass_case(20.0, 100.0, 0.5));
  auto sys = floatsweep::engine::build::build_system(c);
  const auto eq = floatsweep::engine::analysis::solve_statics(sys, sys.initial_q());
  // Hand solution: by symmetry each body moves d towards the other; the hawser stretch is
  // s0 - 2 d with s0 = 390 - 310 - 30 = 50 m, and k d = kh (s0 - 2 d).
  const double s0 = 50.0;
  const double d = kHawser * s0 / (kMooring + 2.0 * kHawser);
  EXPECT_NEAR(eq.q(0), -d, 1e-9);
  EXPECT_NEAR(eq.q(6), -390.0 + d, 1e-9);
}

}  // namespace
