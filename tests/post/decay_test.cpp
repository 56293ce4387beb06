// The decay analysis against closed forms: a linearly damped oscillator (its decrement is
// exactly p1 = 2 zeta omega_n per unit time, its period 2 pi / omega_d), and oscillators with
// quadratic damping integrated here by classical Runge-Kutta, whose p2 the decrement relation
// recovers to the accuracy of the equivalent linearisation (a few per cent at these
// decrements).
#include "engine/post/decay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace floatsweep::engine::post {
namespace {

constexpr double kPi = std::numbers::pi;

// x'' + p1 x' + p2 x' |x'| + w^2 x = 0 from (x0, 0), RK4 at dt / 20, sampled every dt.
std::vector<double> integrate(double p1, double p2, double w, double x0, double dt, double t_end) {
  auto f = [&](double x, double v) { return -p1 * v - p2 * v * std::abs(v) - w * w * x; };
  std::vector<double> out;
  double x = x0, v = 0.0;
  const int sub = 20;
  const double h = dt / sub;
  for (long i = 0; i * dt <= t_end; ++i) {
    out.push_back(x);
    for (int k = 0; k < sub; ++k) {
      const double k1x = v, k1v = f(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = f(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = f(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = f(x + h * k3x, v + h * k3v);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return out;
}

TEST(Decay, LinearDampingIsExact) {
  const double zeta = 0.05, wn = 2 * kPi / 20.0, wd = wn * std::sqrt(1 - zeta * zeta);
  const double dt = 0.05, offset = 3.0;  // about an equilibrium of 3 m
  std::vector<double> x;
  for (double t = 0; t < 200.0; t += dt)
    x.push_back(offset + std::exp(-zeta * wn * t) * std::cos(wd * t));
  const DecayAnalysis d = analyse_decay(x, dt, offset);
  ASSERT_GE(d.cycles.size(), 15u);
  EXPECT_NEAR(d.mean_period_s, 2 * kPi / wd, 1e-4 * 2 * kPi / wd);
  EXPECT_NEAR(d.p1_1_s, 2 * zeta * wn, 1e-3 * 2 * zeta * wn);
  EXPECT_NEAR(d.p2, 0.0, 1e-3 * 2 * zeta * wn / (16.0 / 3.0 / 20.0));  // p2 x ~ 1e-3 p1
  EXPECT_NEAR(d.damping_ratio, zeta, 1e-3 * zeta);
  for (const auto& c : d.cycles) EXPECT_NEAR(c.damping_ratio, zeta, 2e-3 * zeta);
  // the amplitudes follow the envelope e^{-zeta wn t} (a peak sits a little off it)
  for (const auto& c : d.cycles) EXPECT_NEAR(c.amplitude, std::exp(-zeta * wn * c.time_s), 0.01);
}

TEST(Decay, QuadraticDampingRecovered) {
  const double w = 2 * kPi / 25.0, p2 = 0.04, dt = 0.1;
  const auto x = integrate(0.0, p2, w, 8.0, dt, 600.0);
  const DecayAnalysis d = analyse_decay(x, dt, 0.0);
  ASSERT_GE(d.cycles.size(), 10u);
  EXPECT_NEAR(d.p2, p2, 0.03 * p2);
  // no linear damping: p1 is small against the quadratic term's equivalent at mid amplitude
  const double equivalent =
      (16.0 / 3.0) * d.cycles[d.cycles.size() / 2].amplitude / d.mean_period_s * p2;
  EXPECT_LT(std::abs(d.p1_1_s), 0.05 * equivalent);
  EXPECT_NEAR(d.mean_period_s, 25.0, 0.01 * 25.0);
}

TEST(Decay, LinearAndQuadraticTogether) {
  const double w = 2 * kPi / 30.0, p1 = 0.006, p2 = 0.02, dt = 0.1;
  const auto x = integrate(p1, p2, w, 10.0, dt, 900.0);
  const DecayAnalysis d = analyse_decay(x, dt, 0.0, 1e-3);
  ASSERT_GE(d.cycles.size(), 10u);
  EXPECT_NEAR(d.p1_1_s, p1, 0.08 * p1);
  EXPECT_NEAR(d.p2, p2, 0.05 * p2);
}

TEST(Decay, TooShortAndNoise) {
  const std::vector<double> flat(100, 1.0);
  const DecayAnalysis d = analyse_decay(flat, 0.1, 1.0);
  EXPECT_TRUE(d.cycles.empty());
  EXPECT_TRUE(std::isnan(d.mean_period_s));
  EXPECT_TRUE(std::isnan(d.p1_1_s));
  EXPECT_THROW(analyse_decay(flat, 0.0, 1.0), std::invalid_argument);
  // extrema below the noise level end the analysis
  std::vector<double> x;
  for (double t = 0; t < 200.0; t += 0.1) x.push_back(std::exp(-0.05 * t) * std::cos(t));
  const auto all = analyse_decay(x, 0.1, 0.0), some = analyse_decay(x, 0.1, 0.0, 0.01);
  EXPECT_LT(some.cycles.size(), all.cycles.size());
  for (const auto& c : some.cycles) EXPECT_GT(c.amplitude, 0.01);
}

}  // namespace
}  // namespace floatsweep::engine::post
