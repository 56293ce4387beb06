// The three interaction methods of the dissertation on systems where they must agree.
// Reference: with no hydrodynamic coupling terms (no data set, or only diagonal blocks in
// use), `iteration` (bodies solved apart, coupling forces exchanged until they agree) must
// converge to the monolithic `combined` / `none` solution, step by step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
#include "engine/core/errors.hpp"
#include "io/hydro_library.hpp"
#include "tests/engine/case_text.hpp"

namespace fs = floatsweep;

namespace {

// Every recorded dataset (motions in m and rad, tensions in N), one vector each.
std::vector<std::vector<double>> run(const std::string& yaml, long* iterations = nullptr) {
  const auto c = fs::testing::case_from_yaml(yaml);
  auto sys = fs::engine::build::build_system(c, fs::io::load_hydro(c));
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  fs::engine::analysis::Recorder rec(sys);
  const auto start = c.analysis.type == fs::model::AnalysisType::decay
                         ? fs::engine::analysis::decay_start(c, eq.q)
                         : eq.q;
  const auto r = fs::engine::analysis::run_time_domain(sys, c.analysis, start, rec);
  EXPECT_FALSE(r.failure.has_value()) << (r.failure ? r.failure->what() : "");
  if (iterations) *iterations = r.newton_iterations;
  std::vector<std::vector<double>> out;
  for (const auto& d : rec.datasets()) out.push_back(d.values);
  return out;
}

// The largest difference of two runs, relative to the largest magnitude of its dataset.
double max_difference(const std::vector<std::vector<double>>& a,
                      const std::vector<std::vector<double>>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    double diff = 0.0, size = 0.0;
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      diff = std::max(diff, std::abs(a[k][i] - b[k][i]));
      size = std::max(size, std::abs(a[k][i]));
    }
    if (size > 0) d = std::max(d, diff / size);
  }
  return d;
}

std::string tandem(const char* interaction) {
  return std::string(R"(floatsweep: 1
name: tandem
environment: {water_depth: 1828.8}
bodies:
  - {name: fpso, mass: 2.543e8, radii_of_gyration: [14.77, 77.47, 79.30],
     fixed_dofs: [heave, roll, pitch], stiffness: [0, 0, 0, 0, 0, 5.0e9]}
  - {name: shuttle, mass: 1.2e8, radii_of_gyration: [12, 60, 62], position: [-390, 0, 0, 0, 0, 0],
     fixed_dofs: [heave, roll, pitch], stiffness: [0, 0, 0, 0, 0, 2.0e9]}
connections:
  - {name: m1, kind: spring, a: {body: fpso, point: [0, 0, 0]}, b: {anchor: [1000, 50, 0]},
     stiffness: 2.389e5, unstretched_length: 990, tension_only: false}
  - {name: m2, kind: spring, a: {body: shuttle, point: [0, 0, 0]}, b: {anchor: [-1390, -40, 0]},
     stiffness: 2.389e5, unstretched_length: 990, tension_only: false}
  - {name: hawser, kind: spring, a: {body: fpso, point: [-155, 2, 2]},
     b: {body: shuttle, point: [155, -1, 2]}, stiffness: 1868.0, unstretched_length: 30.0}
analysis: {type: decay, body: fpso, dof: surge, offset: 20, duration: 600, time_step: 0.5,
           interaction: )") +
         interaction + ", newton: {tolerance: 1.0e-11, reuse_tangent: false}}\n";
}

TEST(InteractionModes, IterationConvergesToTheMonolithicSolution) {
  long it_combined = 0, it_iteration = 0;
  const auto combined = run(tandem("combined"), &it_combined);
  const auto none = run(tandem("none"));
  const auto iteration = run(tandem("iteration"), &it_iteration);
  ASSERT_EQ(combined.size(), iteration.size());
  // Without hydrodynamic data all three are the same model; the partitioned solve only
  // converges to it, to the Newton tolerance (positions of hundreds of m, tensions of 1e5 N).
  EXPECT_EQ(max_difference(combined, none), 0.0);
  EXPECT_LT(max_difference(combined, iteration), 1e-8);
  // the hawser's coupling is exchanged through the residual: linear convergence, more
  // iterations than the monolithic Newton (the proof that the solve is partitioned)
  EXPECT_GT(it_iteration, it_combined + it_combined / 4);
}

const std::string kRm3 = FLOATSWEEP_SHARED_DATA_DIR "/hydro/wecsim_rm3_two_body/rm3";
const std::string kSphere = FLOATSWEEP_SHARED_DATA_DIR "/hydro/wecsim_hemisphere/sphere";

// The RM3 wave energy converter (two bodies of one WAMIT set, joined by a spring-damper) in a
// regular wave. `hydro` replaces the two bodies' hydro keys and `sets` adds data sets.
std::string rm3(const std::string& interaction,
                const std::string& float_hydro = "{set: rm3, body: 1}",
                const std::string& spar_hydro = "{set: rm3, body: 2}", const std::string& sets = "",
                const std::string& float_x = "0") {
  return R"(floatsweep: 1
name: rm3
environment:
  water_depth: 1000
  water_density: 1000
  gravity: 9.81
  waves: {spectrum: regular, height: 1.0, period: 8.0, heading: 0}
hydro:
  - {name: rm3, wamit: )" +
         kRm3 + R"(, memory: 40, body_positions: [[0, 0, 0], [0, 0, 0]]}
)" + sets +
         R"(bodies:
  - {name: float, hydro: )" +
         float_hydro + R"(, mass: 727010, radii_of_gyration: [5.4, 5.4, 7.1],
     position: [)" +
         float_x + R"(, 0, -0.72, 0, 0, 0], hydrostatics: wamit,
     fixed_dofs: [surge, sway, roll, pitch, yaw]}
  - {name: spar, hydro: )" +
         spar_hydro + R"(, mass: 878300, radii_of_gyration: [10.4, 10.4, 5.7],
     position: [0, 0, -21.29, 0, 0, 0], hydrostatics: wamit,
     fixed_dofs: [surge, sway, roll, pitch, yaw], damping: {linear: [0, 0, 3.0e5, 0, 0, 0]}}
