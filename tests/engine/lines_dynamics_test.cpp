// Dynamics of finite-element lines in the coupled system, against independent references:
//   1. the time integrator's order: generalised-alpha is second order for every rho_inf, so
//      the error of a line driven by a smooth prescribed end motion falls as dt^2;
//   2. energy conservation of a free, undamped line in vacuum (kinetic + strain + gravity +
//      end springs, computed here from the state with the Hermite interpolation written out
//      below): its error falls as dt^2 with rho_inf = 1, and rho_inf < 1 only removes energy;
//   3. the small-oscillation periods of a hanging chain against the closed form in Bessel
//      functions (derived below), with a point mass at its foot because the model cannot
//      leave a line end free;
//   4. the public path (statics, run_time_domain, Recorder) gives the same tensions with the
//      arrow and the sparse-LU Newton solvers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "engine/analysis/recorder.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/analysis/time_domain.hpp"
#include "engine/build/build_system.hpp"
#include "engine/lines/line_component.hpp"
#include "engine/lines/rod_element.hpp"
#include "engine/loads/applied_load.hpp"
#include "engine/time/generalized_alpha.hpp"
#include "io/case_reader.hpp"
#include "tests/engine/case_text.hpp"
#include "tests/engine/line_energy.hpp"

namespace fs = floatsweep;
namespace ln = fs::engine::lines;
using fs::core::Vec3;
using fs::core::VecX;

