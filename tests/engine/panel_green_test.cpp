// The infinite-depth free-surface Green function (engine/panel/green_infinite) against
// evaluations independent of its method:
//   - the defining integral F(X, Y) = PV int_0^inf e^{tY} J0(tX) / (t - 1) dt (and F_X, with
//     t J1), done here by direct quadrature in its principal-value form
//       int_0^2 [e^{tY} J0(tX) - e^Y J0(X)] / (t - 1) dt + int_2^inf e^{tY} J0(tX) / (t - 1) dt
//     (the PV of 1/(t - 1) over [0, 2] is zero), to 1e-7 over a grid from the free surface's
//     neighbourhood to the far field;
//   - on the free surface (Y = 0): -pi/2 (H0 + Y0), the Struve function by its integral;
//   - the gradient against central differences; G(x, xi) = G(xi, x);
//   - the free-surface condition G_z = K G on z = 0 and the outgoing ring wave far away,
//     G_w -> -2 pi i K e^{Kv} H0^(2)(KR).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>

#include "engine/panel/green_infinite.hpp"

namespace fs = floatsweep;
namespace pn = fs::engine::panel;
using fs::core::Vec3;

namespace {

constexpr double kPi = std::numbers::pi;

// 5-point Gauss-Legendre on [-1, 1] (Abramowitz and Stegun 25.4.30), composite.
double integrate(const std::function<double(double)>& f, double a, double b, int panels) {
  static const double x[5] = {0.0, 0.5384693101056831, -0.5384693101056831, 0.9061798459386640,
                              -0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                              0.2369268850561891, 0.2369268850561891};
  const double h = (b - a) / panels;
  double s = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    for (int i = 0; i < 5; ++i) s += 0.5 * h * w[i] * f(mid + 0.5 * h * x[i]);
  }
  return s;
}

// The defining integral by direct quadrature: value F and X derivative -PV int t e^{tY} J1 / (t-1)
struct Direct {
  double f, f_x;
};
Direct direct(double big_x, double y) {
  auto j0 = [&](double t) { return std::cyl_bessel_j(0.0, t * big_x); };
  auto j1 = [&](double t) { return std::cyl_bessel_j(1.0, t * big_x); };
  const double e1 = std::exp(y), j01 = j0(1.0), j11 = j1(1.0);
  const double tail = 36.0 / -y;  // e^{tY} < 1e-15 beyond
  const int near_panels = 400;
  const int tail_panels = static_cast<int>((tail - 2.0) * std::max(1.0, big_x) * 4.0) + 50;
  Direct d{};
  d.f = integrate([&](double t) { return (std::exp(t * y) * j0(t) - e1 * j01) / (t - 1.0); }, 0.0,
                  2.0, near_panels) +
        integrate([&](double t) { return std::exp(t * y) * j0(t) / (t - 1.0); }, 2.0, tail,
                  tail_panels);
  d.f_x = -integrate([&](double t) { return (t * std::exp(t * y) * j1(t) - e1 * j11) / (t - 1.0); },
                     0.0, 2.0, near_panels) -
          integrate([&](double t) { return t * std::exp(t * y) * j1(t) / (t - 1.0); }, 2.0, tail,
                    tail_panels);
  return d;
}

TEST(PanelGreen, WaveIntegralMatchesDirectQuadrature) {
  struct P {
    double x, y;
  };
  std::vector<P> points;
  for (double y : {-0.3, -1.0, -3.0, -8.0, -20.0, -30.0})
    for (double x : {0.0, 1e-7, 1e-3, 0.05, 0.4, 1.0, 2.5, 6.0, 15.0, 23.0, 26.0, 40.0})
      points.push_back({x, y});
  // near the free surface (the tail of the quadrature is long there)
  for (double x : {1e-3, 0.5, 5.0, 30.0}) points.push_back({x, -0.05});
  double worst = 0.0;
  for (const P& p : points) {
    const Direct d = direct(p.x, p.y);
    const pn::WaveIntegral w = pn::wave_integral(p.x, p.y);
    // relative to the size of the function there (F ~ -1/r1 far away)
    const double scale = std::max(std::abs(d.f), 1.0 / std::hypot(p.x, p.y));
    const double scale_x = std::max(std::abs(d.f_x), 1.0 / (p.x * p.x + p.y * p.y));
    EXPECT_NEAR(w.f, d.f, 1e-7 * scale) << "X " << p.x << " Y " << p.y;
    EXPECT_NEAR(w.f_x, d.f_x, 1e-7 * scale_x) << "X " << p.x << " Y " << p.y;
    worst = std::max({worst, std::abs(w.f - d.f) / scale, std::abs(w.f_x - d.f_x) / scale_x});
  }
  std::printf("[green] %zu points: largest relative difference from direct quadrature %.2e\n",
              points.size(), worst);
}

