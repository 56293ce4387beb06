// scheduler/campaign/case_id: FNV-1a, canonical values, case ids and per-case seeds.

#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "scheduler/campaign/case_id.hpp"

namespace floatsweep::scheduler {
namespace {

TEST(CaseId, Fnv1aKnownValues) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(CaseId, CanonicalNumbers) {
  EXPECT_EQ(canonical_number(1868.0), "1868");
  EXPECT_EQ(canonical_number(-0.0), "0");
  EXPECT_EQ(canonical_number(0.1), "0.1");
  EXPECT_EQ(canonical_number(2.5e-7), "2.5e-07");
  EXPECT_EQ(canonical_number(-6e5), "-600000");
  EXPECT_EQ(canonical_number(1e20), "1e+20");
}

TEST(CaseId, CanonicalValues) {
  const YAML::Node v = YAML::Load(
      "[1868, 1868.0, 1.868e3, +1868, 0.10, \"5\", \"fpso\", fpso, "
      "[1, 2.50], {a: 1.0}, true]");
  EXPECT_EQ(canonical_value(v[0]), "1868");
  EXPECT_EQ(canonical_value(v[1]), "1868");
  EXPECT_EQ(canonical_value(v[2]), "1868");
  EXPECT_EQ(canonical_value(v[3]), "1868");
  EXPECT_EQ(canonical_value(v[4]), "0.1");
  EXPECT_EQ(canonical_value(v[5]), "\"5\"");  // text, not the number 5
  EXPECT_EQ(canonical_value(v[6]), "fpso");
  EXPECT_EQ(canonical_value(v[7]), "fpso");
  EXPECT_EQ(canonical_value(v[8]), "[1, 2.5]");
  EXPECT_EQ(canonical_value(v[9]), "{a: 1}");
  EXPECT_EQ(canonical_value(v[10]), "true");
  EXPECT_EQ(numeric_value(v[2]).value(), 1868.0);
  EXPECT_FALSE(numeric_value(v[5]).has_value());
  EXPECT_FALSE(numeric_value(v[8]).has_value());
}

TEST(CaseId, IdFormatAndDefinition) {
  const std::map<std::string, std::string> p = {{"heading", "150"}, {"seed", "1"}};
  const std::string id = case_id(p);
  EXPECT_TRUE(std::regex_match(id, std::regex("c-[0-9a-f]{12}"))) << id;
  char expected[16];
  std::snprintf(expected, sizeof expected, "%012llx",
                static_cast<unsigned long long>(fnv1a64("heading=150\nseed=1\n") >> 16));
  EXPECT_EQ(id, std::string("c-") + expected);
  EXPECT_EQ(case_id(p), id);
  EXPECT_NE(case_id({{"heading", "150"}, {"seed", "2"}}), id);
}

TEST(CaseId, SeedsAreStableDistinctAndFitA63BitSeed) {
  const auto s = case_seed("tandem-sweep", "c-0123456789ab");
  EXPECT_EQ(s, case_seed("tandem-sweep", "c-0123456789ab"));
  EXPECT_NE(s, case_seed("other", "c-0123456789ab"));
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const auto x = case_seed("tandem-sweep", "c-" + std::to_string(i));
    EXPECT_LT(x, 1ULL << 63);
    seen.insert(x);
  }
  EXPECT_EQ(seen.size(), 1000u);
}

}  // namespace
}  // namespace floatsweep::scheduler
