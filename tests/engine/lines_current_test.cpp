// A line in a current, against closed forms: a taut vertical riser between two fixed points
// in a uniform current carries the Morison drag 1/2 rho d Cd U^2 per metre, all of it
// normal to the riser; its ends share it equally and its mid-span deflection is the
// string's w = q L^2 / (8 T), where T = EA (s / L0 - 1) and the deflected parabola is longer
// than the span, s = L + 8 w^2 / (3 L) (which adds 2 % to T here): solved together. The
// deflection angle (~0.01 rad) changes these by ~1e-4, as does the 1 N/m wet weight the
// catenary start needs, acting along the riser.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/simulation.hpp"

namespace fs = floatsweep;

namespace {

constexpr double kRho = 1025.0, kD = 0.2, kCd = 1.2, kU = 1.5;  // kg/m^3, m, -, m/s
constexpr double kEa = 1.0e9, kL0 = 89.9, kSpan = 90.0;         // N, m (unstretched), m

std::string riser(int elements, const std::string& analysis = "analysis: {type: static}\n") {
  return R"(floatsweep: 1
name: riser-in-current
environment:
  water_depth: 100
  current: {heading: 0, profile: [[0, 1.5], [100, 1.5]]}
line_types:
  - {name: riser, diameter: 0.2, mass_per_length: 100, weight_in_water: 1.0, ea: 1.0e9,
     cd_normal: 1.2, cd_tangential: 0.0, ca_normal: 1.0}
lines:
  - name: r1
    end_a: {anchor: [0, 0, -100]}
    end_b: {anchor: [0, 0, -10]}
    segments: [{type: riser, length: 89.9, elements: )" +
         std::to_string(elements) + "}]\n" + analysis;
}

TEST(LinesCurrent, TautRiserCarriesTheMorisonDragOfAUniformCurrent) {
  const auto sys = fs::engine::build::build_system(fs::testing::case_from_yaml(riser(20)));
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  const auto* line = sys.lines().front();
  const double q_drag = 0.5 * kRho * kD * kCd * kU * kU;  // N per m of unstretched length
  const double total = q_drag * kL0;
  const double q_span = q_drag * kL0 / kSpan;  // per m of span
  double tension = kEa * (kSpan / kL0 - 1.0), w_string = 0.0;
  for (int it = 0; it < 50; ++it) {
    w_string = q_span * kSpan * kSpan / (8.0 * tension);
    tension = kEa * ((kSpan + 8.0 * w_string * w_string / (3.0 * kSpan)) / kL0 - 1.0);
  }
  // the pull of the line on its upper anchor: half the drag, downstream
  const fs::core::Vec3 fb = line->force_b(eq.q);
  std::printf("[lines-current] end force %.2f N of %.2f N (half the drag), tension %.0f N\n",
              fb.x(), 0.5 * total, line->tension_b(eq.q));
  EXPECT_NEAR(fb.x(), 0.5 * total, 1e-3 * total);
  EXPECT_NEAR(fb.y(), 0.0, 1e-9 * total);
  EXPECT_NEAR(line->tension_b(eq.q), tension, 1e-3 * tension);
  // mid-span deflection of a string under q per metre of span
  const int mid = line->offset() + 8 * (line->elements() / 2);
  std::printf("[lines-current] mid-span deflection %.5f m, string %.5f m\n", eq.q(mid), w_string);
  EXPECT_NEAR(eq.q(mid), w_string, 2e-3 * w_string);
}

// A steady current in a dynamic run is the same drag as in statics: started from the static
// equilibrium at rest, the riser stays there (the line moves through nothing but the
// current, whose drag the equilibrium already balances). The Newton tolerance is set well
// below the bound checked, which the default of a line case (1e-6) would only just meet.
TEST(LinesCurrent, DynamicRunInASteadyCurrentStaysAtTheStaticEquilibrium) {
  const auto c = fs::testing::case_from_yaml(riser(
      20,
      "analysis: {type: dynamic, duration: 20, time_step: 0.1, newton: {tolerance: 1.0e-9}}\n"));
  const fs::testing::Simulation sim(c);
  ASSERT_FALSE(sim.run.failure.has_value()) << sim.run.failure->what();
  const double t0 = sim.sys.lines().front()->tension_b(sim.statics.q);
  const std::vector<double> tb = sim.values("lines/r1/tension_b");
  ASSERT_FALSE(tb.empty());
  double worst = 0.0;
  for (const double t : tb) worst = std::max(worst, std::abs(t - t0));
  std::printf(
      "[lines-current] dynamic run in the steady current: tension within %.3e N of %.0f N\n", worst,
      t0);
  EXPECT_LT(worst, 1e-6 * t0);
}

}  // namespace