connections:
  - {name: pto, kind: spring, a: {body: float, point: [0, 0, 0]}, b: {body: spar, point: [0, 0, 0]},
     stiffness: 5.0e5, unstretched_length: 20.57, tension_only: false, damping: 1.0e5}
analysis: {type: dynamic, duration: 60, time_step: 0.08, ramp: 20, interaction: )" +
         interaction + ", newton: {tolerance: 1.0e-11, reuse_tangent: false}}\n";
}

bool have_rm3() {
  return std::filesystem::exists(kRm3 + ".1") && std::filesystem::exists(kSphere + ".1");
}

// The located error a case gets when it is built (the data sets read).
std::string build_error(const std::string& yaml) {
  try {
    const auto c = fs::testing::case_from_yaml(yaml);
    fs::engine::build::build_system(c, fs::io::load_hydro(c));
  } catch (const fs::core::InputError& e) {
    return e.what();
  }
  return "";
}

// `none` (the dissertation's chapter IX): each body's coefficients computed with it alone in
// the water. Without them it is refused, naming the key; with them, the run is that of the
// bodies on their single-body sets, which the test gives as separate data sets of their own
// (two names for the WAMIT hemisphere, a stand-in single-body set: only its use matters here).
TEST(InteractionModes, NoneUsesEachBodysSingleBodyData) {
  if (!have_rm3()) GTEST_SKIP() << "shared data not found: " << kRm3 << ", " << kSphere;
  const std::string refused = build_error(rm3("none"));
  EXPECT_NE(refused.find("bodies[float].hydro.alone"), std::string::npos) << refused;
  EXPECT_NE(refused.find("single-body"), std::string::npos) << refused;
  const std::string alone_sets = "  - {name: float_alone, wamit: " + kSphere +
                                 "}\n  - {name: spar_alone, wamit: " + kSphere + "}\n";
  const auto none = run(rm3("none", "{set: rm3, body: 1, alone: float_alone}",
                            "{set: rm3, body: 2, alone: {set: spar_alone, body: 1}}", alone_sets));
  const auto direct = run(rm3("combined", "{set: float_alone}", "{set: spar_alone}", alone_sets));
  EXPECT_LT(max_difference(none, direct), 1e-10);
  // and the multi-body data give another motion: the comparison can fail
  EXPECT_GT(max_difference(none, run(rm3("combined"))), 1e-3);
  // a multi-body set named as the single-body one is refused
  const std::string wrong = build_error(rm3("none", "{set: rm3, body: 1, alone: rm3}"));
  EXPECT_NE(wrong.find("bodies[float].hydro.alone"), std::string::npos) << wrong;
}

// `iteration` keeps each body's self-coupling blocks of the multi-body data (the other body's
// presence is in them), `combined` the full 12 x 12 matrices: on RM3, whose bodies share an
// axis, they differ.
TEST(InteractionModes, IterationKeepsTheSelfCouplingBlocks) {
  if (!have_rm3()) GTEST_SKIP() << "shared data not found: " << kRm3;
  const auto iteration = run(rm3("iteration"));
  const auto combined = run(rm3("combined"));
  EXPECT_GT(max_difference(iteration, combined), 1e-4);
}

// A body of a multi-body set placed away from where the set says its coefficients were
// computed (hydro[rm3].body_positions) is refused, naming the body's position; `none`, on
// single-body data, may place it anywhere.
TEST(InteractionModes, MultiBodyDataRefuseAnotherLayout) {
  if (!have_rm3()) GTEST_SKIP() << "shared data not found: " << kRm3;
  const std::string moved =
      build_error(rm3("combined", "{set: rm3, body: 1}", "{set: rm3, body: 2}", "", "30"));
  EXPECT_NE(moved.find("bodies[float].position"), std::string::npos) << moved;
  EXPECT_NE(moved.find("body_positions"), std::string::npos) << moved;
  EXPECT_EQ(build_error(rm3("combined")), "");
  const std::string alone_sets = "  - {name: float_alone, wamit: " + kSphere +
                                 "}\n  - {name: spar_alone, wamit: " + kSphere + "}\n";
  EXPECT_EQ(build_error(rm3("none", "{set: rm3, body: 1, alone: float_alone}",
                            "{set: rm3, body: 2, alone: spar_alone}", alone_sets, "30")),
            "");
}

}  // namespace
