// Wave spectra. References: the variance Hs^2/16 by numerical quadrature (composite Simpson on
// a logarithmic grid, split at the peak, with the omega^-5 tail added in closed form), the peak
// at omega_p by golden-section search, and the DNV and Pierson-Moskowitz closed forms written
// out here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "engine/environment/wave_spectrum.hpp"

namespace fe = floatsweep::engine::environment;
namespace fm = floatsweep::model;

namespace {

constexpr double kPi = std::numbers::pi;

// Composite Simpson in t = ln(omega) over [ln a, ln b]: the integrand is S(omega) omega.
double log_simpson(const std::function<double(double)>& s, double a, double b, int intervals) {
  const double ta = std::log(a), h = (std::log(b) - ta) / intervals;
  auto f = [&](double t) {
    const double w = std::exp(t);
    return s(w) * w;
  };
  double sum = f(ta) + f(std::log(b));
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(ta + i * h);
  return sum * h / 3.0;
}

// The spectral moment m0 over (0, infinity). Below 0.05 omega_p S is below 1e-300. The grid
// has a node at omega_p, where sigma switches (S'' jumps). Above 100 omega_p the peak term is
// exp(-(99/0.09)^2/2) = 0 and S = C omega^-5 exp(-(5/4)(omega_p/omega)^4), whose integral is
// S(top) top / 4 to a relative 2e-8 of a tail that is itself 1.25e-8 of the variance.
double variance(const fe::JonswapSpectrum& s) {
  const double wp = s.omega_p_rad_s(), top = 100.0 * wp;
  const auto f = [&](double w) { return s(w); };
  return log_simpson(f, 0.05 * wp, wp, 100000) + log_simpson(f, wp, top, 100000) +
         s(top) * top / 4.0;
}

// DNV-RP-C205 3.5.5 written out: A_gamma (5/16) Hs^2 wp^4 w^-5 exp(-(5/4)(w/wp)^-4) gamma^...
double dnv_formula(double w, double hs, double tp, double gamma) {
  const double wp = 2.0 * kPi / tp;
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) *
                    std::exp(-1.25 * std::pow(w / wp, -4));
  return (1.0 - 0.287 * std::log(gamma)) * pm *
         std::pow(gamma, std::exp(-std::pow(w - wp, 2) / (2.0 * sigma * sigma * wp * wp)));
}

TEST(WaveSpectrum, ExactJonswapVarianceIsHsSquaredOver16) {
  const double hs = 12.19, tp = 14.0, m0 = hs * hs / 16.0;
  for (double gamma : {1.0, 2.0, 3.3, 5.0, 7.0, 10.0}) {
    SCOPED_TRACE(gamma);
    const fe::JonswapSpectrum s(hs, tp, gamma, fm::WaveNormalisation::exact);
    const double v = variance(s);
    std::printf("exact JONSWAP gamma %4.1f: A = %.12f, m0 / (Hs^2/16) - 1 = %.2e\n", gamma,
                s.normalisation_factor(), v / m0 - 1.0);
    EXPECT_NEAR(v / m0, 1.0, 1e-8);
  }
  // The factor depends on gamma only, not on the sea state.
  EXPECT_EQ(fe::JonswapSpectrum(2.0, 7.0, 3.3, fm::WaveNormalisation::exact).normalisation_factor(),
            fe::jonswap_exact_normalisation(3.3));
  EXPECT_EQ(fe::jonswap_exact_normalisation(1.0), 1.0);
}

