// The infinite-depth free-surface Green function (engine/panel/green_infinite) against
// evaluations independent of its method:
//   - the defining integral F(X, Y) = PV int_0^inf e^{tY} J0(tX) / (t - 1) dt (and F_X, with
//     t J1), done here by direct quadrature in its principal-value form
//       int_0^2 [e^{tY} J0(tX) - e^Y J0(X)] / (t - 1) dt + int_2^inf e^{tY} J0(tX) / (t - 1) dt
//     (the PV of 1/(t - 1) over [0, 2] is zero), to 1e-8 (the table 5e-6) over a grid from the free
//     surface's neighbourhood to the far field;
//   - on the free surface (Y = 0): -pi/2 (H0 + Y0), the Struve function by its integral;
//   - the table wave_integral reads against the direct evaluation at random points;
//   - the gradient against central differences; G(x, xi) = G(xi, x);
//   - the free-surface condition G_z = K G on z = 0 and the outgoing ring wave far away,
//     G_w -> -2 pi i K e^{Kv} H0^(2)(KR).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <random>

#include "engine/panel/free_surface_panel.hpp"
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
  const int tail_panels = static_cast<int>((tail - 2.0) * std::max(1.0, big_x) * 2.0) + 50;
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
  double worst_direct = 0.0, worst_table = 0.0;
  for (const P& p : points) {
    const Direct d = direct(p.x, p.y);
    // relative to the size of the function there (F ~ -1/r1 far away)
    const double scale = std::max(std::abs(d.f), 1.0 / std::hypot(p.x, p.y));
    const double scale_x = std::max(std::abs(d.f_x), 1.0 / (p.x * p.x + p.y * p.y));
    const pn::WaveIntegral w = pn::wave_integral_direct(p.x, p.y);
    EXPECT_NEAR(w.f, d.f, 1e-8 * scale) << "X " << p.x << " Y " << p.y;
    EXPECT_NEAR(w.f_x, d.f_x, 1e-8 * scale_x) << "X " << p.x << " Y " << p.y;
    worst_direct =
        std::max({worst_direct, std::abs(w.f - d.f) / scale, std::abs(w.f_x - d.f_x) / scale_x});
    const pn::WaveIntegral t = pn::wave_integral(p.x, p.y);  // from the table
    EXPECT_NEAR(t.f, d.f, 5e-6 * scale) << "X " << p.x << " Y " << p.y;
    EXPECT_NEAR(t.f_x, d.f_x, 5e-6 * scale_x) << "X " << p.x << " Y " << p.y;
    worst_table =
        std::max({worst_table, std::abs(t.f - d.f) / scale, std::abs(t.f_x - d.f_x) / scale_x});
  }
  std::printf(
      "[green] %zu points: largest relative difference from direct quadrature %.2e "
      "(direct evaluation), %.2e (table)\n",
      points.size(), worst_direct, worst_table);
}

// The table between its nodes, against the direct evaluation (checked above) at random points
// of the region it covers, near the free surface and the axis most.
TEST(PanelGreen, TableMatchesTheDirectEvaluationBetweenItsNodes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 30000; ++i) {
    double x = 0, y = 0;
    switch (i % 3) {
      case 0:
        x = 24.0 * unit(rng), y = -24.0 * unit(rng);
        break;
      case 1:
        x = std::pow(10.0, -3 + 3 * unit(rng)), y = -std::pow(10.0, -3 + 3 * unit(rng));
        break;
      default:
        x = 24.0 * unit(rng), y = -0.1 * unit(rng);
    }
    const double r1 = std::hypot(x, y);
    const pn::WaveIntegral t = pn::wave_integral(x, y), d = pn::wave_integral_direct(x, y);
    const double e = std::max(std::abs(t.f - d.f) / std::max(std::abs(d.f), 1.0 / r1),
                              std::abs(t.f_x - d.f_x) / std::max(std::abs(d.f_x), 1.0 / (r1 * r1)));
    worst = std::max(worst, e);
    ASSERT_LT(e, 5e-6) << "X " << x << " Y " << y;
  }
  std::printf("[green] table against the direct evaluation at 30,000 points: %.2e\n", worst);
  // the residue's Bessel functions too (tabulated with F): G_w's imaginary part is
  // -2 pi K e^{Kv} J0(KR), its horizontal derivative's 2 pi K^2 e^{Kv} J1(KR)
  const double k = 0.5;
  for (const double r : {0.3, 2.0, 9.0, 30.0, 47.0})
    for (const double v : {-0.05, -1.0, -6.0}) {
      const pn::WaveGreen g = pn::wave_green(Vec3(r, 0, v / 2), Vec3(0, 0, v / 2), k);
      const double e = std::exp(k * v);
      EXPECT_NEAR(g.value.imag(), -2 * kPi * k * e * std::cyl_bessel_j(0.0, k * r), 5e-6 * k) << r;
      EXPECT_NEAR(g.gradient.x().imag(), 2 * kPi * k * k * e * std::cyl_bessel_j(1.0, k * r),
                  5e-6 * k * k)
          << r;
    }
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
    const pn::WaveIntegral w = pn::wave_integral_direct(x, 0.0), t = pn::wave_integral(x, 0.0);
    EXPECT_NEAR(w.f, f, 1e-8 * std::max(1.0, std::abs(f))) << x;
    EXPECT_NEAR(w.f_x, f_x, 1e-8 * std::max(1.0, std::abs(f_x))) << x;
    EXPECT_NEAR(t.f, f, 5e-6 * std::max(1.0, std::abs(f))) << x;
    EXPECT_NEAR(t.f_x, f_x, 5e-6 * std::max(1.0, std::abs(f_x))) << x;
  }
}

