// The results do not depend on the number of threads (issue 12, item 7): the lines assemble,
// take their water kinematics and factor their blocks in parallel (build::System,
// solve::ArrowSolver), and each line's share of the bodies' rows and of the Schur complement
// is summed in line order. A coupled system with every kind of line-body coupling (chains
// with one end on a body, a hose between two bodies, a riser clamped to a body by a
// rotational spring) in an irregular sea, with a harmonic load, runs on 1 and on 2 threads:
// every recorded value, the Newton iteration and factorisation counts and the static
// equilibrium must agree to the bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "tests/engine/case_text.hpp"
#include "tests/engine/simulation.hpp"

namespace fs = floatsweep;

namespace {

// The OC3 spar's data-free twin (tests/engine/coupled_statics_test.cpp) on six chains of 14
// elements (106 elements in all: above build::kParallelLineElements) in three pairs 5 degrees
// apart, a riser from the floor clamped to the keel, and a 250 m hose to a buoy on springs 200 m
// away; JONSWAP sea, 40 components; 40 s at 0.1 s.
std::string coupled_case() {
  std::string t = R"(floatsweep: 1
name: threads
environment:
  water_depth: 320
  gravity: 9.80665
  waves: {spectrum: jonswap, hs: 6.0, tp: 10.0, gamma: 3.3, heading: 30, components: 40, seed: 2}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,
     ea: 384.243e6, cd_normal: 1.6, cd_tangential: 0.05, ca_normal: 1.0}
  - {name: hose, diameter: 0.5, mass_per_length: 200, weight_in_water: 300, ea: 5.0e8,
     cd_normal: 1.2, ca_normal: 1.0}
  - {name: riser, diameter: 0.3, mass_per_length: 150, weight_in_water: 400, ea: 2.0e9,
     ei: 2.0e7, cd_normal: 1.0, ca_normal: 1.0}
bodies:
  - name: spar
    mass: 8066048
    displaced_volume: 8029.21
    cog: [0, 0, -78.0]
    radii_of_gyration: [48, 48, 4.5]
    hydrostatics: [0, 0, 332941, -4.99918e9, -4.99918e9, 0]
    stiffness: [0, 0, 0, 0, 0, 9.834e7]
    damping: {linear: [1.0e5, 1.0e5, 1.3e5, 0, 0, 1.3e7]}
    loads: [{harmonic: {amplitude: [3.0e5, 1.0e5, 0, 0, 0, 2.0e6], period: 45}}]
  - name: buoy
    mass: 1.0e6
    radii_of_gyration: [5, 5, 5]
    position: [200, 0, 0, 0, 0, 0]
    stiffness: [2.0e4, 2.0e4, 1.0e6, 1.0e8, 1.0e8, 1.0e7]
    damping: {linear: [1.0e4, 1.0e4, 1.0e5, 1.0e6, 1.0e6, 1.0e6]}
lines:
)";
  const double pi = 3.14159265358979323846;
  const double deg[6] = {175.0, 185.0, 55.0, 65.0, 295.0, 305.0};
  for (int k = 0; k < 6; ++k) {
    const double a = deg[k] * pi / 180.0;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "  - name: chain%d\n    end_a: {anchor: [%.6f, %.6f, -320]}\n"
                  "    end_b: {body: spar, point: [%.6f, %.6f, -70]}\n"
                  "    segments: [{type: chain, length: 902.2, elements: 14}]\n",
                  k + 1, 853.87 * std::cos(a), 853.87 * std::sin(a), 5.2 * std::cos(a),
                  5.2 * std::sin(a));
    t += buf;
  }
  t += R"(  - name: riser
    end_a: {anchor: [0, -300, -320]}
    end_b: {body: spar, point: [0, -4, -100], rotational_stiffness: 1.0e7, direction: [0, 0, -1]}
    segments: [{type: riser, length: 380, elements: 12}]
  - name: hose
    end_a: {body: spar, point: [5, 0, -10]}
    end_b: {body: buoy, point: [-5, 0, -5]}
    segments: [{type: hose, length: 250, elements: 10}]
analysis: {type: dynamic, duration: 40, time_step: 0.1, ramp: 10, output_interval: 0.1}
)";
  return t;
}

std::unique_ptr<fs::testing::Simulation> run_on(int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  auto sim = std::make_unique<fs::testing::Simulation>(fs::testing::case_from_yaml(coupled_case()));
  omp_set_num_threads(before);
  return sim;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

TEST(Threads, OneAndTwoThreadsGiveTheSameBits) {
  const auto one = run_on(1);
  const auto two = run_on(2);
  ASSERT_FALSE(one->run.failure) << one->run.failure->what();
  ASSERT_FALSE(two->run.failure) << two->run.failure->what();
  ASSERT_EQ(one->run.steps, 400);
  EXPECT_EQ(one->sys.threads(), 1);
  ASSERT_EQ(two->sys.threads(), 2);  // the lines did assemble on two threads
  EXPECT_EQ(one->run.steps, two->run.steps);
  EXPECT_EQ(one->run.newton_iterations, two->run.newton_iterations);
  EXPECT_EQ(one->run.factorisations, two->run.factorisations);
  EXPECT_EQ(one->run.line_factorisations, two->run.line_factorisations);
  ASSERT_EQ(one->statics.q.size(), two->statics.q.size());
  EXPECT_EQ(0, std::memcmp(one->statics.q.data(), two->statics.q.data(),
                           static_cast<std::size_t>(one->statics.q.size()) * sizeof(double)));
  EXPECT_TRUE(same_bits(one->time_s(), two->time_s()));
  const auto& d1 = one->recorder.datasets();
  const auto& d2 = two->recorder.datasets();
  ASSERT_EQ(d1.size(), d2.size());
  int compared = 0;
  for (std::size_t i = 0; i < d1.size(); ++i) {
    ASSERT_EQ(d1[i].path, d2[i].path);
    EXPECT_TRUE(same_bits(d1[i].values, d2[i].values)) << d1[i].path;
    ++compared;
  }
  // the run is not trivial: the lines pull, the bodies move
  const std::vector<double> motion = one->values("bodies/spar/motion");  // nt x 6
  const std::vector<double> hose = one->values("lines/hose/tension_a");
  ASSERT_GE(motion.size(), 12u);
  ASSERT_FALSE(hose.empty());
  double moved = 0.0;  // surge, m
  for (std::size_t i = 0; i < motion.size(); i += 6)
    moved = std::max(moved, std::abs(motion[i] - motion[0]));
  EXPECT_GT(moved, 0.01);
  EXPECT_GT(hose.back(), 1e3);
  std::printf("[threads] %d datasets compared bit for bit over %ld steps (%ld Newton iterations)\n",
              compared, one->run.steps, one->run.newton_iterations);
}
