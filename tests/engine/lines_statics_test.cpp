// Line statics (the rod FE) and the engine's catenary against an independent elastic catenary
// written here: nested bisection (V for the vertical span at fixed H, then H for the
// horizontal span) on the explicit profile equations, walked from the fairlead down. It shares
// no code and no method with engine/lines/catenary.cpp (Newton on (H, V)).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/lines/catenary.hpp"
#include "engine/lines/line_statics.hpp"

namespace ln = floatsweep::engine::lines;

namespace {

// ------------------------------------------------------------------ the reference catenary
struct RefSegment {
  double length, w, ea;  // m, N/m, N; numbered from the anchor
};
struct RefSolution {
  double h, v, grounded;  // N, N, m
  double tension() const { return std::hypot(h, v); }
};

// Horizontal and vertical spans for fairlead forces (h, v), frictionless floor when contact.
void ref_spans(const std::vector<RefSegment>& segs, double h, double v, bool contact, double& x,
               double& z, double& grounded) {
  x = z = grounded = 0;
  double vt = v;  // vertical force at the top of the current segment
  for (int i = static_cast<int>(segs.size()) - 1; i >= 0; --i) {
    const RefSegment& s = segs[i];
    const double vb = vt - s.w * s.length;
    if (contact && vt <= 0) {
      x += s.length * (1 + h / s.ea);
      grounded += s.length;
    } else if (contact && vb < 0) {
      const double ls = vt / s.w, lg = s.length - ls;
      x += lg * (1 + h / s.ea) + h / s.w * std::asinh(vt / h) + h * ls / s.ea;
      z += h / s.w * (std::hypot(1.0, vt / h) - 1) + s.w * ls * ls / (2 * s.ea);
      grounded += lg;
    } else {
      x += h / s.w * (std::asinh(vt / h) - std::asinh(vb / h)) + h * s.length / s.ea;
      z += h / s.w * (std::hypot(1.0, vt / h) - std::hypot(1.0, vb / h)) +
           (vt * s.length - s.w * s.length * s.length / 2) / s.ea;
    }
    vt = vb;
  }
}

double ref_weight(const std::vector<RefSegment>& segs) {
  double w = 0;
  for (const auto& s : segs) w += s.w * s.length;
  return w;
}

// V such that the vertical span is z_span, at fixed h (z increases with V).
double ref_v_for(const std::vector<RefSegment>& segs, double h, double z_span, bool contact) {
  const double weight = ref_weight(segs);
  double x, z, g;
  double lo = contact ? 0.0 : -weight, hi = weight;
  for (ref_spans(segs, h, lo, contact, x, z, g); !contact && z > z_span;
       ref_spans(segs, h, lo, contact, x, z, g))
    lo *= 2;
  for (ref_spans(segs, h, hi, contact, x, z, g); z < z_span;
       ref_spans(segs, h, hi, contact, x, z, g))
    hi *= 2;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    ref_spans(segs, h, mid, contact, x, z, g);
    (z < z_span ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

RefSolution ref_catenary(const std::vector<RefSegment>& segs, double x_span, double z_span,
                         bool contact) {
  double x, z, g;
  auto reach = [&](double h) {
    ref_spans(segs, h, ref_v_for(segs, h, z_span, contact), contact, x, z, g);
    return x;
  };
  double lo = 1e-3, hi = ref_weight(segs);
  while (reach(hi) < x_span) hi *= 2;
  for (int it = 0; it < 200; ++it) {  // bisection in log H
    const double mid = std::sqrt(lo * hi);
    (reach(mid) < x_span ? lo : hi) = mid;
  }
  const double h = std::sqrt(lo * hi), v = ref_v_for(segs, h, z_span, contact);
  ref_spans(segs, h, v, contact, x, z, g);
  return {h, v, g};
}

// ------------------------------------------------------------------ problems
// OC3 Hywind mooring line (references.md; Jonkman 2010), MAP++ solution with g = 9.80665.
constexpr double kOc3Length = 902.2, kOc3W = 698.094, kOc3Ea = 384.243e6, kOc3D = 0.09;
constexpr double kOc3AnchorR = 853.87, kOc3FairR = 5.2, kOc3Depth = 320, kOc3FairZ = -70;
constexpr double kMapH = 736939, kMapV = 535728, kMapT = 911089, kMapGrounded = 134.8;

ln::RodProperties rod(double w, double ea, double d) {
  ln::RodProperties r;
  r.ea_n = ea;
  r.wet_weight_n_m = w;
  r.mass_per_length_kg_m = w / 9.80665 * 1.15;
  r.diameter_m = d;
  return r;
}

ln::SeabedContact oc3_floor() {
  ln::SeabedContact s;
  s.depth_m = kOc3Depth;
  s.stiffness_pa_per_m = 3.0e6;  // the model's default (model::Seabed)
  s.damping_pa_s_per_m = 3.0e5;
  return s;
}

ln::LineStaticsProblem oc3_line(double length, int elements, double anchor_z = -kOc3Depth) {
  ln::LineStaticsProblem p;
  p.name = "oc3";
  p.segments = {{rod(kOc3W, kOc3Ea, kOc3D), length, elements}};
  p.end_a_m = ln::Vec3(kOc3AnchorR, 0, anchor_z);
  p.end_b_m = ln::Vec3(kOc3FairR, 0, kOc3FairZ);
  p.seabed = oc3_floor();
  return p;
}

struct Fairlead {
  double h, v, t_lambda;  // from the reaction force, and the tension lambda |r'|
};

Fairlead fairlead(const ln::LineStaticsResult& r) {
  return {std::hypot(r.force_on_b_n.x(), r.force_on_b_n.y()), -r.force_on_b_n.z(), r.tension_b_n};
}

double rel(double a, double b) {
  return std::abs(a / b - 1);
}

// ------------------------------------------------------------------ the reference itself
TEST(LinesReferenceCatenary, Oc3MatchesMapPlusPlus) {
  const auto ref = ref_catenary({{kOc3Length, kOc3W, kOc3Ea}}, kOc3AnchorR - kOc3FairR,
                                kOc3Depth + kOc3FairZ, true);
  std::printf("[reference] OC3: H %.1f V %.1f T %.1f N, grounded %.3f m\n", ref.h, ref.v,
              ref.tension(), ref.grounded);
  EXPECT_LT(rel(ref.h, kMapH), 1e-3);
  EXPECT_LT(rel(ref.v, kMapV), 1e-3);
  EXPECT_LT(rel(ref.tension(), kMapT), 1e-3);
  EXPECT_NEAR(ref.grounded, kMapGrounded, 0.05);
}

// ------------------------------------------------------------------ engine catenary
struct CatCase {
  const char* what;
  std::vector<RefSegment> segs;
  double x, z;
  bool contact;
};

TEST(LinesCatenary, AgreesWithTheReferenceFromSlackToTaut) {
  const std::vector<CatCase> cases = {
      {"OC3", {{902.2, kOc3W, kOc3Ea}}, 848.67, 250, true},
      {"slack, most on the floor", {{1080, kOc3W, kOc3Ea}}, 848.67, 250, true},
      {"near the slack limit", {{1098, kOc3W, kOc3Ea}}, 848.67, 250, true},
      {"suspended", {{890, kOc3W, kOc3Ea}}, 848.67, 250, true},
      {"near-taut (L = distance)", {{884.69, kOc3W, kOc3Ea}}, 848.67, 250, true},
      {"taut, stretched 1.7 %", {{870, kOc3W, kOc3Ea}}, 848.67, 250, true},
      {"free hanging, no floor", {{902.2, kOc3W, kOc3Ea}}, 848.67, 250, false},
      {"fairlead below the anchor", {{400, 1000, 5e8}}, 300, -120, false},
      {"chain-polyester", {{250, 1500, 7e8}, {800, 60, 1.2e8}}, 1040, 180, true},
      {"chain-polyester-chain",
       {{300, 1500, 7e8}, {600, 60, 1.2e8}, {50, 1500, 7e8}},
       900,
       180,
       true},
  };
  for (const auto& c : cases) {
    ln::CatenaryProblem p;
    p.name = c.what;
    p.horizontal_span_m = c.x;
    p.vertical_span_m = c.z;
    p.seabed_contact = c.contact;
    double total = 0;
    for (const auto& s : c.segs) {
      p.segments.push_back({s.length, s.w, s.ea});
      total += s.length;
    }
    const auto sol = ln::solve_catenary(p);
    const auto ref = ref_catenary(c.segs, c.x, c.z, c.contact);
    EXPECT_LT(rel(sol.h_n, ref.h), 1e-8) << c.what;
    EXPECT_LT(rel(sol.v_n, ref.v), 1e-8) << c.what;
    EXPECT_NEAR(sol.grounded_length_m, ref.grounded, 1e-6 * total) << c.what;
    const auto end = ln::catenary_point(p, sol, total);  // the profile reaches the fairlead
    EXPECT_NEAR(end.x_m, c.x, 1e-8 * total) << c.what;
    EXPECT_NEAR(end.z_m, c.z, 1e-8 * total) << c.what;
    EXPECT_NEAR(end.tension_n, sol.fairlead_tension_n, 1e-9 * sol.fairlead_tension_n) << c.what;
  }
}

TEST(LinesCatenary, RejectsBadInputAndImpossibleGeometry) {
  ln::CatenaryProblem p;
  p.name = "bad";
  p.horizontal_span_m = 800;
  p.vertical_span_m = 250;
  p.segments = {{0, kOc3W, kOc3Ea}};
  EXPECT_THROW(ln::solve_catenary(p), std::invalid_argument);
  p.segments = {{900, kOc3W, -1}};
  EXPECT_THROW(ln::solve_catenary(p), std::invalid_argument);
  p.segments = {{900, 0, kOc3Ea}};
  EXPECT_THROW(ln::solve_catenary(p), std::invalid_argument);
  p.segments = {{500, kOc3W, kOc3Ea}};  // 840 m apart: would need 68 % strain
  try {
    ln::solve_catenary(p);
    FAIL() << "a line too short must throw";
  } catch (const floatsweep::core::NumericalError& e) {
    EXPECT_EQ(e.component(), "line bad");
    EXPECT_NE(e.detail().find("too short to reach its ends"), std::string::npos) << e.what();
  }
  p.segments = {{1500, kOc3W, kOc3Ea}};  // cannot lie straight on a frictionless floor
  EXPECT_THROW(ln::solve_catenary(p), floatsweep::core::NumericalError);
}

// ------------------------------------------------------------------ FE statics
TEST(LinesStatics, Oc3LineAgreesWithTheCatenaryAndMapPlusPlus) {
  const auto ref = ref_catenary({{kOc3Length, kOc3W, kOc3Ea}}, kOc3AnchorR - kOc3FairR,
                                kOc3Depth + kOc3FairZ, true);
  const auto r = ln::solve_line_statics(oc3_line(kOc3Length, 20));
  const Fairlead f = fairlead(r);
  std::printf(
      "[statics] OC3, 20 elements: H %.1f V %.1f T %.1f N (|F| %.1f), grounded %.3f m "
      "(below the floor plane %.3f m), %d iterations\n",
      f.h, f.v, f.t_lambda, r.force_on_b_n.norm(), r.grounded_length_m, r.contact_length_m,
      r.iterations);
  EXPECT_LT(rel(f.h, ref.h), 1e-3);
  EXPECT_LT(rel(f.v, ref.v), 1e-3);
  EXPECT_LT(rel(f.t_lambda, ref.tension()), 1e-3);
  EXPECT_LT(rel(r.force_on_b_n.norm(), f.t_lambda), 1e-5);  // reaction vs lambda |r'|
  EXPECT_NEAR(r.grounded_length_m, ref.grounded, 1.0);
  EXPECT_NEAR(r.suspended_length_m, kOc3Length - ref.grounded, 1.0);
  // the anchor sees H and (on the floor) little vertical force: it holds the line up the
  // 2.6 mm the foundation sinks it, about the weight of a few metres of chain
  EXPECT_LT(rel(std::hypot(r.force_on_a_n.x(), r.force_on_a_n.y()), ref.h), 1e-3);
  EXPECT_LT(std::abs(r.force_on_a_n.z()), 5e-3 * ref.h);
  // a finer mesh places the touchdown within centimetres
  const auto fine = ln::solve_line_statics(oc3_line(kOc3Length, 160));
  EXPECT_NEAR(fine.grounded_length_m, ref.grounded, 0.05);
  EXPECT_LT(rel(fairlead(fine).h, ref.h), 3e-5);  // what is left: the soft floor (2.6 mm)
}

// Errors for 5, 10, 20, 40 elements and the observed orders log2(e_N / e_2N).
struct Convergence {
  std::vector<double> err_h, err_t;
};

Convergence convergence(double length, const RefSolution& ref, const char* what,
                        const RefSolution* self = nullptr) {
  Convergence c;
  std::printf("[convergence] %s\n  N     err H (reaction)  rate   err T (lambda|r'|)  rate\n",
              what);
  for (int n : {5, 10, 20, 40}) {
    const Fairlead f = fairlead(ln::solve_line_statics(oc3_line(length, n)));
    const RefSolution& against = self ? *self : ref;
    c.err_h.push_back(rel(f.h, against.h));
    c.err_t.push_back(rel(f.t_lambda, against.tension()));
    const std::size_t k = c.err_h.size() - 1;
    if (k == 0) {
      std::printf("  %-4d  %.3e                %.3e\n", n, c.err_h[k], c.err_t[k]);
    } else {
      std::printf("  %-4d  %.3e        %5.2f  %.3e          %5.2f\n", n, c.err_h[k],
                  std::log2(c.err_h[k - 1] / c.err_h[k]), c.err_t[k],
                  std::log2(c.err_t[k - 1] / c.err_t[k]));
    }
  }
  return c;
}

TEST(LinesStatics, SuspendedLineConvergesWithTheElementCount) {
  // 890 m between the OC3 points: V exceeds the weight, the line leaves the anchor upwards.
  const auto ref = ref_catenary({{890, kOc3W, kOc3Ea}}, kOc3AnchorR - kOc3FairR, 250, true);
  ASSERT_EQ(ref.grounded, 0.0);
  const auto c = convergence(890, ref, "suspended (890 m)");
  for (std::size_t k = 0; k < c.err_h.size(); ++k) {
    EXPECT_LT(c.err_h[k], 1e-6);
    EXPECT_LT(c.err_t[k], 1e-4);
  }
  for (std::size_t k = 1; k < c.err_t.size(); ++k)  // lambda |r'| at the end: third order
    EXPECT_GT(std::log2(c.err_t[k - 1] / c.err_t[k]), 2.7);
  EXPECT_GT(std::log2(c.err_h[0] / c.err_h[2]) / 2, 5.0);  // the reaction: sixth order
}

TEST(LinesStatics, TautLineConvergesWithTheElementCount) {
  // 870 m across 884.7 m: 1.7 % strain, T = 6.7 MN; here Garrett's constraint would be off.
  const auto ref = ref_catenary({{870, kOc3W, kOc3Ea}}, kOc3AnchorR - kOc3FairR, 250, true);
  const auto c = convergence(870, ref, "taut (870 m, 1.7 % strain)");
  for (std::size_t k = 0; k < c.err_h.size(); ++k) {
    EXPECT_LT(c.err_h[k], 1e-8);
    EXPECT_LT(c.err_t[k], 1e-6);
  }
  for (std::size_t k = 1; k < c.err_t.size(); ++k)
    if (c.err_t[k] > 1e-11) {  // above round-off
      EXPECT_GT(std::log2(c.err_t[k - 1] / c.err_t[k]), 2.7);
    }
}

TEST(LinesStatics, LineOnTheFloorConvergesWithTheElementCount) {
  const auto ref = ref_catenary({{kOc3Length, kOc3W, kOc3Ea}}, kOc3AnchorR - kOc3FairR, 250, true);
  const auto c = convergence(kOc3Length, ref, "OC3 on the floor vs catenary");
  EXPECT_LT(c.err_h[0], 1e-3);  // 5 elements of 180 m already within 0.1 %
  EXPECT_LT(c.err_h[2], 1e-4);
  EXPECT_LT(c.err_h[3], 5e-5);
  // against a 320-element solution (same soft floor): the discretisation error alone
  const Fairlead f = fairlead(ln::solve_line_statics(oc3_line(kOc3Length, 320)));
  const RefSolution self{f.h, f.v, 0};
  const auto s = convergence(kOc3Length, ref, "OC3 on the floor vs 320 el.", &self);
  EXPECT_LT(s.err_h[3], s.err_h[2]);
  EXPECT_LT(s.err_h[2], s.err_h[1]);
}

TEST(LinesStatics, TwoSegmentChainPolyesterAgreesWithTheCatenary) {
  // 250 m studless chain on the floor, 800 m polyester (1 % strain) to a fairlead 20 m deep
  const std::vector<RefSegment> segs = {{250, 1500, 7e8}, {800, 60, 1.2e8}};
  const auto ref = ref_catenary(segs, 1040, 180, true);
  ln::LineStaticsProblem p;
  p.name = "chain-polyester";
  p.segments = {{rod(1500, 7e8, 0.1), 250, 8}, {rod(60, 1.2e8, 0.15), 800, 24}};
  p.end_a_m = ln::Vec3(1040, 0, -200);
  p.end_b_m = ln::Vec3(0, 0, -20);
  p.seabed = oc3_floor();
  p.seabed.depth_m = 200;
  const auto r = ln::solve_line_statics(p);
  const Fairlead f = fairlead(r);
  std::printf(
      "[statics] chain-polyester, 32 elements: H %.1f (ref %.1f) V %.1f (ref %.1f) "
      "T %.1f (ref %.1f) N, grounded %.2f (ref %.2f) m\n",
      f.h, ref.h, f.v, ref.v, f.t_lambda, ref.tension(), r.grounded_length_m, ref.grounded);
  EXPECT_LT(rel(f.h, ref.h), 1e-3);
  EXPECT_LT(rel(f.v, ref.v), 1e-3);
  EXPECT_LT(rel(f.t_lambda, ref.tension()), 1e-3);
  EXPECT_NEAR(r.grounded_length_m, ref.grounded, 5.0);
  // the tension along the line: continuous through the junction, H on the floor
  EXPECT_LT(rel(r.node_tension_n[8], std::hypot(ref.h, ref.v - 60 * 800.0)), 1e-3);
  EXPECT_LT(rel(r.node_tension_n[1], ref.h), 1e-3);
}

// The catenary problem of segments between a lower and an upper end (their vertical plane).
ln::CatenaryProblem plane_problem(const std::string& name, const std::vector<RefSegment>& segs,
                                  const ln::Vec3& lower, const ln::Vec3& upper, bool contact) {
  ln::CatenaryProblem cp;
  cp.name = name;
  cp.horizontal_span_m = std::hypot(upper.x() - lower.x(), upper.y() - lower.y());
  cp.vertical_span_m = upper.z() - lower.z();
  cp.seabed_contact = contact;
  for (const auto& g : segs) cp.segments.push_back({g.length, g.w, g.ea});
  return cp;
}

// The extensible string in its plane, independent of the closed forms: dV/ds = w(s),
// dx/ds = (H/T)(1 + T/EA), dz/ds = (V/T)(1 + T/EA), T = sqrt(H^2 + V^2), by RK4 (V is linear
// within a step, so k3 = k2) on a 0.01 m grid of arc length that holds the segment ends
// (w jumps there), from (s0, x0, z = 0) with vertical force v0 to the end of the line.
// each(s, x, z) after every step.
std::array<double, 2> string_ode(const std::vector<RefSegment>& segs, double h, double s0,
                                 double x0, double v0,
                                 const std::function<void(double, double, double)>& each) {
  auto at = [&](double s) {
    double end = 0;
    for (const auto& g : segs) {
      end += g.length;
      if (s < end) return g;
    }
    return segs.back();
  };
  double total = 0;
  for (const auto& g : segs) total += g.length;
  const double grid = 0.01;
  double x = x0, z = 0, v = v0, s = s0;
  while (s < total - 0.5 * grid) {
    const double ds = std::ceil((s + 1e-9) / grid) * grid - s;
    const RefSegment g = at(s + 0.5 * ds);
    auto rates = [&](double vv) {
      const double t = std::hypot(h, vv);
      return std::array<double, 2>{h / t * (1 + t / g.ea), vv / t * (1 + t / g.ea)};
    };
    const auto k1 = rates(v), k2 = rates(v + 0.5 * ds * g.w), k4 = rates(v + ds * g.w);
    x += ds / 6 * (k1[0] + 4 * k2[0] + k4[0]);
    z += ds / 6 * (k1[1] + 4 * k2[1] + k4[1]);
    v += ds * g.w;
    s += ds;
    each(s, x, z);
  }
  return {x, z};
}

// A buoyant segment between two heavy ones (a steep wave; w < 0 in the middle), ends in
// mid-water. The string's ODE from the anchor, where the vertical force is V - W, must reach
// the fairlead from the engine's catenary forces; the rod FE must find the same forces and
// pass through the ODE's points.
TEST(LinesStatics, BuoyantMidSegmentAgreesWithTheStringOde) {
  const double ea = 5e9;
  // a neutral, a nearly neutral and a lightly buoyant middle first (the catenary's divided
  // differences where H/w [F(a) - F(b)] would cancel), against the ODE's end point
  for (const double w_mid : {0.0, 1e-4, -3e-2, -40.0}) {
    const std::vector<RefSegment> mid = {{300, 800, ea}, {150, w_mid, ea}, {300, 800, ea}};
    const ln::CatenaryProblem cp =
        plane_problem("steep-wave", mid, ln::Vec3(0, 0, -300), ln::Vec3(500, 0, -20), false);
    const ln::CatenarySolution sol = ln::solve_catenary(cp);
    const auto end =
        string_ode(mid, sol.h_n, 0, 0, sol.v_n - ref_weight(mid), [](double, double, double) {});
    std::printf("[statics] middle segment %g N/m: the ODE ends %.2e m, %.2e m from the fairlead\n",
                w_mid, end[0] - cp.horizontal_span_m, end[1] - cp.vertical_span_m);
    EXPECT_NEAR(end[0], cp.horizontal_span_m, 1e-6 * 750) << w_mid;
    EXPECT_NEAR(end[1], cp.vertical_span_m, 1e-6 * 750) << w_mid;
  }
  const std::vector<RefSegment> segs = {{300, 800, ea}, {150, -1500, ea}, {300, 800, ea}};
  const ln::Vec3 anchor(0, 0, -300), top(500, 0, -20);
  const ln::CatenaryProblem cp = plane_problem("steep-wave", segs, anchor, top, false);
  const ln::CatenarySolution sol = ln::solve_catenary(cp);
  std::vector<std::array<double, 3>> profile = {{0, 0, 0}};  // s, x, z every metre
  const auto end = string_ode(segs, sol.h_n, 0, 0, sol.v_n - ref_weight(segs),
                              [&](double s, double x, double z) {
                                if (std::abs(s - std::round(s)) < 1e-6)
                                  profile.push_back({s, x, z});
                              });
  std::printf(
      "[statics] steep wave (buoyant middle): catenary H %.1f V %.1f N; the ODE ends %.2e m, "
      "%.2e m from the fairlead\n",
      sol.h_n, sol.v_n, end[0] - cp.horizontal_span_m, end[1] - cp.vertical_span_m);
  ASSERT_EQ(profile.size(), 751u);
  EXPECT_NEAR(end[0], cp.horizontal_span_m, 1e-6 * 750);
  EXPECT_NEAR(end[1], cp.vertical_span_m, 1e-6 * 750);
  // the arch: the buoyant part rises above its ends' chord (the line is not a plain sag)
  double zmax_mid = -1e9;
  for (const auto& p : profile)
    if (p[0] > 300 && p[0] < 450) zmax_mid = std::max(zmax_mid, p[2]);
  EXPECT_GT(zmax_mid, profile[300][2] + 5.0);

  ln::LineStaticsProblem p;
  p.name = "steep-wave";
  p.segments = {
      {rod(800, ea, 0.3), 300, 20}, {rod(-1500, ea, 0.8), 150, 10}, {rod(800, ea, 0.3), 300, 20}};
  p.end_a_m = anchor;
  p.end_b_m = top;
  p.seabed = oc3_floor();
  p.seabed.depth_m = 1000;
  const auto r = ln::solve_line_statics(p);
  const Fairlead f = fairlead(r);
  double worst = 0;
  for (std::size_t n = 0; n < r.nodes_m.size(); ++n) {
    const auto& q = profile[static_cast<std::size_t>(std::lround(r.node_s_m[n]))];
    worst = std::max(worst, std::hypot(r.nodes_m[n].x() - anchor.x() - q[1],
                                       r.nodes_m[n].z() - anchor.z() - q[2]));
  }
  std::printf(
      "[statics] steep wave, 50 elements: H %.1f (catenary %.1f) V %.1f (%.1f) N; nodes within "
      "%.3f m of the ODE\n",
      f.h, sol.h_n, f.v, sol.v_n, worst);
  EXPECT_LT(rel(f.h, sol.h_n), 1e-3);
  EXPECT_LT(rel(f.v, sol.v_n), 1e-3);
  EXPECT_LT(worst, 0.05);
}

// A lazy wave: the heavy lower part rests on the floor from the anchor, the buoyant part
// arches, the upper part hangs from the top. From the catenary's touchdown (V = 0 there, the
// grounded part straight at tension H) the string's ODE must reach the top; the rod FE on
// its elastic floor must find the same forces.
TEST(LinesStatics, LazyWaveAgreesWithTheStringOde) {
  const double ea = 5e9, depth = 300;
  const std::vector<RefSegment> segs = {{350, 800, ea}, {150, -1500, ea}, {300, 800, ea}};
  const ln::Vec3 anchor(-600, 0, -depth), top(0, 0, -10);
  const ln::CatenaryProblem cp = plane_problem("lazy-wave", segs, anchor, top, true);
  const ln::CatenarySolution sol = ln::solve_catenary(cp);
  ASSERT_GT(sol.grounded_length_m, 10.0);
  ASSERT_LT(sol.grounded_length_m, 350.0);
  const double lg = sol.grounded_length_m;
  double z_hog = -1e9, z_sag = 1e9;
  const auto end =
      string_ode(segs, sol.h_n, lg, lg * (1 + sol.h_n / ea), 0.0, [&](double s, double, double z) {
        if (s > 350 && s < 500) z_hog = std::max(z_hog, z);
        if (s > 500) z_sag = std::min(z_sag, z);
      });
  std::printf(
      "[statics] lazy wave: catenary H %.1f V %.1f N, grounded %.2f m; the ODE ends %.2e m, "
      "%.2e m from the top; hog bend %.2f m, sag bend %.2f m above the floor\n",
      sol.h_n, sol.v_n, lg, end[0] - cp.horizontal_span_m, end[1] - cp.vertical_span_m, z_hog,
      z_sag);
  EXPECT_NEAR(end[0], cp.horizontal_span_m, 1e-5 * 800);
  EXPECT_NEAR(end[1], cp.vertical_span_m, 1e-5 * 800);
  EXPECT_GT(z_hog, z_sag + 5.0);  // a wave: the hog bend above the sag bend
  EXPECT_GT(z_sag, 0.0);          // and the sag bend off the floor

  ln::LineStaticsProblem p;
  p.name = "lazy-wave";
  p.segments = {
      {rod(800, ea, 0.3), 350, 35}, {rod(-1500, ea, 0.8), 150, 15}, {rod(800, ea, 0.3), 300, 30}};
  p.end_a_m = anchor;
  p.end_b_m = top;
  p.seabed = oc3_floor();
  p.seabed.depth_m = depth;
  const auto r = ln::solve_line_statics(p);
  const Fairlead f = fairlead(r);
  std::printf(
      "[statics] lazy wave, 80 elements: H %.1f (catenary %.1f) V %.1f (%.1f) N, grounded "
      "%.2f (%.2f) m\n",
      f.h, sol.h_n, f.v, sol.v_n, r.grounded_length_m, lg);
  EXPECT_LT(rel(f.h, sol.h_n), 2e-3);
  EXPECT_LT(rel(f.v, sol.v_n), 1e-3);
  EXPECT_NEAR(r.grounded_length_m, lg, 5.0);
}

TEST(LinesStatics, EndsSwappedAndRotatedGiveTheSameForces) {
  const auto base = ln::solve_line_statics(oc3_line(kOc3Length, 20));
  // the OC3 line at 120 degrees, numbered from the fairlead to the anchor
  auto p = oc3_line(kOc3Length, 20);
  const double c = std::cos(2.0943951023931953), s = std::sin(2.0943951023931953);
  p.end_a_m = ln::Vec3(kOc3FairR * c, kOc3FairR * s, kOc3FairZ);
  p.end_b_m = ln::Vec3(kOc3AnchorR * c, kOc3AnchorR * s, -kOc3Depth);
  const auto r = ln::solve_line_statics(p);
  const ln::Vec3 radial(c, s, 0);  // the fairlead is pulled outwards, towards the anchor
  EXPECT_NEAR(r.force_on_a_n.dot(radial), fairlead(base).h, 1e-6 * fairlead(base).h);
  EXPECT_NEAR(-r.force_on_a_n.z(), fairlead(base).v, 1e-6 * fairlead(base).h);
  EXPECT_NEAR(r.tension_a_n, base.tension_b_n, 1e-6 * base.tension_b_n);
  EXPECT_NEAR(r.grounded_length_m, base.grounded_length_m, 1e-3);
  EXPECT_NEAR(r.force_on_a_n.dot(ln::Vec3(-s, c, 0)), 0, 1e-6 * fairlead(base).h);
}

TEST(LinesStatics, LoadSteppingReachesTheSameEquilibrium) {
  ln::LineStaticsOptions opt;
  const auto one = ln::solve_line_statics(oc3_line(kOc3Length, 20), opt);
  opt.load_steps = 4;
  const auto four = ln::solve_line_statics(oc3_line(kOc3Length, 20), opt);
  EXPECT_EQ(one.load_steps, 1);
  EXPECT_EQ(four.load_steps, 4);
  EXPECT_LT((one.unknowns - four.unknowns)
                .cwiseQuotient(one.unknowns.cwiseAbs().cwiseMax(1.0))
                .lpNorm<Eigen::Infinity>(),
            1e-7);
}

TEST(LinesStatics, FailsClearlyWhenNewtonDoesNotConverge) {
  ln::LineStaticsOptions opt;
  opt.max_iterations = 1;
  opt.max_step_cuts = 1;
  opt.tolerance = 1e-30;  // unreachable
  try {
    ln::solve_line_statics(oc3_line(kOc3Length, 10), opt);
    FAIL() << "expected a NumericalError";
  } catch (const floatsweep::core::NumericalError& e) {
    EXPECT_EQ(e.component(), "line oc3");
    EXPECT_NE(e.detail().find("iteration"), std::string::npos) << e.what();
    EXPECT_NE(e.detail().find("residual"), std::string::npos) << e.what();
  }
}

TEST(LinesStatics, RejectsBadInputAndALineTooShort) {
  auto p = oc3_line(kOc3Length, 10);
  p.segments[0].length_m = 0;
  EXPECT_THROW(ln::solve_line_statics(p), std::invalid_argument);
  p = oc3_line(-5, 10);
  EXPECT_THROW(ln::solve_line_statics(p), std::invalid_argument);
  p = oc3_line(kOc3Length, 0);
  EXPECT_THROW(ln::solve_line_statics(p), std::invalid_argument);
  p = oc3_line(kOc3Length, -3);
  EXPECT_THROW(ln::solve_line_statics(p), std::invalid_argument);
  p = oc3_line(kOc3Length, 10);
  p.segments[0].rod.ea_n = 0;
  EXPECT_THROW(ln::solve_line_statics(p), std::invalid_argument);
  p.segments[0].rod.ea_n = -1e8;
  EXPECT_THROW(ln::solve_line_statics(p), std::invalid_argument);
  p = oc3_line(kOc3Length, 10);
  p.segments.clear();
  EXPECT_THROW(ln::solve_line_statics(p), std::invalid_argument);
  p = oc3_line(600, 10);  // 884.7 m between the ends
  try {
    ln::solve_line_statics(p);
    FAIL() << "a line too short must throw";
  } catch (const floatsweep::core::NumericalError& e) {
    EXPECT_EQ(e.component(), "line oc3");
    EXPECT_NE(e.detail().find("too short"), std::string::npos) << e.what();
  }
}

}  // namespace
