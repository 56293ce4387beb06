// A turret (docs/theory.md section 5b): a turntable whose yaw is one unknown of the bodies'
// block carries the lines, on a bearing about the hull's vertical axis through the turret
// point. Checked against references the solver does not share:
// - the mount's Jacobian and Hessian, and every Newton tangent of a system with a turret,
//   against central differences;
// - statics: a hull turned 30 deg by a constant yaw moment against a yaw spring K turns by
//   exactly M / K about its turret (the lines' net force and their moment about the free
//   turntable vanish), the turntable stays, and the lines' shapes and tensions are those of
//   the unturned equilibrium; the same lines on the hull itself twist and resist;
// - dynamics, frictionless: a constant yaw moment spins the hull as I psi'' = M
//   (psi = M t^2 / 2 I), and the lines and the turntable do not notice;
// - dynamics with the bearing's friction and damping: the hull reaches the rate at which
//   its damping and the bearing carry the moment, (B + c) w + M_f w / sqrt(w^2 + w_e^2) = M;
//   the bearing carries M - B w, the lines hold the turntable with that moment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/bodies/mount.hpp"
#include "engine/build/build_system.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/finite_difference.hpp"

namespace fs = floatsweep;
namespace bd = fs::engine::bodies;
using fs::core::MatX;
using fs::core::Vec3;
using fs::core::VecX;

namespace {

constexpr double kPi = std::numbers::pi;

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test text has no " + from);
  return text.replace(at, from.size(), to);
}

// ------------------------------------------------------------------ the mount's kinematics

// r(q) of a turntable point, for the central differences.
Vec3 point_at(const bd::Mount& m, const VecX& q, const Vec3& p, bool point) {
  const bd::MountPose mp = bd::make_mount_pose(m, q);
  return point ? bd::mount_point_position(mp, p) : Vec3(mp.hull.rot.R * (mp.rz * p));
}

TEST(TurretMount, JacobianAndHessianMatchFiniteDifferences) {
  bd::Mount m{0, 6, Vec3(63.0, -2.0, -20.0)};
  VecX q(7);
  q << 3.0, -4.0, -1.5, 0.07, -0.05, 0.6, 0.2;  // roll, pitch non-zero; theta = -0.4
  const Vec3 p(5.0, 4.0, -1.0), f(2.0e6, -0.7e6, 1.3e6);
  for (const bool point : {true, false}) {
    const bd::MountPose mp = bd::make_mount_pose(m, q);
    const bd::MountJacobian g = bd::mount_jacobian(mp, p, point);
    const bd::MountHessian h = bd::mount_hessian(mp, p, f, point);
    const double step = 1e-6;
    double eg = 0, eh = 0;
    for (int k = 0; k < 7; ++k) {
      VecX qp = q, qm = q;
      qp(k) += step;
      qm(k) -= step;
      const Vec3 dr = (point_at(m, qp, p, point) - point_at(m, qm, p, point)) / (2 * step);
      eg = std::max(eg, (dr - g.col(k)).norm() / g.norm());
      // d(G^T f)/dq_k = column k of the Hessian
      const auto gp = bd::mount_jacobian(bd::make_mount_pose(m, qp), p, point);
      const auto gm = bd::mount_jacobian(bd::make_mount_pose(m, qm), p, point);
      const Eigen::Matrix<double, 7, 1> dh = (gp - gm).transpose() * f / (2 * step);
      eh = std::max(eh, (dh - h.col(k)).norm() / h.norm());
    }
    EXPECT_LT(eg, 1e-8) << (point ? "point" : "direction");
    EXPECT_LT(eh, 1e-7) << (point ? "point" : "direction");
  }
  // a level hull: the turntable's points do not move with the hull's yaw about the turret
  // (d r / d psi is the turret point's own, e_z x R c) and turn with phi alone
  VecX level = q;
  level(3) = level(4) = 0.0;
  const bd::MountPose mp = bd::make_mount_pose(m, level);
  const bd::MountJacobian g = bd::mount_jacobian(mp, p);
  const Vec3 rc = mp.hull.rot.R * m.turret_point_m;
  EXPECT_LT((g.col(5) - Vec3::UnitZ().cross(rc)).norm(), 1e-12 * rc.norm());
  const Vec3 arm = bd::mount_point_position(mp, p) - (level.head<3>() + rc);
  EXPECT_LT((g.col(6) - Vec3::UnitZ().cross(arm)).norm(), 1e-12 * arm.norm());
}

