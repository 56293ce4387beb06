// The hints a failed statics gives about the lines (analysis::statics_hints), against the
// geometry written into the case: a line from an anchor at (0, 0, -100) to a body's point
// (300, 0, -10) has a horizontal span of 300 m and a height of 90 m, so a line of 390 m or
// more has no catenary touching the floor; a fairlead at z = +50 is above the water.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "engine/analysis/run_case.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"

namespace {

std::string hints_of(double length_m, double fairlead_z_m) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(floatsweep: 1
name: hints
environment: {water_depth: 100}
bodies:
  - {name: buoy, mass: 1.0e5, radii_of_gyration: [5, 5, 5],
     position: [300, 0, 0, 0, 0, 0], stiffness: [0, 0, 1.0e6, 1.0e7, 1.0e7, 0]}
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8}
lines:
  - name: ml1
    end_a: {anchor: [0, 0, -100]}
    end_b: {body: buoy, point: [0, 0, %g]}
    segments: [{type: chain, length: %g, elements: 10}]
analysis: {type: static}
)",
                fairlead_z_m, length_m);
  const auto c = floatsweep::testing::case_from_yaml(buf);
  const auto sys = floatsweep::engine::build::build_system(c);
  return floatsweep::engine::analysis::statics_hints(c, sys);
}

TEST(StaticsHints, ALineThatHangsGivesNone) {
  EXPECT_EQ(hints_of(350.0, -10.0), "");  // 350 < 300 + 90
}

TEST(StaticsHints, ALineLongerThanSpanPlusHeightIsNamed) {
  const std::string h = hints_of(400.0, -10.0);
  EXPECT_NE(h.find("line ml1: 400 m long"), std::string::npos) << h;
  EXPECT_NE(h.find("horizontal span 300 m plus its height 90 m"), std::string::npos) << h;
}

TEST(StaticsHints, AFairleadAboveTheWaterIsNamed) {
  const std::string h = hints_of(350.0, 50.0);
  EXPECT_NE(h.find("line ml1: end_b is 50 m above the water"), std::string::npos) << h;
}

}  // namespace
