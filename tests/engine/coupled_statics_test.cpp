// Static equilibrium of free-floating bodies on their FE lines with every DOF free (issue 12):
// the OC3 spar on its three chains, a box held by one chain, two bodies joined by an FE hose,
// swept over element counts, line lengths and loads. Each solution is checked against
// references the coupled solver does not share: MAP++'s fairlead tension (OC3); the line
// solved alone (lines/line_statics.hpp) to where the body's fairlead came to rest, its pull
// held by the body's own restoring; the elastic catenary (lines/catenary.hpp, Irvine's
// closed form) there; and the symmetries of the systems. Iteration counts are printed and bounded
// (a stalled Newton runs into the 200 of StaticOptions), and the rate near the solution is
// quadratic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "engine/lines/catenary.hpp"
#include "engine/lines/line_statics.hpp"
#include "io/hydro_library.hpp"
#include "tests/engine/case_text.hpp"

namespace fs = floatsweep;
namespace ln = fs::engine::lines;

namespace {

// OC3 Hywind (Jonkman 2010, NREL/TP-500-47535) and MAP++'s fairlead tension (g = 9.80665).
constexpr double kMapT = 911089;
// The OC3 chain (the same in every system here: a 0.09 m studless chain).
constexpr double kChainW = 698.094, kChainEa = 384.243e6;
const char* kChain =
    "line_types:\n"
    "  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,\n"
    "     ea: 384.243e6}\n";

struct Solved {
  fs::engine::build::System sys;
  fs::engine::analysis::StaticResult res;
};

Solved solve(const std::string& yaml, const std::string& dir = ".") {
  const auto c = fs::io::parse_case(yaml, "<test>", dir);
  Solved s{fs::engine::build::build_system(c, fs::io::load_hydro(c)), {}};
  s.res = fs::engine::analysis::solve_statics(s.sys, s.sys.initial_q());
  return s;
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// The elastic catenary on a rigid, frictionless floor between an anchor on it and a fairlead
// (global positions, m): the horizontal force on the fairlead, N.
double catenary_h(const ln::Vec3& anchor, const ln::Vec3& fairlead, double length_m, bool contact) {
  ln::CatenaryProblem p;
  p.name = "reference";
  p.horizontal_span_m = std::hypot(fairlead.x() - anchor.x(), fairlead.y() - anchor.y());
  p.vertical_span_m = fairlead.z() - anchor.z();
  p.segments = {{length_m, kChainW, kChainEa}};
  p.seabed_contact = contact;
  return ln::solve_catenary(p).h_n;
}

// Newton's rate near the solution: each full step squares the scaled residual, up to a
// constant c, while it is above the round-off floor (full steps from r_k <= 1e-2 to r_{k+1} >=
// 1e-9): r_{k+1} <= c r_k^2. Returns the largest c seen and the smallest r_k it was seen at.
// A method converging linearly at a rate rho has c = rho / r_k: c < 10 seen at r_k <= 1e-3
// would need rho < 0.01.
struct Rate {
  double c = 0.0;
  double deepest = 1.0;
};
Rate quadratic_rate(const fs::engine::analysis::StaticResult& res) {
  Rate r;
  for (std::size_t k = 0; k + 1 < res.history.size(); ++k) {
    const double a = res.history[k], b = res.history[k + 1];
    if (a > 1e-2 || b < 1e-9 || res.steps[k] != 1.0) continue;
    r.c = std::max(r.c, b / (a * a));
    r.deepest = std::min(r.deepest, a);
  }
  return r;
}

void expect_quadratic(const fs::engine::analysis::StaticResult& res) {
  const Rate r = quadratic_rate(res);
  EXPECT_LE(r.deepest, 1e-3);
  EXPECT_LT(r.c, 10.0);
}

// The OC3 spar, every DOF free, on its three chains of `elements` elements: the whole
// floating system (platform, tower, rotor-nacelle: 8,066,048 kg, cog 78.0 m below the SWL;
// campaigns/examples/oc3-spar-moored.yaml says where the numbers come from), buoyancy of the
// displaced 8,029.21 m^3, and the hydrostatics of the WAMIT set's .hst given as a matrix
// (C33 = 332,941 N/m; C44 = C55 = -4.99918e9 N m/rad, buoyancy only) with the delta lines' yaw
// spring 9.834e7 N m/rad: the data-free twin of the example.
std::string oc3_spar(int elements, double heading_deg = 0.0) {
  std::string t =
      "floatsweep: 1\nname: oc3-spar\nenvironment: {water_depth: 320, gravity: 9.80665}\n";
  t += kChain;
  t += "bodies:\n  - name: spar\n    mass: 8066048\n    displaced_volume: 8029.21\n"
       "    cog: [0, 0, -78.0]\n    radii_of_gyration: [48, 48, 4.5]\n"
       "    hydrostatics: [0, 0, 332941, -4.99918e9, -4.99918e9, 0]\n"
       "    stiffness: [0, 0, 0, 0, 0, 9.834e7]\nlines:\n";
  const double pi = 3.14159265358979323846;
  const double deg[3] = {180.0, 60.0, 300.0};
  for (int k = 0; k < 3; ++k) {
    const double a = (deg[k] + heading_deg) * pi / 180.0;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "  - name: line%d\n    end_a: {anchor: [%.9f, %.9f, -320]}\n"
                  "    end_b: {body: spar, point: [%.9f, %.9f, -70]}\n"
                  "    segments: [{type: chain, length: 902.2, elements: %d}]\n",
                  k + 1, 853.87 * std::cos(a), 853.87 * std::sin(a), 5.2 * std::cos(a),
                  5.2 * std::sin(a), elements);
    t += buf;
  }
  return t + "analysis: {type: static}\n";
}

void expect_oc3_spar(const Solved& s, const char* label) {
  const auto& lines = s.sys.lines();
  const double t1 = lines[0]->tension_b(s.res.q);
  std::printf(
      "[coupled statics] %s: fairlead tensions %.1f %.1f %.1f N (MAP++ %.0f), %d "
      "iterations, body x %.2e y %.2e yaw %.2e\n",
      label, t1, lines[1]->tension_b(s.res.q), lines[2]->tension_b(s.res.q), kMapT,
      s.res.iterations, s.res.q(0), s.res.q(1), s.res.q(5));
  EXPECT_LT(rel(t1, kMapT), 5e-3);
  // three lines 120 degrees apart: equal tensions, the spar stays on its axis, no yaw
  for (int k = 1; k < 3; ++k) EXPECT_LT(rel(lines[k]->tension_b(s.res.q), t1), 1e-6);
  // (the example's anchors are given to 0.1 mm: 1e-5 m of surge)
  EXPECT_LT(std::abs(s.res.q(0)) + std::abs(s.res.q(1)), 1e-4);
  EXPECT_LT(std::abs(s.res.q(5)), 1e-9);
  EXPECT_LE(s.res.iterations, 8);
  // within the tolerance of every row's yardstick, not only at the round-off floor: the yaw
  // row, where the three lines' moments are each round-off, is measured by their pull at
  // their arms
  EXPECT_LE(s.res.scaled_residual, 1e-10);
}

TEST(CoupledStatics, Oc3SparOnItsChainsEveryDofFree) {
  std::printf("[coupled statics] OC3 spar, every DOF free: elements / iterations / T (N)\n");
  for (const int n : {10, 15, 20, 30, 40}) {
    const Solved s = solve(oc3_spar(n));
    std::printf("  %2d  %2d  %.1f\n", n, s.res.iterations, s.sys.lines()[0]->tension_b(s.res.q));
    SCOPED_TRACE(n);
    expect_oc3_spar(s, "OC3 spar");
  }
}

// The convergence measure of a body's rows does not depend on how the case's axes are drawn:
// the spar's lines turned by 17 degrees about z give the same yardstick (Assembly::scale) in
// every body row at the equilibrium, and the yaw row's, where each line's moment is
// round-off, holds the lines' pull at their arms (|p| = 70.2 m).
TEST(CoupledStatics, BodyYardstickDoesNotDependOnTheAxes) {
  fs::core::VecX scale[2];
  double tension = 0.0;
  for (int k = 0; k < 2; ++k) {
    const Solved s = solve(oc3_spar(20, k == 0 ? 0.0 : 17.0));
    auto a = s.sys.make_assembly();
    a.reset(false);
    const fs::core::VecX zero = fs::core::VecX::Zero(s.sys.size());
    s.sys.assemble({s.res.q, zero, zero, 0.0, 0.0, true}, a);
    scale[k] = a.scale.head<6>();
    tension = s.sys.lines()[0]->tension_b(s.res.q);
  }
  std::printf("[coupled statics] body yardstick at 0 / 17 deg:");
  for (int i = 0; i < 6; ++i) std::printf(" %.4e/%.4e", scale[0](i), scale[1](i));
  std::printf("\n");
  for (int i = 0; i < 6; ++i) EXPECT_LT(rel(scale[1](i), scale[0](i)), 1e-6) << "row " << i;
  EXPECT_GT(scale[0](5), 3.0 * tension * std::hypot(5.2, 70.0));
}

// The shipped example (campaigns/examples/oc3-spar-moored.yaml) with the WAMIT set's .hst.
TEST(CoupledStatics, Oc3SparExampleWithItsWamitSet) {
  const std::string data = FLOATSWEEP_SHARED_DATA_DIR "/hydro/oc3_hywind_spar/spar";
  if (!std::filesystem::exists(data + ".hst")) GTEST_SKIP() << "shared data not found: " << data;
  std::ifstream in(FLOATSWEEP_SOURCE_DIR "/campaigns/examples/oc3-spar-moored.yaml");
  ASSERT_TRUE(in) << "campaigns/examples/oc3-spar-moored.yaml";
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "../../../shared/data/hydro/oc3_hywind_spar/spar";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), data);
  const Solved s = solve(yaml);
  expect_oc3_spar(s, "OC3 spar example (WAMIT .hst)");
}