namespace {

constexpr double kGravity = 9.80665;  // the reader's default (environment.gravity)

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

using fs::testing::consistent_lambdas;
using fs::testing::Energy;
using fs::testing::hermite;
using fs::testing::Interpolated;
using fs::testing::line_energy;
using fs::testing::node_index;
using fs::testing::node_position;
using fs::testing::node_tangent;
using fs::testing::quadratic_basis;
using fs::testing::Section;
using fs::testing::simulate;
using fs::testing::stepper_options;

fs::engine::analysis::StaticResult statics(const fs::engine::build::System& sys, double tol) {
  fs::engine::analysis::StaticOptions so;
  so.tolerance = tol;
  return fs::engine::analysis::solve_statics(sys, sys.initial_q(), so);
}

double order(double coarse_error, double fine_error) {
  return std::log2(coarse_error / fine_error);
}

// ---------------------------------------------------------------- 1. order in time
// A 110 m rope from an anchor to a fairlead 100 m away, in water (drag and added mass on),
// the fairlead moved by a prescribed harmonic a sin(2 pi t / T) (phase -90 deg) ramped in
// over the whole run, 1/2 (1 - cos(pi t / 4 s)): the end's displacement, velocity and
// acceleration all start at zero, so the exact solution is smooth from t = 0.
constexpr double kRopeLength = 110.0, kRopeMass = 20.0, kRopeWeight = 120.0, kRopeEa = 2.0e7;

std::string driven_rope_case(double rho_inf, double tolerance, bool reuse,
                             const std::string& solver) {
  return R"(floatsweep: 1
name: driven-rope
environment: {water_depth: 200}
line_types:
  - {name: rope, diameter: 0.1, mass_per_length: )" +
         num(kRopeMass) + ", weight_in_water: " + num(kRopeWeight) + ", ea: " + num(kRopeEa) +
         R"(,
     cd_normal: 1.2, cd_tangential: 0.2, ca_normal: 1.0, ca_tangential: 0.1}
lines:
  - name: l
    end_a: {anchor: [0, 0, -100]}
    end_b:
      prescribed:
        point: [60, 0, -20]
        harmonic: {amplitude: [3, 1.5, 1], period: 5, phase: -90}
    segments: [{type: rope, length: )" +
         num(kRopeLength) + R"(, elements: 10}]
analysis:
  type: dynamic
  duration: 4
  time_step: 0.04
  ramp: 4
  integrator: {rho_infinity: )" +
         num(rho_inf) + "}\n  newton: {tolerance: " + num(tolerance) +
         ", max_iterations: 60, reuse_tangent: " + (reuse ? "true" : "false") +
         ", solver: " + solver + "}\n";
}

struct DrivenResult {
  Vec3 mid;                   // mid node position at t_end, m
  double tension_b;           // fairlead tension at t_end as the line reports it, N
  double consistent_b;        // from the lambda consistent with the step-end positions, N
  std::vector<Vec3> history;  // mid node position every 0.04 s, m
};

DrivenResult run_driven(double rho_inf, double h, double t_end) {
  // Full Newton to 1e-9 (it lands far below). A tighter tolerance is out of reach at the
  // finest step: the round-off of the inertia terms grows as 1 / dt^2 (2e-10 at 2.5 ms).
  const auto c = fs::testing::case_from_yaml(driven_rope_case(rho_inf, 1e-9, false, "arrow"));
  auto sys = fs::engine::build::build_system(c);
  const auto eq = statics(sys, 1e-12);
  const auto& line = *sys.lines().front();
  const int mid = line.elements() / 2;
  const Vec3 ref_a(0, 0, -100), ref_b(60, 0, -20);
  DrivenResult out;
  const long every = std::lround(0.04 / h);
  long count = 0;
  const auto end = simulate(sys, stepper_options(c.analysis), eq.q, VecX::Zero(sys.size()), h,
                            t_end, [&](const fs::engine::time::Kinematics& s) {
                              if (++count % every == 0)
                                out.history.push_back(node_position(line, s.q, mid, ref_a, ref_b));
                            });
  out.mid = node_position(line, end.q, mid, ref_a, ref_b);
  out.tension_b = line.tension_b(end.q);
  const Section sec{kRopeLength, kRopeMass, kRopeWeight, kRopeEa};
  const Eigen::VectorXd lam = consistent_lambdas(line, sec, end.q, ref_a, ref_b);
  out.consistent_b = lam(lam.size() - 1) * node_tangent(line, end.q, line.elements()).norm();
  return out;
}

TEST(LinesDynamics, DrivenLineConvergesAtSecondOrderInTime) {
  const double t_end = 4.0, h0 = 0.04;
  for (const double rho : {1.0, 0.8}) {
    const DrivenResult ref = run_driven(rho, h0 / 16, t_end);
    std::vector<double> e_pos, e_hist, e_con, e_ten;
    for (const double h : {h0, h0 / 2, h0 / 4}) {
      const DrivenResult r = run_driven(rho, h, t_end);
      e_pos.push_back((r.mid - ref.mid).norm());
      double worst = 0;
      for (std::size_t i = 0; i < r.history.size(); ++i)
        worst = std::max(worst, (r.history[i] - ref.history[i]).norm());
      e_hist.push_back(worst);
      e_con.push_back(std::abs(r.consistent_b - ref.consistent_b));
      e_ten.push_back(std::abs(r.tension_b - ref.tension_b));
    }
    // The reference has its own error, (1/16)^2 of the coarsest: the expected ratios are
    // (1 - 1/256) / (1/4 - 1/256) and (1/4 - 1/256) / (1/16 - 1/256), orders 2.02 and 2.07.
    std::printf(
        "[lines-dyn] order in time, rho_inf %.1f, dt %.3f/%.3f/%.3f s (reference %.4f s):\n"
        "[lines-dyn]   mid node at 4 s: error %.3e %.3e %.3e m, orders %.3f %.3f\n"
        "[lines-dyn]   mid node, max over 0-4 s: %.3e %.3e %.3e m, orders %.3f %.3f\n"
        "[lines-dyn]   fairlead tension from the step-end positions: %.3e %.3e %.3e N, "
        "orders %.3f %.3f (T %.1f N)\n"
        "[lines-dyn]   fairlead tension as reported (step-end lambda): %.3e %.3e %.3e N, "
        "orders %.3f %.3f\n",
        rho, h0, h0 / 2, h0 / 4, h0 / 16, e_pos[0], e_pos[1], e_pos[2], order(e_pos[0], e_pos[1]),
        order(e_pos[1], e_pos[2]), e_hist[0], e_hist[1], e_hist[2], order(e_hist[0], e_hist[1]),
        order(e_hist[1], e_hist[2]), e_con[0], e_con[1], e_con[2], order(e_con[0], e_con[1]),
        order(e_con[1], e_con[2]), ref.consistent_b, e_ten[0], e_ten[1], e_ten[2],
        order(e_ten[0], e_ten[1]), order(e_ten[1], e_ten[2]));
    for (const auto* e : {&e_pos, &e_hist, &e_con}) {
      for (std::size_t i = 1; i < e->size(); ++i) {
        const double p = order((*e)[i - 1], (*e)[i]);
        EXPECT_GT(p, 1.8) << "rho_inf " << rho;
        EXPECT_LT(p, 2.2) << "rho_inf " << rho;
      }
    }
    // The reported tension converges too, and is the more accurate one at these steps, but
    // not at a clean rate: lambda at the step's end is extrapolated from the intermediate
    // point, and the unresolved axial and end-spring modes (omega dt >> 1) set its error.
    EXPECT_LT(e_ten[1], e_ten[0]);
    EXPECT_LT(e_ten[2], e_ten[1]);
    // the errors stand well clear of the Newton tolerance's reach
    EXPECT_GT(e_pos[2], 1e-7);
  }
}

// ---------------------------------------------------------------- 2. energy
// A 50 m chain slack between an anchor and a point 40 m away at the same depth, in vacuum
// (no drag, no added mass, weight = m g, the line clear of the sea floor). The second end is
// carried 10 m sideways in 2 s by a prescribed motion with zero velocity and acceleration at
// both ends of the move (the smooth step 10 x^3 - 15 x^4 + 6 x^5) and then held: from then
// on nothing does work on the line, and its energy (line_energy) must stay constant while it
// swings through and out of its plane.
constexpr double kChainMass = 10.0, kChainLength = 50.0, kChainEa = 1.0e6;
constexpr double kDriveTime = 2.0, kDriveOffset = 10.0;

double smooth_step(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (10 - 15 * x + 6 * x * x);
}

// The drive as a time series, written to a temporary file (removed by the caller).
std::string drive_csv() {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("floatsweep_lines_dyn_drive_" + std::to_string(::getpid()) + ".csv"))
                               .string();
  std::ofstream f(path);
  f << "time, x, y, z\n";
  const int n = 4000;  // every 0.5 ms: linear interpolation within 2e-6 m of the smooth step
  for (int i = 0; i <= n; ++i) {
    const double t = kDriveTime * i / n;
    f << num(t) << ", 0, " << num(kDriveOffset * smooth_step(t / kDriveTime)) << ", 0\n";
  }
  f << "1000, 0, " << num(kDriveOffset) << ", 0\n";
  return path;
}

