// Current drag on Morison strips (a spar's `current: {model: morison}`). References, all
// derived here by hand: the drag of a cylinder in a uniform flow, 1/2 rho Cd D L U^2, and its
// moment from the strip's mid-depth lever arm; the exact integrals of U(z)^2 and z U(z)^2 of a
// piecewise-linear profile; the submerged length of a surface-piercing strip; the
// relative-velocity rule (a body moving with the water feels nothing); the exact integral of
// |u| u for a flow that reverses along a pitching strip; the static offset F / K on a spring;
// and the tangents against central differences of the residual.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/analysis/statics.hpp"
#include "engine/bodies/kinematics.hpp"
#include "engine/build/build_system.hpp"
#include "engine/hydro/hull_loads.hpp"
#include "engine/hydro/morison_strips.hpp"
#include "tests/engine/case_text.hpp"

namespace fs = floatsweep;
namespace fh = floatsweep::engine::hydro;
namespace fm = floatsweep::model;
using fs::core::Vec3;
using fs::core::Vec6;
using fs::core::VecX;

namespace {

constexpr double kRho = 1025.0;  // kg/m^3, sea water (the model's default)
constexpr double kPi = std::numbers::pi;

fm::Body spar(const std::vector<fm::MorisonStrip>& strips, const Vec3& centre = Vec3::Zero()) {
  fm::Body b;
  b.name = "spar";
  b.mass_kg = 7.5e6;
  b.current.model = fm::HullLoadModel::morison;
  b.current.strips = strips;
  b.current.centre_m = centre;
  return b;
}

fm::Environment water(const std::vector<fm::CurrentPoint>& profile, double heading_deg = 0.0) {
  fm::Environment env;
  env.water_depth_m = 320.0;
  env.water_density_kg_m3 = kRho;
  env.current.heading_deg = heading_deg;
  env.current.profile = profile;
  return env;
}

// The contract's sheared profile (case-format.md): 1.0668 m/s to 60.96 m, then linear to
// 0.0914 m/s at 91.44 m and constant below.
const std::vector<fm::CurrentPoint> kSheared = {
    {0.0, 1.0668}, {60.96, 1.0668}, {91.44, 0.0914}, {1828.8, 0.0914}};

// The generalised load (N, N m) the hull-load component applies at (q, v): minus its residual.
Vec6 load(const fm::Body& b, const fm::Environment& env, const Vec6& q, const Vec6& v,
          bool statics = false) {
  const fh::HullLoadComponent comp("strips", 0, b, env);
  const VecX qq = q, vv = v, a = VecX::Zero(6);
  fs::engine::system::Assembly out(6);
  out.reset(false);
  comp.assemble({qq, vv, a, 10.0, 1.0, statics}, out);
  return -out.residual;
}

// Drag per unit length over speed squared, 1/2 rho Cd D (N s^2/m^3).
double drag_k(const fm::MorisonStrip& s) {
  return 0.5 * kRho * s.cd * s.diameter_m;
}

// Integrals over depth d0..d1 (m, positive down) of U(d)^2 and d U(d)^2 for a piecewise-linear
// profile, segment by segment from the antiderivatives of (alpha + beta d)^2 and
// d (alpha + beta d)^2; constant above the first and below the last point.
struct DepthIntegrals {
  double u2 = 0.0;    // m^3/s^2
  double d_u2 = 0.0;  // m^4/s^2
};
DepthIntegrals profile_integrals(const std::vector<fm::CurrentPoint>& p, double d0, double d1) {
  struct Piece {
    double lo, hi, alpha, beta;
  };
  std::vector<Piece> pieces = {{-1e9, p.front().depth_m, p.front().speed_m_s, 0.0}};
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double beta = (p[i + 1].speed_m_s - p[i].speed_m_s) / (p[i + 1].depth_m - p[i].depth_m);
    pieces.push_back({p[i].depth_m, p[i + 1].depth_m, p[i].speed_m_s - beta * p[i].depth_m, beta});
  }
  pieces.push_back({p.back().depth_m, 1e9, p.back().speed_m_s, 0.0});
  DepthIntegrals r;
  for (const auto& c : pieces) {
    const double lo = std::max(c.lo, d0), hi = std::min(c.hi, d1);
    if (!(hi > lo)) continue;
    const double a = c.alpha, b = c.beta;
    auto f_u2 = [&](double d) { return a * a * d + a * b * d * d + b * b * d * d * d / 3.0; };
    auto f_du2 = [&](double d) {
      return a * a * d * d / 2.0 + 2.0 * a * b * d * d * d / 3.0 + b * b * d * d * d * d / 4.0;
    };
    r.u2 += f_u2(hi) - f_u2(lo);
    r.d_u2 += f_du2(hi) - f_du2(lo);
  }
  return r;
}

