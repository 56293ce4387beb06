// The Newton tangents of a system with a line attached to a body, against central finite
// differences of the assembled residual: K = dR/dq (at rest: the velocity-dependent
// stiffness terms are left out on purpose, as in tangent_test.cpp), C = dR/dv, M = dR/da.
// Line columns are checked against their own norm, so the stiff end springs do not hide the
// line's own terms; the end nodes are perturbed by 1e-5 m only, since 5 cm would stretch the
// end springs to 2.5e8 N and bury the differences in round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/bodies/kinematics.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/finite_difference.hpp"

namespace fs = floatsweep;

namespace {

const char* kLineOnBody = R"(floatsweep: 1
name: line-tangent
environment: {water_depth: 200}
bodies:
  - name: buoy
    mass: 2.0e6
    cog: [1.5, -0.5, -2.0]
    radii_of_gyration: [8, 20, 21]
    position: [1, 2, -0.5, 0.05, -0.03, 0.4]
    stiffness: [1.0e5, 1.0e5, 2.0e6, 3.0e8, 4.0e8, 1.0e7]
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7, weight_in_water: 698.1, ea: 3.84e8,
     cd_normal: 1.6, cd_tangential: 0.1, ca_normal: 1.0, ca_tangential: 0.2}
lines:
  - name: l1
    end_a: {anchor: [250, 40, -150]}
    end_b: {body: buoy, point: [10, 3, -20]}
    segments: [{type: chain, length: 300, elements: 4}]
analysis: {type: dynamic, duration: 10, time_step: 0.1}
)";

// The same with bending stiffness and a rotational spring at both ends: the anchor's tangent
// clamped to a fixed direction, the body end's to a direction that turns with the body.
std::string with_rotational_springs() {
  std::string text = kLineOnBody;
  auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("ca_tangential: 0.2}", "ca_tangential: 0.2, ei: 2.0e7}");
  replace("end_a: {anchor: [250, 40, -150]}",
          "end_a: {anchor: [250, 40, -150], rotational_stiffness: 3.0e6, direction: [-1, 0.1, "
          "0.4]}");
  replace("end_b: {body: buoy, point: [10, 3, -20]}",
          "end_b: {body: buoy, point: [10, 3, -20], rotational_stiffness: 5.0e6, direction: "
          "[-0.6, -0.2, 1]}");
  return text;
}

using fs::core::MatX;
using fs::core::VecX;

double tangent_error(const fs::engine::build::System& sys, const VecX& q, const VecX& v,
                     const VecX& a, fs::testing::Wrt wrt, const MatX& analytic) {
  const MatX all = fs::testing::central_difference(sys, q, v, a, wrt);
  double worst = 0;
  for (int k = 0; k < sys.size(); ++k) {
    const VecX fd = all.col(k);
    const double norm = analytic.col(k).norm();
    if (norm == 0) {  // a column without terms (a lambda's rate): noise against the whole
      worst = std::max(worst, fd.norm() / analytic.norm());
      continue;
    }
    // body columns against the whole matrix (as tangent_test.cpp: the body's own tiny
    // velocity terms), line columns against their own norm
    const double e = (fd - analytic.col(k)).norm() / (k < 6 ? analytic.norm() : norm);
    worst = std::max(worst, e);
  }
  return worst;
}

void check_tangents(const std::string& yaml, const char* label) {
  const auto sys = fs::engine::build::build_system(fs::testing::case_from_yaml(yaml));
  const int n = sys.size();
  ASSERT_EQ(n, 6 + 8 * 5 - 1);
  // a perturbed state away from the catenary start, moving
  VecX q = sys.initial_q();
  VecX v(n), a(n);
  for (int i = 0; i < n; ++i) {
    const double u = std::sin(1.7 * i + 0.3);
    const int k = i - 6;
    const bool end_position = k >= 0 && (k < 6 || (k >= 32 && k < 38)) && k % 2 == 0;
    q(i) += (i < 6 ? 0.02 : (end_position ? 1e-5 : 0.05)) * u;
    v(i) = 0.3 * std::cos(0.9 * i) * (i < 6 && i >= 3 ? 0.1 : 1.0);
    a(i) = 0.05 * std::sin(2.3 * i) * (i < 6 && i >= 3 ? 0.1 : 1.0);
  }
  // the body end node follows the body point (end unknowns are offsets from its start)
  const fs::core::Vec3 p(10, 3, -20);
  const fs::core::Vec3 moved =
      fs::engine::bodies::point_position(fs::engine::bodies::make_pose(q.head<6>()), p) -
      fs::engine::bodies::point_position(fs::engine::bodies::make_pose(sys.initial_q().head<6>()),
                                         p);
  for (int i = 0; i < 3; ++i) q(6 + 32 + 2 * i) += moved(i);
  fs::engine::system::Assembly out = sys.make_assembly();
  out.reset(true);
  sys.assemble({q, v, a, 3.0, 1.0, false}, out);
  const double e_m = tangent_error(sys, q, v, a, fs::testing::Wrt::a, out.M.to_dense());
  const double e_c = tangent_error(sys, q, v, a, fs::testing::Wrt::v, out.C.to_dense());
  const VecX zero = VecX::Zero(n);
  out.reset(true);
  sys.assemble({q, zero, a, 3.0, 1.0, false}, out);
  const double e_k = tangent_error(sys, q, zero, a, fs::testing::Wrt::q, out.K.to_dense());
  // statics: the static part only
  out.reset(true);
  sys.assemble({q, zero, zero, 0.0, 0.0, true}, out);
  const MatX fd_static = fs::testing::central_difference(sys, q, zero, zero, fs::testing::Wrt::q,
                                                         /*statics=*/true);
  double e_ks = 0;
  const MatX k_static = out.K.to_dense();
  for (int k = 0; k < n; ++k) {
    e_ks = std::max(e_ks, (fd_static.col(k) - k_static.col(k)).norm() / k_static.col(k).norm());
  }
  std::printf("[tangent] %s: K %.2e (statics %.2e), C %.2e, M %.2e\n", label, e_k, e_ks, e_c, e_m);
  EXPECT_LT(e_m, 1e-6);
  EXPECT_LT(e_c, 1e-5);
  EXPECT_LT(e_k, 1e-5);
  EXPECT_LT(e_ks, 1e-5);
}

