// WavePoints, the wave kinematics carried from step to step at moving points. Reference: the
// direct sum over the components, written out below (cosh/sinh depth factors, Wheeler
// stretching z' = h (z - eta) / (h + eta), zero in air and below the floor), at the same points
// and times. Tolerance: what WavePoints may leave out at each point (the components beyond
// components_needed(z'), each at its largest there; the last test checks that each is below
// kTolerance / N of the sea's scale), plus 1e-12 of the sea's sum a omega (velocity) and
// sum a omega^2 (acceleration) for round-off (the reference's own phase omega t rounds to
// 1e-13 rad at t = 150 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <tuple>
#include <vector>

#include "engine/environment/wave_components.hpp"
#include "engine/environment/wave_kinematics.hpp"
#include "engine/environment/wave_points.hpp"

namespace fe = floatsweep::engine::environment;
namespace fm = floatsweep::model;
using floatsweep::core::Vec3;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.80665;
constexpr double kRoundOff = 1e-12;

struct Direct {
  double eta = 0.0;
  Vec3 v = Vec3::Zero(), a = Vec3::Zero();
};

// The direct sum. Depth factors cosh k(z'+h) / sinh kh and sinh k(z'+h) / sinh kh as they are
// (finite for the depths used here, k h < 200), e^{k z'} in deep water.
Direct direct_sum(const std::vector<fe::WaveComponent>& comps, double heading_deg, double h,
                  const Vec3& p, double t) {
  const double beta = heading_deg * kPi / 180.0;
  const double s = p.x() * std::cos(beta) + p.y() * std::sin(beta);
  Direct out;
  for (const auto& c : comps)
    out.eta += c.amplitude_m * std::cos(c.omega_rad_s * t - c.wavenumber_rad_m * s + c.phase_rad);
  const bool deep = std::isinf(h);
  if (p.z() > out.eta || (!deep && (p.z() < -h || h + out.eta <= 0.0))) return out;
  const double zs = deep ? p.z() - out.eta : h * (p.z() - out.eta) / (h + out.eta);
  double u_h = 0.0, w = 0.0, a_h = 0.0, a_w = 0.0;
  for (const auto& c : comps) {
    const double k = c.wavenumber_rad_m, om = c.omega_rad_s;
    const double theta = om * t - k * s + c.phase_rad;
    const double ch = deep ? std::exp(k * zs) : std::cosh(k * (zs + h)) / std::sinh(k * h);
    const double sh = deep ? std::exp(k * zs) : std::sinh(k * (zs + h)) / std::sinh(k * h);
    u_h += c.amplitude_m * om * ch * std::cos(theta);
    w -= c.amplitude_m * om * sh * std::sin(theta);
    a_h -= c.amplitude_m * om * om * ch * std::sin(theta);
    a_w -= c.amplitude_m * om * om * sh * std::cos(theta);
  }
  out.v = Vec3(u_h * std::cos(beta), u_h * std::sin(beta), w);
  out.a = Vec3(a_h * std::cos(beta), a_h * std::sin(beta), a_w);
  return out;
}

std::vector<fe::WaveComponent> jonswap(double hs, double tp, int count, double depth,
                                       double omega_max = 2.0) {
  fm::Waves w;
  w.spectrum = fm::WaveSpectrum::jonswap;
  w.hs_m = hs;
  w.tp_s = tp;
  w.gamma = 3.3;
  w.omega_min_rad_s = 0.25;
  w.omega_max_rad_s = omega_max;
  w.components = count;
  w.seed = 1;
  return fe::discretise(w, depth, kG);
}

struct Scale {
  double v = 0.0, a = 0.0;  // sum a omega, sum a omega^2
};
Scale scale_of(const std::vector<fe::WaveComponent>& comps) {
  Scale s;
  for (const auto& c : comps) {
    s.v += c.amplitude_m * c.omega_rad_s;
    s.a += c.amplitude_m * c.omega_rad_s * c.omega_rad_s;
  }
  return s;
}

struct Errors {
  double v = 0.0, a = 0.0;          // largest error beyond the allowance, relative to the scale
  double v_raw = 0.0, a_raw = 0.0;  // largest error, relative to the scale
  int wet = 0, dry = 0;
  int left_out = 0;  // evaluations where WavePoints may leave components out
};

// What WavePoints may leave out at a point at stretched height zs: the components (sorted by
// wavenumber) from components_needed(zs) on, each at its largest there, relative to the scale.
Scale allowance(const std::vector<fe::WaveComponent>& sorted, const fe::WavePoints& wp, double h,
                double zs, const Scale& sc) {
  Scale out;
  for (std::size_t j = static_cast<std::size_t>(wp.components_needed(zs)); j < sorted.size(); ++j) {
    const auto& c = sorted[j];
    const double k = c.wavenumber_rad_m;
    const double ch = std::isinf(h) ? std::exp(k * zs) : std::cosh(k * (zs + h)) / std::sinh(k * h);
    out.v += c.amplitude_m * c.omega_rad_s * ch / sc.v;
    out.a += c.amplitude_m * c.omega_rad_s * c.omega_rad_s * ch / sc.a;
  }
  return out;
}