TEST(WaveSpectrum, DnvJonswapVarianceIsTheStandardsFit) {
  const double hs = 12.19, tp = 14.0, m0 = hs * hs / 16.0;
  // The DNV normalisation A = 1 - 0.287 ln gamma is a fit: within 0.25 % for gamma <= 5...
  for (double gamma : {1.0, 2.0, 3.3, 5.0}) {
    SCOPED_TRACE(gamma);
    EXPECT_NEAR(variance(fe::JonswapSpectrum(hs, tp, gamma, fm::WaveNormalisation::dnv)) / m0, 1.0,
                0.0025);
  }
  // ...but 1.75 % low at gamma = 7 and 6.9 % at 10 (the standard's form, kept as written for
  // `normalisation: dnv`; see docs/environment.md). Pinned so a change to the formula is noticed.
  const double v7 = variance(fe::JonswapSpectrum(hs, tp, 7.0, fm::WaveNormalisation::dnv)) / m0;
  const double v10 = variance(fe::JonswapSpectrum(hs, tp, 10.0, fm::WaveNormalisation::dnv)) / m0;
  std::printf("dnv JONSWAP: m0 / (Hs^2/16) - 1 = %.5f %% (gamma 7), %.4f %% (gamma 10)\n",
              100.0 * (v7 - 1.0), 100.0 * (v10 - 1.0));
  EXPECT_NEAR(v7, 1.0 - 0.017535, 0.00001);
  EXPECT_NEAR(v10, 1.0 - 0.06920, 0.00001);
}

TEST(WaveSpectrum, DnvValuesAreTheStandardsFormula) {
  const double hs = 4.0, tp = 10.0, wp = 2.0 * kPi / tp;
  for (double gamma : {1.0, 2.5, 3.3, 7.0}) {
    const fe::JonswapSpectrum s(hs, tp, gamma, fm::WaveNormalisation::dnv);
    EXPECT_EQ(s.normalisation_factor(), 1.0 - 0.287 * std::log(gamma));
    for (double x : {0.5, 0.8, 0.95, 1.0, 1.02, 1.1, 1.5, 3.0}) {
      const double w = x * wp, ref = dnv_formula(w, hs, tp, gamma);
      EXPECT_NEAR(s(w), ref, 1e-13 * ref) << "gamma " << gamma << " omega / omega_p " << x;
    }
  }
}

TEST(WaveSpectrum, ExactAndDnvDifferByAConstantFactor) {
  const double hs = 6.0, tp = 10.0, wp = 2.0 * kPi / tp;
  for (double gamma : {1.0, 2.0, 3.3, 7.0, 10.0}) {
    const fe::JonswapSpectrum exact(hs, tp, gamma, fm::WaveNormalisation::exact);
    const fe::JonswapSpectrum dnv(hs, tp, gamma, fm::WaveNormalisation::dnv);
    const double ratio = exact(wp) / dnv(wp);
    EXPECT_NEAR(ratio, exact.normalisation_factor() / dnv.normalisation_factor(), 1e-15);
    if (gamma == 1.0) {
      EXPECT_EQ(ratio, 1.0);
    }
    for (double x = 0.3; x < 5.0; x *= 1.01) {
      EXPECT_NEAR(exact(x * wp) / dnv(x * wp), ratio, 1e-12 * ratio)
          << "gamma " << gamma << " omega / omega_p " << x;
    }
  }
}

TEST(WaveSpectrum, PeakIsAtOmegaP) {
  const double hs = 4.0, tp = 10.0, wp = 2.0 * kPi / tp;
  for (double gamma : {1.0, 3.3, 7.0}) {
    const fe::JonswapSpectrum s(hs, tp, gamma, fm::WaveNormalisation::exact);
    // Golden-section search for the maximum on [0.5, 2] omega_p.
    double a = 0.5 * wp, b = 2.0 * wp;
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 200 && b - a > 1e-12; ++i) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      if (s(c) > s(d))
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
  for (auto n : {fm::WaveNormalisation::exact, fm::WaveNormalisation::dnv})
    EXPECT_EQ(fe::JonswapSpectrum(hs, tp, 1.0, n)(w), fe::pierson_moskowitz(w, hs, tp));
  // At the peak the JONSWAP / PM ratio is A gamma exactly.
  const double g = 3.3;
  const fe::JonswapSpectrum s(hs, tp, g, fm::WaveNormalisation::dnv);
  EXPECT_NEAR(s(wp) / fe::pierson_moskowitz(wp, hs, tp), (1.0 - 0.287 * std::log(g)) * g, 1e-13);
  EXPECT_EQ(s(0.0), 0.0);
  EXPECT_EQ(s(-1.0), 0.0);
  EXPECT_EQ(s(1e-3), 0.0);  // underflows cleanly, no NaN
}

}  // namespace