std::string swinging_chain_case(double rho_inf, const std::string& csv) {
  return R"(floatsweep: 1
name: swinging-chain
environment: {water_depth: 500}
line_types:
  - {name: chain, diameter: 0.05, mass_per_length: )" +
         num(kChainMass) + ", weight_in_water: " + num(kChainMass * kGravity) +
         ", ea: " + num(kChainEa) + R"(}
lines:
  - name: l
    end_a: {anchor: [0, 0, -50]}
    end_b: {prescribed: {point: [40, 0, -50], time_series: )" +
         csv + R"(}}
    segments: [{type: chain, length: 50, elements: 10}]
analysis:
  type: dynamic
  duration: 6
  time_step: 0.04
  integrator: {rho_infinity: )" +
         num(rho_inf) + R"(}
  newton: {tolerance: 1.0e-9, max_iterations: 60, reuse_tangent: false}
)";
}

struct EnergyRun {
  // after the drive, relative to the kinetic energy KE1 at its end: max (E - E1), max (E1 - E)
  double max_gain = 0, max_loss = 0;
  double final_change = 0;  // (E(t_end) - E1) / KE1
  double naive_drift = 0;   // max |E - E1| / KE1 with the strain energy int EA/2 e^2 ds
  double kinetic1 = 0, swing_deg = 0;
};