// A 20 x 20 m box (5 m draft: 2,050 t, heave stiffness rho g A = 4.02e6 N/m, pitch and roll
// stiffness 8.4e7 N m/rad) in 100 m of water, held by one chain from an anchor 300 m off
// (fairlead at the box's edge, 5 m down), against a surge load F away from the anchor and weak
// horizontal springs k_h (N/m; 0: the chain alone holds it).
std::string box(int elements, double length_m, double load_n, double k_h) {
  char buf[1400];
  std::snprintf(buf, sizeof buf,
                "floatsweep: 1\nname: moored-box\nenvironment: {water_depth: 100}\n%s"
                "bodies:\n  - name: box\n    mass: 2.05e6\n    cog: [0, 0, -1]\n"
                "    radii_of_gyration: [8, 8, 8]\n"
                "    stiffness: [%g, %g, 4.02e6, 8.4e7, 8.4e7, 0]\n"
                "    loads: [{constant: [%g, 0, 0, 0, 0, 0]}]\n"
                "lines:\n  - name: chain\n    end_a: {anchor: [-300, 0, -100]}\n"
                "    end_b: {body: box, point: [-10, 0, -5]}\n"
                "    segments: [{type: chain, length: %g, elements: %d}]\n"
                "analysis: {type: static}\n",
                kChain, k_h, k_h, load_n, length_m, elements);
  return buf;
}