TEST(HydroMorisonStrips, UniformCurrentOnASubmergedStrip) {
  const fm::MorisonStrip s{-4.0, -20.0, 6.5, 0.6};
  const double u = 1.2, length = 16.0, z_mid = -12.0;
  const double f = drag_k(s) * length * u * u;
  const Vec6 zero = Vec6::Zero();
  const Vec6 g = load(spar({s}), water({{0.0, u}, {500.0, u}}), zero, zero, true);
  EXPECT_NEAR(g(0), f, 1e-12 * f);
  EXPECT_NEAR(g(4), z_mid * f, 1e-12 * f * 12.0);  // M_y = z F_x: below the reference, nose up
  for (int k : {1, 2, 3, 5}) EXPECT_NEAR(g(k), 0.0, 1e-9 * f) << k;

  // A 30 degree heading splits it; with the axis offset to (2, -1) it also yaws:
  // M_x = -z F_y, M_y = z F_x, M_z = x F_y - y F_x.
  const double c = std::cos(kPi / 6.0), sn = std::sin(kPi / 6.0);
  const Vec6 h =
      load(spar({s}, Vec3(2.0, -1.0, 0.0)), water({{0.0, u}, {500.0, u}}, 30.0), zero, zero, true);
  EXPECT_NEAR(h(0), f * c, 1e-12 * f);
  EXPECT_NEAR(h(1), f * sn, 1e-12 * f);
  EXPECT_NEAR(h(2), 0.0, 1e-9 * f);
  EXPECT_NEAR(h(3), -z_mid * f * sn, 1e-11 * f);
  EXPECT_NEAR(h(4), z_mid * f * c, 1e-11 * f);
  EXPECT_NEAR(h(5), 2.0 * f * sn + 1.0 * f * c, 1e-11 * f);
}

TEST(HydroMorisonStrips, ShearedProfileIntegratesExactly) {
  // A spar's three strips (a taper below 12 m), the top one through the surface. Body z and
  // depth: d = -(heave + z). Force and moment are the exact integrals of k U^2 and k z U^2.
  const std::vector<fm::MorisonStrip> strips = {
      {10.0, -4.0, 6.5, 0.6}, {-4.0, -12.0, 6.5, 0.6}, {-12.0, -120.0, 9.4, 0.6}};
  for (double heave : {0.0, -3.0, 1.5}) {
    double f = 0.0, m = 0.0;
    for (const auto& s : strips) {
      const double d0 = std::max(0.0, -(heave + s.z_top_m)), d1 = -(heave + s.z_bottom_m);
      const DepthIntegrals i = profile_integrals(kSheared, d0, d1);
      f += drag_k(s) * i.u2;
      m += drag_k(s) * (-i.d_u2 - heave * i.u2);  // z = -d - heave
    }
    Vec6 q = Vec6::Zero();
    q(2) = heave;
    const Vec6 g = load(spar(strips), water(kSheared), q, Vec6::Zero(), true);
    EXPECT_NEAR(g(0), f, 1e-12 * f) << heave;
    EXPECT_NEAR(g(4), m, 1e-12 * std::abs(m)) << heave;
    EXPECT_NEAR(g(1), 0.0, 1e-9 * f);
  }
}

TEST(HydroMorisonStrips, OnlyTheSubmergedLengthIsLoaded) {
  const fm::MorisonStrip s{10.0, -14.0, 6.5, 0.6};
  const double u = 0.8;
  const auto env = water({{0.0, u}, {500.0, u}});
  const double k = drag_k(s) * u * u;
  Vec6 q = Vec6::Zero();
  Vec6 g = load(spar({s}), env, q, Vec6::Zero(), true);
  EXPECT_NEAR(g(0), k * 14.0, 1e-12 * k * 14.0);         // 0 to -14 of the 24 m
  EXPECT_NEAR(g(4), -k * 14.0 * 7.0, 1e-11 * k * 98.0);  // lever arm -7 m
  q(2) = 2.0;                                            // raised 2 m: body z -2 to -14
  g = load(spar({s}), env, q, Vec6::Zero(), true);
  EXPECT_NEAR(g(0), k * 12.0, 1e-12 * k * 12.0);
  EXPECT_NEAR(g(4), -k * 12.0 * 8.0, 1e-11 * k * 96.0);
  q(2) = 20.0;  // lifted clear of the water
  EXPECT_EQ(load(spar({s}), env, q, Vec6::Zero(), true).norm(), 0.0);

  // Pitched by 10 degrees, the axis meets the surface at body z = 0 still; the normal flow is
  // U cos(theta) in body x, so the body-axes force is k cos^2(theta) times 14 m.
  const double theta = 10.0 * kPi / 180.0;
  Vec6 qp = Vec6::Zero();
  qp(4) = theta;
  const Vec6 w =
      fh::morison_strip_wrench(spar({s}).current, fs::engine::bodies::make_pose(qp), Vec6::Zero(),
                               fs::engine::environment::CurrentProfile(env.current), kRho);
  const double c2 = std::cos(theta) * std::cos(theta);
  EXPECT_NEAR(w(0), k * c2 * 14.0, 1e-12 * k * 14.0);
  EXPECT_NEAR(w(4), -k * c2 * 98.0, 1e-11 * k * 98.0);
  EXPECT_NEAR(w(2), 0.0, 1e-9 * k);
}

