// Tests of post/fatigue_curves and post/damage: the published curve constants at a point,
// Miner's sum of constant-amplitude loading against n / N, and the narrow-band spectral
// damage of a narrow-band Gaussian tension against the rainflow damage of its record.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/post/damage.hpp"
#include "engine/post/fatigue_curves.hpp"
#include "engine/post/rainflow.hpp"
#include "narrow_band.hpp"

namespace floatsweep::engine::post {
namespace {

const FatigueCurve& curve(const char* name) {
  const FatigueCurve* c = find_curve(standard_curves(), name);
  EXPECT_NE(c, nullptr) << name;
  return *c;
}

// N = K R^-M with API RP 2SK's (M, K) and DNV-OS-E301's (m, a_D), evaluated by hand.
TEST(FatigueCurves, PublishedConstantsAtAPoint) {
  EXPECT_NEAR(cycles_to_failure(curve("api-2sk-studlink-chain"), 0.1), 1000.0 / 1e-3, 1e-6);
  EXPECT_NEAR(cycles_to_failure(curve("api-2sk-studless-chain"), 0.1), 316.0 / 1e-3, 1e-6);
  // wire ropes: log10 K = 3.20 - 2.79 Lm (six strand), 3.25 - 3.43 Lm (spiral strand)
  EXPECT_NEAR(std::log10(cycles_to_failure(curve("api-2sk-six-strand-wire"), 0.1, 0.2)),
              3.20 - 2.79 * 0.2 + 4.09, 1e-12);
  EXPECT_NEAR(std::log10(cycles_to_failure(curve("api-2sk-spiral-strand-wire"), 0.1, 0.2)),
              3.25 - 3.43 * 0.2 + 5.05, 1e-12);
  EXPECT_NEAR(std::log10(cycles_to_failure(curve("api-2sk-polyester"), 0.1)),
              std::log10(25000.0) + 5.20, 1e-12);
  EXPECT_NEAR(cycles_to_failure(curve("dnv-os-e301-studless-chain"), 100.0), 6.0e10 / 1e6, 1e-3);
  EXPECT_NEAR(cycles_to_failure(curve("dnv-os-e301-studlink-chain"), 100.0), 1.2e11 / 1e6, 1e-3);
  for (const auto& c : standard_curves()) {
    EXPECT_FALSE(c.standard.empty()) << c.name;
    EXPECT_FALSE(c.edition.empty()) << c.name;
  }
}

// Constant amplitude: a triangle wave between T0 - A and T0 + A, n cycles, counts n cycles
// of range 2A, and Miner's sum is n / N(2A / RBS).
TEST(Miner, ConstantAmplitudeIsNOverN) {
  const double t0 = 2.0e6, amplitude = 4.0e5, rbs = 1.0e7;  // N
  const int n = 1000;
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    x.push_back(t0 - amplitude);
    x.push_back(t0 + amplitude);
  }
  x.push_back(t0 - amplitude);
  const auto cycles = rainflow(x);
  double counted = 0.0;
  for (const auto& c : cycles) {
    EXPECT_DOUBLE_EQ(c.range, 2.0 * amplitude);
    counted += c.count;
  }
  EXPECT_DOUBLE_EQ(counted, n);
  for (const char* name :
       {"api-2sk-studless-chain", "api-2sk-six-strand-wire", "api-2sk-polyester"}) {
    CurveReference ref;
    ref.breaking_strength_n = rbs;
    ref.mean_tension_n = t0;
    const FatigueCurve& c = curve(name);
    const double expected = n / cycles_to_failure(c, 2.0 * amplitude / rbs, t0 / rbs);
    EXPECT_NEAR(miner_damage(cycles, c, ref), expected, 1e-13 * expected) << name;
  }
  CurveReference area;
  area.area_m2 = chain_nominal_area_m2(0.1);
  const FatigueCurve& dnv = curve("dnv-os-e301-studless-chain");
  const double s_mpa = 2.0 * amplitude / area.area_m2 / 1e6;
  const double expected = n / cycles_to_failure(dnv, s_mpa);
  EXPECT_NEAR(miner_damage(cycles, dnv, area), expected, 1e-13 * expected);
  EXPECT_NEAR(life_years(expected, kSecondsPerYear), 1.0 / expected, 1e-12 / expected);
}

// Bendat's narrow-band damage is exact for an ideally narrow band; a band of +-3 % around
// w0 is close: the rainflow damage of a long record (about 150,000 cycles) agrees within 5 %.
TEST(Miner, NarrowBandSpectralDamageMatchesRainflow) {
  const double sigma = 3.0e5, w0 = 0.8, dt = 2.0 * 3.14159265358979 / w0 / 30.0;
  const auto r = test::narrow_band(sigma, w0, 0.03, dt, 4'500'000, 7);
  const double duration = dt * static_cast<double>(r.x.size() - 1);
  CurveReference ref;
  ref.breaking_strength_n = 1.0e7;
  for (const char* name : {"api-2sk-studless-chain", "api-2sk-polyester"}) {
    const FatigueCurve& c = curve(name);
    const double spectral = narrow_band_damage(r.m0, r.m2, duration, c, ref);
    const double counted = miner_damage(rainflow(r.x), c, ref);
    EXPECT_NEAR(counted / spectral, 1.0, 0.05) << name;
  }
}

TEST(Miner, CurveWithoutItsReferenceIsRefused) {
  const std::vector<RainflowCycle> one = {{1.0, 0.0, 1.0}};
  EXPECT_THROW(miner_damage(one, curve("api-2sk-studless-chain"), CurveReference{}),
               std::invalid_argument);
  EXPECT_THROW(miner_damage(one, curve("dnv-os-e301-studless-chain"), CurveReference{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace floatsweep::engine::post
