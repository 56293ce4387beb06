// The Newton tangents of the assembled system against central finite differences of its
// residual: M = dR/da and C = dR/dv everywhere, K = dR/dq at rest (velocity-dependent
// stiffness terms are left out of K on purpose: they change Newton's rate, not the answer).
#include <gtest/gtest.h>

#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/finite_difference.hpp"

namespace fs = floatsweep;

namespace {

const char* kTwoBodies = R"(floatsweep: 1
name: tangent
environment: {water_depth: 100}
bodies:
  - name: a
    mass: 2.0e6
    cog: [1.5, -0.5, -2.0]
    radii_of_gyration: [8, 20, 21]
    position: [1, 2, -0.5, 3, -2, 40]
    stiffness: [0, 0, 2.0e6, 3.0e8, 4.0e8, 1.0e7]
    added_mass: [[1.0e5, 0, 0, 0, 2.0e5, 0], [0, 2.0e5, 0, 0, 0, 0], [0, 0, 3.0e6, 0, 0, 0],
                 [0, 0, 0, 5.0e7, 0, 0], [2.0e5, 0, 0, 0, 6.0e7, 0], [0, 0, 0, 0, 0, 7.0e7]]
    damping: {linear: [1.0e5, 2.0e5, 3.0e5, 1.0e7, 2.0e7, 3.0e7],
              quadratic: [4.0e4, 5.0e4, 6.0e4, 1.0e6, 2.0e6, 3.0e6]}
  - name: b
    mass: 1.0e6
    radii_of_gyration: [6, 15, 16]
    position: [-120, 5, 0.2, -1, 1.5, -20]
    stiffness: [0, 0, 1.0e6, 1.0e8, 2.0e8, 0]
added_mass_coupling:
  - {a: a, b: b, matrix: [1.0e4, 2.0e4, 3.0e4, 4.0e5, 5.0e5, 6.0e5]}
connections:
  - {name: hawser, kind: spring, a: {body: a, point: [-50, 1, 3]}, b: {body: b, point: [40, -2, 3]},
     stiffness: 2.0e4, unstretched_length: 10, damping: 3.0e3}
  - {name: mooring, kind: spring, a: {body: a, point: [50, 3, -10]}, b: {anchor: [400, 30, -90]},
     stiffness: 1.0e5, unstretched_length: 300, tension_only: false, damping: 1.0e4}
analysis: {type: dynamic, duration: 10, time_step: 0.1}
)";

using fs::core::MatX;
using fs::core::VecX;

// Relative error of an analytic tangent against central differences in one set of unknowns.
double tangent_error(const fs::engine::build::System& sys, const VecX& q, const VecX& v,
                     const VecX& a, fs::testing::Wrt wrt, const MatX& analytic) {
  return (fs::testing::central_difference(sys, q, v, a, wrt) - analytic).norm() / analytic.norm();
}

TEST(Tangent, MatchesFiniteDifferencesOfTheResidual) {
  const auto c = fs::testing::case_from_yaml(kTwoBodies);
  const auto sys = fs::engine::build::build_system(c);
  const int n = sys.size();
  VecX q = sys.initial_q();
  VecX v(n), a(n);
  for (int i = 0; i < n; ++i) {
    v(i) = (i % 3 == 0 ? 0.3 : -0.2) * (i < 6 ? 1.0 : 0.5) * (i % 6 >= 3 ? 0.1 : 1.0);
    a(i) = (i % 2 == 0 ? 0.05 : -0.04) * (i % 6 >= 3 ? 0.1 : 1.0);
  }
  fs::engine::system::Assembly out = sys.make_assembly();
  out.reset(true);
  sys.assemble({q, v, a, 3.0, 1.0, false}, out);
  EXPECT_LT(tangent_error(sys, q, v, a, fs::testing::Wrt::a, out.M.to_dense()), 1e-7);
  EXPECT_LT(tangent_error(sys, q, v, a, fs::testing::Wrt::v, out.C.to_dense()), 1e-5);

  const VecX zero = VecX::Zero(n);
  out.reset(true);
  sys.assemble({q, zero, a, 3.0, 1.0, false}, out);
  EXPECT_LT(tangent_error(sys, q, zero, a, fs::testing::Wrt::q, out.K.to_dense()), 1e-5);
}

}  // namespace

// An applied moment fixed in global axes on a body at large angles: its generalised force
// (R E_b)^T m turns with the angles, and K carries that (statics and dynamics alike).
TEST(Tangent, AppliedMomentTurnsWithTheAngles) {
  const char* text = R"(floatsweep: 1
name: moment
environment: {water_depth: 100}
bodies:
  - name: a
    mass: 2.0e6
    cog: [1.5, -0.5, -2.0]
    radii_of_gyration: [8, 20, 21]
    position: [1, 2, -0.5, 25, -30, 40]
    stiffness: [1.0e5, 1.0e5, 2.0e6, 3.0e8, 4.0e8, 1.0e7]
    loads:
      - {constant: [1.0e5, -2.0e5, 3.0e4, 4.0e7, -3.0e7, 5.0e7]}
      - {harmonic: {amplitude: [0, 0, 0, 1.0e7, 2.0e7, -1.0e7], period: 10.0, phase: 0.3}}
analysis: {type: dynamic, duration: 10, time_step: 0.1}
)";
  const auto sys = fs::engine::build::build_system(fs::testing::case_from_yaml(text));
  const VecX q = sys.initial_q(), zero = VecX::Zero(sys.size());
  for (const bool statics : {true, false}) {
    fs::engine::system::Assembly out = sys.make_assembly();
    out.reset(true);
    sys.assemble({q, zero, zero, statics ? 0.0 : 3.0, statics ? 0.0 : 1.0, statics}, out);
    const MatX k = out.K.to_dense();
    const MatX fd =
        fs::testing::central_difference(sys, q, zero, zero, fs::testing::Wrt::q, statics);
    // the moment's part of K is 1e-1 of the whole here: leaving it out fails by far
    EXPECT_LT((fd - k).norm() / k.norm(), 1e-7) << (statics ? "statics" : "dynamics");
  }
}
