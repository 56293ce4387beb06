// Wave spectra. References: the variance Hs^2/16 by numerical quadrature (composite Simpson),
// the peak at omega_p by golden-section search, and the Pierson-Moskowitz closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "engine/environment/wave_spectrum.hpp"

namespace fe = floatsweep::engine::environment;

namespace {

constexpr double kPi = std::numbers::pi;

double simpson(const std::function<double(double)>& f, double a, double b, int intervals) {
  const double h = (b - a) / intervals;
  double s = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

// The spectral moment m0 over (0, infinity): below 0.05 omega_p S is below 1e-300, and the
// omega^-5 tail above 30 omega_p holds (5/4) 30^-4 = 1.5e-6 of the variance, added exactly.
double variance(double hs, double tp, double gamma) {
  const double wp = 2.0 * kPi / tp, top = 30.0 * wp;
  const double tail = (5.0 / 64.0) * hs * hs * std::pow(wp / top, 4);
  return simpson([&](double w) { return fe::jonswap(w, hs, tp, gamma); }, 0.05 * wp, top, 400000) +
         tail * (1.0 - 0.287 * std::log(gamma));
}

TEST(WaveSpectrum, JonswapVarianceIsHsSquaredOver16) {
  const double hs = 12.19, tp = 14.0;
  // The DNV normalisation A = 1 - 0.287 ln gamma is a fit: within 0.25 % for gamma <= 5...
  for (double gamma : {1.0, 2.0, 3.3, 5.0}) {
    SCOPED_TRACE(gamma);
    EXPECT_NEAR(variance(hs, tp, gamma) / (hs * hs / 16.0), 1.0, 0.01);
  }
  // ...but 1.75 % low at gamma = 7 (the standard's form, kept as written; see
  // docs/environment.md). Pin the value so a change to the formula is noticed.
  EXPECT_NEAR(variance(hs, tp, 7.0) / (hs * hs / 16.0), 1.0 - 0.01754, 0.0005);
}

TEST(WaveSpectrum, PeakIsAtOmegaP) {
  const double hs = 4.0, tp = 10.0, wp = 2.0 * kPi / tp;
  for (double gamma : {1.0, 3.3, 7.0}) {
    // Golden-section search for the maximum on [0.5, 2] omega_p.
    double a = 0.5 * wp, b = 2.0 * wp;
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 200 && b - a > 1e-12; ++i) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      if (fe::jonswap(c, hs, tp, gamma) > fe::jonswap(d, hs, tp, gamma))
        b = d;
      else
        a = c;
    }
    EXPECT_NEAR(0.5 * (a + b), wp, 1e-6 * wp) << "gamma " << gamma;
  }
}

TEST(WaveSpectrum, PiersonMoskowitzClosedFormAndPeakEnhancement) {
  const double hs = 4.0, tp = 10.0, wp = 2.0 * kPi / tp;
  const double w = 0.8;
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) *
                    std::exp(-1.25 * std::pow(w / wp, -4));
  EXPECT_NEAR(fe::pierson_moskowitz(w, hs, tp), pm, 1e-14 * pm);
  // At the peak the JONSWAP / PM ratio is A_gamma gamma exactly.
  const double g = 3.3;
  EXPECT_NEAR(fe::jonswap(wp, hs, tp, g) / fe::pierson_moskowitz(wp, hs, tp),
              (1.0 - 0.287 * std::log(g)) * g, 1e-13);
  EXPECT_EQ(fe::jonswap(0.0, hs, tp, g), 0.0);
  EXPECT_EQ(fe::jonswap(-1.0, hs, tp, g), 0.0);
  EXPECT_EQ(fe::jonswap(1e-3, hs, tp, g), 0.0);  // underflows cleanly, no NaN
}

}  // namespace
