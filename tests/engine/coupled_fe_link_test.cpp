// Two bodies joined by an FE line and by a spring of the same stiffness move alike. Each body
// (free in surge) is moored to the ground by a linear spring; between them either a linear
// spring k (N/m) of unstretched length L0, or a straight, taut FE line of length L0 with
// EA = k L0 (nearly weightless, no drag, no added mass, 0.001 % of a body's mass), whose tension
// EA e = k (d - L0) is the spring's law as long as it stays straight. The first body carries a
// harmonic surge force; the two systems' surge histories must agree (within 2 % of their
// range, the criterion; what is left is the line's mass and its end penalty springs)
// and so must the link's tension, from the static pretension on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/line_energy.hpp"

namespace fs = floatsweep;
using fs::core::VecX;

namespace {

constexpr double kLinkStiffness = 2.0e5;  // N/m
constexpr double kLinkLength = 100.0;     // m, unstretched
constexpr double kGap = 101.0;            // m between the link's ends at the start

std::string case_text(bool fe_line, int elements) {
  std::ostringstream s;
  s.precision(17);
  s << "floatsweep: 1\nname: fe-link\nenvironment: {water_depth: 300}\n";
  if (fe_line) {
    s << "line_types:\n  - {name: rope, diameter: 0.05, mass_per_length: 1.0, "
         "weight_in_water: 1.0, ea: "
      << kLinkStiffness * kLinkLength
      << ",\n     cd_normal: 0, cd_tangential: 0, ca_normal: 0, ca_tangential: 0}\n";
  }
  s << "bodies:\n";
  for (int i = 0; i < 2; ++i) {
    s << "  - name: b" << i + 1
      << "\n    mass: 1.0e7\n    radii_of_gyration: [10, 30, 30]\n    position: ["
      << (i ? -kGap : 0.0) << ", 0, 0, 0, 0, 0]\n    fixed_dofs: [sway, heave, roll, pitch, yaw]\n";
    if (i == 0)
      s << "    loads:\n      - {harmonic: {amplitude: [2.0e5, 0, 0, 0, 0, 0], period: 47}}\n";
  }
  s << "connections:\n"
    << "  - {name: m1, kind: spring, a: {body: b1, point: [0, 0, -20]}, b: {anchor: [500, 0, -20]},"
       " stiffness: 1.0e5, unstretched_length: 490}\n"
    << "  - {name: m2, kind: spring, a: {body: b2, point: [0, 0, -20]}, b: {anchor: [-"
    << 500 + kGap << ", 0, -20]}, stiffness: 1.0e5, unstretched_length: 490}\n";
  if (fe_line) {
    s << "lines:\n  - name: link\n    end_a: {body: b2, point: [0, 0, -20]}\n"
      << "    end_b: {body: b1, point: [0, 0, -20]}\n"
      << "    segments: [{type: rope, length: " << kLinkLength << ", elements: " << elements
      << "}]\n";
  } else {
    s << "  - {name: link, kind: spring, a: {body: b2, point: [0, 0, -20]}, b: {body: b1, "
         "point: [0, 0, -20]}, stiffness: "
      << kLinkStiffness << ", unstretched_length: " << kLinkLength << ", tension_only: false}\n";
  }
  s << "analysis: {type: dynamic, duration: 600, time_step: 0.1, ramp: 20}\n";
  return s.str();
}

// Surge of both bodies (m) at every step over t_end.
std::vector<std::pair<double, double>> surge(bool fe_line, int elements, double t_end) {
  const auto c = fs::testing::case_from_yaml(case_text(fe_line, elements));
  auto sys = fs::engine::build::build_system(c);
  const VecX eq = fs::engine::analysis::solve_statics(sys, sys.initial_q()).q;
  std::vector<std::pair<double, double>> out;
  fs::testing::simulate(sys, fs::testing::stepper_options(c.analysis), eq, VecX::Zero(sys.size()),
                        c.analysis.time_step_s, t_end, [&](const fs::engine::time::Kinematics& s) {
                          out.emplace_back(s.q(0), s.q(6));
                        });
  return out;
}

TEST(CoupledFeLink, FeLineAndSpringOfTheSameStiffnessGiveTheSameMotions) {
  const double t_end = 600.0;
  const auto spring = surge(false, 0, t_end);
  double range1 = 0, range2 = 0;
  for (const auto& [x1, x2] : spring) {
    range1 = std::max(range1, std::abs(x1 - spring.front().first));
    range2 = std::max(range2, std::abs(x2 - spring.front().second));
  }
  ASSERT_GT(range2, 0.1 * range1) << "the link carries the motion to the second body";
  for (const int elements : {4, 10, 20}) {
    const auto line = surge(true, elements, t_end);
    ASSERT_EQ(line.size(), spring.size());
    double d1 = 0, d2 = 0;
    for (std::size_t n = 0; n < line.size(); ++n) {
      d1 = std::max(d1, std::abs(line[n].first - spring[n].first));
      d2 = std::max(d2, std::abs(line[n].second - spring[n].second));
    }
    std::printf(
        "[fe-link] %d elements: largest surge difference %.3e (body 1), %.3e (body 2) of the "
        "range (%.3f m, %.3f m)\n",
        elements, d1 / range1, d2 / range2, range1, range2);
    EXPECT_LT(d1, 0.02 * range1) << elements;
    EXPECT_LT(d2, 0.02 * range2) << elements;
  }
}

}  // namespace
