// A body turned through large yaw by a moment against a spring on one of its points.
// Reference: the equilibrium angle from the planar geometry, solved here by bisection
// (moment balance M + (r_p x F)_z = 0 with the spring force written out by hand), and the
// spring tension recomputed by hand from the recorded yaw during a 90-degree decay.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"

namespace fs = floatsweep;

namespace {

constexpr double kArm = 50.0;       // m, body point (kArm, 0, 0)
constexpr double kSpringL = 500.0;  // m, anchor at (kArm + kSpringL, 0, 0)
constexpr double kL0 = 450.0;       // m, unstretched length
constexpr double kK = 2.0e4;        // N/m

// Restoring yaw moment of the spring at yaw psi (body fixed otherwise), N m.
double spring_moment(double psi) {
  const double px = kArm * std::cos(psi), py = kArm * std::sin(psi);
  const double dx = kArm + kSpringL - px, dy = -py;
  const double len = std::hypot(dx, dy);
  const double t = kK * (len - kL0);
  return px * (t * dy / len) - py * (t * dx / len);
}

std::string yaw_case(double moment, const std::string& analysis) {
  return R"(floatsweep: 1
name: yaw
environment: {water_depth: 100}
bodies:
  - name: b
    mass: 1.0e7
    radii_of_gyration: [10, 40, 40]
    fixed_dofs: [surge, sway, heave, roll, pitch]
    loads: [{constant: [0, 0, 0, 0, 0, )" +
         std::to_string(moment) + R"(]}]
connections:
  - {name: s, kind: spring, a: {body: b, point: [50, 0, 0]}, b: {anchor: [550, 0, 0]},
     stiffness: 2.0e4, unstretched_length: 450}
analysis: )" +
         analysis + "\n";
}

TEST(LargeYaw, StaticEquilibriumMatchesHandGeometry) {
  // The spring stretches as the point swings round: the restoring moment peaks near 105 deg
  // at about 1.08e8 N m, so 1e8 N m turns the body well past 80 deg.
  const double moment = 1.0e8;
  double lo = 0.0, hi = 0.5 * std::numbers::pi;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (moment + spring_moment(mid) > 0.0 ? lo : hi) = mid;
  }
  const double psi_ref = 0.5 * (lo + hi);
  ASSERT_GT(psi_ref, 1.4);  // a large angle: over 80 degrees

  const auto c = fs::testing::case_from_yaml(yaw_case(moment, "{type: static}"));
  auto sys = fs::engine::build::build_system(c);
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  EXPECT_NEAR(eq.q(5), psi_ref, 1e-9);
}

TEST(LargeYaw, NinetyDegreeDecayKeepsThePointOnTheBody) {
  // Released at rest from 90 degrees of yaw with no applied moment: the spring swings the
  // body back through zero. The recorded tension must be the hand geometry's at every yaw.
  const auto c = fs::testing::case_from_yaml(yaw_case(
      0.0, "{type: decay, body: b, dof: yaw, offset: 90, duration: 400, time_step: 0.05}"));
  auto sys = fs::engine::build::build_system(c);
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  fs::engine::analysis::Recorder rec(sys);
  const auto run = fs::engine::analysis::run_time_domain(
      sys, c.analysis, fs::engine::analysis::decay_start(c, eq.q), rec);
  ASSERT_FALSE(run.failure.has_value());
  const auto ds = rec.datasets();
  double min_yaw = 10.0, max_yaw = -10.0;
  for (std::size_t i = 0; i < rec.samples(); ++i) {
    const double psi = ds[0].values[6 * i + 5];
    min_yaw = std::min(min_yaw, psi);
    max_yaw = std::max(max_yaw, psi);
    const double px = kArm * std::cos(psi), py = kArm * std::sin(psi);
    const double len = std::hypot(kArm + kSpringL - px, py);
    // The spring has no damper: tension from geometry alone.
    EXPECT_NEAR(ds[1].values[i], kK * (len - kL0), 1e-6 * kK * kL0);
  }
  EXPECT_NEAR(max_yaw, 0.5 * std::numbers::pi, 1e-12);
  // Undamped and conservative: it swings through zero to about -90 degrees and back.
  EXPECT_LT(min_yaw, -0.49 * std::numbers::pi);
}

}  // namespace
