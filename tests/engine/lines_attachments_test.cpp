// Point masses and weights at line nodes, against closed forms:
// - statics: a clump weight W at the middle node of a line hung between two anchors at the
//   same height; by symmetry each anchor carries half of (w L + W) vertically;
// - dynamics: a mass M at the middle of a taut, light string (tension T, span L, mass per
//   length m) oscillates in its symmetric mode at the root of the exact frequency equation
//   2 T k cot(k L / 2) = M omega^2, k = omega sqrt(m / T) (the string's own inertia
//   included), excited by a small sideways step of one end.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/analysis/statics.hpp"
#include "engine/system/system.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/simulation.hpp"

namespace fs = floatsweep;

namespace {

TEST(LinesAttachments, ClumpWeightIsSharedByTheAnchors) {
  const auto c = fs::testing::case_from_yaml(R"(floatsweep: 1
name: clump
environment: {water_depth: 500}
line_types:
  - {name: wire, diameter: 0.08, mass_per_length: 30, weight_in_water: 250, ea: 5.0e8}
lines:
  - name: l1
    end_a: {anchor: [-200, 0, -100]}
    end_b: {anchor: [200, 0, -100]}
    segments: [{type: wire, length: 420, elements: 20}]
    attachments: [{node: 10, mass: 8000, weight_in_water: 6.0e4}]
analysis: {type: static}
)");
  const auto sys = fs::engine::system::build_system(c);
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  const auto* line = sys.lines().front();
  const double total = 250.0 * 420.0 + 6.0e4;  // N
  const auto fb = line->force_b(eq.q);
  std::printf("[lines-attach] anchor b vertical %.3f N of %.3f N\n", -fb.z(), 0.5 * total);
  EXPECT_NEAR(-fb.z(), 0.5 * total, 1e-6 * total);
  // the clump pulls the middle node down to a kink: well below the sag of the line alone
  const double z_mid = line->node_position(eq.q, 10).z();
  EXPECT_LT(z_mid, -100.0 - 40.0);
}

// Root of 2 T k cot(k L / 2) - M omega^2 = 0 below the string's first free mode.
double string_mass_omega(double tension, double span, double m_line, double m_point) {
  auto f = [&](double w) {
    const double k = w * std::sqrt(m_line / tension);
    return 2.0 * tension * k / std::tan(0.5 * k * span) - m_point * w * w;
  };
  double lo = 1e-6, hi = 0.999 * std::numbers::pi * std::sqrt(tension / m_line) / (0.5 * span) / 2;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Period (s) of the mass on the string with `elements` equal elements.
double string_mass_period(int elements) {
  const auto c = fs::testing::case_from_yaml(R"(floatsweep: 1
name: string-mass
environment: {water_depth: 500}
line_types:
  - {name: string, diameter: 0.05, mass_per_length: 1.0, weight_in_water: 0.001, ea: 1.0e8}
lines:
  - name: l1
    end_a: {anchor: [0, 0, -100]}
    end_b:
      prescribed:
        point: [100, 0, -100]
        time_series: )" + std::string(FLOATSWEEP_SOURCE_DIR) +
                                             R"(/tests/engine/data/step_sideways.csv
    segments: [{type: string, length: 99.9, elements: )" +
                                             std::to_string(elements) + R"(}]
    attachments: [{node: )" + std::to_string(elements / 2) +
                                             R"(, mass: 1.0e4, weight_in_water: 0}]
    outputs: {shape: true}
analysis: {type: dynamic, duration: 62, time_step: 0.05, newton: {tolerance: 1.0e-10}}
)");
  const fs::testing::Simulation sim(c);
  EXPECT_FALSE(sim.run.failure.has_value()) << sim.run.failure->what();
  const std::vector<double> shape = sim.values("lines/l1/shape");
  const std::size_t nc = 3 * static_cast<std::size_t>(elements + 1);  // x, y, z per node
  if (shape.empty()) return 0.0;
  const std::size_t col = 3 * static_cast<std::size_t>(elements / 2) + 1;  // y of the mass
  const auto& t = sim.time_s();
  // oscillation about the moved equilibrium (y_b / 2 = 0.025 m at the middle): up-crossings
  std::vector<double> up;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double y0 = shape[(i - 1) * nc + col] - 0.025;
    const double y1 = shape[i * nc + col] - 0.025;
    if (t[i] > 2.0 && y0 < 0 && y1 >= 0)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * -y0 / (y1 - y0));
  }
  EXPECT_GE(up.size(), 4u);
  if (up.size() < 2) return 0.0;
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

TEST(LinesAttachments, MassOnATautStringConvergesToTheClosedFormFrequency) {
  const double span = 100.0, l0 = 99.9, ea = 1.0e8, m_line = 1.0, m_point = 1.0e4;
  const double tension = ea * (span / l0 - 1.0);  // the straight, stretched string
  const double expected = 2 * std::numbers::pi / string_mass_omega(tension, span, m_line, m_point);
  // The string kinks at the mass; the C1 Hermite element cannot kink at a node, so the error
  // is first order in the element length there (docs/line-model.md): it must halve with
  // the element length, and the Richardson extrapolation must meet the closed form.
  const double p20 = string_mass_period(20), p40 = string_mass_period(40),
               p80 = string_mass_period(80);
  const double e20 = std::abs(p20 / expected - 1), e40 = std::abs(p40 / expected - 1),
               e80 = std::abs(p80 / expected - 1);
  const double extrapolated = 2 * p80 - p40;
  std::printf(
      "[lines-attach] string-mass period %.4f / %.4f / %.4f s (20 / 40 / 80 elements), "
      "extrapolated %.4f s, closed form %.4f s; order %.2f, %.2f\n",
      p20, p40, p80, extrapolated, expected, std::log2(e20 / e40), std::log2(e40 / e80));
  EXPECT_LT(e40, 0.6 * e20);
  EXPECT_LT(e80, 0.6 * e40);
  EXPECT_NEAR(extrapolated, expected, 1e-3 * expected);
}

}  // namespace
