#include "engine/lines/rod_element.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/core/clones.hpp"
#include "engine/lines/rod_residual.hpp"

namespace floatsweep::engine::lines {

namespace {

using Mat3 = Eigen::Matrix3d;
using Shape = Eigen::Matrix<double, 3, kElementDofs>;  // maps U to a 3-vector field

// Smallest |r'| and |v| used as divisors: a fully collapsed element or exactly zero relative
// velocity has no direction; the terms that need one vanish there.
constexpr double kTinyStretch = 1e-12;
constexpr double kTinySpeed = 1e-14;
// Floor-crossing roots closer than this to an element end (in xi) are snapped to the end.
constexpr double kEndSnap = 1e-10;
// a root of the penetration cubic is located to this width in xi (near double round-off)
constexpr double kRootWidth = 1e-15;

struct ShapeAt {
  Shape n, n1, n2;  // r = n U, r' = n1 U, r'' = n2 U
  ElementVector p;  // lambda = p . U
};

ShapeAt shape_at(double length, double xi) {
  const double x2 = xi * xi, x3 = x2 * xi, L = length;
  const double a[4] = {1 - 3 * x2 + 2 * x3, L * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, L * (x3 - x2)};
  const double a1[4] = {(-6 * xi + 6 * x2) / L, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / L,
                        3 * x2 - 2 * xi};
  const double a2[4] = {(-6 + 12 * xi) / (L * L), (-4 + 6 * xi) / L, (6 - 12 * xi) / (L * L),
                        (6 * xi - 2) / L};
  const double pm[3] = {1 - 3 * xi + 2 * x2, 4 * xi * (1 - xi), xi * (2 * xi - 1)};
  ShapeAt s;
  s.n.setZero();
  s.n1.setZero();
  s.n2.setZero();
  s.p.setZero();
  for (int i = 0; i < 3; ++i) {
    for (int l = 0; l < 4; ++l) {
      s.n(i, position_index(i, l)) = a[l];
      s.n1(i, position_index(i, l)) = a1[l];
      s.n2(i, position_index(i, l)) = a2[l];
    }
  }
  for (int m = 0; m < 3; ++m) s.p(lambda_index(m)) = pm[m];
  return s;
}

// Gauss-Legendre on [-1, 1], 4 points (Abramowitz & Stegun 25.4.30), mapped to [0, 1].
struct GaussRule {
  std::array<double, kGaussPoints> xi, w;
  GaussRule() {
    const double x[2] = {0.3399810435848562648026658, 0.8611363115940525752239465};
    const double wt[2] = {0.6521451548625461426269361, 0.3478548451374538573730639};
    for (int k = 0; k < 2; ++k) {
      xi[2 * k] = 0.5 * (1 - x[k]);
      xi[2 * k + 1] = 0.5 * (1 + x[k]);
      w[2 * k] = w[2 * k + 1] = 0.5 * wt[k];
    }
  }
};

const GaussRule& rule() {
  static const GaussRule r;
  return r;
}

// d(c |v| v)/dv = c (|v| I + v v^T / |v|)
// always inlined: called from the AVX2 clone of rod_element, which would otherwise call
// this baseline copy once per Gauss point
[[gnu::always_inline]] inline Mat3 quadratic_drag_jacobian(double c, const Vec3& v) {
  const double speed = v.norm();
  if (speed < kTinySpeed) return Mat3::Zero();
  return c * (speed * Mat3::Identity() + v * v.transpose() / speed);
}

}  // namespace

ContactIntervals contact_intervals(double length_m, const ElementVector& u, double depth_m) {
  // penetration(xi) = -depth - z(xi) as a cubic c0 + c1 xi + c2 xi^2 + c3 xi^3
  const double z1 = u(4), t1 = u(5) * length_m, z2 = u(12), t2 = u(13) * length_m;
  const double c[4] = {-depth_m - z1, -t1, -(3 * (z2 - z1) - 2 * t1 - t2),
                       -(2 * (z1 - z2) + t1 + t2)};
  auto pen = [&](double x) { return c[0] + x * (c[1] + x * (c[2] + x * c[3])); };
  auto slope = [&](double x) { return c[1] + x * (2 * c[2] + x * 3 * c[3]); };
  ContactIntervals out;
  // The cubic lies inside the hull of its Bezier control heights: an element clear of the
  // floor (most of a line), or wholly below it, needs no root finding.
  const double bz[4] = {z1, z1 + t1 / 3, z2 - t2 / 3, z2};
  const double lo_z = std::min(std::min(bz[0], bz[1]), std::min(bz[2], bz[3]));
  const double hi_z = std::max(std::max(bz[0], bz[1]), std::max(bz[2], bz[3]));
  if (lo_z >= -depth_m) return out;
  if (hi_z < -depth_m) {
    out.push(0.0, 1.0);
    return out;
  }
  // split [0, 1] at the stationary points (roots of 3 c3 x^2 + 2 c2 x + c1): pen is monotone
  // on each piece, so each holds at most one root
  double cuts[4] = {0.0};
  int n_cuts = 1;
  const double qa = 3 * c[3], qb = 2 * c[2], qc = c[1];
  if (std::abs(qa) > 0) {
    const double disc = qb * qb - 4 * qa * qc;
    if (disc > 0) {
      const double sq = std::sqrt(disc);
      double ra = (-qb - sq) / (2 * qa), rb = (-qb + sq) / (2 * qa);
      if (ra > rb) std::swap(ra, rb);
      for (double rt : {ra, rb})
        if (rt > 0 && rt < 1) cuts[n_cuts++] = rt;
    }
  } else if (std::abs(qb) > 0) {
    const double rt = -qc / qb;
    if (rt > 0 && rt < 1) cuts[n_cuts++] = rt;
  }
  cuts[n_cuts++] = 1.0;
  double roots[5] = {0.0};
  int n_roots = 1;
  for (int k = 0; k + 1 < n_cuts; ++k) {
    double lo = cuts[k], hi = cuts[k + 1];
    const bool lo_in = pen(lo) > 0;
    if (lo_in == (pen(hi) > 0)) continue;
    // Newton kept inside the shrinking bracket (bisection where it would leave it): the
    // root to round-off in a handful of iterations instead of 60 halvings
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 60 && hi - lo > kRootWidth; ++it) {
      const double f = pen(x);
      ((f > 0) == lo_in ? lo : hi) = x;
      const double d = slope(x);
      const double next = d != 0.0 ? x - f / d : 0.5 * (lo + hi);
      const double x_new = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
      if (std::abs(x_new - x) <= kRootWidth) {
        x = x_new;
        break;
      }
      x = x_new;
    }
    // a root within round-off of an end (a node exactly on the floor) is the end itself
    if (x > kEndSnap && x < 1 - kEndSnap) roots[n_roots++] = x;
  }
  roots[n_roots++] = 1.0;
  for (int k = 0; k + 1 < n_roots; ++k) {
    const double a = roots[k], b = roots[k + 1];
    if (!(b > a) || !(pen(0.5 * (a + b)) > 0)) continue;
    if (!out.empty() && out.back().second == a)
      out.back().second = b;
    else
      out.push(a, b);
  }
  return out;
}

