// An unstable or unbounded system stops as a numerical failure, with its time and its
// component (docs/theory.md sections 6 and 7), instead of running to "done":
// - the statics refuse an equilibrium whose stiffness has a negative diagonal entry (a
//   negative heave stiffness with nothing else holding the body), a necessary condition of
//   positive definiteness;
// - the time integration stops when a body moves farther than kDivergenceFactor times the
//   system's size from its start. Reference: with a negative stiffness -k alone, a mass m let
//   go at z0 at rest moves as z0 cosh(sqrt(k/m) t) (no equilibrium pulls it back), so it
//   crosses the limit L at t* = acosh(L / z0) / sqrt(k/m); the failure must come at t* to
//   within the integrator's error over that time.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/run_case.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
#include "engine/core/errors.hpp"
#include "tests/engine/case_text.hpp"

namespace {

namespace fa = floatsweep::engine::analysis;
using floatsweep::core::NumericalError;

constexpr double kM = 1.0e5;      // kg
constexpr double kK = 4.0e4;      // N/m: the negative heave stiffness's size, sqrt(k/m) = 0.63 /s
constexpr double kDepth = 100.0;  // m

std::string heave_case(double heave_stiffness_n_m, double duration_s) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(floatsweep: 1
name: unbounded
environment: {water_depth: %g}
bodies:
  - name: b
    mass: %g
    radii_of_gyration: [1, 1, 1]
    fixed_dofs: [surge, sway, roll, pitch, yaw]
    stiffness: [0, 0, %g, 0, 0, 0]
analysis: {type: dynamic, duration: %g, time_step: 0.01, newton: {tolerance: 1.0e-12}}
)",
                kDepth, kM, heave_stiffness_n_m, duration_s);
  return buf;
}

TEST(Unbounded, StaticsRefuseANegativeHeaveStiffness) {
  const auto c = floatsweep::testing::case_from_yaml(heave_case(-kK, 10.0));
  const auto sys = floatsweep::engine::build::build_system(c);
  try {
    fa::solve_statics(sys, sys.initial_q(), fa::static_options(c.analysis));
    FAIL() << "an equilibrium with a negative heave stiffness was accepted";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.time_s(), 0.0);
    EXPECT_EQ(e.component(), "body b heave");
    EXPECT_NE(e.detail().find("unstable"), std::string::npos) << e.detail();
  }
}

TEST(Unbounded, StaticsAcceptAPositiveHeaveStiffness) {
  // the same body the other way round: the check is on the sign, not on the body
  const auto c = floatsweep::testing::case_from_yaml(heave_case(kK, 10.0));
  const auto sys = floatsweep::engine::build::build_system(c);
  EXPECT_NO_THROW(fa::solve_statics(sys, sys.initial_q(), fa::static_options(c.analysis)));
}

TEST(Unbounded, TimeIntegrationStopsWhereTheRunawayCrossesTheLimit) {
  const double duration = 60.0;
  const auto c = floatsweep::testing::case_from_yaml(heave_case(-kK, duration));
  auto sys = floatsweep::engine::build::build_system(c);
  floatsweep::core::VecX q = sys.initial_q();
  const double z0 = 1.0;  // m, let go here at rest
  q(2) += z0;
  const double limit = fa::divergence_limit_m(c, sys.initial_q(), 1);
  EXPECT_DOUBLE_EQ(limit, fa::kDivergenceFactor * kDepth);  // the depth is the largest size
  fa::Recorder recorder(sys);
  const auto run = fa::run_time_domain(sys, c.analysis, q, recorder, {}, limit);
  ASSERT_TRUE(run.failure) << "the runaway ran to the end";
  EXPECT_EQ(run.failure->component(), "body b heave");
  EXPECT_NE(run.failure->detail().find("unbounded"), std::string::npos) << run.failure->detail();
  const double t_star = std::acosh(limit / z0) / std::sqrt(kK / kM);  // 11.9 s
  EXPECT_NEAR(run.failure->time_s(), t_star, 0.02 * t_star);
  EXPECT_LT(recorder.time_s().back(), duration);
}

TEST(Unbounded, ABoundedRunIsNotStopped) {
  // a positive stiffness from the same start oscillates within z0 and runs to the end
  const double duration = 30.0;
  const auto c = floatsweep::testing::case_from_yaml(heave_case(kK, duration));
  auto sys = floatsweep::engine::build::build_system(c);
  floatsweep::core::VecX q = sys.initial_q();
  q(2) += 1.0;
  fa::Recorder recorder(sys);
  const auto run = fa::run_time_domain(sys, c.analysis, q, recorder, {},
                                       fa::divergence_limit_m(c, sys.initial_q(), 1));
  EXPECT_FALSE(run.failure) << run.failure->what();
  EXPECT_NEAR(recorder.time_s().back(), duration, 1e-9);
}

TEST(StaticOptions, NewtonKeysThatApplyAreHonoured) {
  // max_iterations above the statics' own limit raises it; below, the limit stays (a time
  // step's Newton starts a step away, the statics from the case's start)
  auto c = floatsweep::testing::case_from_yaml(heave_case(kK, 10.0));
  c.analysis.newton_max_iterations = 1000;
  EXPECT_EQ(fa::static_options(c.analysis).max_iterations, 1000);
  c.analysis.newton_max_iterations = 10;
  EXPECT_EQ(fa::static_options(c.analysis).max_iterations, fa::kStaticIterations);
  c.analysis.newton_tolerance = 1e-12;
  EXPECT_EQ(fa::static_options(c.analysis).tolerance, 1e-12);
  c.analysis.newton_solver = floatsweep::model::NewtonSolver::klu;
  EXPECT_EQ(fa::static_options(c.analysis).solver, floatsweep::engine::solve::SolverKind::klu);
}

}  // namespace
