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
#include <string>
#include <vector>

#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "engine/environment/current_profile.hpp"
#include "engine/environment/wave_kinematics.hpp"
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
  const auto sys = fs::engine::build::build_system(c);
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

// The y history (m, every 0.05 s) of the middle node of the string below, `attachment` the
// keys of its attachment there.
std::vector<double> string_mass_history(int elements, const std::string& attachment,
                                        std::vector<double>* time = nullptr) {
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
                                             ", " + attachment + R"(}]
    outputs: {shape: true}
analysis: {type: dynamic, duration: 62, time_step: 0.05, newton: {tolerance: 1.0e-10}}
)");
  const fs::testing::Simulation sim(c);
  EXPECT_FALSE(sim.run.failure.has_value()) << sim.run.failure->what();
  const std::vector<double> shape = sim.values("lines/l1/shape");
  const std::size_t nc = 3 * static_cast<std::size_t>(elements + 1);       // x, y, z per node
  const std::size_t col = 3 * static_cast<std::size_t>(elements / 2) + 1;  // y of the mass
  std::vector<double> y;
  for (std::size_t i = 0; i * nc < shape.size(); ++i) y.push_back(shape[i * nc + col]);
  if (time) *time = sim.time_s();
  return y;
}

// Period (s) of the mass on the string with `elements` equal elements.
double string_mass_period(int elements, const std::string& attachment = "mass: 1.0e4") {
  std::vector<double> t;
  const std::vector<double> y = string_mass_history(elements, attachment, &t);
  if (y.empty()) return 0.0;
  // oscillation about the moved equilibrium (y_b / 2 = 0.025 m at the middle): up-crossings
  std::vector<double> up;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double y0 = y[i - 1] - 0.025;
    const double y1 = y[i] - 0.025;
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

// Added mass is inertia in still water: m + m_a oscillates as a dry mass m + m_a does (to
// round-off), and the extrapolated period meets the closed form with M = m + m_a.
TEST(LinesAttachments, AddedMassActsAsInertiaInStillWater) {
  const double span = 100.0, l0 = 99.9, ea = 1.0e8, m_line = 1.0;
  const double tension = ea * (span / l0 - 1.0);
  const double expected = 2 * std::numbers::pi / string_mass_omega(tension, span, m_line, 2.0e4);
  const double wet40 = string_mass_period(40, "mass: 1.0e4, added_mass: 1.0e4");
  const double dry40 = string_mass_period(40, "mass: 2.0e4");
  const double wet80 = string_mass_period(80, "mass: 1.0e4, added_mass: 1.0e4");
  const double extrapolated = 2 * wet80 - wet40;
  std::printf(
      "[lines-attach] m 1e4 + m_a 1e4: period %.6f s (40 elements; dry 2e4 kg %.6f s), "
      "extrapolated %.4f s, closed form %.4f s\n",
      wet40, dry40, extrapolated, expected);
  EXPECT_NEAR(wet40, dry40, 1e-9 * dry40);
  EXPECT_NEAR(extrapolated, expected, 1e-3 * expected);
}

// Quadratic drag F = -k |v| v on an oscillator of mass M and frequency w takes (4/3) k w^2 A^3
// of energy per half cycle (the integral of |cos|^3), so to first order in the decrement the
// amplitude falls as 1/A_{n+1} - 1/A_n = (4/3) k / M from one extreme to the next, with
// k = 1/2 rho Cd A_p (rho = 1025 kg/m^3, the default water) and M the mass plus the string's
// modal share mu L / 3 (the triangular mode).
TEST(LinesAttachments, DragDampsTheOscillationAsQuadraticDamping) {
  const double mass = 1.0e4, cd = 1.0, area = 22.0, rho = 1025.0;
  std::vector<double> t;
  const std::vector<double> y = string_mass_history(
      40, "mass: 1.0e4, cd: " + std::to_string(cd) + ", area: " + std::to_string(area), &t);
  ASSERT_GT(y.size(), 10u);
  // extremes after the end's 2 s step, by a parabola through the three samples around each
  std::vector<double> amplitude;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const double a = y[i - 1] - 0.025, b = y[i] - 0.025, c = y[i + 1] - 0.025;
    if (t[i] < 4.0 || !((std::abs(b) >= std::abs(a)) && (std::abs(b) > std::abs(c)))) continue;
    if ((b - a) * (c - b) > 0) continue;  // not an extreme
    const double curvature = a - 2 * b + c;
    amplitude.push_back(std::abs(b - 0.125 * (c - a) * (c - a) / curvature));
  }
  ASSERT_GE(amplitude.size(), 6u);
  // least-squares slope of 1 / A over the extremes
  double sn = 0, sx = 0, sxx = 0, sxy = 0, sy = 0;
  for (std::size_t n = 0; n < amplitude.size(); ++n) {
    const double x = static_cast<double>(n), yy = 1.0 / amplitude[n];
    sn += 1;
    sx += x;
    sy += yy;
    sxx += x * x;
    sxy += x * yy;
  }
  const double slope = (sn * sxy - sx * sy) / (sn * sxx - sx * sx);
  const double k = 0.5 * rho * cd * area, modal = mass + 1.0 * 99.9 / 3.0;
  const double expected = 4.0 / 3.0 * k / modal;
  std::printf(
      "[lines-attach] drag Cd A %.0f m^2: %zu extremes, amplitude %.5f -> %.5f m; slope of "
      "1/A %.4f 1/m per half cycle, closed form %.4f\n",
      cd * area, amplitude.size(), amplitude.front(), amplitude.back(), slope, expected);
  EXPECT_NEAR(slope, expected, 0.03 * expected);
  // the decay is the drag's: without it the amplitude holds
  const std::vector<double> free = string_mass_history(40, "mass: 1.0e4");
  double hi = 0, lo = 1e9;
  for (std::size_t i = 0; i < free.size(); ++i) {
    if (t[i] < 4.0) continue;
    hi = std::max(hi, free[i] - 0.025);
    lo = std::min(lo, free[i] - 0.025);
  }
  EXPECT_NEAR(hi, -lo, 0.02 * hi);
  EXPECT_GT(hi, 1.3 * amplitude.back());
}