// Runs `points(n)` at times t(n) for n < steps, comparing every evaluation: the errors beyond
// what may be left out at the point.
template <typename Points, typename Times>
Errors compare(std::vector<fe::WaveComponent> comps, double heading, double depth, int steps,
               Points points, Times times) {
  const fe::WaveField field(comps, heading, depth);
  fe::WavePoints wp(field);
  const Scale sc = scale_of(comps);
  std::sort(comps.begin(), comps.end(),
            [](const auto& a, const auto& b) { return a.wavenumber_rad_m < b.wavenumber_rad_m; });
  Errors e;
  std::vector<fe::Kinematics> out;
  for (int n = 0; n < steps; ++n) {
    const std::vector<Vec3> p = points(n);
    const double t = times(n);
    out.resize(p.size());
    wp.evaluate(p, t, out);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Direct d = direct_sum(comps, heading, depth, p[i], t);
      const bool dry = d.v.isZero(0.0) && d.a.isZero(0.0);
      (dry ? e.dry : e.wet) += 1;
      Scale allowed;
      if (!dry) {
        const double zs =
            std::isinf(depth) ? p[i].z() - d.eta : depth * (p[i].z() - d.eta) / (depth + d.eta);
        allowed = allowance(comps, wp, depth, zs, sc);
        if (wp.components_needed(zs) < static_cast<int>(comps.size())) ++e.left_out;
      }
      const double ev = (out[i].velocity - d.v).cwiseAbs().maxCoeff() / sc.v;
      const double ea = (out[i].acceleration - d.a).cwiseAbs().maxCoeff() / sc.a;
      e.v = std::max(e.v, ev - allowed.v);
      e.a = std::max(e.a, ea - allowed.a);
      e.v_raw = std::max(e.v_raw, ev);
      e.a_raw = std::max(e.a_raw, ea);
    }
  }
  return e;
}

// Points in groups of WavePoints::kLanes moving by about 0.1 mm, 5 mm, 2 cm, 12 cm and 1 m per
// evaluation (in x and z), so that each group's state is carried by another Taylor series (or
// computed afresh), from `x0` at heights z0 + 0.15 i.
std::vector<Vec3> moving_groups(int n, double x0, double z0) {
  std::vector<Vec3> p;
  const double steps[] = {1e-4, 5e-3, 2e-2, 0.12, 1.0};
  for (int g = 0; g < 5; ++g) {
    for (int l = 0; l < fe::WavePoints::kLanes; ++l) {
      const int i = g * fe::WavePoints::kLanes + l;
      const double d = steps[g] * n * (1.0 + 0.1 * l);
      p.emplace_back(x0 + 2.5 * i + d, 0.7 * l, z0 + 0.15 * i + 0.2 * std::sin(d));
    }
  }
  return p;
}

}  // namespace

// The benchmark's sea (H_s 6 m, T_p 10 s, 100 components) in 320 m of water, at the points of
// a mooring line from the sea floor (some below it, on the ground) to 3 m under the mean
// surface (in and out of the troughs), moving a few centimetres per step like a line and now
// and then by metres, over 1,500 steps of 0.1 s (beyond one period of exact recomputation).
TEST(WavePoints, MatchesTheDirectSumAtAMovingLine) {
  const auto comps = jonswap(6.0, 10.0, 100, 320.0);
  auto points = [](int n) {
    std::vector<Vec3> p;
    const double t = 0.1 * n;
    for (int i = 0; i < 45; ++i) {
      const double u = i / 44.0;
      double x = -800.0 + 795.0 * u + 5.0 * u * std::sin(2 * kPi * t / 100.0);
      const double y = 3.0 * u * std::cos(2 * kPi * t / 60.0);
      const double z = std::max(-320.2, -340.0 + 337.0 * u + 0.8 * std::sin(0.7 * t + 5 * u));
      if (n % 400 == 399 && i % 3 == 0) x += 2.0;  // a jump: computed afresh
      p.emplace_back(x, y, z);
    }
    return p;
  };
  auto times = [](int n) { return 0.1 * n + 0.05; };
  const Errors e = compare(comps, 0.0, 320.0, 1500, points, times);
  EXPECT_LT(e.v, kRoundOff);
  EXPECT_LT(e.a, kRoundOff);
  EXPECT_GT(e.dry, 1500);  // on the ground and in the air, as well as in the water
  EXPECT_GT(e.wet, 30000);
  EXPECT_GT(e.left_out, 20000);  // mostly where components are left out
  std::cout << "[ measured ] against the direct sum, of the sea's sum a omega (velocity) and "
               "sum a omega^2 (acceleration): "
            << e.v_raw << ", " << e.a_raw << "\n";
}