// ------------------------------------------------------------------ the system's tangents

const char* kTangentCase = R"(floatsweep: 1
name: turret-tangent
environment: {water_depth: 200}
bodies:
  - name: hull
    mass: 2.0e7
    cog: [1.5, -0.5, -2.0]
    radii_of_gyration: [8, 40, 41]
    position: [1, 2, -0.5, 0.05, -0.03, 0.4]
    stiffness: [1.0e5, 1.0e5, 2.0e7, 3.0e9, 4.0e9, 1.0e7]
    turret: {point: [30, 0, -12], inertia_zz: 4.0e7,
             bearing: {damping: 3.0e6, friction_moment: 2.0e5}}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7, weight_in_water: 698.1, ea: 3.84e8,
     cd_normal: 1.6, cd_tangential: 0.1, ca_normal: 1.0, ca_tangential: 0.2, ei: 2.0e7}
lines:
  - name: l1
    end_a: {anchor: [280, 40, -200]}
    end_b: {body: hull, turret: true, point: [6, 3, -2], rotational_stiffness: 5.0e6,
            direction: [-0.6, -0.2, 1]}
    segments: [{type: chain, length: 330, elements: 4}]
analysis: {type: dynamic, duration: 10, time_step: 0.1}
)";

double column_error(const MatX& fd, const MatX& analytic, int body_columns) {
  double worst = 0;
  for (int k = 0; k < fd.cols(); ++k) {
    const double norm = analytic.col(k).norm();
    const double ref = (k < body_columns || norm == 0) ? analytic.norm() : norm;
    const double e = (fd.col(k) - analytic.col(k)).norm() / ref;
    worst = std::max(worst, e);
  }
  return worst;
}

TEST(TurretTangent, EveryTangentMatchesFiniteDifferences) {
  const auto sys = fs::engine::build::build_system(fs::testing::case_from_yaml(kTangentCase));
  const int n = sys.size(), nb = sys.body_size();
  ASSERT_EQ(nb, 7);
  ASSERT_EQ(sys.dof_name(6), "body hull turret yaw");
  VecX q = sys.initial_q(), v(n), a(n);
  for (int i = 0; i < n; ++i) {
    const double u = std::sin(1.7 * i + 0.3);
    // the end nodes' positions barely (their springs are stiff), as lines_system_tangent_test
    const int k = i - nb;
    const bool end_position = k >= 0 && (k < 6 || (k >= 32 && k < 38)) && k % 2 == 0;
    q(i) += (i < nb ? 0.02 : (end_position ? 1e-5 : 0.05)) * u;
    v(i) = 0.3 * std::cos(0.9 * i) * (i >= 3 && i < nb ? 0.01 : 1.0);
    a(i) = 0.05 * std::sin(2.3 * i) * (i >= 3 && i < nb ? 0.1 : 1.0);
  }
  // the turntable's end node follows its point (the end unknowns are offsets from the start)
  const Vec3 p(6, 3, -2);
  const bd::Mount mount{0, 6, Vec3(30, 0, -12)};
  const Vec3 moved = bd::mount_point_position(bd::make_mount_pose(mount, q), p) -
                     bd::mount_point_position(bd::make_mount_pose(mount, sys.initial_q()), p);
  for (int i = 0; i < 3; ++i) q(nb + 32 + 2 * i) += moved(i);
  // the bearing's relative rate inside the friction's regularisation and outside it
  for (const double rate : {3e-4, 5e-3}) {
    v(6) = v(5) + rate;
    fs::engine::system::Assembly out = sys.make_assembly();
    out.reset(true);
    sys.assemble({q, v, a, 3.0, 1.0, false}, out);
    const MatX m = out.M.to_dense(), c = out.C.to_dense();
    const double e_m =
        column_error(fs::testing::central_difference(sys, q, v, a, fs::testing::Wrt::a), m, nb);
    const double e_c =
        column_error(fs::testing::central_difference(sys, q, v, a, fs::testing::Wrt::v), c, nb);
    std::printf("[turret tangent] bearing rate %.0e rad/s: M %.2e, C %.2e\n", rate, e_m, e_c);
    EXPECT_LT(e_m, 1e-6);
    EXPECT_LT(e_c, 1e-5);
    EXPECT_GT(std::abs(c(6, 6)), 3.0e6);  // the bearing's damping is there
  }
  const VecX zero = VecX::Zero(n);
  fs::engine::system::Assembly out = sys.make_assembly();
  out.reset(true);
  sys.assemble({q, zero, a, 3.0, 1.0, false}, out);
  const double e_k = column_error(
      fs::testing::central_difference(sys, q, zero, a, fs::testing::Wrt::q), out.K.to_dense(), nb);
  out.reset(true);
  sys.assemble({q, zero, zero, 0.0, 0.0, true}, out);
  const MatX ks = out.K.to_dense();
  const double e_ks = column_error(
      fs::testing::central_difference(sys, q, zero, zero, fs::testing::Wrt::q, true), ks, nb);
  std::printf("[turret tangent] K %.2e, statics K %.2e\n", e_k, e_ks);
  EXPECT_LT(e_k, 1e-5);
  EXPECT_LT(e_ks, 1e-5);
  EXPECT_GT(std::abs(ks(6, 6)), 0.0);  // the line holds the turntable's yaw
}