// In statics a uniform current's drag on the attachment, 1/2 rho Cd A U^2 along the current,
// is carried by the two anchors (the line itself has no drag coefficients here).
TEST(LinesAttachments, CurrentDragIsCarriedByTheAnchors) {
  const auto c = fs::testing::case_from_yaml(R"(floatsweep: 1
name: buoy-in-current
environment:
  water_depth: 500
  current: {heading: 90, profile: [[0, 1.5], [500, 1.5]]}
line_types:
  - {name: wire, diameter: 0.08, mass_per_length: 30, weight_in_water: 250, ea: 5.0e8}
lines:
  - name: l1
    end_a: {anchor: [-200, 0, -100]}
    end_b: {anchor: [200, 0, -100]}
    segments: [{type: wire, length: 402, elements: 20}]
    attachments: [{node: 7, mass: 3000, weight_in_water: 2.0e4, cd: 1.2, area: 4.0}]
analysis: {type: static}
)");
  const auto sys = fs::engine::build::build_system(c);
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  const auto* line = sys.lines().front();
  const fs::core::Vec3 total = line->force_a(eq.q) + line->force_b(eq.q);
  const double drag = 0.5 * 1025.0 * 1.2 * 4.0 * 1.5 * 1.5;
  const fs::core::Vec3 along =
      fs::engine::environment::CurrentProfile(c.environment.current).velocity(-100.0).normalized();
  const double weight = 250.0 * 402.0 + 2.0e4;
  std::printf(
      "[lines-attach] current drag on the attachment: anchors carry %.3f N along the current "
      "(closed form %.3f N), %.3f N across; %.3f N down (weight %.3f N)\n",
      total.dot(along), drag, (total - total.dot(along) * along).head<2>().norm(), -total.z(),
      weight);
  EXPECT_NEAR(total.dot(along), drag, 1e-6 * drag);
  EXPECT_NEAR((total - total.dot(along) * along).head<2>().norm(), 0.0, 1e-6 * drag);
  EXPECT_NEAR(-total.z(), weight, 1e-6 * weight);
}

