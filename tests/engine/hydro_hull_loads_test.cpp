// Wind and current loads on a hull. References: the OCIMF-style formulas evaluated by hand
// (F = 1/2 rho C A V^2), the mirror symmetry of a half table, and the relative-velocity rule
// (a hull moving with the flow feels nothing).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "engine/hydro/hull_loads.hpp"

namespace fh = floatsweep::engine::hydro;
namespace fm = floatsweep::model;

namespace {

fm::HullLoad half_table() {
  fm::HullLoad h;
  h.model = fm::HullLoadModel::table;
  h.frontal_area_m2 = 1012.0;
  h.lateral_area_m2 = 3772.0;
  h.length_m = 310.0;
  h.draft_m = 18.0;
  // angle, cx, cy, cmz: a made-up but typical shape (Cx even, Cy and Cmz odd).
  h.table = {{0, 0.9, 0.0, 0.0}, {90, 0.0, 0.8, 0.05}, {180, -0.7, 0.0, 0.0}};
  return h;
}

TEST(HullLoads, HalfTableIsMirroredAboutTheCentreline) {
  const auto h = half_table();
  for (double a : {10.0, 45.0, 90.0, 135.0, 170.0}) {
    const auto p = fh::hull_coefficients(h, a), m = fh::hull_coefficients(h, -a);
    EXPECT_DOUBLE_EQ(p(0), m(0));
    EXPECT_DOUBLE_EQ(p(1), -m(1));
    EXPECT_DOUBLE_EQ(p(2), -m(2));
  }
  EXPECT_DOUBLE_EQ(fh::hull_coefficients(h, 45.0)(0), 0.45);  // linear between 0 and 90
  EXPECT_DOUBLE_EQ(fh::hull_coefficients(h, 315.0)(1), -0.4);
}

TEST(HullLoads, TableLoadsMatchTheFormulaByHand) {
  const auto h = half_table();
  // Wind from ahead: the air moves towards -x in body axes at 30 m/s.
  const Eigen::Vector3d w = fh::hull_table_load(h, true, 1.225, {-30.0, 0.0});
  EXPECT_NEAR(w(0), 0.5 * 1.225 * 900.0 * (-0.7) * 1012.0, 1e-6);
  EXPECT_NEAR(w(1), 0.0, 1e-9);
  // Current on the beam: water moving towards +y at 1.2 m/s, scaled by L T.
  const Eigen::Vector3d c = fh::hull_table_load(h, false, 1025.0, {0.0, 1.2});
  const double q = 0.5 * 1025.0 * 1.44;
  EXPECT_NEAR(c(1), q * 0.8 * 310.0 * 18.0, 1e-6);
  EXPECT_NEAR(c(2), q * 0.05 * 310.0 * 310.0 * 18.0, 1e-3);
}

fm::Body body_with_current() {
  fm::Body b;
  b.name = "fpso";
  b.mass_kg = 1e8;
  b.current = half_table();
  return b;
}

fm::Environment current_env(double heading_deg) {
  fm::Environment env;
  env.water_depth_m = 1000.0;
  env.current.heading_deg = heading_deg;
  env.current.profile = {{0.0, 1.2}, {1000.0, 0.1}};
  return env;
}

TEST(HullLoads, ComponentAppliesTheSurfaceCurrentInStatics) {
  const fh::HullLoadComponent comp("current", 0, body_with_current(), current_env(90.0));
  floatsweep::core::VecX q = floatsweep::core::VecX::Zero(6), zero = q;
  floatsweep::engine::system::Assembly out(6);
  out.reset(false);
  comp.assemble({q, zero, zero, 0.0, 0.0, true}, out);
  const double q_dyn = 0.5 * 1025.0 * 1.44;
  // Residual = -applied force: the beam current pushes the hull towards +y.
  EXPECT_NEAR(-out.residual(1), q_dyn * 0.8 * 310.0 * 18.0, 1e-6);
  EXPECT_NEAR(-out.residual(5), q_dyn * 0.05 * 310.0 * 310.0 * 18.0, 1e-3);
  EXPECT_NEAR(out.residual(0), 0.0, 1e-9);
}

TEST(HullLoads, AHullMovingWithTheCurrentFeelsNothing) {
  const fh::HullLoadComponent comp("current", 0, body_with_current(), current_env(0.0));
  floatsweep::core::VecX q = floatsweep::core::VecX::Zero(6), v = q, a = q;
  v(0) = 1.2;  // drifting with the 1.2 m/s surface current
  floatsweep::engine::system::Assembly out(6);
  out.reset(false);
  comp.assemble({q, v, a, 10.0, 1.0, false}, out);
  EXPECT_LT(out.residual.norm(), 1e-9);
  // Yawed 90 degrees, the same current meets the hull on its beam (relative heading -90).
  q(5) = 0.5 * 3.14159265358979323846;
  v.setZero();
  out.reset(false);
  comp.assemble({q, v, a, 10.0, 1.0, false}, out);
  const double q_dyn = 0.5 * 1025.0 * 1.44;
  EXPECT_NEAR(-out.residual(5), -q_dyn * 0.05 * 310.0 * 310.0 * 18.0, 1e-2);
}

TEST(HullLoads, CurrentOffsetsAMooredHullByForceOverStiffness) {
  // A hull free in surge only, on a 2e5 N/m spring, in a head current of 1.2 m/s towards +x:
  // the static offset is F / k with F = 1/2 rho Cx(0) L T V^2 (hand value).
  fm::Case c;
  c.name = "current-offset";
  c.environment = current_env(0.0);
  auto b = body_with_current();
  b.inertia_cog_kg_m2 = Eigen::Matrix3d::Identity() * 1e10;
  b.fixed_dofs = {false, true, true, true, true, true};
  b.stiffness(0, 0) = 2.0e5;
  c.bodies.push_back(b);
  c.analysis.type = fm::AnalysisType::statics;
  auto sys = floatsweep::engine::build::build_system(c);
  const auto eq = floatsweep::engine::analysis::solve_statics(sys, sys.initial_q());
  const double force = 0.5 * 1025.0 * 1.44 * 0.9 * 310.0 * 18.0;
  EXPECT_NEAR(eq.q(0), force / 2.0e5, 1e-9 * force / 2.0e5);
}

}  // namespace