TEST(HydroMorisonStrips, RelativeVelocityOfTheBody) {
  const fm::MorisonStrip s{-4.0, -20.0, 6.5, 0.6};
  const double u = 1.2, length = 16.0;
  const double f = drag_k(s) * length * u * u;
  const auto env = water({{0.0, u}, {500.0, u}});
  const Vec6 q = Vec6::Zero();
  Vec6 v = Vec6::Zero();
  v(0) = u;  // drifting with the current
  EXPECT_LT(load(spar({s}), env, q, v).norm(), 1e-9 * f);
  v(0) = 2.0 * u;  // overtaking it at the same relative speed: the load reverses
  const Vec6 g = load(spar({s}), env, q, v);
  EXPECT_NEAR(g(0), -f, 1e-12 * f);
  EXPECT_NEAR(g(4), 12.0 * f, 1e-11 * f * 12.0);

  // Still water, the axis 5 m off the reference point, a yaw rate r: every point moves at
  // 5 r along +y, and the drag k (5 r)^2 per metre opposes it, M_z = 5 F_y, M_x = -z_mid F_y.
  const double r = 0.02, speed = 5.0 * r;
  Vec6 vy = Vec6::Zero();
  vy(5) = r;
  const Vec6 y = load(spar({s}, Vec3(5.0, 0.0, 0.0)), water({}), q, vy);
  const double fy = -drag_k(s) * length * speed * speed;
  EXPECT_NEAR(y(1), fy, 1e-12 * std::abs(fy));
  EXPECT_NEAR(y(5), 5.0 * fy, 1e-11 * std::abs(fy) * 5.0);
  EXPECT_NEAR(y(3), 12.0 * fy, 1e-11 * std::abs(fy) * 12.0);
  EXPECT_NEAR(y(0), 0.0, 1e-12 * std::abs(fy));
}

TEST(HydroMorisonStrips, FlowReversingAlongAPitchingStrip) {
  // A pitch rate omega moves the point at body z = s by omega s along x: the relative flow
  // u(s) = U - omega s changes sign at s = U / omega. With G(u) = u^2 |u| / 3,
  //   int u|u| ds = -(G(u_top) - G(u_bottom)) / omega,
  //   int s u|u| ds = -(U G(u) - u^3 |u| / 4)|_bottom^top / omega^2.
  const fm::MorisonStrip s{-4.0, -40.0, 6.5, 0.6};
  const double u = 1.0, omega = -0.05;  // reversal at s = -20
  auto rel = [&](double z) { return u - omega * z; };
  auto g1 = [](double x) { return x * x * std::abs(x) / 3.0; };
  auto g2 = [&](double x) { return u * g1(x) - x * x * x * std::abs(x) / 4.0; };
  const double i0 = -(g1(rel(s.z_top_m)) - g1(rel(s.z_bottom_m))) / omega;
  const double i1 = -(g2(rel(s.z_top_m)) - g2(rel(s.z_bottom_m))) / (omega * omega);
  Vec6 v = Vec6::Zero();
  v(4) = omega;
  const Vec6 g = load(spar({s}), water({{0.0, u}, {500.0, u}}), Vec6::Zero(), v);
  const double scale = drag_k(s) * 36.0 * u * u;
  EXPECT_NEAR(g(0), drag_k(s) * i0, 1e-12 * scale);
  EXPECT_NEAR(g(4), drag_k(s) * i1, 1e-12 * scale * 40.0);
}