EnergyRun run_energy(double rho_inf, double h, double t_end) {
  const std::string csv = drive_csv();
  const auto c = fs::testing::case_from_yaml(swinging_chain_case(rho_inf, csv));
  std::filesystem::remove(csv);
  auto sys = fs::engine::build::build_system(c);
  const auto eq = statics(sys, 1e-12);
  const auto& line = *sys.lines().front();
  const Vec3 ref_a(0, 0, -50), ref_b(40, 0, -50), held_b(0, kDriveOffset, 0);
  const Section sec{kChainLength, kChainMass, kChainMass * kGravity, kChainEa};
  const Vec3 chord = (ref_b + held_b - ref_a).normalized();
  const Vec3 side = Vec3::UnitZ().cross(chord).normalized();
  const int mid = line.elements() / 2;
  EnergyRun out;
  double e1 = 0, naive1 = 0;
  bool started = false;
  simulate(sys, stepper_options(c.analysis), eq.q, VecX::Zero(sys.size()), h, t_end,
           [&](const fs::engine::time::Kinematics& s) {
             if (s.t_s < kDriveTime - 1e-9) return;
             const Energy en = line_energy(line, sec, s.q, s.v, ref_a, ref_b, held_b);
             if (!started) {
               started = true;
               e1 = en.total();
               naive1 = en.naive_total();
               out.kinetic1 = en.kinetic;
               return;
             }
             const double de = (en.total() - e1) / out.kinetic1;
             out.max_gain = std::max(out.max_gain, de);
             out.max_loss = std::max(out.max_loss, -de);
             out.final_change = de;
             out.naive_drift =
                 std::max(out.naive_drift, std::abs(en.naive_total() - naive1) / out.kinetic1);
             // the mid node's swing about the chord, out of the chord's vertical plane
             const Vec3 r = node_position(line, s.q, mid, ref_a, ref_b) - ref_a;
             const Vec3 off = r - r.dot(chord) * chord;
             out.swing_deg = std::max(out.swing_deg, std::atan2(std::abs(off.dot(side)), -off.z()) *
                                                         180 / std::numbers::pi);
           });
  return out;
}

TEST(LinesDynamics, FreeLineInVacuumConservesEnergyToSecondOrder) {
  const double t_end = 6.0, h0 = 0.04;
  std::vector<double> drift;
  for (const double h : {h0, h0 / 2, h0 / 4}) {
    const EnergyRun r = run_energy(1.0, h, t_end);
    drift.push_back(std::max(r.max_gain, r.max_loss));
    std::printf(
        "[lines-dyn] energy, 4 s of free swing after the drive, rho_inf 1, dt %.3f s: "
        "max |E - E1| / KE1 = %.3e (gain %.3e, loss %.3e); KE1 %.0f J, swing %.1f deg; with "
        "int EA/2 e^2 as the strain energy: %.3e\n",
        h, drift.back(), r.max_gain, r.max_loss, r.kinetic1, r.swing_deg, r.naive_drift);
    EXPECT_GT(r.swing_deg, 15.0);  // a large, nonlinear swing
  }
  EXPECT_LT(drift[0], 1e-2);
  for (std::size_t i = 1; i < drift.size(); ++i) {
    const double p = order(drift[i - 1], drift[i]);
    std::printf("[lines-dyn] energy error order %.3f\n", p);
    EXPECT_NEAR(p, 2.0, 0.3) << drift[i - 1] << " -> " << drift[i];
  }

  // Numerical damping: rho_inf < 1 only takes energy out (of the high modes). At 0.8 the
  // trapezoidal rule's own O(dt^2) error still shows (an excursion above E1, smaller than at
  // rho_inf = 1); at 0.5 the dissipation dominates and the energy never rises.
  for (const double rho : {0.8, 0.5}) {
    const EnergyRun r = run_energy(rho, h0, t_end);
    std::printf(
        "[lines-dyn] energy after the drive, rho_inf %.1f, dt %.3f s: max gain %.3e, max loss "
        "%.3e, final change %.3e (of KE1)\n",
        rho, h0, r.max_gain, r.max_loss, r.final_change);
    EXPECT_LT(r.max_gain, drift[0]) << "rho_inf " << rho;
    if (rho <= 0.5) {
      EXPECT_LT(r.max_gain, 0.01 * drift[0]);
      EXPECT_LT(r.final_change, -0.1 * drift[0]);
    }
  }
}

