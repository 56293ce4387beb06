// scheduler/campaign/lhs and the lhs design: every stratum of every parameter hit exactly
// once, values inside their bounds, the same points on every run and platform, and for any
// order of the parameters in the file.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "scheduler/campaign/campaign_reader.hpp"
#include "scheduler/campaign/expand.hpp"
#include "scheduler/campaign/lhs.hpp"
#include "tests/scheduler/campaign_test_data.hpp"

namespace floatsweep::scheduler {
namespace {

TEST(Lhs, UnitIntervalAndUniformBelow) {
  EXPECT_EQ(unit_interval(0), 0.0);
  EXPECT_LT(unit_interval(~0ULL), 1.0);
  EXPECT_EQ(unit_interval(1ULL << 63), 0.5);
  std::mt19937_64 rng(1);
  std::vector<int> count(7, 0);
  for (int i = 0; i < 7000; ++i) {
    const auto k = uniform_below(rng, 7);
    ASSERT_LT(k, 7u);
    ++count[k];
  }
  for (int c : count) EXPECT_GT(c, 850);
  EXPECT_EQ(uniform_below(rng, 1), 0u);
}

// mt19937_64's sequence is fixed by the standard: its 10000th draw from the default seed.
TEST(Lhs, GeneratorIsTheStandardOne) {
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
}

TEST(Lhs, EachStratumOnceInEveryDimension) {
  for (std::size_t n : {1u, 2u, 7u, 64u, 1000u}) {
    const auto points = latin_hypercube(n, 4, 7);
    ASSERT_EQ(points.size(), n);
    for (std::size_t d = 0; d < 4; ++d) {
      std::set<std::size_t> strata;
      for (const auto& p : points) {
        ASSERT_GE(p[d], 0.0);
        ASSERT_LT(p[d], 1.0);
        strata.insert(static_cast<std::size_t>(std::floor(p[d] * static_cast<double>(n))));
      }
      EXPECT_EQ(strata.size(), n) << "n = " << n << ", dimension " << d;
    }
  }
}

TEST(Lhs, DeterministicPerSeedAndDimensionsIndependent) {
  const auto a = latin_hypercube(16, 3, 7);
  EXPECT_EQ(a, latin_hypercube(16, 3, 7));
  EXPECT_NE(a, latin_hypercube(16, 3, 8));
  // Dimensions are not permuted alike.
  std::vector<int> s0, s1;
  for (const auto& p : a) {
    s0.push_back(static_cast<int>(p[0] * 16));
    s1.push_back(static_cast<int>(p[1] * 16));
  }
  EXPECT_NE(s0, s1);
}

// Pins the documented draw order, so that a change to it (which would change every lhs
// campaign's cases) is deliberate.
TEST(Lhs, PinnedPoints) {
  const auto p = latin_hypercube(4, 2, 7);
  std::mt19937_64 rng(7);
  std::vector<std::size_t> strata = {0, 1, 2, 3};
  for (std::size_t i = 3; i >= 1; --i) std::swap(strata[i], strata[uniform_below(rng, i + 1)]);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_EQ(p[k][0], (static_cast<double>(strata[k]) + unit_interval(rng())) / 4.0);
  // And the values themselves, to the bit.
  EXPECT_EQ(p[0][0], 0x1.e4546c04d9ff8p-2);
  EXPECT_EQ(p[0][1], 0x1.c17881b052b6ap-2);
  EXPECT_EQ(p[3][0], 0x1.ea901cef46875p-1);
  EXPECT_EQ(p[3][1], 0x1.277dde75e55b6p-1);
}

TEST(LhsDesign, CampaignStrataHitOncePerParameter) {
  const auto spec = scheduler::read_campaign(testing::campaign_file("lhs.yaml"));
  const auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 16u);
  for (const auto& param : spec.parameters) {
    std::set<long> strata;
    for (const auto& c : cases) {
      double x = 0;
      for (const auto& [name, value] : c.numeric)
        if (name == param.name) x = value;
      ASSERT_GE(x, param.min);
      ASSERT_LT(x, param.max);
      strata.insert(static_cast<long>(std::floor((x - param.min) / (param.max - param.min) * 16)));
    }
    EXPECT_EQ(strata.size(), 16u) << param.name;
  }
}

TEST(LhsDesign, ValuesAreShortAndTheSameForAnyParameterOrder) {
  const auto a = expand(scheduler::read_campaign(testing::campaign_file("lhs.yaml")));
  const auto b = expand(scheduler::read_campaign(testing::campaign_file("lhs-reordered.yaml")));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].parameters, b[i].parameters);
    for (const auto& [name, text] : a[i].parameters) EXPECT_LE(text.size(), 12u) << text;
  }
}

}  // namespace
}  // namespace floatsweep::scheduler
