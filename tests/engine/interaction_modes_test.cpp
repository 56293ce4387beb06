// The three interaction methods of the dissertation on systems where they must agree.
// Reference: with no hydrodynamic coupling terms (no data set, or only diagonal blocks in
// use), `iteration` (bodies solved apart, coupling forces exchanged until they agree) must
// converge to the monolithic `combined` / `none` solution, step by step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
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

TEST(InteractionModes, IterationEqualsNoneOnTwoBodyData) {
  const std::string data = FLOATSWEEP_SHARED_DATA_DIR "/hydro/wecsim_rm3_two_body/rm3";
  if (!std::filesystem::exists(data + ".1")) GTEST_SKIP() << "shared data not found: " << data;
  auto rm3 = [&](const char* interaction) {
    return std::string(R"(floatsweep: 1
name: rm3
environment:
  water_depth: 1000
  water_density: 1000
  gravity: 9.81
  waves: {spectrum: regular, height: 1.0, period: 8.0, heading: 0}
hydro:
  - {name: rm3, wamit: )") +
           data + R"(, memory: 40}
bodies:
  - {name: float, hydro: {set: rm3, body: 1}, mass: 727010, radii_of_gyration: [5.4, 5.4, 7.1],
     position: [0, 0, -0.72, 0, 0, 0], hydrostatics: wamit,
     fixed_dofs: [surge, sway, roll, pitch, yaw]}
  - {name: spar, hydro: {set: rm3, body: 2}, mass: 878300, radii_of_gyration: [10.4, 10.4, 5.7],
     position: [0, 0, -21.29, 0, 0, 0], hydrostatics: wamit,
     fixed_dofs: [surge, sway, roll, pitch, yaw], damping: {linear: [0, 0, 3.0e5, 0, 0, 0]}}
connections:
  - {name: pto, kind: spring, a: {body: float, point: [0, 0, 0]}, b: {body: spar, point: [0, 0, 0]},
     stiffness: 5.0e5, unstretched_length: 20.57, tension_only: false, damping: 1.0e5}
analysis: {type: dynamic, duration: 60, time_step: 0.08, ramp: 20, interaction: )" +
           interaction + ", newton: {tolerance: 1.0e-11, reuse_tangent: false}}\n";
  };
  // Both keep only each body's own blocks; the spring-damper between them is the coupling
  // that `iteration` exchanges.
  EXPECT_LT(max_difference(run(rm3("none")), run(rm3("iteration"))), 1e-6);
}

}  // namespace