// ------------------------------------------------------------------ statics: turned by 30 deg

// An FPSO-sized hull (the dissertation's, campaigns/examples/fpso-turret.yaml) held in yaw by
// a spring K, its turret 91.45 m forward of the reference point and 19.6 m down; three chains
// from anchors around the turret to stoppers on a 7 m radius. Roll and pitch are held so that
// the turned hull is the unturned one rotated exactly (a trimmed turntable would tilt the other
// way when turned).
constexpr double kYawSpring = 1.0e9;  // N m/rad
const Vec3 kTurret(91.45, 0.0, -19.6);

std::string fpso_case(double yaw_moment_n_m, bool turret) {
  std::string text = R"(floatsweep: 1
name: turret-statics
environment: {water_depth: 300}
bodies:
  - name: fpso
    mass: 2.4e8
    radii_of_gyration: [14.77, 77.47, 79.30]
    hydrostatics: [0, 0, 1.347e8, 0, 0, 0]
    fixed_dofs: [roll, pitch]
    stiffness: [0, 0, 0, 0, 0, YAWSPRING]
    loads: [{constant: [0, 0, 0, 0, 0, MOMENT]}]
TURRET
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 165, weight_in_water: 1406, ea: 7.95e8}
lines:
)";
  text = replace(text, "MOMENT", std::to_string(yaw_moment_n_m));
  text = replace(text, "YAWSPRING", std::to_string(kYawSpring));
  text = replace(text, "TURRET\n", turret ? "    turret: {point: [91.45, 0, -19.6]}\n" : "");
  // 10, 130 and 250 deg: no symmetry about x
  for (int i = 0; i < 3; ++i) {
    const double a = (10.0 + 120.0 * i) * kPi / 180.0;
    const Vec3 stopper(7.0 * std::cos(a), 7.0 * std::sin(a), 0.0);
    const Vec3 anchor = kTurret + Vec3(600.0 * std::cos(a), 600.0 * std::sin(a), 0.0);
    char line[400];
    const Vec3 p = turret ? stopper : Vec3(kTurret + stopper);
    std::snprintf(line, sizeof line,
                  "  - name: l%d\n    end_a: {anchor: [%.6f, %.6f, -300]}\n"
                  "    end_b: {body: fpso,%s point: [%.6f, %.6f, %.6f]}\n"
                  "    segments: [{type: chain, length: 750, elements: 12}]\n",
                  i + 1, anchor.x(), anchor.y(), turret ? " turret: true," : "", p.x(), p.y(),
                  p.z());
    text += line;
  }
  return text + "analysis: {type: static}\n";
}

struct Static {
  fs::engine::build::System sys;
  fs::engine::analysis::StaticResult res;
};

Static statics(const std::string& yaml) {
  Static s{fs::engine::build::build_system(fs::testing::case_from_yaml(yaml)), {}};
  s.res = fs::engine::analysis::solve_statics(s.sys, s.sys.initial_q());
  return s;
}