// ---------------------------------------------------------------- 3. hanging chain
// A uniform chain (mass mu per length, weight w = mu g) hanging from a fixed point. The model
// cannot leave a line end free (every end is an anchor, a body point or prescribed), so the
// foot is tied to a small body free in surge, sway and heave: a point mass M carrying a
// downward load P = M g (its weight: the body's buoyancy is left at its default, which
// balances its own weight, and a constant load puts it back). Closed form for small lateral
// motion y(xi, t), xi the arc length up from the foot:
//   mu y_tt = (T y_xi)_xi,  T = P + w xi = w (xi + a),  a = P / w,
//   foot: M y_tt = P y_xi (xi = 0),  top: y = 0 (xi = L).
// With z = xi + a and y = Y(z) cos(omega t): (z Y')' + beta^2 Y = 0, beta^2 = mu omega^2 / w,
// solved by Y = A J0(2 beta sqrt z) + B Y0(2 beta sqrt z), dY/dz = -beta / sqrt z (A J1 + B Y1).
// The top gives A J0(u_L) + B Y0(u_L) = 0 (u_L = 2 beta sqrt(L + a)), the foot
//   M omega^2 (A J0 + B Y0)(u_a) - w beta sqrt a (A J1 + B Y1)(u_a) = 0,  u_a = 2 beta sqrt a;
// the frequencies are the roots of their determinant. For M, a -> 0 (Y0 and Y1 unbounded at
// 0, so B -> 0) they become J0(2 beta sqrt L) = 0: omega_n = (j_0n / 2) sqrt(g / L).
struct HangingChain {
  double length, mu, w, tip_mass, tip_load;
  double a() const { return tip_load / w; }
  double beta(double omega) const { return omega * std::sqrt(mu / w); }
  double determinant(double omega) const {
    const double b = beta(omega), ul = 2 * b * std::sqrt(length + a()), ua = 2 * b * std::sqrt(a());
    const double foot_j = tip_mass * omega * omega * std::cyl_bessel_j(0.0, ua) -
                          w * b * std::sqrt(a()) * std::cyl_bessel_j(1.0, ua);
    const double foot_y = tip_mass * omega * omega * std::cyl_neumann(0.0, ua) -
                          w * b * std::sqrt(a()) * std::cyl_neumann(1.0, ua);
    return std::cyl_bessel_j(0.0, ul) * foot_y - std::cyl_neumann(0.0, ul) * foot_j;
  }
  // the n-th root (1-based): a scan, then bisection
  double omega(int n) const {
    const double scale = std::sqrt(w / (mu * length)), step = 1e-3 * scale;
    double lo = step, f_lo = determinant(lo);
    int found = 0;
    for (double hi = 2 * step; hi < 20 * scale; hi += step) {
      const double f_hi = determinant(hi);
      if ((f_lo < 0) != (f_hi < 0) && ++found == n) {
        for (int it = 0; it < 100; ++it) {
          const double mid = 0.5 * (lo + hi), f_mid = determinant(mid);
          if ((f_mid < 0) == (f_lo < 0)) {
            lo = mid;
          } else {
            hi = mid;
          }
        }
        return 0.5 * (lo + hi);
      }
      lo = hi;
      f_lo = f_hi;
    }
    return std::nan("");
  }
  // mode shape Y at height xi above the foot and dY/dxi (A = Y0(u_L), B = -J0(u_L))
  std::pair<double, double> shape(double omega, double xi) const {
    const double b = beta(omega), ul = 2 * b * std::sqrt(length + a());
    const double ca = std::cyl_neumann(0.0, ul), cb = -std::cyl_bessel_j(0.0, ul);
    const double z = xi + a(), u = 2 * b * std::sqrt(z);
    const double y = ca * std::cyl_bessel_j(0.0, u) + cb * std::cyl_neumann(0.0, u);
    const double dy =
        -b / std::sqrt(z) * (ca * std::cyl_bessel_j(1.0, u) + cb * std::cyl_neumann(1.0, u));
    return {y, dy};
  }
};