// The three-strip spar of the contract's example in its sheared current at a heading of
// 30 degrees, as case text; `body` adds keys to the body, `centre` (if any) to its strips.
std::string spar_case(const std::string& body, const std::string& centre,
                      const std::string& analysis) {
  return R"(floatsweep: 1
name: morison
environment:
  water_depth: 1828.8
  current:
    heading: 30
    profile: [[0.0, 1.0668], [60.96, 1.0668], [91.44, 0.0914], [1828.8, 0.0914]]
bodies:
  - name: spar
    mass: 7.466e6
    radii_of_gyration: [50, 50, 4]
)" + body +
         R"(    current:
      model: morison
)" + centre +
         R"(      strips:
        - {z_top: 10.0, z_bottom: -4.0, diameter: 6.5, cd: 0.6}
        - {z_top: -4.0, z_bottom: -12.0, diameter: 6.5, cd: 0.6}
        - {z_top: -12.0, z_bottom: -120.0, diameter: 9.4, cd: 0.6}
analysis: )" +
         analysis + "\n";
}

// The spar on springs in surge and sway (everything else held): it settles at
// x = F cos 30 / K_x, y = F sin 30 / K_y.
TEST(HydroMorisonStrips, StaticsSeeTheCurrentLoad) {
  const auto c = fs::testing::case_from_yaml(spar_case(
      "    fixed_dofs: [heave, roll, pitch, yaw]\n    stiffness: [4.0e4, 6.0e4, 0, 0, 0, 0]\n", "",
      "{type: static}"));
  ASSERT_EQ(c.bodies[0].current.strips.size(), 3u);
  const auto sys = fs::engine::build::build_system(c);
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  double f = 0.0;
  for (const auto& s : c.bodies[0].current.strips) {
    const double d0 = std::max(0.0, -s.z_top_m), d1 = -s.z_bottom_m;
    f += drag_k(s) * profile_integrals(kSheared, d0, d1).u2;
  }
  const double x = f * std::cos(kPi / 6.0) / 4.0e4, y = f * std::sin(kPi / 6.0) / 6.0e4;
  EXPECT_NEAR(eq.q(0), x, 1e-8 * x);
  EXPECT_NEAR(eq.q(1), y, 1e-8 * y);
}

// The spar displaced, heeled and yawed, moving, with its top strip through the surface and
// its axis off the reference point: the component's tangents (forward differences inside it)
// against central differences of its residual, relative step 1e-6.
TEST(HydroMorisonStrips, TangentsMatchFiniteDifferences) {
  const auto c = fs::testing::case_from_yaml(spar_case(
      "", "      centre: [0.5, -0.3]\n", "{type: dynamic, duration: 10, time_step: 0.1}"));
  const fh::HullLoadComponent comp("strips", 0, c.bodies[0], c.environment);
  VecX q(6), v(6);
  q << 3.0, -2.0, -1.5, 4.0 * kPi / 180.0, -3.0 * kPi / 180.0, 25.0 * kPi / 180.0;
  v << 0.3, -0.2, 0.1, 0.01, -0.02, 0.015;
  const VecX a = VecX::Zero(6);
  for (const bool statics : {false, true}) {
    const VecX vel = statics ? VecX::Zero(6) : v;
    auto residual = [&](const VecX& qq, const VecX& vv) {
      fs::engine::system::Assembly out(6);
      out.reset(false);
      comp.assemble({qq, vv, a, 3.0, 1.0, statics}, out);
      return VecX(out.residual);
    };
    fs::core::MatX fd_k(6, 6), fd_c(6, 6);
    for (int k = 0; k < 6; ++k) {
      VecX qp = q, qm = q, vp = vel, vm = vel;
      const double hq = 1e-6 * (1.0 + std::abs(q(k))), hv = 1e-6 * (1.0 + std::abs(vel(k)));
      qp(k) += hq;
      qm(k) -= hq;
      vp(k) += hv;
      vm(k) -= hv;
      fd_k.col(k) = (residual(qp, vel) - residual(qm, vel)) / (2.0 * hq);
      fd_c.col(k) = (residual(q, vp) - residual(q, vm)) / (2.0 * hv);
    }
    fs::engine::system::Assembly out(6);
    out.reset(true);
    comp.assemble({q, vel, a, 3.0, 1.0, statics}, out);
    const fs::core::MatX k_an = out.K.to_dense(), c_an = out.C.to_dense();
    EXPECT_GT(k_an.col(2).norm(), 0.0) << "heave moves the strips through the profile";
    EXPECT_LT((fd_k - k_an).norm() / k_an.norm(), 1e-5) << "statics " << statics;
    if (!statics) {
      // Forward differences of |w| w with a step of 1e-6 rad/s move the keel, 120 m down, by
      // 1.2e-4 m/s: a truncation error of about h / (2 |w|) relative, 3e-5 here.
      EXPECT_LT((fd_c - c_an).norm() / c_an.norm(), 1e-4);
    }
  }
}

}  // namespace