// The chain alone between its anchor and where the box's fairlead came to rest, by the
// single-line solver (lines/line_statics.hpp: its own Newton and scaling, the same element):
// the force on the fairlead, N.
ln::Vec3 single_line_pull(const ln::Vec3& anchor, const ln::Vec3& fairlead, double length_m,
                          int elements) {
  fs::model::LineType t;
  t.name = "chain";
  t.diameter_m = 0.09;
  t.mass_per_length_kg_m = 77.7066;
  t.weight_in_water_n_m = kChainW;
  t.ea_n = kChainEa;
  ln::LineStaticsProblem p;
  p.name = "chain";
  p.segments = {{ln::rod_properties(t, 1025.0, 9.80665), length_m, elements}};
  p.end_a_m = anchor;
  p.end_b_m = fairlead;
  p.seabed.depth_m = 100;
  p.seabed.stiffness_pa_per_m = 3.0e6;
  p.seabed.damping_pa_s_per_m = 3.0e5;
  return ln::solve_line_statics(p).force_on_b_n;
}

// The box's equilibrium: the chain's pull in the coupled solution against the chain solved
// alone to where the fairlead came to rest, and the box's restoring and load holding that
// pull; at 40 elements the pull against the elastic catenary on a rigid floor. Returns the
// iterations.
int check_box(int elements, double length_m, double load_n, double k_h) {
  const Solved s = solve(box(elements, length_m, load_n, k_h));
  const auto* line = s.sys.lines().front();
  // the end nodes where the coupled solution put them, F / k off their points (the end
  // springs' 1e3 EA / L_e: 1e-4 m at 1 MN, 1e-4 of a taut chain's tension)
  const ln::Vec3 anchor = line->node_position(s.res.q, 0);
  const ln::Vec3 fairlead = line->node_position(s.res.q, elements);
  const double h_alone = -single_line_pull(anchor, fairlead, length_m, elements).x();
  const double h_fe = -line->force_b(s.res.q).x();     // the chain pulls the box towards -x
  const double restoring = load_n - k_h * s.res.q(0);  // what the chain must hold
  SCOPED_TRACE(::testing::Message() << elements << " elements, " << length_m << " m, F " << load_n
                                    << " N, k_h " << k_h << " N/m");
  EXPECT_LT(rel(h_fe, h_alone), 1e-6);
  EXPECT_LT(rel(restoring, h_alone), 1e-6);
  if (elements == 40) {
    const double h_cat = catenary_h(ln::Vec3(-300, 0, -100), fairlead, length_m, true);
    // the touchdown lies inside an element: its error is a fraction of that element's weight
    EXPECT_LT(std::abs(h_fe - h_cat), 0.05 * kChainW * length_m / elements);
  }
  // a line in the x-z plane: no sway, roll or yaw
  EXPECT_LT(std::abs(s.res.q(1)) + std::abs(s.res.q(3)) + std::abs(s.res.q(5)), 1e-9);
  return s.res.iterations;
}