// The turret point's global position in the state q.
Vec3 turret_position(const VecX& q) {
  return bd::point_position(bd::make_pose(q.head<6>()), kTurret);
}

TEST(TurretStatics, HullTurnedThirtyDegreesLeavesTheLinesAsTheyWere) {
  const double moment = kYawSpring * kPi / 6.0;
  const Static rest = statics(fpso_case(0.0, true));
  const Static turned = statics(fpso_case(moment, true));
  const VecX& q0 = rest.res.q;
  const VecX& q1 = turned.res.q;
  std::printf("[turret statics] iterations: at rest %d, turned %d\n", rest.res.iterations,
              turned.res.iterations);
  // the hull turns by M / K (no other yaw moment on it), the turntable stays
  // (to the round-off of the end springs, 1e3 EA / L_e, on the turntable's row: ~1 N m
  // against the lines' yaw stiffness about the turret, ~1e7 N m/rad)
  EXPECT_NEAR(q1(5), kPi / 6.0, 1e-9);
  EXPECT_NEAR(q0(6), 0.0, 1e-6);
  EXPECT_NEAR(q1(6), 0.0, 1e-6);
  // the hull swings about its turret: the turret point stays where it was
  EXPECT_LT((turret_position(q1) - turret_position(q0)).norm(), 1e-6);
  EXPECT_GT((q1.head<2>() - q0.head<2>()).norm(), 40.0);  // 2 x 91.45 sin 15 deg = 47.3 m
  // every line as it was: end tensions and every node
  for (std::size_t l = 0; l < rest.sys.lines().size(); ++l) {
    const auto* a = rest.sys.lines()[l];
    const auto* b = turned.sys.lines()[l];
    EXPECT_NEAR(b->tension_b(q1), a->tension_b(q0), 1e-6 * a->tension_b(q0)) << a->name();
    EXPECT_NEAR(b->tension_a(q1), a->tension_a(q0), 1e-6 * a->tension_a(q0)) << a->name();
    double moved = 0;
    for (int n = 0; n <= a->elements(); ++n)
      moved = std::max(moved, (b->node_position(q1, n) - a->node_position(q0, n)).norm());
    EXPECT_LT(moved, 1e-5) << a->name();
  }
  // The lines on the hull itself turn with it and resist: the hull turns less than M / K and
  // the tensions change (the check above is not one that any answer passes).
  const Static rigid = statics(fpso_case(moment, false));
  const Static rigid_rest = statics(fpso_case(0.0, false));
  EXPECT_GT(kPi / 6.0 - rigid.res.q(5), 1e-3);
  double change = 0;
  for (std::size_t l = 0; l < rigid.sys.lines().size(); ++l) {
    const double t0 = rigid_rest.sys.lines()[l]->tension_b(rigid_rest.res.q);
    change = std::max(change, std::abs(rigid.sys.lines()[l]->tension_b(rigid.res.q) - t0) / t0);
  }
  std::printf("[turret statics] lines on the hull: yaw %.2f deg, tensions change by %.1f %%\n",
              rigid.res.q(5) * 180 / kPi, 100 * change);
  EXPECT_GT(change, 1e-3);
}

// ------------------------------------------------------------------ dynamics

// A hull with its turret on the vertical through its reference point (its yaw then moves no
// turntable point), heave, roll and pitch held; three chains at 0, 120 and 240 deg to
// stoppers on a 10 m radius. The yaw moment acts from t = 0 on the equilibrium without it.
constexpr double kHullYawInertia = 1.0e7 * 30.0 * 30.0;  // m k_z^2, kg m^2