// Points moving by each kind of step, near the surface and at depth: in a sea of short waves
// over 25 m (where every component counts), in deep water at another heading, in a regular
// wave.
TEST(WavePoints, MatchesTheDirectSumForEveryKindOfStep) {
  auto times = [](int n) { return 0.1 * n + 0.05; };
  auto near_surface = [](int n) { return moving_groups(n, -40.0, -7.0); };
  const auto shallow = jonswap(2.0, 6.0, 40, 25.0, 1.6);
  const double inf = std::numeric_limits<double>::infinity();
  const auto deep = jonswap(4.0, 8.0, 60, inf);
  fm::Waves w;
  w.spectrum = fm::WaveSpectrum::regular;
  w.height_m = 3.0;
  w.period_s = 9.0;
  const auto regular = fe::discretise(w, 40.0, kG);
  int dry = 0, wet = 0, left_out = 0;
  for (const auto& [comps, heading, depth] :
       {std::tuple{shallow, 30.0, 25.0}, std::tuple{deep, -60.0, inf},
        std::tuple{regular, 90.0, 40.0}}) {
    // and from 80 % of the depth (120 m in deep water, where the short waves are left out)
    const double z_deep = std::isinf(depth) ? -120.0 : -0.8 * depth;
    auto deeper = [z_deep](int n) { return moving_groups(n, 100.0, z_deep); };
    for (int where = 0; where < 2; ++where) {
      const Errors e = where == 0 ? compare(comps, heading, depth, 300, near_surface, times)
                                  : compare(comps, heading, depth, 300, deeper, times);
      EXPECT_LT(e.v, kRoundOff) << depth << " " << where;
      EXPECT_LT(e.a, kRoundOff) << depth << " " << where;
      dry += e.dry;
      wet += e.wet;
      left_out += e.left_out;
    }
  }
  EXPECT_GT(dry, 0);
  EXPECT_GT(wet, 50000);
  EXPECT_GT(left_out, 5000);
}

// Steps of changing size, slightly uneven steps, a time evaluated twice, a time going back, and
// another number of points: the state carries what it can and computes the rest afresh.
TEST(WavePoints, AnySequenceOfTimesAndPoints) {
  const auto comps = jonswap(6.0, 10.0, 100, 320.0);
  auto points = [](int n) {
    std::vector<Vec3> p;
    const int count = n < 150 ? 12 : 17;
    for (int i = 0; i < count; ++i)
      p.emplace_back(-50.0 + 10.0 * i + 0.01 * n, 0.0, -2.0 - 6.0 * i);
    return p;
  };
  auto times = [](int n) {
    if (n < 50) return 0.1 * n;
    if (n < 100) return 5.0 + 0.05 * (n - 50);
    if (n == 100) return 7.45;  // the last time again
    if (n == 101) return 3.0;   // back
    if (n < 200) return 3.0 + 0.2 * (n - 101);
    // steps that differ from the last by 1e-10 s (carried) and by 1e-5 s (afresh)
    return 22.8 + 0.1 * (n - 200) + (n < 250 ? 1e-10 : 1e-5) * std::sin(n);
  };
  const Errors e = compare(comps, 15.0, 320.0, 300, points, times);
  EXPECT_LT(e.v, kRoundOff);
  EXPECT_LT(e.a, kRoundOff);
}

// The components left out at a height z' are those after components_needed(z') (sorted by
// wavenumber), and each of them is negligible there: a omega cosh k(z'+h) / sinh kh at most
// kTolerance / N of the sea's sum a omega, and a omega^2 cosh / sinh at most kTolerance / N of
// sum a omega^2 (so all together at most kTolerance). The last one kept is not negligible. At
// the surface nothing is left out, at the benchmark line's depths most of the sea is.
TEST(WavePoints, LeavesOutOnlyNegligibleComponents) {
  auto comps = jonswap(6.0, 10.0, 100, 320.0);
  const double h = 320.0;
  const fe::WavePoints wp(fe::WaveField(comps, 0.0, h));
  std::sort(comps.begin(), comps.end(),
            [](const auto& a, const auto& b) { return a.wavenumber_rad_m < b.wavenumber_rad_m; });
  const Scale sc = scale_of(comps);
  const double n = static_cast<double>(comps.size());
  auto negligible = [&](const fe::WaveComponent& c, double z) {
    const double ch = std::cosh(c.wavenumber_rad_m * (z + h)) / std::sinh(c.wavenumber_rad_m * h);
    return c.amplitude_m * c.omega_rad_s * ch <= fe::WavePoints::kTolerance * sc.v / n &&
           c.amplitude_m * c.omega_rad_s * c.omega_rad_s * ch <=
               fe::WavePoints::kTolerance * sc.a / n;
  };
  EXPECT_EQ(wp.components_needed(0.0), 100);
  int last = 100;
  for (double z = -2.0; z >= -h; z -= 2.0) {
    const int needed = wp.components_needed(z);
    EXPECT_LE(needed, last) << z;
    last = needed;
    for (int j = needed; j < 100; ++j)
      EXPECT_TRUE(negligible(comps[static_cast<std::size_t>(j)], z)) << z << " " << j;
    if (needed > 0) {
      EXPECT_FALSE(negligible(comps[static_cast<std::size_t>(needed - 1)], z)) << z;
    }
  }
  EXPECT_LT(wp.components_needed(-150.0), 70);
  EXPECT_LT(wp.components_needed(-320.0), 45);
}