RodProperties rod_properties(const model::LineType& type, double water_density_kg_m3,
                             double gravity_m_s2) {
  if (!(type.ea_n > 0)) throw std::invalid_argument("line type " + type.name + ": EA must be > 0");
  if (!(type.ei_n_m2 >= 0))
    throw std::invalid_argument("line type " + type.name + ": EI must be >= 0");
  if (!(type.diameter_m > 0))
    throw std::invalid_argument("line type " + type.name + ": diameter must be > 0");
  RodProperties p;
  p.ea_n = type.ea_n;
  p.ei_n_m2 = type.ei_n_m2;
  p.mass_per_length_kg_m = type.mass_per_length_kg_m;
  const double area = std::numbers::pi * type.diameter_m * type.diameter_m / 4;
  p.wet_weight_n_m = type.weight_in_water_n_m.value_or(
      (type.mass_per_length_kg_m - water_density_kg_m3 * area) * gravity_m_s2);
  p.diameter_m = type.diameter_m;
  p.cd_normal = type.cd_normal;
  p.cd_tangential = type.cd_tangential;
  p.ca_normal = type.ca_normal;
  p.ca_tangential = type.ca_tangential;
  p.water_density_kg_m3 = water_density_kg_m3;
  return p;
}

const std::array<double, kGaussPoints>& gauss_xi() {
  return rule().xi;
}
const std::array<double, kGaussPoints>& gauss_weights() {
  return rule().w;
}

Vec3 element_position(double length_m, const ElementVector& u, double xi) {
  return shape_at(length_m, xi).n * u;
}

Vec3 element_tangent(double length_m, const ElementVector& u, double xi) {
  return shape_at(length_m, xi).n1 * u;
}

double element_lambda(const ElementVector& u, double xi) {
  return shape_at(1.0, xi).p.dot(u);
}

std::array<Vec3, kGaussPoints> gauss_positions(double length_m, const ElementVector& u) {
  std::array<Vec3, kGaussPoints> out;
  for (int g = 0; g < kGaussPoints; ++g) out[g] = element_position(length_m, u, rule().xi[g]);
  return out;
}