TEST(CoupledStatics, MooredBoxOverElementsLengthsAndLoads) {
  const std::vector<int> elements = {10, 12, 15, 20, 25, 30, 35, 40};
  int worst = 0;
  std::printf("[coupled statics] moored box (k_h 2e4 N/m): Newton iterations\n  L (m)  F (N)  ");
  for (const int n : elements) std::printf(" %3d", n);
  std::printf("  (elements)\n");
  for (const double length : {310.0, 320.0, 335.0, 350.0, 365.0, 380.0}) {
    for (const double load : {0.0, 1e3, 1e5}) {
      std::printf("  %5.0f  %5.0e", length, load);
      for (const int n : elements) {
        const int it = check_box(n, length, load, 2e4);
        worst = std::max(worst, it);
        std::printf(" %3d", it);
      }
      std::printf("\n");
    }
  }
  EXPECT_LE(worst, 45);
}

// Large offsets: 1 MN on the springs (the box moves 38 m, the touchdown 150 m along the chain),
// and the chain alone against the load (the box drifts 35 m towards the anchor at 1 kN). Each
// node the touchdown passes costs Newton a few damped steps.
TEST(CoupledStatics, MooredBoxUnderLargeOffsets) {
  const std::vector<int> elements = {10, 15, 20, 25, 30, 40};
  int worst = 0;
  std::printf("[coupled statics] moored box, large offsets: Newton iterations\n");
  const std::pair<double, double> cases[] = {{1e6, 2e4}, {1e3, 0}, {1e4, 0}, {1e5, 0}, {1e6, 0}};
  for (const auto& [load, k_h] : cases) {
    std::printf("  F %5.0e k_h %5.0e:", load, k_h);
    for (const int n : elements) {
      const int it = check_box(n, 350.0, load, k_h);
      worst = std::max(worst, it);
      std::printf(" %3d", it);
    }
    std::printf("\n");
  }
  EXPECT_LE(worst, 110);
}

