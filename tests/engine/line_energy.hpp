#pragma once
// Test helpers for finite-element lines: the state layout of line_component.hpp read back
// (node positions and tangents, the Hermite interpolation written out independently of the
// element), the energy of a line (kinetic, strain, gravity, end springs), and a time loop as
// run_time_domain's. Shared by lines_dynamics_test.cpp and coupled_energy_test.cpp.

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <functional>

#include "engine/build/system.hpp"
#include "engine/core/types.hpp"
#include "engine/lines/line_component.hpp"
#include "engine/lines/rod_element.hpp"
#include "engine/loads/applied_load.hpp"
#include "engine/model/model.hpp"
#include "engine/time/generalized_alpha.hpp"

namespace floatsweep::testing {

// ---------------------------------------------------------------- state of a line
// The layout of line_component.hpp: node n's x, x', y, y', z, z' at offset + 8 n + 0..5, its
// lambda at + 6, element e's mid lambda at 8 e + 7; lambdas scaled by T_ref; the END node
// positions are offsets from the end's initial point (interior nodes are absolute).
inline int node_index(const engine::lines::LineComponent& line, int node, int component) {
  return line.offset() + 8 * node + component;
}

// Absolute position (m) of node `node`; ref_a / ref_b are the ends' initial points.
inline core::Vec3 node_position(const engine::lines::LineComponent& line, const core::VecX& q,
                                int node, const core::Vec3& ref_a, const core::Vec3& ref_b) {
  core::Vec3 r(q(node_index(line, node, 0)), q(node_index(line, node, 2)),
               q(node_index(line, node, 4)));
  if (node == 0) r += ref_a;
  if (node == line.elements()) r += ref_b;
  return r;
}

inline core::Vec3 node_tangent(const engine::lines::LineComponent& line, const core::VecX& q,
                               int node) {
  return {q(node_index(line, node, 1)), q(node_index(line, node, 3)), q(node_index(line, node, 5))};
}

// Cubic Hermite interpolation on an element of length le (written out here rather than taken
// from the element): r(xi) and r'(xi) = dr/ds from the node values and tangents.
struct Interpolated {
  core::Vec3 r, r1;
};
inline Interpolated hermite(const core::Vec3& r0, const core::Vec3& t0, const core::Vec3& r1,
                            const core::Vec3& t1, double le, double xi) {
  const double x2 = xi * xi, x3 = x2 * xi;
  const double h00 = 1 - 3 * x2 + 2 * x3, h10 = xi - 2 * x2 + x3, h01 = 3 * x2 - 2 * x3,
               h11 = x3 - x2;
  const double d00 = -6 * xi + 6 * x2, d10 = 1 - 4 * xi + 3 * x2, d01 = 6 * xi - 6 * x2,
               d11 = 3 * x2 - 2 * xi;
  Interpolated out;
  out.r = h00 * r0 + le * h10 * t0 + h01 * r1 + le * h11 * t1;
  out.r1 = (d00 * r0 + le * d10 * t0 + d01 * r1 + le * d11 * t1) / le;
  return out;
}

// The element's quadratic lambda interpolation P_m(xi) (node 1, mid, node 2).
inline std::array<double, 3> quadratic_basis(double xi) {
  return {1 - 3 * xi + 2 * xi * xi, 4 * xi * (1 - xi), xi * (2 * xi - 1)};
}

struct Section {
  double length_m, mass_kg_m, weight_n_m, ea_n;
};

// lambda (N) of the model's constraint for the positions in q, per element
//   sum_g w_g P_m(xi_g) [s_g (1 - lambda_g / EA) - 1] = 0,   s = |r'|,
// linear in the 2 ne + 1 lambdas (node n at 2 n, element mid e at 2 e + 1). The integrator
// satisfies the constraint at the generalised-alpha intermediate point, not at the step's
// end: this is the lambda the step-end positions carry.
inline Eigen::VectorXd consistent_lambdas(const engine::lines::LineComponent& line,
                                          const Section& sec, const core::VecX& q,
                                          const core::Vec3& ref_a, const core::Vec3& ref_b) {
  const int ne = line.elements(), nl = 2 * ne + 1;
  const double le = sec.length_m / ne;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(nl, nl);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nl);
  for (int k = 0; k < ne; ++k) {
    const core::Vec3 ra = node_position(line, q, k, ref_a, ref_b), ta = node_tangent(line, q, k);
    const core::Vec3 rb = node_position(line, q, k + 1, ref_a, ref_b),
                     tb = node_tangent(line, q, k + 1);
    for (int g = 0; g < engine::lines::kGaussPoints; ++g) {
      const double xi = engine::lines::gauss_xi()[g], ds = engine::lines::gauss_weights()[g] * le;
      const double sg = hermite(ra, ta, rb, tb, le, xi).r1.norm();
      const auto pm = quadratic_basis(xi);
      for (int m = 0; m < 3; ++m) {
        b(2 * k + m) += ds * pm[m] * (sg - 1);
        for (int n = 0; n < 3; ++n) a(2 * k + m, 2 * k + n) += ds * pm[m] * pm[n] * sg / sec.ea_n;
      }
    }
  }
  return a.partialPivLu().solve(b);
}