TEST(PanelGreen, OnTheFreeSurfaceItIsNewmansStruveForm) {
  // H0(x) = 2/pi int_0^{pi/2} sin(x cos t) dt, H1(x) = 2x/pi int_0^{pi/2} sin(x cos t) sin^2 t dt
  for (double x : {0.01, 0.2, 1.0, 3.0, 7.5, 12.0, 22.0, 30.0, 60.0}) {
    const double h0 =
        2.0 / kPi * integrate([&](double t) { return std::sin(x * std::cos(t)); }, 0, kPi / 2, 400);
    const double h1 =
        2.0 * x / kPi *
        integrate([&](double t) { return std::sin(x * std::cos(t)) * std::sin(t) * std::sin(t); },
                  0, kPi / 2, 400);
    const double f = -kPi / 2 * (h0 + std::cyl_neumann(0.0, x));
    const double f_x = -1.0 + kPi / 2 * (h1 + std::cyl_neumann(1.0, x));
    const pn::WaveIntegral w = pn::wave_integral(x, 0.0);
    EXPECT_NEAR(w.f, f, 1e-8 * std::max(1.0, std::abs(f))) << x;
    EXPECT_NEAR(w.f_x, f_x, 1e-8 * std::max(1.0, std::abs(f_x))) << x;
  }
}

TEST(PanelGreen, GradientSymmetryFreeSurfaceConditionAndRingWave) {
  const double k = 0.2;  // 1/m
  const std::vector<std::pair<Vec3, Vec3>> pairs = {
      {{1.0, 2.0, -0.5}, {0.3, -1.0, -2.0}},   {{0.0, 0.0, -3.0}, {0.01, 0.0, -1.0}},
      {{40.0, 10.0, -1.0}, {0.0, 0.0, -0.2}},  {{150.0, -20.0, -4.0}, {1.0, 2.0, -3.0}},
      {{2.0, 0.0, -0.05}, {0.0, 0.0, -0.05}},  {{0.5, 0.5, -30.0}, {0.0, 0.0, -60.0}},
      {{-7.0, 3.0, -12.0}, {5.0, -4.0, -0.01}}};
  for (const auto& [x, xi] : pairs) {
    const pn::WaveGreen g = pn::free_surface_green(x, xi, k);
    const pn::WaveGreen g_swapped = pn::free_surface_green(xi, x, k);
    EXPECT_LT(std::abs(g.value - g_swapped.value), 1e-13 * std::abs(g.value));
    const double step = 1e-4;
    for (int c = 0; c < 3; ++c) {
      Vec3 xp = x, xm = x;
      xp(c) += step;
      xm(c) -= step;
      const std::complex<double> fd =
          (pn::free_surface_green(xp, xi, k).value - pn::free_surface_green(xm, xi, k).value) /
          (2 * step);
      EXPECT_LT(std::abs(fd - g.gradient(c)), 1e-6 * g.gradient.norm() + 1e-9)
          << x.transpose() << " | " << xi.transpose() << " component " << c;
    }
  }
  // G_z = K G on z = 0, the field point on the surface
  for (const Vec3& xi : {Vec3(0.0, 0.0, -1.0), Vec3(3.0, 4.0, -0.1), Vec3(-30.0, 2.0, -6.0),
                         Vec3(0.2, 0.0, -20.0)}) {
    const Vec3 x(1.0, -0.5, 0.0);
    const pn::WaveGreen g = pn::free_surface_green(x, xi, k);
    EXPECT_LT(std::abs(g.gradient.z() - k * g.value), 1e-8 * std::abs(k * g.value))
        << xi.transpose();
  }
  // far away the wave part is the outgoing ring wave -2 pi i K e^{Kv} H0^(2)(KR) and a
  // remainder -2/r1 + O(1/(K r1^2)) (the non-wave part of F, -1/r1 to first order)
  for (double kr : {30.0, 60.0, 120.0, 400.0}) {
    const double v = -0.5 / k;
    const Vec3 x(kr / k, 0.0, v / 2), xi(0.0, 0.0, v / 2);
    const std::complex<double> h2(std::cyl_bessel_j(0.0, kr), -std::cyl_neumann(0.0, kr));
    const std::complex<double> ring =
        -2.0 * kPi * std::complex<double>(0, 1) * k * std::exp(k * v) * h2;
    const double r1 = std::hypot(kr / k, v);
    const std::complex<double> gw = pn::wave_green(x, xi, k).value;
    EXPECT_LT(std::abs(gw - ring + 2.0 / r1), 2.0 / (k * r1 * r1)) << kr;
    EXPECT_GT(std::abs(ring), 5.0 * std::abs(gw - ring)) << kr;
  }
}

}  // namespace