// A neutrally buoyant attachment (weight in water 0: it displaces its own mass of water)
// moving with the water needs no force: the Froude-Krylov force rho V a_f and the added mass
// m_a (a_f - r_tt) give (m + m_a) a_f - m_a a_f = m a_f, its own inertia, whatever m_a; and
// there is no relative flow to drag it. In a regular wave, at the wave's velocity and
// acceleration at the node (from the wave field itself), the attachment adds nothing to
// the residual; held still, it is pushed by (m + m_a) a_f.
TEST(LinesAttachments, ANeutrallyBuoyantAttachmentFollowsTheWater) {
  auto text = [](const std::string& attachment) {
    return std::string(R"(floatsweep: 1
name: float-in-waves
environment:
  water_depth: 100
  waves: {spectrum: regular, height: 4.0, period: 8.0, heading: 30}
line_types:
  - {name: rope, diameter: 0.1, mass_per_length: 10, weight_in_water: 50, ea: 1.0e7,
     cd_normal: 1.0, ca_normal: 1.0}
lines:
  - name: l1
    end_a: {anchor: [-60, 0, -100]}
    end_b: {anchor: [60, 0, -10]}
    segments: [{type: rope, length: 160, elements: 8}]
)") + attachment +
           "analysis: {type: dynamic, duration: 10, time_step: 0.1}\n";
  };
  const auto with = fs::testing::case_from_yaml(
      text("    attachments: [{node: 6, mass: 2000, added_mass: 1500, cd: 1.0, area: 3.0}]\n"));
  const auto without = fs::testing::case_from_yaml(text(""));
  auto sys_with = fs::engine::build::build_system(with);
  auto sys_without = fs::engine::build::build_system(without);
  const fs::engine::environment::WaveField waves =
      fs::engine::environment::make_wave_field(with.environment);
  const fs::core::VecX q = sys_with.initial_q();
  const int n = sys_with.size();
  const fs::core::VecX zero = fs::core::VecX::Zero(n);
  const double t_n = 3.3, h = 0.1, af = 0.5, t_f = t_n + (1 - af) * h;
  const auto* line = sys_with.lines().front();
  const fs::core::Vec3 p = line->node_position(q, 6);
  const auto kin = waves.kinematics(p.x(), p.y(), p.z(), t_f);
  ASSERT_GT(kin.acceleration.norm(), 0.05);  // the node is in moving water
  double moving = 0.0, held = 0.0;
  for (const bool follow : {true, false}) {
    fs::core::VecX v = zero, a = zero;
    const int row = line->offset() + 8 * 6;
    for (int i = 0; i < 3 && follow; ++i) {
      v(row + 2 * i) = kin.velocity(i);
      a(row + 2 * i) = kin.acceleration(i);
    }
    fs::core::VecX r[2];
    fs::engine::build::System* systems[2] = {&sys_with, &sys_without};
    for (int k = 0; k < 2; ++k) {
      // no ramp in this case: the waves act in full
      systems[k]->start({t_n, 0.0, 0.0, 1.0}, q, zero);
      systems[k]->begin_step({t_n, h, af, 1.0});
      fs::engine::system::Assembly out = systems[k]->make_assembly();
      out.reset(false);
      systems[k]->assemble({q, v, a, t_f, 1.0, false}, out);
      r[k] = out.residual;
    }
    const fs::core::VecX d = r[0] - r[1];
    const fs::core::Vec3 at_node(d(row), d(row + 2), d(row + 4));
    (follow ? moving : held) = at_node.norm();
    EXPECT_NEAR((d.norm() - at_node.norm()), 0.0, 1e-9 * d.norm() + 1e-12);  // nowhere else
    if (!follow) {
      // held still: -(m_a + rho V) a_f - drag of the flow u_f, rho V = m
      const fs::core::Vec3 expected = -(1500.0 + 2000.0) * kin.acceleration -
                                      0.5 * 1025.0 * 1.0 * 3.0 * kin.velocity.norm() * kin.velocity;
      EXPECT_LT((at_node - expected).norm(), 1e-9 * expected.norm());
    }
  }
  std::printf(
      "[lines-attach] neutrally buoyant attachment in a regular wave: residual %.2e N moving "
      "with the water, %.2f N held still\n",
      moving, held);
  EXPECT_LT(moving, 1e-9 * held);
}

}  // namespace