std::string RodLayout::name(int k) {
  static const char* kNode[] = {"x", "x'", "y", "y'", "z", "z'", "lambda"};
  const int n = k / kNodeStride;
  if (k == mid_lambda(n)) return "element " + std::to_string(n) + " lambda_mid";
  return "node " + std::to_string(n) + " " + kNode[k % kNodeStride];
}

void add_seabed(double length_m, const RodProperties& rod, const SeabedContact& seabed,
                const ElementState& state, bool dynamics, ElementOutput* out,
                ElementVector* residual) {
  // Exact integration over the parts of the element below the floor plane. The penetration
  // is a cubic in xi, the foundation force times A_l of degree 6: Gauss on each sub-interval
  // integrates it exactly, kink at the touchdown included. The moving interval ends add
  // nothing to the tangent since the penetration is zero there.
  const double L = length_m;
  const double kd = seabed.stiffness_pa_per_m * rod.diameter_m;  // N/m per m
  const double cd = seabed.damping_pa_s_per_m * rod.diameter_m;  // N s/m per m
  // z's Hermite unknowns (element indices of z1, z1', z2, z2'), and x's and y's
  constexpr int kZ[4] = {position_index(2, 0), position_index(2, 1), position_index(2, 2),
                         position_index(2, 3)};
  constexpr int kH[2][4] = {
      {position_index(0, 0), position_index(0, 1), position_index(0, 2), position_index(0, 3)},
      {position_index(1, 0), position_index(1, 1), position_index(1, 2), position_index(1, 3)}};
  const bool friction = dynamics && seabed.friction > 0.0;
  for (const auto& [x0, x1] : contact_intervals(L, state.u, seabed.depth_m)) {
    for (int g = 0; g < kGaussPoints; ++g) {
      const double xi = x0 + (x1 - x0) * rule().xi[g];
      const double wl = rule().w[g] * (x1 - x0) * L;
      const double x2 = xi * xi, x3 = x2 * xi;
      const double a[4] = {1 - 3 * x2 + 2 * x3, L * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3,
                           L * (x3 - x2)};
      double z = 0.0, z_t = 0.0;
      for (int l = 0; l < 4; ++l) {
        z += a[l] * state.u(kZ[l]);
        z_t += a[l] * state.u_dot(kZ[l]);
      }
      const double delta = -seabed.depth_m - z;
      // the residual's factor on A_l (internal minus external): -k delta, + c z_t
      const double f_static = -wl * kd * delta;
      const double f_dynamic = dynamics ? wl * cd * z_t : 0.0;
      for (int l = 0; l < 4; ++l) {
        if (residual) (*residual)(kZ[l]) += (f_static + f_dynamic) * a[l];
        if (!out) continue;
        out->residual_static(kZ[l]) += f_static * a[l];
        if (dynamics) out->residual_dynamic(kZ[l]) += f_dynamic * a[l];
        for (int k = 0; k < 4; ++k) {
          out->stiffness_static(kZ[l], kZ[k]) += wl * kd * a[l] * a[k];
          if (dynamics) out->damping(kZ[l], kZ[k]) += wl * cd * a[l] * a[k];
        }
      }
      if (!friction) continue;
      // Regularised Coulomb friction against the horizontal velocity v of the line:
      // -mu N v / sqrt(|v|^2 + v_e^2) per metre, N = k d delta the foundation's normal force
      double v[2] = {0.0, 0.0};
      for (int h = 0; h < 2; ++h)
        for (int l = 0; l < 4; ++l) v[h] += a[l] * state.u_dot(kH[h][l]);
      const double ve = kFrictionSpeed_m_s;
      const double s = std::sqrt(v[0] * v[0] + v[1] * v[1] + ve * ve);
      const double mu_n = seabed.friction * kd * delta;  // N/m
      for (int h = 0; h < 2; ++h) {
        const double fh = wl * mu_n * v[h] / s;  // residual: + mu N v / s
        for (int l = 0; l < 4; ++l) {
          if (residual) (*residual)(kH[h][l]) += fh * a[l];
          if (!out) continue;
          out->residual_dynamic(kH[h][l]) += fh * a[l];
          for (int k = 0; k < 4; ++k) {
            // through N: d delta / d z_k = -A_k
            out->stiffness_dynamic(kH[h][l], kZ[k]) -=
                wl * seabed.friction * kd * v[h] / s * a[l] * a[k];
            // through v: d(v_h / s) / d v_j = delta_hj / s - v_h v_j / s^3
            for (int j = 0; j < 2; ++j) {
              const double dg = (h == j ? 1.0 / s : 0.0) - v[h] * v[j] / (s * s * s);
              out->damping(kH[h][l], kH[j][k]) += wl * mu_n * dg * a[l] * a[k];
            }
          }
        }
      }
    }
  }
}