// n-th positive zero of J0, by bisection around McMahon's (n - 1/4) pi.
double bessel_j0_zero(int n) {
  const double guess = (n - 0.25) * std::numbers::pi;
  double lo = guess - 0.5, hi = guess + 0.5;
  const bool lo_negative = std::cyl_bessel_j(0.0, lo) < 0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((std::cyl_bessel_j(0.0, mid) < 0) == lo_negative) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

TEST(LinesDynamics, HangingChainClosedFormReducesToBesselZeros) {
  // the reference itself: a vanishing foot mass gives the free chain's j_0n / 2 sqrt(g / L)
  const HangingChain free{10.0, 10.0, 10.0 * kGravity, 1e-9, 1e-9 * kGravity};
  const double j[3] = {2.404825557695773, 5.520078110286311, 8.653727912911012};  // A&S 9.5
  for (int n = 1; n <= 3; ++n) {
    EXPECT_NEAR(bessel_j0_zero(n), j[n - 1], 1e-12);
    const double closed = 0.5 * j[n - 1] * std::sqrt(kGravity / free.length);
    EXPECT_NEAR(free.omega(n) / closed, 1.0, 1e-4) << "mode " << n;
  }
  // a heavy foot (M >> chain) tends to the simple pendulum sqrt(g / L)
  const HangingChain heavy{10.0, 10.0, 10.0 * kGravity, 1e5, 1e5 * kGravity};
  EXPECT_NEAR(heavy.omega(1) / std::sqrt(kGravity / heavy.length), 1.0, 1e-3);
}

constexpr double kHangingEa = 1.0e6;  // strain 1e-3 at the top: 0.05 % longer on average

// The foot body starts where the chain's stretch puts it, (P L + w L^2 / 2) / EA below the
// unstretched length. Placed at the unstretched length, the catenary start puts the lower
// half in compression (a vertical line between points its own length apart), and statics
// converges to a spurious, unstable equilibrium: the last element hooked back on itself in
// compression (lambda = -2 P at the foot), which blows up in the first second of dynamics.
// Newton to 1e-6 (relative to each row's forces): the foot's sway forces are a fraction of a
// newton, and the round-off of its end spring (2e9 N/m) times the coordinates' last digit
// is already 1e-8 of them.
std::string hanging_chain_case(const HangingChain& ch, int elements) {
  const double top = -1.0;  // near the origin: the foot body's coordinates stay small
  const double stretch =
      (ch.tip_load * ch.length + 0.5 * ch.w * ch.length * ch.length) / kHangingEa;
  return R"(floatsweep: 1
name: hanging-chain
environment: {water_depth: 500}
bodies:
  - name: foot
    mass: )" +
         num(ch.tip_mass) +
         R"(
    radii_of_gyration: [0.1, 0.1, 0.1]
    position: [0, 0, )" +
         num(top - ch.length - stretch) + R"(, 0, 0, 0]
    fixed_dofs: [roll, pitch, yaw]
    loads: [{constant: [0, 0, )" +
         num(-ch.tip_load) + R"(, 0, 0, 0]}]
line_types:
  - {name: chain, diameter: 0.05, mass_per_length: )" +
         num(ch.mu) + ", weight_in_water: " + num(ch.w) + ", ea: " + num(kHangingEa) + R"(}
lines:
  - name: chain
    end_a: {anchor: [0, 0, )" +
         num(top) + R"(]}
    end_b: {body: foot, point: [0, 0, 0]}
    segments: [{type: chain, length: )" +
         num(ch.length) + ", elements: " + std::to_string(elements) + R"(}]
analysis:
  type: dynamic
  duration: 40
  time_step: 0.02
  newton: {tolerance: 1.0e-6, max_iterations: 60, reuse_tangent: false}
)";
}

// Mean period between up-crossings of zero, linear interpolation between samples.
double measured_period(const std::vector<double>& t, const std::vector<double>& x, int* count) {
  std::vector<double> up;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < 0 && x[i] >= 0)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * -x[i - 1] / (x[i] - x[i - 1]));
  }
  *count = static_cast<int>(up.size());
  if (up.size() < 2) return std::nan("");
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

TEST(LinesDynamics, HangingChainPeriodsMatchBesselClosedForm) {
  // 10 m of 10 kg/m chain, nearly inextensible (EA 1e7 N: strain 1e-4 at the top), 20
  // elements; the foot mass 5 % of the chain's.
  const HangingChain ch{10.0, 10.0, 10.0 * kGravity, 5.0, 5.0 * kGravity};
  const int elements = 20;
  const auto c = fs::testing::case_from_yaml(hanging_chain_case(ch, elements));
  for (int mode = 1; mode <= 2; ++mode) {
    auto sys = fs::engine::build::build_system(c);
    // the foot's heave row: its end spring (2e10 N/m) times the round-off of the body's
    // coordinate leaves ~1e-8 of the 49 N foot load, so 1e-10 is out of reach
    const auto eq = statics(sys, 1e-8);
    const auto& line = *sys.lines().front();
    const double omega = ch.omega(mode), period = 2 * std::numbers::pi / omega;
    // start in the mode: sway velocity v_foot Y(xi) / Y(0) along the chain
    const double v_foot = 0.02;  // m/s: an amplitude v_foot / omega of a few mm
    const double y_foot = ch.shape(omega, 0.0).first;
    VecX v0 = VecX::Zero(sys.size());
    for (int n = 0; n <= line.elements(); ++n) {
      const double xi = ch.length * (1.0 - static_cast<double>(n) / line.elements());
      const auto [y, dy] = ch.shape(omega, xi);
      v0(node_index(line, n, 2)) = v_foot * y / y_foot;
      v0(node_index(line, n, 3)) = -v_foot * dy / y_foot;  // d/ds = -d/dxi
    }
    v0(1) = v_foot;  // the foot body's sway
    const double h = period / 200;
    std::vector<double> t, y;
    simulate(sys, stepper_options(c.analysis), eq.q, v0, h, 6 * period,
             [&](const fs::engine::time::Kinematics& s) {
               t.push_back(s.t_s);
               y.push_back(s.q(1) - eq.q(1));
             });
    int crossings = 0;
    const double measured = measured_period(t, y, &crossings);
    const double free_chain =
        2 * std::numbers::pi / (0.5 * bessel_j0_zero(mode) * std::sqrt(kGravity / ch.length));
    std::printf(
        "[lines-dyn] hanging chain mode %d (%d elements, foot mass %.0f %% of the chain's): "
        "period %.5f s, closed form %.5f s (error %.2e); the free chain's %.5f s\n",
        mode, elements, 100 * ch.tip_mass / (ch.mu * ch.length), measured, period,
        measured / period - 1, free_chain);
    EXPECT_GE(crossings, 5);
    EXPECT_NEAR(measured / period, 1.0, 5e-3) << "mode " << mode;
  }
}

// ---------------------------------------------------------------- 4. solvers
TEST(LinesDynamics, ArrowAndSparseLuGiveTheSameTensions) {
  std::vector<std::vector<double>> tensions[2];
  for (int k = 0; k < 2; ++k) {
    // the case's defaults apart from the solver and a tolerance that leaves no doubt which
    // Newton iterate ends a step: modified Newton (reuse_tangent), rho_inf 0.8
    const auto c = fs::testing::case_from_yaml(
        driven_rope_case(0.8, 1e-10, false, k == 0 ? "arrow" : "sparse_lu"));
    ASSERT_EQ(c.analysis.newton_solver,
              k == 0 ? fs::model::NewtonSolver::arrow : fs::model::NewtonSolver::sparse_lu);
    auto sys = fs::engine::build::build_system(c);
    fs::engine::analysis::StaticOptions so;
    so.tolerance = 1e-11;
    so.solver =
        k == 0 ? fs::engine::solve::SolverKind::arrow : fs::engine::solve::SolverKind::sparse_lu;
    const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q(), so);
    fs::engine::analysis::Recorder rec(sys);
    const auto run = fs::engine::analysis::run_time_domain(sys, c.analysis, eq.q, rec);
    ASSERT_FALSE(run.failure.has_value()) << run.failure->what();
    for (const auto& d : rec.datasets())
      if (d.path.rfind("lines/", 0) == 0) tensions[k].push_back(d.values);
  }
  ASSERT_EQ(tensions[0].size(), 2u);
  ASSERT_EQ(tensions[1].size(), 2u);
  double worst = 0, t_min = 1e300, t_max = 0;
  for (std::size_t d = 0; d < 2; ++d) {
    ASSERT_EQ(tensions[0][d].size(), tensions[1][d].size());
    for (std::size_t i = 0; i < tensions[0][d].size(); ++i) {
      const double a = tensions[0][d][i], b = tensions[1][d][i];
      worst = std::max(worst, std::abs(a - b) / std::abs(a));
      t_min = std::min(t_min, a);
      t_max = std::max(t_max, a);
    }
  }
  std::printf(
      "[lines-dyn] arrow vs sparse_lu: %zu samples x 2 ends, tensions %.1f .. %.1f N, largest "
      "relative difference %.2e\n",
      tensions[0][0].size(), t_min, t_max, worst);
  EXPECT_GT(t_max - t_min, 0.05 * t_max);  // the run is dynamic, not a constant
  EXPECT_LT(worst, 1e-9);
}