TEST(LinesSystemTangent, LineOnABodyMatchesFiniteDifferences) {
  check_tangents(kLineOnBody, "line on a body");
}

TEST(LinesSystemTangent, RotationalEndSpringsMatchFiniteDifferences) {
  check_tangents(with_rotational_springs(), "rotational end springs");
}

// A point attachment with added mass and drag at an inner node (its inertia in M, its drag
// against the node's velocity in C).
TEST(LinesSystemTangent, AttachmentHydrodynamicsMatchFiniteDifferences) {
  std::string text = kLineOnBody;
  const std::string at = "    segments: [{type: chain, length: 300, elements: 4}]\n";
  text.replace(text.find(at), at.size(),
               at + "    attachments: [{node: 2, mass: 500, weight_in_water: 2000, added_mass: "
                    "300, cd: 1.1, area: 0.8}]\n");
  check_tangents(text, "attachment hydrodynamics");
}

// A partial refresh of the tangent (Assembly::reset_blocks, used by the time stepper when only
// some lines converge slowly): the marked line's band and couplings are those of a whole
// evaluation at the new state; the bodies' block (to which the body, its hull loads and both
// lines' end springs add) and the unmarked line keep the values of the last evaluation; the
// residual is whole.
TEST(LinesSystemTangent, PartialEvaluationRefreshesOnlyTheMarkedLine) {
  std::string text = with_rotational_springs();
  text.replace(text.find("analysis:"), 0,
               "  - name: l2\n"
               "    end_a: {anchor: [-240, -60, -150]}\n"
               "    end_b: {body: buoy, point: [-9, -2, -20]}\n"
               "    segments: [{type: chain, length: 290, elements: 3}]\n");
  const auto sys = fs::engine::build::build_system(fs::testing::case_from_yaml(text));
  const int n = sys.size();
  ASSERT_EQ(sys.lines().size(), 2u);
  VecX q1 = sys.initial_q(), v = VecX::Zero(n), a = VecX::Zero(n);
  for (int i = 0; i < n; ++i) {
    v(i) = 0.2 * std::cos(0.7 * i);
    a(i) = 0.03 * std::sin(1.9 * i);
  }
  VecX q2 = q1;
  for (int i = 0; i < n; ++i) q2(i) += (i < 6 ? 0.01 : 0.03) * std::sin(1.3 * i + 0.2);

  fs::engine::system::Assembly last = sys.make_assembly();
  last.reset(true);
  sys.assemble({q1, v, a, 2.0, 1.0, false}, last);
  fs::engine::system::Assembly whole = sys.make_assembly();
  whole.reset(true);
  sys.assemble({q2, v, a, 2.0, 1.0, false}, whole);
  fs::engine::system::Assembly partial = last;  // the kept tangents
  partial.reset_blocks({0, 1});
  EXPECT_FALSE(partial.body_tangent());
  sys.assemble({q2, v, a, 2.0, 1.0, false}, partial);

  // (an unrefreshed line's residual comes from the residual-only kernel: equal to round-off)
  const VecX yardstick = whole.scale.array() + 1.0;
  EXPECT_LT((partial.residual - whole.residual).cwiseQuotient(yardstick).cwiseAbs().maxCoeff(),
            1e-13);
  EXPECT_LT((partial.scale - whole.scale).cwiseQuotient(yardstick).cwiseAbs().maxCoeff(), 1e-13);
  const fs::engine::solve::ArrowMatrix* got[3] = {&partial.K, &partial.C, &partial.M};
  const fs::engine::solve::ArrowMatrix* kept[3] = {&last.K, &last.C, &last.M};
  const fs::engine::solve::ArrowMatrix* fresh[3] = {&whole.K, &whole.C, &whole.M};
  for (int m = 0; m < 3; ++m) {
    SCOPED_TRACE("matrix " + std::string("KCM").substr(static_cast<std::size_t>(m), 1));
    EXPECT_EQ(got[m]->body, kept[m]->body);
    EXPECT_EQ(got[m]->blocks[0].band.to_dense(), kept[m]->blocks[0].band.to_dense());
    EXPECT_EQ(got[m]->blocks[0].lower_coupling, kept[m]->blocks[0].lower_coupling);
    EXPECT_EQ(got[m]->blocks[1].band.to_dense(), fresh[m]->blocks[1].band.to_dense());
    EXPECT_EQ(got[m]->blocks[1].lower_coupling, fresh[m]->blocks[1].lower_coupling);
    EXPECT_EQ(got[m]->blocks[1].upper_coupling, fresh[m]->blocks[1].upper_coupling);
  }
  // the states differ enough that a kept block is not also a fresh one
  EXPECT_GT((last.K.blocks[1].band.to_dense() - whole.K.blocks[1].band.to_dense()).norm(), 0.0);
  EXPECT_GT((last.K.body - whole.K.body).norm(), 0.0);
}

}  // namespace
