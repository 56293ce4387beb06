// A free rigid body on three FE lines in vacuum (no drag, no added mass, weight = m g, the
// body without hydrodynamics, no damping anywhere), released from a held offset: nothing does
// work on the system, so its energy
//   E = 1/2 nu^T M_b nu              (the body, nu = (v_b, omega_b) in body axes)
//     + 1/2 (q - q0)^T K (q - q0)    (the body's linear restoring)
//     + sum over lines of kinetic + strain + gravity + end springs (line_energy.hpp)
// must stay constant to the integrator's accuracy. The lines are asymmetric in azimuth, so a
// release in one DOF drives the others. Two releases: surge 6 m, nearly linear, where the
// trapezoidal-like rule (rho_inf = 1) conserves a quadratic energy exactly and only the Newton
// tolerance's share is left; and yaw 15 deg, where the fairleads swing 4 m about the body's
// axis and the error must fall at least as dt^2 (generalised alpha is second order). The
// body's weight and buoyancy act at one point and cancel; the energy is computed here from
// the state (the body's angular velocity from the Z-Y-X Euler angles written out below),
// independently of the engine's assembly.
#include <gtest/gtest.h>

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
using fs::core::Vec3;
using fs::core::VecX;

namespace {

constexpr double kGravity = 9.80665;                                       // the reader's default
constexpr double kMass = 2.0e5, kIxx = 3.0e6, kIyy = 4.0e6, kIzz = 5.0e6;  // kg, kg m^2
constexpr double kK33 = 4.0e5, kK44 = 3.0e6, kK55 = 4.0e6;                 // N/m, N m/rad
constexpr double kRopeMass = 20.0, kRopeEa = 2.0e7, kRopeLength = 150.0;   // kg/m, N, m
constexpr int kElements = 10;
constexpr double kAzimuthDeg[3] = {0.0, 110.0, 235.0};
constexpr double kFairleadRadius = 15.0, kFairleadZ = -5.0;  // body frame, m
constexpr double kAnchorRadius = 120.0, kAnchorZ = -100.0;   // m

Vec3 fairlead(int i) {
  const double a = kAzimuthDeg[i] * std::numbers::pi / 180;
  return {kFairleadRadius * std::cos(a), kFairleadRadius * std::sin(a), kFairleadZ};
}
Vec3 anchor(int i) {
  const double a = kAzimuthDeg[i] * std::numbers::pi / 180;
  return {kAnchorRadius * std::cos(a), kAnchorRadius * std::sin(a), kAnchorZ};
}

std::string case_text(double h, const std::string& dof, double offset) {
  std::ostringstream s;
  s.precision(17);
  auto point = [&](const Vec3& p) { s << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]"; };
  s << "floatsweep: 1\nname: body-on-lines-in-vacuum\nenvironment: {water_depth: 500}\n"
    << "line_types:\n  - {name: rope, diameter: 0.1, mass_per_length: " << kRopeMass
    << ", weight_in_water: " << kRopeMass * kGravity << ", ea: " << kRopeEa
    << ",\n     cd_normal: 0, cd_tangential: 0, ca_normal: 0, ca_tangential: 0}\n"
    << "bodies:\n  - name: b\n    mass: " << kMass << "\n    cog: [0, 0, 0]\n"
    << "    inertia: [[" << kIxx << ", 0, 0], [0, " << kIyy << ", 0], [0, 0, " << kIzz << "]]\n"
    << "    stiffness: [0, 0, " << kK33 << ", " << kK44 << ", " << kK55 << ", 0]\nlines:\n";
  for (int i = 0; i < 3; ++i) {
    s << "  - name: l" << i + 1 << "\n    end_a: {anchor: ";
    point(anchor(i));
    s << "}\n    end_b: {body: b, point: ";
    point(fairlead(i));
    s << "}\n    segments: [{type: rope, length: " << kRopeLength << ", elements: " << kElements
      << "}]\n";
  }
  s << "analysis:\n  type: decay\n  body: b\n  dof: " << dof << "\n  offset: " << offset
    << "\n  duration: 1\n";
  s << "  time_step: " << h << "\n  integrator: {rho_infinity: 1}\n"
    << "  newton: {tolerance: 1.0e-9, max_iterations: 60, reuse_tangent: false}\n";
  return s.str();
}

// Z-Y-X Euler angles (roll phi, pitch theta, yaw psi): R = Rz(psi) Ry(theta) Rx(phi) and the
// body-axes angular velocity omega_b = E_b(angles) d(angles)/dt.
Eigen::Matrix3d rotation(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(psi, Vec3::UnitZ()) * Eigen::AngleAxisd(theta, Vec3::UnitY()) *
          Eigen::AngleAxisd(phi, Vec3::UnitX()))
      .toRotationMatrix();
}
Vec3 body_rates(double phi, double theta, double dphi, double dtheta, double dpsi) {
  const double sf = std::sin(phi), cf = std::cos(phi), st = std::sin(theta), ct = std::cos(theta);
  return {dphi - dpsi * st, dtheta * cf + dpsi * sf * ct, -dtheta * sf + dpsi * cf * ct};
}

struct EnergyRun {
  double drift = 0;     // max |E - E0| / (the body's largest kinetic energy)
  double kinetic = 0;   // the body's largest kinetic energy, J
  double yaw_deg = 0;   // largest |yaw|
  double roll_deg = 0;  // largest |roll| (the coupling is exercised)
  double surge_m = 0;   // largest surge excursion from the start, m
};

