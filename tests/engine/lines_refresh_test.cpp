// The per-line refresh of a reused Newton matrix (StepperOptions::refresh_per_line): on the
// OC3 mooring system driven in surge, where the touchdown of the line in the plane of motion
// moves while the two side lines barely change, refreshing only the slow lines must
//   - converge to the same steps (fairlead tensions within what the Newton tolerance allows,
//     both against a whole-refresh run and against a run converged 1e4 times tighter), and
//   - factorise fewer line blocks than refreshing every line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"

namespace fs = floatsweep;

namespace {

// campaigns/bench/oc3-moorings.yaml, 10 elements per line, 300 s.
std::string oc3_case(const std::string& newton) {
  std::string text = R"(floatsweep: 1
name: oc3-refresh
environment: {water_depth: 320}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,
     ea: 384.243e6, cd_normal: 1.6, cd_tangential: 0.1, ca_normal: 1.0, ca_tangential: 0.0}
lines:
)";
  const char* ends[3][2] = {{"[-853.8700, 0.0000, -320]", "[-5.2000, 0.0000, -70]"},
                            {"[426.9350, 739.4731, -320]", "[2.6000, 4.5033, -70]"},
                            {"[426.9350, -739.4731, -320]", "[2.6000, -4.5033, -70]"}};
  for (int k = 0; k < 3; ++k) {
    text += "  - name: line" + std::to_string(k + 1) + "\n    end_a: {anchor: " + ends[k][0] +
            "}\n    end_b:\n      prescribed:\n        point: " + ends[k][1] +
            "\n        harmonic: {amplitude: [5.0, 0, 0], period: 100}\n"
            "    segments: [{type: chain, length: 902.2, elements: 10}]\n";
  }
  text += "analysis: {type: dynamic, duration: 300, time_step: 0.1, ramp: 100, newton: {" + newton +
          "}}\n";
  return text;
}

struct Outcome {
  std::vector<std::vector<double>> tensions;  // every line end, every step, N
  long line_factorisations = 0;
  long iterations = 0;
};

Outcome run(const std::string& newton) {
  const auto c = fs::testing::case_from_yaml(oc3_case(newton));
  auto sys = fs::engine::build::build_system(c);
  fs::engine::analysis::StaticOptions so;
  so.tolerance = 1e-11;
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q(), so);
  fs::engine::analysis::Recorder rec(sys);
  const auto td = fs::engine::analysis::run_time_domain(sys, c.analysis, eq.q, rec);
  EXPECT_FALSE(td.failure.has_value()) << td.failure->what();
  Outcome out;
  for (const auto& d : rec.datasets()) {
    if (d.path.rfind("lines/", 0) == 0) out.tensions.push_back(d.values);
  }
  out.line_factorisations = td.line_factorisations;
  out.iterations = td.newton_iterations;
  return out;
}

// Largest difference over every sample, relative to that series' range (the amplitude's
// yardstick: the tension amplitude is what the benchmark's accuracy is stated in).
double difference(const Outcome& a, const Outcome& b) {
  double worst = 0.0;
  EXPECT_EQ(a.tensions.size(), b.tensions.size());
  for (std::size_t d = 0; d < a.tensions.size(); ++d) {
    const auto& x = a.tensions[d];
    const auto& y = b.tensions[d];
    EXPECT_EQ(x.size(), y.size());
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    for (std::size_t i = 0; i < x.size(); ++i)
      worst = std::max(worst, std::abs(x[i] - y[i]) / (*hi - *lo));
  }
  return worst;
}

TEST(LinesRefresh, PerLineRefreshConvergesToTheSameStepsWithFewerFactorisations) {
  const Outcome per_line = run("refresh: per_line");
  const Outcome whole = run("refresh: whole");
  const Outcome tight = run("tolerance: 1.0e-10, refresh: whole");
  ASSERT_EQ(per_line.tensions.size(), 6u);
  const double d_whole = difference(per_line, whole);
  const double d_tight = difference(per_line, tight);
  const double d_whole_tight = difference(whole, tight);
  std::printf(
      "[lines-refresh] per line: %ld line factorisations, %ld iterations; whole: %ld, %ld. "
      "Largest tension difference / range: per line vs whole %.2e, per line vs tolerance "
      "1e-10 %.2e (whole vs 1e-10 %.2e)\n",
      per_line.line_factorisations, per_line.iterations, whole.line_factorisations,
      whole.iterations, d_whole, d_tight, d_whole_tight);
  // The default tolerance (1e-6) costs the whole refresh d_whole_tight; the per-line refresh
  // may err as much again, not more.
  EXPECT_LT(d_tight, 2.0 * d_whole_tight + 1e-6);
  EXPECT_LT(d_whole, 1e-4);
  // Touchdown moves in one line: fewer blocks factorised, by a clear margin.
  EXPECT_LT(per_line.line_factorisations, 0.8 * whole.line_factorisations);
}

}  // namespace
