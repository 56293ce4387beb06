// The memory estimate refuses a case that cannot fit before anything is allocated, at the
// key whose value makes the largest part (engine/build/memory_estimate.hpp). The parts add
// up from the case's own sizes: elements times the bytes of an element, components times
// (the bytes of a component plus those at each element), samples times channels times the
// bytes of a recorded value.

#include "engine/build/memory_estimate.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "engine/build/build_system.hpp"
#include "engine/core/errors.hpp"
#include "tests/engine/case_text.hpp"

namespace {

namespace fb = floatsweep::engine::build;
using floatsweep::core::InputError;

// A line of `elements` elements in a sea of `components` components, `duration` s long
// (every 0.1 s recorded); the keys' lines are noted beside them.
std::string line_case(long elements, long components, double duration) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(floatsweep: 1
name: sized
environment:
  water_depth: 320
  waves: {spectrum: jonswap, hs: 4, tp: 10, heading: 0,
          components: %ld}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7, weight_in_water: 698, ea: 3.84e8}
lines:
  - name: line1
    end_a: {anchor: [853.87, 0, -320]}
    end_b: {anchor: [5.2, 0, -70]}
    segments:
      - {type: chain, length: 902.2,
         elements: %ld}
analysis:
  type: dynamic
  duration: %g
  time_step: 0.1
)",
                components, elements, duration);
  return buf;
}

constexpr int kComponentsLine = 6, kElementsLine = 15, kDurationLine = 18;

TEST(MemoryEstimate, PartsAddUpFromTheCaseSizes) {
  const auto c = floatsweep::testing::case_from_yaml(line_case(1000, 50, 100.0));
  const auto m = fb::estimate_memory(c);
  EXPECT_DOUBLE_EQ(m.lines_bytes, 1000 * fb::kBytesPerLineElement);
  EXPECT_DOUBLE_EQ(m.waves_bytes,
                   50 * (fb::kBytesPerWaveComponent + 1000 * fb::kBytesPerWaveComponentElement));
  // 1001 samples of time, elevation, the line's two end tensions and the two values counted
  // for its utilisations or moments
  EXPECT_DOUBLE_EQ(m.results_bytes, 1001 * 6 * fb::kBytesPerRecordedValue);
  EXPECT_DOUBLE_EQ(m.results_file_bytes, 1001 * 6 * 8.0);
  EXPECT_DOUBLE_EQ(m.steps, 1000.0);
}

TEST(MemoryEstimate, RefusedAtTheKeyOfTheLargestPart) {
  struct Probe {
    long elements, components;
    double duration;
    int line;
    const char* key;
  };
  for (const Probe& p : {Probe{1'000'000'000, 10, 10.0, kElementsLine, "elements"},
                         Probe{10, 2'000'000'000, 10.0, kComponentsLine, "components"},
                         Probe{10, 10, 1e12, kDurationLine, "duration"}}) {
    const auto c =
        floatsweep::testing::case_from_yaml(line_case(p.elements, p.components, p.duration));
    try {
      fb::check_memory(c, 16.0e9);
      ADD_FAILURE() << p.key << ": not refused";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, p.line) << p.key;
      EXPECT_NE(e.where().key_path.find(p.key), std::string::npos) << e.where().key_path;
      EXPECT_NE(e.expected().find("fits in this machine"), std::string::npos) << e.expected();
    }
  }
}

TEST(MemoryEstimate, BuildSystemRefusesBeforeAllocating) {
  // two billion components would take 100s of GB; the refusal comes at once
  const auto c = floatsweep::testing::case_from_yaml(line_case(20, 2'000'000'000, 10.0));
  EXPECT_THROW(fb::build_system(c), InputError);
}

TEST(MemoryEstimate, AnOrdinaryCaseFits) {
  const auto c = floatsweep::testing::case_from_yaml(line_case(20, 100, 600.0));
  EXPECT_NO_THROW(fb::check_memory(c));
  EXPECT_GT(fb::usable_memory_bytes(), 0.0);
}

}  // namespace
