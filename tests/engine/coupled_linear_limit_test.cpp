// The linear limit of a coupled system: a body on three catenary chains, released at rest from
// a small held offset (its lines and other DOFs at their equilibrium with it), must move as the
// linearised system does,
//   (M + A) x'' + K x = 0,   x(0) = x0,  x'(0) = 0,
//   x(t) = sum_k phi_k cos(omega_k t) phi_k^T (M + A) x0   (phi_k mass-normalised),
// with M + A from the case's numbers and K the quasi-static stiffness of the body on its lines,
// computed here by central differences of the static restoring force (the body's six
// coordinates held at +-delta each, the lines re-equilibrated; the body's own springs in it).
// The eigenvalue problem is solved in the test (Eigen), independently of the time stepping.
// The chains have no drag, no added mass and little mass (0.3 % of the body's), the floor no
// damper, and the body no damping: the decay is undamped and the linear solution holds to the
// lines' inertia and the motion's nonlinearity, both small at these amplitudes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "engine/analysis/decay.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/line_energy.hpp"

namespace fs = floatsweep;
using fs::core::VecX;
using Vec6 = Eigen::Vector<double, 6>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

namespace {

constexpr double kMass = 2.0e7;                                 // kg
const Vec6 kInertia(kMass, kMass, kMass, 4.0e9, 6.0e9, 5.0e9);  // kg, kg m^2 (cog at origin)
const Vec6 kAdded(1.0e7, 1.0e7, 2.0e7, 2.0e9, 3.0e9, 1.0e9);    // kg, kg m^2
const Vec6 kSprings(0.0, 0.0, 3.0e6, 2.0e8, 5.0e8, 0.0);        // N/m, N m/rad

std::string vec(const Vec6& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << v(0);
  for (int i = 1; i < 6; ++i) s << ", " << v(i);
  s << "]";
  return s.str();
}

std::string case_text(const std::string& dof, double offset) {
  std::ostringstream s;
  s.precision(17);
  s << "floatsweep: 1\nname: linear-limit\n"
    << "environment: {water_depth: 200, seabed: {damping: 0}}\n"
    << "line_types:\n  - {name: chain, diameter: 0.08, mass_per_length: 30, "
       "weight_in_water: 250, ea: 4.0e8,\n     cd_normal: 0, cd_tangential: 0, ca_normal: 0, "
       "ca_tangential: 0}\n"
    << "bodies:\n  - name: b\n    mass: " << kMass << "\n    cog: [0, 0, 0]\n"
    << "    inertia: [[" << kInertia(3) << ", 0, 0], [0, " << kInertia(4) << ", 0], [0, 0, "
    << kInertia(5) << "]]\n"
    << "    added_mass: [";
  for (int i = 0; i < 6; ++i) {
    s << (i ? ", " : "") << "[";
    for (int j = 0; j < 6; ++j) s << (j ? ", " : "") << (i == j ? kAdded(i) : 0.0);
    s << "]";
  }
  s << "]\n    stiffness: " << vec(kSprings) << "\nlines:\n";
  for (int i = 0; i < 3; ++i) {
    const double a = (15.0 + 120.0 * i) * std::numbers::pi / 180;  // off the axes: coupling
    s << "  - name: l" << i + 1 << "\n    end_a: {anchor: [" << 600 * std::cos(a) << ", "
      << 600 * std::sin(a) << ", -200]}\n    end_b: {body: b, point: [" << 10 * std::cos(a) << ", "
      << 10 * std::sin(a) << ", -10]}\n"
      << "    segments: [{type: chain, length: 650, elements: 20}]\n";
  }
  s << "analysis:\n  type: decay\n  body: b\n  dof: " << dof << "\n  offset: " << offset
    << "\n  duration: 1\n  time_step: 0.1\n"
    << "  newton: {tolerance: 1.0e-9}\n";
  return s.str();
}

// The body's generalised restoring force (N, N m) with its six coordinates at q's values and
// the lines in equilibrium with them.
Vec6 restoring(const fs::engine::build::System& sys, const VecX& q) {
  fs::engine::analysis::StaticOptions so;
  so.tolerance = 1e-12;
  so.hold = {0, 1, 2, 3, 4, 5};
  const VecX qs = fs::engine::analysis::solve_statics(sys, q, so).q;
  auto a = sys.make_assembly();
  a.reset(false);
  const VecX zero = VecX::Zero(sys.size());
  sys.assemble({qs, zero, zero, 0.0, 1.0, true}, a);
  return a.residual.head<6>();
}

TEST(CoupledLinearLimit, SmallDecaysFollowTheLinearisedSystemsModes) {
  struct Release {
    const char* dof;
    double offset;  // m or deg
    int k;          // its coordinate
  };
  for (const Release& rel : {Release{"surge", 0.5, 0}, Release{"heave", 0.1, 2},
                             Release{"pitch", 0.2, 4}, Release{"yaw", 0.3, 5}}) {
    const auto c = fs::testing::case_from_yaml(case_text(rel.dof, rel.offset));
    auto sys = fs::engine::build::build_system(c);
    fs::engine::analysis::StaticOptions so;
    so.tolerance = 1e-12;
    const VecX eq = fs::engine::analysis::solve_statics(sys, sys.initial_q(), so).q;

    // K by central differences of the restoring force
    Mat6 k;
    for (int j = 0; j < 6; ++j) {
      const double d = j < 3 ? 1e-3 : 1e-5;  // m, rad
      VecX qp = eq, qm = eq;
      qp(j) += d;
      qm(j) -= d;
      k.col(j) = (restoring(sys, qp) - restoring(sys, qm)) / (2 * d);
    }
    const Mat6 ks = 0.5 * (k + k.transpose());
    EXPECT_LT((k - ks).norm(), 1e-3 * k.norm()) << "a conservative system: K symmetric";
    const Mat6 m = (kInertia + kAdded).asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> eig(ks, m);
    ASSERT_EQ(eig.info(), Eigen::Success);
    const Vec6 omega2 = eig.eigenvalues();
    ASSERT_GT(omega2.minCoeff(), 0.0) << "stable";
    const Mat6 phi = eig.eigenvectors();  // phi^T M phi = I

    // the decay from the held offset
    const VecX q0 = fs::engine::analysis::decay_start_held(sys, c, eq, so).q;
    const Vec6 x0 = (q0 - eq).head<6>();
    const Vec6 modal = phi.transpose() * m * x0;
    // two and a half cycles of the mode that carries most of the released DOF's motion
    int dominant = 0;
    (phi.row(rel.k).transpose().cwiseProduct(modal)).cwiseAbs().maxCoeff(&dominant);
    const double period = 2 * std::numbers::pi / std::sqrt(omega2(dominant));
    const double duration = 2.5 * period;
    double worst = 0;
    fs::testing::simulate(
        sys, fs::testing::stepper_options(c.analysis), q0, VecX::Zero(sys.size()),
        c.analysis.time_step_s, duration, [&](const fs::engine::time::Kinematics& st) {
          Vec6 lin = Vec6::Zero();
          for (int i = 0; i < 6; ++i)
            lin += phi.col(i) * modal(i) * std::cos(std::sqrt(omega2(i)) * st.t_s);
          const double sim = st.q(rel.k) - eq(rel.k);
          worst = std::max(worst, std::abs(sim - lin(rel.k)));
        });
    std::printf(
        "[linear-limit] %s %.2f released: the mode's period %.2f s (%.1f cycles in %.0f s); "
        "largest |x - x_linear| %.3e of the offset\n",
        rel.dof, rel.offset, period, duration / period, duration, worst / std::abs(x0(rel.k)));
    EXPECT_LT(worst, 0.02 * std::abs(x0(rel.k))) << rel.dof;
  }
}

}  // namespace