// ---------------------------------------------------------------- energy of a line
// Kinetic 1/2 int m |r_t|^2 ds (the consistent mass), gravity int w z ds, the end penalty
// springs 1/2 k |r - r_target|^2 (k = kEndStiffnessFactor EA / L_e), and the strain energy.
//
// Strain energy. The law is T = EA e (e = |r'| - 1, T = lambda |r'|), whose energy density is
// EA e^2 / 2. But the element imposes it WEAKLY (lambda quadratic, the constraint weighted by
// quadratics), so the discrete line stores the mixed energy instead. With a = 1 - lambda / EA
// and s = |r'|, the density
//   F(s, lambda) = lambda s^2 / 2 - lambda / (2 a)
// has dF/ds = lambda s (the element's force lambda r' . dr') and dF/dlambda = (s^2 - 1/a^2)/2,
// which vanishes exactly where the constraint s a - 1 = 0 holds; there F = lambda s (s - 1)/2
// = T e / 2 = EA e^2 / 2. Evaluated with the lambda of the constraint (consistent_lambdas), the
// element's internal force is the gradient of int F ds up to terms of relative size strain x
// (the part of F's lambda-derivative the quadratic weights miss): the strain energy of the
// discrete model. (int EA/2 e^2 ds, which differs from it by the part of e no quadratic lambda
// can carry, wobbles with the axial vibration by far more than the time-stepping error.)
struct Energy {
  double kinetic = 0, strain = 0, gravity = 0, ends = 0;
  double naive_strain = 0;  // int EA/2 e^2 ds, for comparison only
  double total() const { return kinetic + strain + gravity + ends; }
  double naive_total() const { return kinetic + naive_strain + gravity + ends; }
};

// A one-segment line; its end springs pull towards ref_a and ref_b + target_b.
inline Energy line_energy(const engine::lines::LineComponent& line, const Section& sec,
                          const core::VecX& q, const core::VecX& v, const core::Vec3& ref_a,
                          const core::Vec3& ref_b, const core::Vec3& target_b) {
  Energy e;
  const int ne = line.elements();
  const double le = sec.length_m / ne, ea = sec.ea_n;
  const core::Vec3 zero = core::Vec3::Zero();
  const Eigen::VectorXd lam = consistent_lambdas(line, sec, q, ref_a, ref_b);
  for (int k = 0; k < ne; ++k) {
    const core::Vec3 ra = node_position(line, q, k, ref_a, ref_b), ta = node_tangent(line, q, k);
    const core::Vec3 rb = node_position(line, q, k + 1, ref_a, ref_b),
                     tb = node_tangent(line, q, k + 1);
    // rates: the end nodes' reference points do not move
    const core::Vec3 va = node_position(line, v, k, zero, zero), wa = node_tangent(line, v, k);
    const core::Vec3 vb = node_position(line, v, k + 1, zero, zero),
                     wb = node_tangent(line, v, k + 1);
    for (int g = 0; g < engine::lines::kGaussPoints; ++g) {
      const double xi = engine::lines::gauss_xi()[g], ds = engine::lines::gauss_weights()[g] * le;
      const Interpolated p = hermite(ra, ta, rb, tb, le, xi);
      const Interpolated u = hermite(va, wa, vb, wb, le, xi);
      e.kinetic += 0.5 * ds * sec.mass_kg_m * u.r.squaredNorm();
      e.gravity += ds * sec.weight_n_m * p.r.z();
      const double sg = p.r1.norm();
      const auto pm = quadratic_basis(xi);
      const double l = pm[0] * lam(2 * k) + pm[1] * lam(2 * k + 1) + pm[2] * lam(2 * k + 2);
      e.strain += ds * (0.5 * l * sg * sg - 0.5 * l / (1 - l / ea));
      e.naive_strain += 0.5 * ds * ea * (sg - 1) * (sg - 1);
    }
  }
  const double k_end = engine::lines::kEndStiffnessFactor * ea / le;
  e.ends += 0.5 * k_end * node_position(line, q, 0, zero, zero).squaredNorm();
  e.ends += 0.5 * k_end * (node_position(line, q, ne, zero, zero) - target_b).squaredNorm();
  return e;
}

// ---------------------------------------------------------------- time stepping
inline engine::time::StepperOptions stepper_options(const model::Analysis& a) {
  engine::time::StepperOptions o;
  o.rho_infinity = a.rho_infinity;
  o.tolerance = a.newton_tolerance;
  o.max_iterations = a.newton_max_iterations;
  o.ramp_s = a.ramp_s;
  o.reuse_tangent = a.newton_reuse_tangent;
  return o;
}

// Integrates from (q0, v0) with step h to t_end as run_time_domain does, calling each(state)
// after every step.
inline engine::time::Kinematics simulate(
    engine::build::System& sys, engine::time::StepperOptions opt, const core::VecX& q0,
    const core::VecX& v0, double h, double t_end,
    const std::function<void(const engine::time::Kinematics&)>& each = {}) {
  engine::time::GeneralizedAlpha stepper(sys, opt);
  engine::time::Kinematics s;
  s.q = q0;
  s.v = v0;
  s.t_s = 0.0;
  sys.start({0.0, 0.0, 0.0, engine::loads::ramp_factor(0.0, opt.ramp_s)}, s.q, s.v);
  s.a = stepper.initial_acceleration(s.q, s.v, 0.0);
  const long n = std::lround(t_end / h);
  for (long i = 1; i <= n; ++i) {
    stepper.step(s, h);
    s.t_s = static_cast<double>(i) * h;
    if (each) each(s);
  }
  return s;
}

}  // namespace floatsweep::testing
