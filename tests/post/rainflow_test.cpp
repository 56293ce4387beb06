// Tests of post/rainflow: the worked example of ASTM E1049-85 (its figure 6 and cycle
// table), and long random records against a literal, independent transcription of the
// standard's steps written here.

#include "engine/post/rainflow.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <list>
#include <map>
#include <random>
#include <vector>

#include "engine/post/damage.hpp"

namespace floatsweep::engine::post {
namespace {

/// Cycles per range, half cycles as 0.5.
std::map<double, double> table(const std::vector<RainflowCycle>& cycles) {
  std::map<double, double> t;
  for (const auto& c : cycles) t[c.range] += c.count;
  return t;
}

// ASTM E1049-85 (2017), 5.4.4 and figure 6: the history A..I = -2, 1, -3, 5, -1, 3, -4, 4,
// -2 counts as: range 3, 0.5 cycle (A-B); 4, 1.5 (B-C half, E-F full); 6, 0.5 (H-I);
// 8, 1.0 (C-D and G-H halves); 9, 0.5 (D-G); no cycle of range 1, 2, 5, 7 or 10.
TEST(Rainflow, AstmE1049Example) {
  const std::vector<double> history = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  const std::map<double, double> expected = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(table(rainflow(history)), expected);
}

// The same history sampled finely (points on straight lines between the reversals, and a
// plateau) reduces to the same reversals and so the same table.
TEST(Rainflow, SampledHistoryReducesToItsReversals) {
  const std::vector<double> rev = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  std::vector<double> x;
  for (std::size_t i = 0; i + 1 < rev.size(); ++i) {
    for (int k = 0; k < 7; ++k) x.push_back(rev[i] + (rev[i + 1] - rev[i]) * k / 7.0);
    if (i == 3) x.push_back(rev[i + 1]);  // a plateau at the peak E... repeated sample
  }
  x.push_back(rev.back());
  EXPECT_EQ(reversals(x), rev);
  EXPECT_EQ(table(rainflow(x)), table(rainflow(rev)));
}

/// ASTM E1049-85 5.4.4 step by step, on a linked list with an explicit starting point S,
/// as the standard words it; the point is not speed but an independent reading.
std::vector<RainflowCycle> literal_astm(const std::vector<double>& history) {
  // reduce to peaks and valleys: keep a point when the slope changes sign around it
  std::vector<double> pv;
  for (double v : history) {
    if (!pv.empty() && v == pv.back()) continue;
    if (pv.size() >= 2 && (pv.back() - pv[pv.size() - 2]) * (v - pv.back()) > 0)
      pv.back() = v;
    else
      pv.push_back(v);
  }
  struct Point {
    double value;
    bool start;
  };
  std::list<Point> points;
  std::vector<RainflowCycle> out;
  std::size_t next = 0;
  bool first = true;
  while (true) {
    // (1) read the next peak or valley; out of data: (6)
    if (next == pv.size()) break;
    points.push_back({pv[next++], first});
    first = false;
    // (2) with three points or more, X and Y from the three most recent
    while (points.size() >= 3) {
      auto c = std::prev(points.end());
      auto b = std::prev(c);
      auto a = std::prev(b);
      const double x = std::abs(c->value - b->value);
      const double y = std::abs(b->value - a->value);
      if (x < y) break;  // (3a)
      if (a->start || b->start) {
        // (5) half cycle; discard Y's first point, S moves to its second
        out.push_back({y, 0.5 * (a->value + b->value), 0.5});
        points.erase(a);
        b->start = true;
      } else {
        // (4) a cycle; discard Y's peak and valley
        out.push_back({y, 0.5 * (a->value + b->value), 1.0});
        points.erase(a);
        points.erase(b);
      }
    }
  }
  // (6) every range not counted: half cycles
  for (auto it = points.begin(); std::next(it) != points.end(); ++it)
    out.push_back({std::abs(std::next(it)->value - it->value),
                   0.5 * (it->value + std::next(it)->value), 0.5});
  return out;
}

bool same_cycle(const RainflowCycle& a, const RainflowCycle& b) {
  return a.range == b.range && a.mean == b.mean && a.count == b.count;
}

TEST(Rainflow, LiteralAstmOnTheExample) {
  // the transcription itself reproduces the standard's table
  const std::map<double, double> expected = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(table(literal_astm({-2, 1, -3, 5, -1, 3, -4, 4, -2})), expected);
}

TEST(Rainflow, LongRandomRecordsAgreeWithTheLiteralStandard) {
  const FatigueCurve& chain = *find_curve(standard_curves(), "api-2sk-studless-chain");
  CurveReference ref;
  ref.breaking_strength_n = 50.0;
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<double> x(200000);
    // a random walk with a restoring pull and white noise: reversals of every size
    double v = 0.0;
    for (double& s : x) {
      v = 0.97 * v + n(rng);
      s = v + 0.3 * n(rng);
    }
    const auto fast = rainflow(x);
    const auto slow = literal_astm(x);
    ASSERT_EQ(fast.size(), slow.size()) << "seed " << seed;
    EXPECT_TRUE(std::equal(fast.begin(), fast.end(), slow.begin(), same_cycle)) << "seed " << seed;
    // damage: sum of n / N with the curve's formula, cycle by cycle
    double damage = 0.0;
    for (const auto& c : slow) damage += c.count / cycles_to_failure(chain, c.range / 50.0);
    EXPECT_NEAR(miner_damage(fast, chain, ref), damage, 1e-12 * damage);
  }
}

TEST(Rainflow, HistogramHoldsEveryCycle) {
  const auto cycles = rainflow(std::vector<double>{-2, 1, -3, 5, -1, 3, -4, 4, -2});
  const RangeHistogram h = range_histogram(cycles, 9);
  ASSERT_EQ(h.cycles.size(), 9u);
  EXPECT_DOUBLE_EQ(h.range_upper.back(), 9.0);
  // bins of width 1: (2,3] holds the 3, (3,4] the 4s, (5,6] the 6, (7,8] the 8s, (8,9] the 9
  const std::vector<double> expected = {0, 0, 0.5, 1.5, 0, 0.5, 0, 1.0, 0.5};
  for (std::size_t b = 0; b < 9; ++b) EXPECT_DOUBLE_EQ(h.cycles[b], expected[b]) << b;
}

}  // namespace
}  // namespace floatsweep::engine::post
