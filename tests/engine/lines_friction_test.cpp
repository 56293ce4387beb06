// Sea-floor friction against the force balance of a line sliding on the floor: a taut chain
// lying on the floor, both ends moved together along it at 0.5 m/s, no water drag: in steady
// sliding nothing accelerates, so the difference of the end tensions is the friction of the
// whole line, mu N v / sqrt(v^2 + v_e^2) (the regularised Coulomb law, v_e = 0.01 m/s), where
// N = w L - V_a - V_b is the weight the floor carries: the ends, held at the floor plane,
// carry the part within the soft floor's transition length sqrt(T / (k d)) ~ 0.8 m of them
// (V from the static state, the same at both ends by symmetry). 80 elements resolve that
// transition (with 20, 5 m long, the tension difference is 0.5 % high).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/lines/rod_element.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/simulation.hpp"

namespace fs = floatsweep;

namespace {

TEST(LinesFriction, SlidingLineCarriesMuTimesItsWeight) {
  const std::string csv = std::string(FLOATSWEEP_SOURCE_DIR) + "/tests/engine/data/slide_x.csv";
  const auto c = fs::testing::case_from_yaml(R"(floatsweep: 1
name: sliding-chain
environment:
  water_depth: 100
  seabed: {friction: 0.5}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,
     ea: 384.243e6}
lines:
  - name: l1
    end_a: {prescribed: {point: [0, 0, -100], time_series: )" +
                                             csv + R"(}}
    end_b: {prescribed: {point: [100, 0, -100], time_series: )" +
                                             csv + R"(}}
    segments: [{type: chain, length: 99.95, elements: 80}]
analysis: {type: dynamic, duration: 20, time_step: 0.05}
)");
  const fs::testing::Simulation sim(c);
  ASSERT_FALSE(sim.run.failure.has_value()) << sim.run.failure->what();
  const std::vector<double> ta = sim.values("lines/l1/tension_a");
  const std::vector<double> tb = sim.values("lines/l1/tension_b");
  const auto& t = sim.time_s();
  ASSERT_EQ(ta.size(), t.size());
  double sum = 0.0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 10.0) continue;  // after the start-up transient of the soft floor
    const double d = tb[i] - ta[i];
    sum += d;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    ++n;
  }
  const double v = 0.5, ve = fs::engine::lines::kFrictionSpeed_m_s;
  const double v_end =
      -sim.sys.lines().front()->force_b(sim.statics.q).z();  // the line pulls its end down
  const double normal = 698.094 * 99.95 - 2.0 * v_end;
  const double expected = 0.5 * normal * v / std::sqrt(v * v + ve * ve);
  const double mean = sum / n;
  std::printf(
      "[lines-friction] T_b - T_a %.1f N (%.1f .. %.1f) over 10-20 s, mu N %.1f N (end"
      " reactions %.1f N each of w L %.1f N)\n",
      mean, lo, hi, expected, v_end, 698.094 * 99.95);
  EXPECT_NEAR(mean, expected, 1e-3 * expected);
}

}  // namespace