// 5. The waves' kinematics are taken where the Gauss points are: the cubic Hermite
//    interpolation of the nodes (written out above) at the Gauss abscissae; the time they take
//    is reported (and nothing in calm water).
TEST(LinesDynamics, WavesAreEvaluatedAtTheGaussPointsAndTimed) {
  auto text = [](const std::string& waves) {
    return "floatsweep: 1\nname: line-in-waves\nenvironment:\n  water_depth: 100\n" + waves +
           R"(line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 60, weight_in_water: 500, ea: 5.0e8,
     cd_normal: 1.2, ca_normal: 1.0}
lines:
  - name: l1
    end_a: {anchor: [-300, 0, -100]}
    end_b: {anchor: [0, 20, -15]}
    segments: [{type: chain, length: 340, elements: 12}]
analysis: {type: dynamic, duration: 4, time_step: 0.1, ramp: 1}
)";
  };
  const std::string sea =
      "  waves: {spectrum: jonswap, hs: 4.0, tp: 9.0, heading: 20, omega_min: 0.3, omega_max: "
      "1.8, components: 30}\n";
  const auto c = fs::testing::case_from_yaml(text(sea));
  auto sys = fs::engine::build::build_system(c);
  const VecX q = sys.initial_q();
  sys.start({2.0, 0.0, 0.0, 1.0}, q, VecX::Zero(sys.size()));  // past the ramp: the waves are in
  const auto& line = *sys.lines().front();
  const auto& points = line.wave_points();
  ASSERT_EQ(points.size(), static_cast<std::size_t>(ln::kGaussPoints * line.elements()));
  const double le = 340.0 / 12;
  for (int e = 0; e < line.elements(); ++e) {
    const Vec3 ra = line.node_position(q, e), rb = line.node_position(q, e + 1);
    const Vec3 ta = node_tangent(line, q, e), tb = node_tangent(line, q, e + 1);
    for (int g = 0; g < ln::kGaussPoints; ++g) {
      const Vec3 expected = hermite(ra, ta, rb, tb, le, ln::gauss_xi()[g]).r;
      EXPECT_LT((points[static_cast<std::size_t>(ln::kGaussPoints * e + g)] - expected).norm(),
                1e-10)
          << e << " " << g;
    }
  }
  EXPECT_GT(line.kinematics_seconds(), 0.0);
  for (const bool waves : {true, false}) {
    const auto run_case = fs::testing::case_from_yaml(text(waves ? sea : ""));
    auto s = fs::engine::build::build_system(run_case);
    const auto eq = fs::engine::analysis::solve_statics(s, s.initial_q());
    fs::engine::analysis::Recorder rec(s);
    const auto run = fs::engine::analysis::run_time_domain(s, run_case.analysis, eq.q, rec);
    ASSERT_FALSE(run.failure.has_value());
    if (waves) {
      EXPECT_GT(run.kinematics_s, 0.0);
      EXPECT_LE(run.kinematics_s, s.lines().front()->kinematics_seconds());
    } else {
      EXPECT_EQ(run.kinematics_s, 0.0);
    }
  }
}

