// A damped single-DOF oscillator under a harmonic load (a body free in surge only, with the
// case's extra stiffness and linear damping). References: the closed-form steady response
//   X = F / sqrt((k - m w^2)^2 + (c w)^2), lag phi = atan2(c w, k - m w^2),
// and the closed-form complete response from rest (steady part plus the free damped
// transient fitted to x(0) = 0, x'(0) = 0), for the integrator's convergence order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"

namespace {

constexpr double kM = 1.0e6;     // kg
constexpr double kK = 4.0e5;     // N/m: natural period 2 pi sqrt(m/k) = 9.93 s
constexpr double kC = 1.2e5;     // N s/m: 9.5 % of critical
constexpr double kF = 2.0e5;     // N
constexpr double kPeriod = 8.0;  // s

std::string sdof_case(double dt, double duration, double rho_inf, double ramp) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(floatsweep: 1
name: sdof
environment: {water_depth: 100}
bodies:
  - name: b
    mass: %g
    radii_of_gyration: [1, 1, 1]
    fixed_dofs: [sway, heave, roll, pitch, yaw]
    stiffness: [%g, 0, 0, 0, 0, 0]
    damping: {linear: [%g, 0, 0, 0, 0, 0]}
    loads: [{harmonic: {amplitude: [%g, 0, 0, 0, 0, 0], period: %g}}]
analysis: {type: dynamic, duration: %g, time_step: %g, ramp: %g,
           integrator: {rho_infinity: %g}, newton: {tolerance: 1.0e-12}}
)",
                kM, kK, kC, kF, kPeriod, duration, dt, ramp, rho_inf);
  return buf;
}

struct Series {
  std::vector<double> t, x;
};

Series simulate(double dt, double duration, double rho_inf, double ramp) {
  const auto c = floatsweep::testing::case_from_yaml(sdof_case(dt, duration, rho_inf, ramp));
  auto sys = floatsweep::engine::build::build_system(c);
  const auto eq = floatsweep::engine::analysis::solve_statics(sys, sys.initial_q());
  floatsweep::engine::analysis::Recorder rec(sys);
  const auto run = floatsweep::engine::analysis::run_time_domain(sys, c.analysis, eq.q, rec);
  EXPECT_FALSE(run.failure.has_value());
  Series s;
  s.t = rec.time_s();
  const auto ds = rec.datasets();
  for (std::size_t i = 0; i < rec.samples(); ++i) s.x.push_back(ds[0].values[6 * i]);
  return s;
}

// Exact response from rest to F cos(w t), applied from t = 0 without a ramp.
double exact_from_rest(double t) {
  const double w = 2.0 * std::numbers::pi / kPeriod;
  const double wn = std::sqrt(kK / kM), zeta = kC / (2.0 * std::sqrt(kK * kM));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double den = (kK - kM * w * w) * (kK - kM * w * w) + (kC * w) * (kC * w);
  const double a = kF * (kK - kM * w * w) / den, b = kF * kC * w / den;  // a cos + b sin
  // Transient e^{-zeta wn t}(A cos wd t + B sin wd t) with x(0) = 0, x'(0) = 0.
  const double big_a = -a;
  const double big_b = (-b * w + zeta * wn * big_a) / wd;
  return a * std::cos(w * t) + b * std::sin(w * t) +
         std::exp(-zeta * wn * t) * (big_a * std::cos(wd * t) + big_b * std::sin(wd * t));
}

TEST(SdofHarmonic, SteadyAmplitudeAndPhaseMatchClosedForm) {
  const double w = 2.0 * std::numbers::pi / kPeriod;
  const double amp = kF / std::hypot(kK - kM * w * w, kC * w);
  const double lag = std::atan2(kC * w, kK - kM * w * w);
  const Series s = simulate(0.05, 400.0, 1.0, 20.0);
  // Least-squares fit x = p cos(w t) + q sin(w t) over the last 20 periods (transient gone:
  // e^{-zeta wn 240 s} ~ 1e-10).
  double scc = 0, sss = 0, scs = 0, sxc = 0, sxs = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < 400.0 - 20 * kPeriod) continue;
    const double cw = std::cos(w * s.t[i]), sw = std::sin(w * s.t[i]);
    scc += cw * cw;
    sss += sw * sw;
    scs += cw * sw;
    sxc += s.x[i] * cw;
    sxs += s.x[i] * sw;
  }
  const double det = scc * sss - scs * scs;
  const double p = (sxc * sss - sxs * scs) / det, q = (sxs * scc - sxc * scs) / det;
  std::printf("steady amplitude %.6f m (closed form %.6f m), lag %.6f rad (%.6f rad)\n",
              std::hypot(p, q), amp, std::atan2(q, p), lag);
  EXPECT_NEAR(std::hypot(p, q) / amp, 1.0, 5e-3);
  EXPECT_NEAR(std::atan2(q, p), lag, 5e-3 * lag);
}

class SdofOrder : public ::testing::TestWithParam<double> {};

TEST_P(SdofOrder, HalvingTheStepQuartersTheError) {
  const double rho = GetParam();
  std::vector<double> errors;
  for (double dt : {0.2, 0.1, 0.05}) {
    const Series s = simulate(dt, 60.0, rho, 0.0);
    double e = 0.0;
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      e = std::max(e, std::abs(s.x[i] - exact_from_rest(s.t[i])));
    }
    errors.push_back(e);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    std::printf("rho_inf %.1f: max error %.3e m -> %.3e m, order %.3f\n", rho, errors[i - 1],
                errors[i], order);
    EXPECT_NEAR(order, 2.0, 0.15) << "rho_inf = " << rho << ", errors " << errors[i - 1] << " -> "
                                  << errors[i];
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, SdofOrder, ::testing::Values(1.0, 0.6, 0.0));

}  // namespace