std::string spinning_case(double moment, const std::string& bearing, const std::string& damping) {
  std::string text = R"(floatsweep: 1
name: turret-spin
environment: {water_depth: 200}
bodies:
  - name: hull
    mass: 1.0e7
    radii_of_gyration: [10, 10, 30]
    hydrostatics: [0, 0, 1.0e7, 0, 0, 0]
    fixed_dofs: [heave, roll, pitch]
DAMPING    turret: {point: [0, 0, -10], inertia_zz: 2.0e6BEARING}
LOADSline_types:
  - {name: chain, diameter: 0.12, mass_per_length: 290, weight_in_water: 2500, ea: 1.2e9,
     cd_normal: 2.4, cd_tangential: 1.15, ca_normal: 1.0, ca_tangential: 0.5}
lines:
)";
  text = replace(text, "DAMPING", damping);
  text = replace(text, "BEARING", bearing);
  text = replace(text, "LOADS",
                 moment != 0.0
                     ? "    loads: [{constant: [0, 0, 0, 0, 0, " + std::to_string(moment) + "]}]\n"
                     : "");
  for (int i = 0; i < 3; ++i) {
    const double a = 120.0 * i * kPi / 180.0;
    char line[400];
    std::snprintf(line, sizeof line,
                  "  - name: l%d\n    end_a: {anchor: [%.6f, %.6f, -200]}\n"
                  "    end_b: {body: hull, turret: true, point: [%.6f, %.6f, 0]}\n"
                  "    segments: [{type: chain, length: 420, elements: 10}]\n",
                  i + 1, 350.0 * std::cos(a), 350.0 * std::sin(a), 10.0 * std::cos(a),
                  10.0 * std::sin(a));
    text += line;
  }
  return text + "analysis: {type: dynamic, duration: 40, time_step: 0.1}\n";
}

struct Run {
  explicit Run(const fs::model::Case& c) : sys(fs::engine::build::build_system(c)), rec(sys) {}
  fs::engine::build::System sys;
  fs::engine::analysis::Recorder rec;
  fs::engine::analysis::TimeDomainResult result;
  VecX q0;  ///< the equilibrium without the moment, where the run starts
  std::vector<double> values(const std::string& path) const {
    for (const auto& d : rec.datasets())
      if (d.path == path) return d.values;
    return {};
  }
};

// The case with `moment`, started from the equilibrium without it.
std::unique_ptr<Run> spin(double moment, const std::string& bearing, const std::string& damping) {
  const auto at_rest = fs::testing::case_from_yaml(spinning_case(0.0, bearing, damping));
  const auto rest_sys = fs::engine::build::build_system(at_rest);
  const auto c = fs::testing::case_from_yaml(spinning_case(moment, bearing, damping));
  auto run = std::make_unique<Run>(c);
  run->q0 = fs::engine::analysis::solve_statics(rest_sys, rest_sys.initial_q()).q;
  run->result = fs::engine::analysis::run_time_domain(run->sys, c.analysis, run->q0, run->rec);
  return run;
}

TEST(TurretDynamics, FrictionlessBearingLetsTheHullSpinFreely) {
  // 30 deg in 40 s: psi = M t^2 / (2 I)
  const double moment = 2.0 * kHullYawInertia * (kPi / 6.0) / (40.0 * 40.0);
  const auto run = spin(moment, "", "");
  ASSERT_FALSE(run->result.failure) << run->result.failure->what();
  const auto& t = run->rec.time_s();
  const auto motion = run->values("bodies/hull/motion");
  const auto turret = run->values("bodies/hull/turret");
  const auto t1 = run->values("lines/l1/tension_b");
  ASSERT_EQ(turret.size(), 3 * t.size());
  double e_yaw = 0, turntable = 0, bearing = 0, tension = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double exact = moment * t[i] * t[i] / (2.0 * kHullYawInertia);
    e_yaw = std::max(e_yaw, std::abs(motion[6 * i + 5] - exact));
    turntable = std::max(turntable, std::abs(turret[3 * i]));
    bearing = std::max(bearing, std::abs(turret[3 * i + 2]));
    tension = std::max(tension, std::abs(t1[i] - t1[0]) / t1[0]);
  }
  std::printf(
      "[turret dynamics] frictionless: yaw %.2f deg at 40 s, error %.1e rad; turntable %.1e rad, "
      "tension change %.1e\n",
      motion[6 * (t.size() - 1) + 5] * 180 / kPi, e_yaw, turntable, tension);
  EXPECT_NEAR(motion[6 * (t.size() - 1) + 5], kPi / 6.0, 1e-4);
  EXPECT_LT(e_yaw, 1e-5 * kPi / 6.0 + 1e-7);
  EXPECT_LT(turntable, 1e-9);
  EXPECT_EQ(bearing, 0.0);
  EXPECT_LT(tension, 1e-8);
}