// Two bodies 200 m apart joined by a 0.5 m hose (an FE line with both ends on bodies), each
// body on springs in every DOF: the hose hangs between them and pulls them together.
std::string hose(int elements, double length_m) {
  char buf[1400];
  std::snprintf(buf, sizeof buf,
                "floatsweep: 1\nname: hose\nenvironment: {water_depth: 200}\n"
                "line_types:\n  - {name: hose, diameter: 0.5, mass_per_length: 200, "
                "weight_in_water: 300, ea: 5.0e8}\n"
                "bodies:\n"
                "  - {name: a, mass: 1.0e7, radii_of_gyration: [10, 30, 30],\n"
                "     stiffness: [1.0e5, 1.0e5, 1.0e7, 1.0e9, 1.0e9, 1.0e8]}\n"
                "  - {name: b, mass: 1.0e7, radii_of_gyration: [10, 30, 30],\n"
                "     position: [200, 0, 0, 0, 0, 0],\n"
                "     stiffness: [1.0e5, 1.0e5, 1.0e7, 1.0e9, 1.0e9, 1.0e8]}\n"
                "lines:\n  - name: hose\n    end_a: {body: a, point: [20, 0, -5]}\n"
                "    end_b: {body: b, point: [-20, 0, -5]}\n"
                "    segments: [{type: hose, length: %g, elements: %d}]\n"
                "analysis: {type: static}\n",
                length_m, elements);
  return buf;
}

TEST(CoupledStatics, HoseBetweenTwoBodiesOverElementsAndLengths) {
  int worst = 0;
  std::printf("[coupled statics] FE hose between two bodies: elements / iterations per length\n");
  for (const double length : {230.0, 250.0, 280.0}) {
    std::printf("  %3.0f m:", length);
    for (int n = 10; n <= 40; n += 2) {
      const Solved s = solve(hose(n, length));
      const auto* line = s.sys.lines().front();
      const double h_a = line->force_a(s.res.q).x(), h_b = -line->force_b(s.res.q).x();
      // the suspended hose's catenary between where its ends came to rest
      ln::CatenaryProblem p;
      p.name = "hose";
      const ln::Vec3 ra = line->node_position(s.res.q, 0), rb = line->node_position(s.res.q, n);
      p.horizontal_span_m = std::hypot(rb.x() - ra.x(), rb.y() - ra.y());
      p.vertical_span_m = rb.z() - ra.z();
      p.segments = {{length, 300.0, 5.0e8}};
      p.seabed_contact = false;
      const double h_cat = ln::solve_catenary(p).h_n;
      SCOPED_TRACE(::testing::Message() << n << " elements, " << length << " m");
      EXPECT_LT(rel(h_a, h_cat), 1e-4);
      EXPECT_LT(rel(h_b, h_cat), 1e-4);
      // each body's surge spring carries the hose's pull; the two are mirror images
      EXPECT_LT(rel(1.0e5 * s.res.q(0), h_cat), 1e-4);
      EXPECT_LT(rel(-1.0e5 * (s.res.q(6) - 200.0), h_cat), 1e-4);
      EXPECT_LT(std::abs(s.res.q(4) + s.res.q(10)), 1e-9);
      worst = std::max(worst, s.res.iterations);
      std::printf(" %d", s.res.iterations);
    }
    std::printf("\n");
  }
  EXPECT_LE(worst, 8);
}

// Newton's rate near the solution, on systems that need no data: the spar and the box, each
// started away from its equilibrium (the spar 30 m off and turned 10 degrees, the box 25 m
// off), so that the bodies' Newton takes several steps.
std::string started_at(std::string yaml, const std::string& position) {
  const std::string at = "    stiffness:";
  yaml.insert(yaml.find(at), "    position: " + position + "\n");
  return yaml;
}

TEST(CoupledStatics, ConvergesQuadraticallyNearTheSolution) {
  for (const auto& [label, yaml] :
       {std::pair<const char*, std::string>{"OC3 spar",
                                            started_at(oc3_spar(20), "[30, -10, 0, 0, 0, 10]")},
        {"moored box", started_at(box(20, 350, 1e5, 2e4), "[25, 0, 0, 0, 0, 0]")}}) {
    const Solved s = solve(yaml);
    const Rate r = quadratic_rate(s.res);
    std::printf("[coupled statics] %s: scaled residual per iteration", label);
    for (const double h : s.res.history) std::printf(" %.1e", h);
    std::printf("; r_{k+1} / r_k^2 <= %.1f down to r_k = %.1e\n", r.c, r.deepest);
    SCOPED_TRACE(label);
    expect_quadratic(s.res);
  }
}

}  // namespace