TEST(PanelGreen, GradientSymmetryFreeSurfaceConditionAndRingWave) {
  // F_X and F_Y = F + 1/r1 against central differences of the direct evaluation
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0.3, -0.2}, {2.0, -0.01}, {5.0, -3.0}, {0.02, -1.5}, {12.0, -0.5}, {30.0, -2.0}}) {
    const double step = 1e-5;
    const pn::WaveIntegral w = pn::wave_integral_direct(x, y);
    const double f_x =
        (pn::wave_integral_direct(x + step, y).f - pn::wave_integral_direct(x - step, y).f) /
        (2 * step);
    const double f_y =
        (pn::wave_integral_direct(x, y + step).f - pn::wave_integral_direct(x, y - step).f) /
        (2 * step);
    EXPECT_NEAR(w.f_x, f_x, 1e-7 * std::max(1.0, std::abs(f_x))) << x << " " << y;
    EXPECT_NEAR(w.f + 1.0 / std::hypot(x, y), f_y, 1e-7 * std::max(1.0, std::abs(f_y)))
        << x << " " << y;
  }
  // the dimensional gradient (the chain rule, the image and the residue) against central
  // differences of G itself, which the table gives to 5e-6 (its derivative to about 1e-4)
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
    const double step = 1e-3;
    for (int c = 0; c < 3; ++c) {
      Vec3 xp = x, xm = x;
      xp(c) += step;
      xm(c) -= step;
      const std::complex<double> fd =
          (pn::free_surface_green(xp, xi, k).value - pn::free_surface_green(xm, xi, k).value) /
          (2 * step);
      EXPECT_LT(std::abs(fd - g.gradient(c)), 2e-4 * g.gradient.norm())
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

// The wave part integrated over a panel (free_surface_panel) against 64 x 64 sub-panels of
// 2 x 2 Gauss points: a waterline panel seen from its own centroid and from its neighbour's
// (x's image, where G_w has its logarithm, a panel height away), and a deep panel.
TEST(PanelGreen, WavePanelIntegralMatchesSubdividedQuadrature) {
  const double k = 0.8;  // 1/m: panels of 1 m are then K dS = 0.8
  const std::array<Vec3, 4> waterline = {Vec3(0, 0, 0), Vec3(0, 0, -1), Vec3(1, 0, -1),
                                         Vec3(1, 0, 0)};
  const std::array<Vec3, 4> deep = {Vec3(0, 0, -3), Vec3(0, 0, -4), Vec3(1, 0.2, -4),
                                    Vec3(1, 0.2, -3)};
  pn::Mesh mesh;
  for (const auto* c : {&waterline, &deep}) {
    const int base = static_cast<int>(mesh.vertices.size());
    for (const Vec3& v : *c) mesh.vertices.push_back(v);
    mesh.panels.push_back({base, base + 1, base + 2, base + 3});
  }
  for (int p = 0; p < 2; ++p) {
    const auto corners = mesh.corners(p);
    const pn::PanelGeometry geo = pn::panel_geometry(mesh, p);
    for (const Vec3& x : {Vec3(geo.centroid), Vec3(geo.centroid + Vec3(1.0, 0.0, 0.0)),
                          Vec3(0.5, 0.6, -0.1), Vec3(6.0, 2.0, -2.0)}) {
      const pn::WaveGreen panel = pn::wave_panel_integral(corners, geo, x, k);
      const pn::PanelMap map(corners);
      std::complex<double> value = 0.0;
      pn::Vec3c gradient = pn::Vec3c::Zero();
      const int m = 64;
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
          for (const double gu : pn::kGauss2)
            for (const double gv : pn::kGauss2) {
              const double u = (i + gu) / m, v = (j + gv) / m;
              const double ds = 0.25 * map.area_vector(u, v).norm() / (m * m);
              const pn::WaveGreen g = pn::wave_green(x, map.point(u, v), k);
              value += ds * g.value;
              gradient += ds * g.gradient;
            }
      EXPECT_LT(std::abs(panel.value - value), 1e-3 * std::abs(value)) << p << " " << x.transpose();
      EXPECT_LT((panel.gradient - gradient).norm(), 2e-3 * gradient.norm())
          << p << " " << x.transpose();
      std::printf("[green] panel %d at (%.1f %.1f %.1f): value %.2e, gradient %.2e relative\n", p,
                  x.x(), x.y(), x.z(), std::abs(panel.value - value) / std::abs(value),
                  (panel.gradient - gradient).norm() / gradient.norm());
    }
  }
}

}  // namespace
