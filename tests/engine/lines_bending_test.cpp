// Bending stiffness of the finite-element line: a horizontal tensioned beam (riser) with
// pinned ends sagging under its own weight, solved by the system's statics, against the
// closed form of the beam-string equation derived below; its pure-string limit; and the
// convergence of the mid-span deflection with the element count.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "engine/lines/line_component.hpp"
#include "tests/engine/case_text.hpp"

namespace fs = floatsweep;
using fs::core::Vec3;
using fs::core::VecX;

namespace {

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// ---------------------------------------------------------------- the closed form
// A beam of bending stiffness EI under an axial tension H, pinned at x = 0 and x = X, with a
// uniform lateral load q (down); w(x) the deflection (down). Small slopes:
//   EI w'''' - H w'' = q,   w = w'' = 0 at both ends.
// With k^2 = H / EI, the particular solution q x (X - x) / (2 H) has w'' = -q / H; adding
// C cosh(k (x - X/2)) + D (w'''' - k^2 w'' = 0 for both) and imposing the end conditions,
// C k^2 cosh(k X / 2) = q / H and C cosh(k X / 2) + D = 0:
//   w(x) = q x (X - x) / (2 H) + q / (H k^2) [cosh(k (x - X/2)) / cosh(k X / 2) - 1],
//   w(X/2) = q X^2 / (8 H) - q EI / H^2 (1 - 1 / cosh(k X / 2)).
// EI -> 0 (k -> infinity) leaves the string's parabola, q X^2 / (8 H); H -> 0 the pinned
// beam's 5 q X^4 / (384 EI).
struct TensionedBeam {
  double span, q, h, ei;
  double deflection(double x) const {
    const double string = q * x * (span - x) / (2 * h);
    if (ei == 0.0) return string;
    const double k = std::sqrt(h / ei);
    // cosh(k (x - X/2)) / cosh(k X / 2) without overflow for large k X
    const double ratio = std::exp(k * (std::abs(x - span / 2) - span / 2)) *
                         (1 + std::exp(-2 * k * std::abs(x - span / 2))) /
                         (1 + std::exp(-k * span));
    return string + q / (h * k * k) * (ratio - 1);
  }
};

TEST(LinesBending, ClosedFormHasItsLimits) {
  // the reference itself, against the classical limits and the equation by differences
  const double X = 100, q = 100;
  const TensionedBeam string{X, q, 1e6, 0.0}, nearly_string{X, q, 1e6, 1.0};
  EXPECT_NEAR(nearly_string.deflection(X / 2) / (q * X * X / (8 * 1e6)), 1.0, 1e-5);
  EXPECT_DOUBLE_EQ(string.deflection(X / 2), q * X * X / (8 * 1e6));
  // nearly slack: k X / 2 = u = 0.01, where the series of sech gives the beam's 5 / 384 times
  // 1 - (61 / 11520) / (5 / 384) u^2 = 1 - 4e-5
  const double ei = 1e9, u = 0.01;
  const TensionedBeam slack_beam{X, q, 4 * ei * u * u / (X * X), ei};
  EXPECT_NEAR(slack_beam.deflection(X / 2) / (5 * q * std::pow(X, 4) / (384 * ei)), 1.0, 1e-4);
  EXPECT_LT(slack_beam.deflection(X / 2) / (5 * q * std::pow(X, 4) / (384 * ei)), 1.0);
  const TensionedBeam beam{X, q, 1e6, 2.5e9};
  const double d = 0.5;  // EI w'''' - H w'' by central differences at x = 30 m
  auto w = [&](double x) { return beam.deflection(x); };
  const double x = 30;
  const double w2 = (w(x + d) - 2 * w(x) + w(x - d)) / (d * d);
  const double w4 =
      (w(x + 2 * d) - 4 * w(x + d) + 6 * w(x) - 4 * w(x - d) + w(x - 2 * d)) / std::pow(d, 4);
  EXPECT_NEAR((beam.ei * w4 - beam.h * w2) / q, 1.0, 1e-3);
  EXPECT_NEAR(w(0.0), 0.0, 1e-12);
  EXPECT_NEAR(w(X), 0.0, 1e-12);
}

// ---------------------------------------------------------------- the model
// A 100 m riser, horizontal at z = -50 m, from an anchor (x = 0) to a point on a body free
// only in surge, pulled along +x by a constant load H: the line's horizontal tension is H
// exactly, whatever it stretches. EA = 1e10 N keeps the strain at H / EA = 1e-4, so the
// unstretched and stretched spans differ by 0.01 % (the model's bending acts on d/ds of the
// unstretched length, the closed form's on d/dx); the lateral load is the wet weight w per
// unstretched metre, q = w L / X per metre of span. The line's end springs are translational
// only: the ends are pinned (no moment), w'' = 0. The body starts at the stretched span.
constexpr double kLength = 100, kWeight = 100, kTension = 1e6, kEa = 1e10, kDepth = -50;

struct Solved {
  double span, mid_deflection, shape_error;  // m, m, max |w_FE - w| over the nodes, m
  double reference_mid;                      // the closed form at mid-span, m
  double horizontal_force;                   // the line's pull on the body along x, N
  double slope_a;                            // w'(0): -z' of the line's tangent at end a
  double moment_a = 0;                       // the line's report of its end spring's moment, N m
  std::vector<double> x, w;                  // every node's span coordinate and deflection, m
};

// k_rot > 0: end a's tangent held horizontal (along +x) by a rotational spring, N m/rad.
Solved solve_riser(double ei, int elements, double k_rot = 0.0) {
  const std::string rotation =
      k_rot > 0 ? ", rotational_stiffness: " + num(k_rot) + ", direction: [1, 0, 0]" : "";
  const double x0 = kLength * (1 + kTension / kEa);
  const std::string yaml = R"(floatsweep: 1
name: tensioned-riser
environment: {water_depth: 200}
bodies:
  - name: puller
    mass: 1000
    radii_of_gyration: [1, 1, 1]
    position: [)" + num(x0) +
                           ", 0, " + num(kDepth) + R"(, 0, 0, 0]
    fixed_dofs: [sway, heave, roll, pitch, yaw]
    loads: [{constant: [)" +
                           num(kTension) +
                           R"(, 0, 0, 0, 0, 0]}]
line_types:
  - {name: riser, diameter: 0.5, mass_per_length: 100, weight_in_water: )" +
                           num(kWeight) + ", ea: " + num(kEa) + ", ei: " + num(ei) + R"(}
lines:
  - name: riser
    end_a: {anchor: [0, 0, )" +
                           num(kDepth) + "]" + rotation +
                           R"(}
    end_b: {body: puller, point: [0, 0, 0]}
    segments: [{type: riser, length: )" +
                           num(kLength) + ", elements: " + std::to_string(elements) + R"(}]
analysis: {type: static}
)";
  const auto c = fs::testing::case_from_yaml(yaml);
  const auto sys = fs::engine::build::build_system(c);
  // 1e-8: the body's surge row cannot do better than its end spring (1e3 EA / L_e, up to
  // 4e13 N/m) times the last digit of its 100 m coordinate, some 1e-9 of the 1e6 N pull
  fs::engine::analysis::StaticOptions options;
  options.tolerance = 1e-8;
  const auto res = fs::engine::analysis::solve_statics(sys, sys.initial_q(), options);
  const auto& line = *sys.lines().front();
  // node positions (line_component.hpp): x, y, z at 8 n, 8 n + 2, 8 n + 4 from the line's
  // offset; the end nodes' are offsets from the ends' initial points
  const Vec3 ref_a(0, 0, kDepth), ref_b(x0, 0, kDepth);
  auto node = [&](int n) {
    const int o = line.offset() + 8 * n;
    Vec3 r(res.q(o), res.q(o + 2), res.q(o + 4));
    if (n == 0) r += ref_a;
    if (n == elements) r += ref_b;
    return r;
  };
  const Vec3 a = node(0), b = node(elements);
  Solved out;
  out.span = b.x() - a.x();
  const TensionedBeam beam{out.span, kWeight * kLength / out.span, kTension, ei};
  auto deflection = [&](const Vec3& r) {  // below the chord of the end nodes
    const double f = (r.x() - a.x()) / out.span;
    return (1 - f) * a.z() + f * b.z() - r.z();
  };
  out.mid_deflection = deflection(node(elements / 2));
  out.reference_mid = beam.deflection(node(elements / 2).x() - a.x());
  out.shape_error = 0;
  for (int n = 0; n <= elements; ++n) {
    const Vec3 r = node(n);
    out.shape_error =
        std::max(out.shape_error, std::abs(deflection(r) - beam.deflection(r.x() - a.x())));
  }
  out.horizontal_force = line.force_b(res.q).x();
  for (int n = 0; n <= elements; ++n) {
    out.x.push_back(node(n).x() - a.x());
    out.w.push_back(deflection(node(n)));
  }
  const int t0 = line.offset() + 5;  // z' of node 0
  out.slope_a = -res.q(t0) / std::hypot(res.q(line.offset() + 1), res.q(t0));
  out.moment_a = line.end_moment_a(res.q).value_or(0.0);
  EXPECT_EQ(line.end_moment_a(res.q).has_value(), k_rot > 0);
  EXPECT_FALSE(line.end_moment_b(res.q).has_value());
  return out;
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(LinesBending, StringLimitSagsAsTheParabola) {
  const Solved s = solve_riser(0.0, 20);
  const double parabola = kWeight * kLength / s.span * s.span * s.span / (8 * kTension);
  std::printf(
      "[lines-bend] EI 0 (string), 20 elements: mid-span sag %.6f m, q X^2 / (8 H) %.6f m "
      "(error %.2e), shape error %.2e m, span %.4f m, line pull %.1f N\n",
      s.mid_deflection, parabola, rel(s.mid_deflection, parabola), s.shape_error, s.span,
      -s.horizontal_force);
  EXPECT_LT(rel(-s.horizontal_force, kTension), 1e-6);  // statics balanced the pull
  EXPECT_LT(rel(s.mid_deflection, parabola), 5e-3);
  EXPECT_LT(s.shape_error, 5e-3 * parabola);
}

TEST(LinesBending, TensionedBeamDeflectionMatchesClosedForm) {
  // k X / 2 = 1 (bending carries most of the load) and 4 (a string with bending boundary
  // layers 1 / k = 12.5 m long at the pins); EI = H / k^2
  for (const double kx2 : {1.0, 4.0}) {
    const double k = 2 * kx2 / kLength, ei = kTension / (k * k);
    const Solved s = solve_riser(ei, 20);
    const double string = kWeight * kLength * s.span / (8 * kTension);
    std::printf(
        "[lines-bend] k X / 2 = %.0f (EI %.4g N m^2), 20 elements: mid-span deflection %.6f "
        "m, closed form %.6f m (error %.2e); shape error %.2e m; the string's %.6f m\n",
        kx2, ei, s.mid_deflection, s.reference_mid, rel(s.mid_deflection, s.reference_mid),
        s.shape_error, string);
    EXPECT_LT(rel(-s.horizontal_force, kTension), 1e-6);
    EXPECT_LT(rel(s.mid_deflection, s.reference_mid), 5e-3) << "k X / 2 = " << kx2;
    EXPECT_LT(s.shape_error, 5e-3 * s.reference_mid) << "k X / 2 = " << kx2;
    // bending matters here: the string alone would be far off
    EXPECT_GT(rel(string, s.reference_mid), 0.1);
  }
}

// ---------------------------------------------------------------- a rotational end spring
// The same beam with end a held by a rotational spring k_r on its slope: the variation of
//   Pi = int (EI w''^2 / 2 + H w'^2 / 2 - q w) dx + k_r w'(0)^2 / 2
// gives EI w'''' - H w'' = q with w(0) = w(X) = 0, EI w''(X) = 0 (the pin) and the natural
// condition EI w''(0) = k_r w'(0). General solution w = c0 + c1 x + c2 cosh kx + c3 sinh kx
// - q x^2 / (2 H); the four conditions are four linear equations in c (solved here).
struct SpringEndBeam {
  double span, q, h, ei, k_rot;
  Eigen::Vector4d c() const {
    const double k = std::sqrt(h / ei), X = span;
    Eigen::Matrix4d m;
    Eigen::Vector4d rhs;
    m << 1, 0, 1, 0,                                               //
        1, X, std::cosh(k * X), std::sinh(k * X),                  //
        0, 0, k * k * std::cosh(k * X), k * k * std::sinh(k * X),  //
        0, -k_rot, ei * k * k, -k_rot * k;
    rhs << 0, q * X * X / (2 * h), q / h, ei * q / h;
    return m.fullPivLu().solve(rhs);
  }
  double deflection(double x) const {
    const Eigen::Vector4d cc = c();
    const double k = std::sqrt(h / ei);
    return cc(0) + cc(1) * x + cc(2) * std::cosh(k * x) + cc(3) * std::sinh(k * x) -
           q * x * x / (2 * h);
  }
  double slope_at_a() const {
    const Eigen::Vector4d cc = c();
    return cc(1) + cc(3) * std::sqrt(h / ei);
  }
  /// EI w''(0): the beam's bending moment at the spring support, N m.
  double moment_at_a() const {
    const Eigen::Vector4d cc = c();
    return ei * (cc(2) * h / ei - q / h);
  }
};

TEST(LinesBending, SpringEndBeamHasItsLimits) {
  // the reference against the pinned closed form (k_r -> 0) and the equation's conditions
  const double X = 100, q = 100, h = 1e6, ei = 2.5e9;
  const SpringEndBeam soft{X, q, h, ei, 1e-6};
  const TensionedBeam pinned{X, q, h, ei};
  for (const double x : {10.0, 50.0, 90.0})
    EXPECT_NEAR(soft.deflection(x), pinned.deflection(x), 1e-9 * pinned.deflection(50));
  const SpringEndBeam held{X, q, h, ei, 3e7};
  const double d = 1e-3;
  auto w = [&](double x) { return held.deflection(x); };
  const double w1 = (w(d) - w(-d)) / (2 * d), w2 = (w(d) - 2 * w(0) + w(-d)) / (d * d);
  EXPECT_NEAR(w(0), 0.0, 1e-12);
  EXPECT_NEAR(w(X), 0.0, 1e-9);
  EXPECT_NEAR(ei * w2, held.k_rot * w1, 1e-5 * held.k_rot * std::abs(w1));
  EXPECT_NEAR(w1, held.slope_at_a(), 1e-6 * std::abs(w1));
}

TEST(LinesBending, RotationalEndSpringMatchesTheBeamWithASpringSupport) {
  // k X / 2 = 1; k_r from a soft spring (the end still turns by a good part of the pinned
  // slope) to a nearly clamped end
  const double k = 2.0 / kLength, ei = kTension / (k * k);
  const double pinned_slope = SpringEndBeam{kLength, kWeight, kTension, ei, 1e-9}.slope_at_a();
  for (const double k_rot : {0.3 * ei * k, 3.0 * ei * k, 1e4 * ei * k}) {
    const Solved s = solve_riser(ei, 20, k_rot);
    const SpringEndBeam beam{s.span, kWeight * kLength / s.span, kTension, ei, k_rot};
    double shape = 0, w_max = 0;
    for (std::size_t n = 0; n < s.x.size(); ++n) {
      shape = std::max(shape, std::abs(s.w[n] - beam.deflection(s.x[n])));
      w_max = std::max(w_max, std::abs(beam.deflection(s.x[n])));
    }
    const double slope = beam.slope_at_a();
    std::printf(
        "[lines-bend] rotational end spring %.3g N m/rad: slope at a %.6e (closed form %.6e, "
        "pinned %.6e), shape error %.2e of the largest deflection %.5f m; moment %.6e N m "
        "(closed form EI w''(0) %.6e)\n",
        k_rot, s.slope_a, slope, pinned_slope, shape / w_max, w_max, s.moment_a,
        beam.moment_at_a());
    // the moment the output reports is the beam's at its support
    EXPECT_NEAR(s.moment_a, std::abs(beam.moment_at_a()), 2e-3 * std::abs(beam.moment_at_a()))
        << k_rot;
    EXPECT_LT(shape, 1e-3 * w_max) << k_rot;
    EXPECT_NEAR(s.slope_a, slope, 1e-3 * std::abs(pinned_slope)) << k_rot;
    // the spring really holds the end: its slope is well below the pinned beam's
    EXPECT_LT(std::abs(slope), 0.9 * std::abs(pinned_slope)) << k_rot;
  }
}

TEST(LinesBending, MidSpanDeflectionConvergesWithElements) {
  // k X / 2 = 4: the pins' boundary layers need resolving. Cubic Hermite elements: nodal
  // values converge as h^4 (the error's energy-norm h^2 times that of the nodal Green's
  // function's approximation); measured on successive differences, so the closed form's own
  // small-slope error does not enter.
  const double k = 8 / kLength, ei = kTension / (k * k);
  std::vector<double> mid, err;
  std::vector<int> counts = {2, 4, 8, 16, 32};
  for (const int n : counts) {
    const Solved s = solve_riser(ei, n);
    mid.push_back(s.mid_deflection);
    err.push_back(rel(s.mid_deflection, s.reference_mid));
  }
  std::printf("[lines-bend] k X / 2 = 4, mid-span deflection by elements:");
  for (std::size_t i = 0; i < counts.size(); ++i)
    std::printf(" %d: %.7f m (error %.2e)", counts[i], mid[i], err[i]);
  std::printf("\n[lines-bend]   orders of successive differences:");
  std::vector<double> orders;
  for (std::size_t i = 2; i < counts.size(); ++i) {
    orders.push_back(std::log2(std::abs(mid[i - 2] - mid[i - 1]) / std::abs(mid[i - 1] - mid[i])));
    std::printf(" %.2f", orders.back());
  }
  std::printf("\n");
  // Against the closed form, the error falls until it meets the closed form's own: small
  // slopes, of relative size slope^2 = (q X / 2 H)^2 = 2.5e-5.
  const double slope = kWeight * kLength / (2 * kTension), small_slope = slope * slope;
  for (std::size_t i = 1; i < err.size(); ++i) {
    if (err[i - 1] > 10 * small_slope) {
      EXPECT_LT(err[i], err[i - 1]) << counts[i] << " elements";
    }
  }
  EXPECT_GT(err.front(), 10 * small_slope);  // the coarse meshes are off by more than that
  EXPECT_LT(err.back(), 4 * small_slope);
  for (const double p : orders) EXPECT_GT(p, 3.5);
}

}  // namespace
