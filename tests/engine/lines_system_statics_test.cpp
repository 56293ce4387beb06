// Finite-element lines in the coupled system: the OC3 line solved by the system's own
// statics (solve_statics through build_system from a case) against the single-line solver
// (line_statics) and the closed-form catenary of MAP++; the same line on a body.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "engine/lines/line_statics.hpp"
#include "tests/engine/case_text.hpp"

namespace fs = floatsweep;
namespace ln = fs::engine::lines;

namespace {

// OC3 Hywind (Jonkman 2010) and the MAP++ solution of its line (g = 9.80665).
constexpr double kMapH = 736939, kMapV = 535728, kMapT = 911089;

const std::string kHeader = R"(floatsweep: 1
name: oc3-line
environment: {water_depth: 320}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,
     ea: 384.243e6}
)";

const std::string kStatic = "analysis: {type: static}\n";

std::string anchored_case() {
  return kHeader + R"(lines:
  - name: l1
    end_a: {anchor: [853.87, 0, -320]}
    end_b: {anchor: [5.2, 0, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
)" + kStatic;
}

// The fairlead on a body at the origin; `free` lists nothing or "surge" (with a spring).
std::string body_case(bool surge_free) {
  std::string body = R"(bodies:
  - name: spar
    mass: 7.466e6
    radii_of_gyration: [50, 50, 10]
    position: [0, 0, 0, 0, 0, 0]
    stiffness: [1.0e6, 0, 0, 0, 0, 0]
)";
  body += surge_free ? "    fixed_dofs: [sway, heave, roll, pitch, yaw]\n"
                     : "    fixed_dofs: [surge, sway, heave, roll, pitch, yaw]\n";
  return kHeader + body + R"(lines:
  - name: l1
    end_a: {anchor: [853.87, 0, -320]}
    end_b: {body: spar, point: [5.2, 0, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
)" + kStatic;
}

// The single-line solver on the same line, with the fairlead at x.
ln::LineStaticsResult single_line(double fairlead_x) {
  ln::LineStaticsProblem p;
  p.name = "l1";
  fs::model::LineType t;
  t.name = "chain";
  t.diameter_m = 0.09;
  t.mass_per_length_kg_m = 77.7066;
  t.weight_in_water_n_m = 698.094;
  t.ea_n = 384.243e6;
  p.segments = {{ln::rod_properties(t, 1025.0, 9.80665), 902.2, 20}};
  p.end_a_m = ln::Vec3(853.87, 0, -320);
  p.end_b_m = ln::Vec3(fairlead_x, 0, -70);
  p.seabed.depth_m = 320;
  p.seabed.stiffness_pa_per_m = 3.0e6;
  p.seabed.damping_pa_s_per_m = 3.0e5;
  return ln::solve_line_statics(p);
}

struct Fairlead {
  double h, v, t, t_spring;
};

Fairlead fairlead(const fs::engine::build::System& sys, const fs::core::VecX& q) {
  const auto* line = sys.lines().front();
  const fs::core::Vec3 f = line->force_b(q);
  return {std::hypot(f.x(), f.y()), -f.z(), line->tension_b(q), f.norm()};
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

void expect_oc3(const Fairlead& f, const ln::LineStaticsResult& ref, bool against_map) {
  const double h_ref = std::hypot(ref.force_on_b_n.x(), ref.force_on_b_n.y());
  const double v_ref = -ref.force_on_b_n.z();
  EXPECT_LT(rel(f.h, h_ref), 1e-3);
  EXPECT_LT(rel(f.v, v_ref), 1e-3);
  EXPECT_LT(rel(f.t, ref.tension_b_n), 1e-3);
  // the element's tension at the end and the end spring's force agree at convergence
  EXPECT_LT(rel(f.t_spring, f.t), 1e-5);
  if (!against_map) return;
  EXPECT_LT(rel(f.h, kMapH), 1e-3);
  EXPECT_LT(rel(f.v, kMapV), 1e-3);
  EXPECT_LT(rel(f.t, kMapT), 1e-3);
}

TEST(LinesSystemStatics, Oc3LineBetweenFixedPointsMatchesSingleLineAndCatenary) {
  const auto sys = fs::engine::build::build_system(fs::testing::case_from_yaml(anchored_case()));
  ASSERT_EQ(sys.size(), ln::line_unknown_count(20));
  const auto res = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  const Fairlead f = fairlead(sys, res.q);
  const auto ref = single_line(5.2);
  std::printf(
      "[system statics] OC3: H %.1f V %.1f T %.1f N (spring %.1f), %d iterations; "
      "single line T %.1f; suspended %.2f m\n",
      f.h, f.v, f.t, f.t_spring, res.iterations, ref.tension_b_n,
      sys.lines().front()->suspended_length(res.q));
  expect_oc3(f, ref, true);
  EXPECT_LT(rel(sys.lines().front()->suspended_length(res.q), ref.suspended_length_m), 1e-3);
}

TEST(LinesSystemStatics, Oc3LineOnAFixedBodyGivesTheSameFairleadForces) {
  const auto sys = fs::engine::build::build_system(fs::testing::case_from_yaml(body_case(false)));
  ASSERT_EQ(sys.size(), 6 + ln::line_unknown_count(20));
  const auto res = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  const Fairlead f = fairlead(sys, res.q);
  std::printf("[system statics] OC3 on a fixed body: H %.1f V %.1f T %.1f N, %d iterations\n", f.h,
              f.v, f.t, res.iterations);
  expect_oc3(f, single_line(5.2), true);
}

TEST(LinesSystemStatics, BodyRestoringBalancesTheLineForce) {
  const auto sys = fs::engine::build::build_system(fs::testing::case_from_yaml(body_case(true)));
  const auto res = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  const double x = res.q(0);
  const Fairlead f = fairlead(sys, res.q);
  const fs::core::Vec3 force = sys.lines().front()->force_b(res.q);
  std::printf("[system statics] OC3 on a surge spring: x %.4f m, k x %.1f N, line Fx %.1f N\n", x,
              1.0e6 * x, force.x());
  EXPECT_GT(x, 0.1);  // the line pulls the body towards its anchor
  EXPECT_LT(rel(1.0e6 * x, force.x()), 1e-8);
  expect_oc3(f, single_line(5.2 + x), false);
}

// The OC3 mooring system's surge stiffness (Jonkman 2010, NREL/TP-500-47535: K11 = 41,180 N/m
// about the undisplaced position): the three lines, 120 degrees apart,
// with their fairleads moved together by +-0.5 m in surge; central difference of the total
// horizontal force they apply on the fairleads.
std::string oc3_three_lines(double surge_m, int elements) {
  std::string text = kHeader + "lines:\n";
  const double pi = 3.14159265358979323846;
  const double deg[3] = {180.0, 60.0, 300.0};
  for (int k = 0; k < 3; ++k) {
    const double a = deg[k] * pi / 180.0;
    char buf[400];
    std::snprintf(
        buf, sizeof buf,
        "  - name: l%d\n    end_a: {anchor: [%.6f, %.6f, -320]}\n"
        "    end_b: {prescribed: {point: [%.6f, %.6f, -70], harmonic: {amplitude: [0, 0, 0],"
        " period: 100}}}\n    segments: [{type: chain, length: 902.2, elements: %d}]\n",
        k + 1, 853.87 * std::cos(a), 853.87 * std::sin(a), 5.2 * std::cos(a) + surge_m,
        5.2 * std::sin(a), elements);
    text += buf;
  }
  return text + kStatic;
}

double oc3_surge_force(double surge_m, int elements = 20) {
  const auto sys = fs::engine::build::build_system(
      fs::testing::case_from_yaml(oc3_three_lines(surge_m, elements)));
  const auto res = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  double fx = 0.0;
  for (const auto* l : sys.lines()) fx += l->force_b(res.q).x();
  return fx;
}

TEST(LinesSystemStatics, Oc3SystemSurgeStiffnessMatchesTheDefinition) {
  auto k11 = [](int n) { return -(oc3_surge_force(0.5, n) - oc3_surge_force(-0.5, n)) / 1.0; };
  const double k20 = k11(20), k40 = k11(40), k80 = k11(80);
  std::printf(
      "[system statics] OC3 three lines: K11 %.0f / %.0f / %.0f N/m (20 / 40 / 80 "
      "elements), definition 41,180 N/m; net Fx at rest %.3e N\n",
      k20, k40, k80, oc3_surge_force(0.0));
  // a 45 m element holds the touchdown, whose motion with the fairlead the stiffness is
  // about: 20 elements are 1 % stiff, 80 meet the definition (and the engine's catenary,
  // 41,181 N/m)
  EXPECT_NEAR(k80, 41180.0, 1e-3 * 41180.0);
  EXPECT_NEAR(k40, 41180.0, 3e-3 * 41180.0);
  EXPECT_NEAR(k20, 41180.0, 2e-2 * 41180.0);
  EXPECT_NEAR(oc3_surge_force(0.0), 0.0, 1.0);  // symmetric at rest
}

}  // namespace