// Released at rest from the held offset (dof, offset: m or deg).
EnergyRun run(double h, double t_end, const std::string& dof, double offset) {
  const auto c = fs::testing::case_from_yaml(case_text(h, dof, offset));
  auto sys = fs::engine::build::build_system(c);
  fs::engine::analysis::StaticOptions so;
  so.tolerance = 1e-12;
  const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q(), so);
  const VecX q0 = fs::engine::analysis::decay_start_held(sys, c, eq.q, so).q;
  const VecX v0 = VecX::Zero(sys.size());
  const fs::testing::Section sec{kRopeLength, kRopeMass, kRopeMass * kGravity, kRopeEa};
  const Eigen::Vector<double, 6> k_body(0, 0, kK33, kK44, kK55, 0);
  const int body = 0;  // the body's six coordinates come first (build_system)
  auto energy = [&](const VecX& q, const VecX& v, double* body_kinetic) {
    const Vec3 angles = q.segment<3>(body + 3), rates = v.segment<3>(body + 3);
    const Eigen::Matrix3d r = rotation(angles(0), angles(1), angles(2));
    const Vec3 w = body_rates(angles(0), angles(1), rates(0), rates(1), rates(2));
    const Vec3 vb = r.transpose() * v.segment<3>(body);
    const double kin = 0.5 * kMass * vb.squaredNorm() +
                       0.5 * (kIxx * w(0) * w(0) + kIyy * w(1) * w(1) + kIzz * w(2) * w(2));
    if (body_kinetic) *body_kinetic = kin;
    double e = kin;
    const Eigen::Vector<double, 6> dq = q.segment<6>(body);  // the case starts at zero
    e += 0.5 * dq.cwiseProduct(k_body).dot(dq);
    for (int i = 0; i < 3; ++i) {
      const auto& line = *sys.lines()[static_cast<std::size_t>(i)];
      // the end springs pull the end nodes to the anchor and to the body's fairlead now
      const Vec3 target_b = q.segment<3>(body) + r * fairlead(i) - fairlead(i);
      e += fs::testing::line_energy(line, sec, q, v, anchor(i), fairlead(i), target_b).total();
    }
    return e;
  };
  EnergyRun out;
  double e0 = 0;
  bool first = true;
  std::vector<std::pair<double, double>> history;  // (E, the body's kinetic energy)
  auto options = fs::testing::stepper_options(c.analysis);
  fs::testing::simulate(sys, options, q0, v0, h, t_end, [&](const fs::engine::time::Kinematics& s) {
    double kin = 0;
    const double e = energy(s.q, s.v, &kin);
    if (first) {
      e0 = energy(q0, v0, nullptr);
      first = false;
    }
    history.emplace_back(e, kin);
    out.kinetic = std::max(out.kinetic, kin);
    out.yaw_deg = std::max(out.yaw_deg, std::abs(s.q(body + 5)) * 180 / std::numbers::pi);
    out.roll_deg = std::max(out.roll_deg, std::abs(s.q(body + 3)) * 180 / std::numbers::pi);
    out.surge_m = std::max(out.surge_m, std::abs(s.q(body) - q0(body)));
  });
  for (const auto& [e, kin] : history) out.drift = std::max(out.drift, std::abs(e - e0));
  out.drift /= out.kinetic;
  return out;
}

TEST(CoupledEnergy, FreeBodyOnLinesInVacuumConservesEnergyToSecondOrder) {
  const double t_end = 20.0, h0 = 0.1;
  struct Release {
    const char* dof;
    double offset;  // m or deg
  };
  for (const Release& rel : {Release{"surge", 6.0}, Release{"yaw", 15.0}}) {
    std::vector<double> drift;
    for (const double h : {h0, h0 / 2, h0 / 4}) {
      const EnergyRun r = run(h, t_end, rel.dof, rel.offset);
      drift.push_back(r.drift);
      std::printf(
          "[coupled-energy] %s %.0f released, dt %.4f s, %.0f s: max |E - E0| / KE_max = %.3e "
          "(KE_max %.4g J; yaw up to %.2f deg, roll up to %.2f deg, surge up to %.2f m)\n",
          rel.dof, rel.offset, h, t_end, r.drift, r.kinetic, r.yaw_deg, r.roll_deg, r.surge_m);
      // the asymmetric lines couple the motions: the release moves every DOF
      EXPECT_GT(r.roll_deg, 0.01) << rel.dof;
      EXPECT_GT(r.yaw_deg, 0.01) << rel.dof;
      EXPECT_GT(r.surge_m, 0.005) << rel.dof;
    }
    if (rel.dof == std::string("surge")) {
      // Nearly linear: the rule conserves a quadratic energy exactly, so what is left is the
      // Newton tolerance's share (1e-9 of the residual's scale), whatever dt.
      for (const double d : drift) EXPECT_LT(d, 1e-6) << rel.dof;
      continue;
    }
    // A large rotation: second order at least. A force that is not the gradient of this
    // energy (a missing gyroscopic term, an end spring at the wrong point) leaves an error
    // that does not fall with dt.
    EXPECT_LT(drift[0], 1e-2) << rel.dof;
    for (std::size_t i = 1; i < drift.size(); ++i) {
      const double p = std::log2(drift[i - 1] / drift[i]);
      std::printf("[coupled-energy] %s: energy error order %.3f\n", rel.dof, p);
      EXPECT_GT(p, 1.8) << rel.dof << ": " << drift[i - 1] << " -> " << drift[i];
    }
  }
}

}  // namespace