// The lines' yaw moment about the turret's axis on the turntable (N m) in the state q.
double lines_moment(const fs::engine::build::System& sys, const VecX& q) {
  const Vec3 axis_point = bd::point_position(bd::make_pose(q.head<6>()), Vec3(0, 0, -10));
  // (the turret's axis is vertical: roll and pitch are held)
  double m = 0;
  for (const auto* l : sys.lines()) {
    const Vec3 arm = l->node_position(q, l->elements()) - axis_point;
    m += arm.cross(l->force_b(q)).z();
  }
  return m;
}

TEST(TurretDynamics, BearingFrictionCarriesTheMoment) {
  const double moment = 2.0e7, b = 2.0e9;            // N m, N m s/rad (the hull's yaw damping)
  const double friction = 1.0e6, c_bearing = 2.0e7;  // N m, N m s/rad
  char bearing[120], damping[120];
  std::snprintf(bearing, sizeof bearing,
                ",\n             bearing: {damping: %g, friction_moment: %g}", c_bearing, friction);
  std::snprintf(damping, sizeof damping, "    damping: {linear: [0, 0, 0, 0, 0, %g]}\n", b);
  const auto run = spin(moment, bearing, damping);
  ASSERT_FALSE(run->result.failure) << run->result.failure->what();
  // the terminal rate: (B + c) w + M_f w / sqrt(w^2 + w_e^2) = M (scalar Newton; the
  // turntable's own rate is negligible against the hull's)
  const double we = fs::engine::bodies::kBearingSlipRate_rad_s;
  double w = (moment - friction) / (b + c_bearing);
  for (int k = 0; k < 20; ++k) {
    const double s = std::sqrt(w * w + we * we);
    const double f = (b + c_bearing) * w + friction * w / s - moment;
    w -= f / (b + c_bearing + friction * we * we / (s * s * s));
  }
  const auto& t = run->rec.time_s();
  const std::size_t last = t.size() - 1;
  const auto motion = run->values("bodies/hull/motion");
  const auto turret = run->values("bodies/hull/turret");
  // Means over the second half: the turntable sticks to the hull for the first 12 s (until
  // the lines' moment reaches the friction), then slips and rocks gently on its lines (period
  // ~15 s, +-0.002 rad) about where the bearing's moment holds it.
  std::size_t half = 0;
  while (t[half] < 20.0) ++half;
  const double rate = (motion[6 * last + 5] - motion[6 * half + 5]) / (t[last] - t[half]);
  double m_b = 0, yaw = 0;  // m_b on the turntable: it resists theta' = -w
  for (std::size_t i = half; i <= last; ++i) {
    m_b += turret[3 * i + 2] / static_cast<double>(last - half + 1);
    yaw += turret[3 * i] / static_cast<double>(last - half + 1);
  }
  // The lines' moment on the turntable at its mean yaw: the lines' own equilibrium with the
  // hull and the turntable held there, their end forces at their arms.
  VecX q = run->q0;
  for (int k = 0; k < 6; ++k) q(k) = motion[6 * last + static_cast<std::size_t>(k)];
  q(6) = yaw;
  fs::engine::analysis::StaticOptions held;
  held.hold = {0, 1, 2, 3, 4, 5, 6};
  const VecX q_lines = fs::engine::analysis::solve_statics(run->sys, q, held).q;
  const double m_lines = lines_moment(run->sys, q_lines);
  std::printf(
      "[turret dynamics] friction: rate %.6f rad/s (closed form %.6f), bearing %.4e N m (M - B w "
      "= %.4e, lines %.4e), turntable %.4f rad\n",
      rate, w, m_b, moment - b * w, m_lines, yaw);
  EXPECT_NEAR(rate, w, 2e-3 * w);
  // the hull: the bearing carries what its damping does not; the turntable: the lines hold it
  EXPECT_NEAR(-m_b, moment - b * w, 5e-3 * (moment - b * w));
  EXPECT_NEAR(m_lines, m_b, 1e-2 * std::abs(m_b));
  // the turntable turns a quarter as far as the hull, and no further  EXPECT_LT(std::abs(yaw),
  // 0.1);
  EXPECT_LT(std::abs(turret[3 * last] - yaw), 0.005);
}

}  // namespace