// AVX2 and baseline clones, as rod_element_residual (rod_residual.cpp).
FLOATSWEEP_VECTOR_CLONES ElementOutput rod_element(double length_m, const RodProperties& rod,
                                                   const SeabedContact& seabed,
                                                   const ElementState& state,
                                                   const FluidAtGauss* fluid, bool dynamics) {
  if (!(seabed.friction >= 0.0))
    throw std::invalid_argument("rod element: sea-floor friction must be >= 0");
  const double L = length_m, ea = rod.ea_n, d = rod.diameter_m, rho_w = rod.water_density_kg_m3;
  const double area = std::numbers::pi * d * d / 4;
  const double c_n = 0.5 * rho_w * d * rod.cd_normal;
  const double c_t = 0.5 * rho_w * std::numbers::pi * d * rod.cd_tangential;
  const Mat3 I = Mat3::Identity();
  const Vec3 ez = Vec3::UnitZ();

  ElementOutput out;
  out.residual_static.setZero();
  out.residual_dynamic.setZero();
  out.stiffness_static.setZero();
  out.stiffness_dynamic.setZero();
  out.damping.setZero();
  out.mass.setZero();

  // Every term is a 3 x 3 (or 3-vector) coefficient times products of the 4 Hermite values
  // of each component: the loops below touch only those entries (not 3 x 15 shape matrices).
  const ElementShapes shapes(L);
  auto pos = [](int i, int l) { return position_index(i, l); };
  // The position-position blocks accumulate over the Gauss points in a compact layout,
  // [i][j][4 l + k] for the entry (pos(i, l), pos(j, k)), and go into the 15 x 15 matrices
  // once per element: each Gauss point's term is then 16 contiguous products per (i, j).
  struct Compact {
    double v[3][3][16] = {};
  };
  Compact c_kstat, c_kdyn, c_damp, c_mass;
  auto outer = [](const std::array<double, 4>& alpha, const std::array<double, 4>& beta,
                  double* ab) {
    for (int l = 0; l < 4; ++l)
      for (int k = 0; k < 4; ++k) ab[4 * l + k] = alpha[l] * beta[k];
  };
  // m(pos(i, l), pos(j, k)) += X_ij alpha_l beta_k
  auto add_block = [&](Compact& m, const Mat3& x, const std::array<double, 4>& alpha,
                       const std::array<double, 4>& beta) {
    double ab[16];
    outer(alpha, beta, ab);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double xij = x(i, j);
        for (int t = 0; t < 16; ++t) m.v[i][j][t] += xij * ab[t];
      }
  };
  // the same for X = c I
  auto add_diagonal = [&](Compact& m, double c, const std::array<double, 4>& alpha,
                          const std::array<double, 4>& beta) {
    double ab[16];
    outer(alpha, beta, ab);
    for (int i = 0; i < 3; ++i)
      for (int t = 0; t < 16; ++t) m.v[i][i][t] += c * ab[t];
  };
  auto scatter = [&](const Compact& m, ElementMatrix& out_m) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < 4; ++l)
          for (int k = 0; k < 4; ++k) out_m(pos(i, l), pos(j, k)) += m.v[i][j][4 * l + k];
  };
  // residual(pos(i, l)) += f_i alpha_l
  auto add_force = [&](ElementVector& r, const Vec3& f, const std::array<double, 4>& alpha) {
    for (int i = 0; i < 3; ++i)
      for (int l = 0; l < 4; ++l) r(pos(i, l)) += f(i) * alpha[l];
  };
  auto field = [&](const std::array<double, 4>& alpha, const ElementVector& x) {
    Vec3 v;
    for (int i = 0; i < 3; ++i)
      v(i) = alpha[0] * x(pos(i, 0)) + alpha[1] * x(pos(i, 1)) + alpha[2] * x(pos(i, 2)) +
             alpha[3] * x(pos(i, 3));
    return v;
  };

  for (int g = 0; g < kGaussPoints; ++g) {
    const auto &A = shapes.a[g], &A1 = shapes.a1[g], &A2 = shapes.a2[g];
    const auto& P = shapes.p[g];
    const double wl = shapes.wl[g];  // ds of this point
    const Vec3 r1 = field(A1, state.u), r2 = field(A2, state.u);
    const double lam = P[0] * state.u(6) + P[1] * state.u(7) + P[2] * state.u(14);
    const double stretch = std::max(r1.norm(), kTinyStretch);
    const Vec3 tau = r1 / stretch;

    // ---- static: bending, axial (lambda r'), weight; the constraint
    add_force(out.residual_static, wl * rod.ei_n_m2 * r2, A2);
    add_force(out.residual_static, wl * lam * r1, A1);
    add_force(out.residual_static, wl * rod.wet_weight_n_m * ez, A);
    const double gv = wl * (stretch * (1 - lam / ea) - 1);
    for (int m = 0; m < 3; ++m) out.residual_static(lambda_index(m)) += gv * P[m];

    ElementMatrix& ks = out.stiffness_static;
    if (rod.ei_n_m2 != 0.0) add_diagonal(c_kstat, wl * rod.ei_n_m2, A2, A2);
    add_diagonal(c_kstat, wl * lam, A1, A1);
    const double cg = wl * (1 - lam / ea);
    for (int m = 0; m < 3; ++m) {
      for (int i = 0; i < 3; ++i) {
        for (int l = 0; l < 4; ++l) {
          ks(pos(i, l), lambda_index(m)) += wl * r1(i) * A1[l] * P[m];   // dR/dlambda
          ks(lambda_index(m), pos(i, l)) += cg * P[m] * tau(i) * A1[l];  // dG/dU
        }
      }
      for (int n = 0; n < 3; ++n)
        ks(lambda_index(m), lambda_index(n)) -= wl * (stretch / ea) * P[m] * P[n];  // dG/dlambda
    }

    if (!dynamics) continue;

    // ---- dynamic: inertia with added mass, fluid inertia, drag
    const Vec3 r_t = field(A, state.u_dot), r_tt = field(A, state.u_ddot);
    const Vec3 uf = fluid ? fluid->velocity[g] : Vec3::Zero();
    const Vec3 af = fluid ? fluid->acceleration[g] : Vec3::Zero();
    const Mat3 tt = tau * tau.transpose();
    const Mat3 nn = I - tt;
    const double ma_n = rho_w * area * rod.ca_normal, ma_t = rho_w * area * rod.ca_tangential;
    const Mat3 m = rod.mass_per_length_kg_m * I + ma_n * nn + ma_t * tt;
    const Vec3 v = uf - r_t;
    const double vt = tau.dot(v);
    const Vec3 v_n = v - vt * tau;
    Vec3 qd =
        rho_w * area * ((1 + rod.ca_normal) * (nn * af) + (1 + rod.ca_tangential) * (tt * af));
    qd += c_n * v_n.norm() * v_n + c_t * std::abs(vt) * vt * tau;
    add_force(out.residual_dynamic, wl * (m * r_tt - qd), A);

    add_block(c_mass, wl * m, A, A);
    // dq/dv for v = u - r_t, so dR/dr_t = +dq/dv
    const Mat3 dn = quadratic_drag_jacobian(c_n, v_n);
    const Mat3 dq_dv = dn * nn + 2 * c_t * std::abs(vt) * tt;
    add_block(c_damp, wl * dq_dv, A, A);

    // Dependence on the direction tau(r'): d tau / d r' = N / |r'|.
    const Mat3 dtau = nn / stretch;
    // (Ca_t - Ca_n) tau (tau . b): d/dtau = (tau . b) I + tau b^T
    auto d_ttb = [&](const Vec3& b) -> Mat3 { return tau.dot(b) * I + tau * b.transpose(); };
    Mat3 dres_dtau = (ma_t - ma_n) * d_ttb(r_tt);
    dres_dtau -= rho_w * area * (rod.ca_tangential - rod.ca_normal) * d_ttb(af);
    dres_dtau -= dn * (-d_ttb(v));  // v_n = v - tau (tau . v)
    dres_dtau -= c_t * std::abs(vt) * (vt * I + 2 * tau * v.transpose());  // |vt| vt tau
    add_block(c_kdyn, wl * dres_dtau * dtau, A, A1);
  }
  scatter(c_kstat, out.stiffness_static);
  if (dynamics) {
    scatter(c_kdyn, out.stiffness_dynamic);
    scatter(c_damp, out.damping);
    scatter(c_mass, out.mass);
  }

  if (seabed.enabled) add_seabed(L, rod, seabed, state, dynamics, &out);

  const Vec3 t0(state.u(1), state.u(3), state.u(5)), t1(state.u(9), state.u(11), state.u(13));
  out.tension_start_n = state.u(6) * t0.norm();
  out.tension_end_n = state.u(14) * t1.norm();
  return out;
}

}  // namespace floatsweep::engine::lines