// The OC3 moorings (fairleads prescribed) for an hour in the 100-component JONSWAP sea of the
// spar storm, the case an engineer runs first: time-domain Newton cycled between two states at
// a node lying on the floor (line1 node 2 at t = 3,380.2 s with seed 1; with full Newton at
// 1,680.2 s with seed 3) while the floor damper switched on at the contact (line-model.md §2).
TEST(LinesDynamics, Oc3MooringsRunTheHourInAnIrregularSea) {
  const std::string path =
      std::string(FLOATSWEEP_SOURCE_DIR) + "/campaigns/bench/oc3-moorings-jonswap.yaml";
  for (const auto& [seed, reuse] : {std::pair{1, true}, std::pair{3, false}}) {
    auto c = fs::io::read_case(path);
    ASSERT_EQ(c.analysis.duration_s, 3600.0);
    c.environment.waves.seed = static_cast<std::uint64_t>(seed);
    c.analysis.newton_reuse_tangent = reuse;
    if (!reuse) c.analysis.duration_s = 1700.0;  // full Newton costs 4 x: past its stall
    auto sys = fs::engine::build::build_system(c);
    const auto eq = fs::engine::analysis::solve_statics(sys, sys.initial_q());
    fs::engine::analysis::Recorder rec(sys);
    const auto run = fs::engine::analysis::run_time_domain(sys, c.analysis, eq.q, rec);
    EXPECT_FALSE(run.failure.has_value())
        << "seed " << seed << ": " << (run.failure ? run.failure->what() : "");
  }
}

}  // namespace
