#include "engine/lines/rod_residual.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace floatsweep::engine::lines {
namespace {
// as rod_element.cpp: divisors of a collapsed element and of a zero relative speed
constexpr double kTinyStretch = 1e-12;
}  // namespace

ElementShapes::ElementShapes(double length) : length_m(length) {
  const double L = length;
  for (int g = 0; g < kGaussPoints; ++g) {
    const double xi = gauss_xi()[g], x2 = xi * xi, x3 = x2 * xi;
    a[g] = {1 - 3 * x2 + 2 * x3, L * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, L * (x3 - x2)};
    a1[g] = {(-6 * xi + 6 * x2) / L, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / L, 3 * x2 - 2 * xi};
    a2[g] = {(-6 + 12 * xi) / (L * L), (-4 + 6 * xi) / L, (6 - 12 * xi) / (L * L),
             (6 * xi - 2) / L};
    p[g] = {1 - 3 * xi + 2 * x2, 4 * xi * (1 - xi), xi * (2 * xi - 1)};
    wl[g] = gauss_weights()[g] * L;
  }
}

ElementVector rod_element_residual(const ElementShapes& sh, const RodProperties& rod,
                                   const SeabedContact& seabed, const ElementState& state,
                                   const FluidAtGauss* fluid, bool dynamics) {
  if (!(seabed.friction >= 0.0))
    throw std::invalid_argument("rod element: sea-floor friction must be >= 0");
  const double ea = rod.ea_n, ei = rod.ei_n_m2, d = rod.diameter_m, rho_w = rod.water_density_kg_m3;
  const double area = std::numbers::pi * d * d / 4;
  const double c_n = 0.5 * rho_w * d * rod.cd_normal;
  const double c_t = 0.5 * rho_w * std::numbers::pi * d * rod.cd_tangential;
  const double ma_n = rho_w * area * rod.ca_normal, ma_t = rho_w * area * rod.ca_tangential;
  const double fk_n = rho_w * area * (1 + rod.ca_normal),
               fk_t = rho_w * area * (1 + rod.ca_tangential);
  const double mass = rod.mass_per_length_kg_m;
  const double* u = state.u.data();
  const double* ud = state.u_dot.data();
  const double* udd = state.u_ddot.data();

  ElementVector r = ElementVector::Zero();
  for (int g = 0; g < kGaussPoints; ++g) {
    const auto& A = sh.a[g];
    const auto& A1 = sh.a1[g];
    const auto& A2 = sh.a2[g];
    // the 4 Hermite unknowns of component i: u[b + 2i], u[b + 2i + 1] for b = 0, 8
    double r1[3], r2[3];
    for (int i = 0; i < 3; ++i) {
      const double* c0 = u + 2 * i;
      const double* c1 = u + 8 + 2 * i;
      r1[i] = A1[0] * c0[0] + A1[1] * c0[1] + A1[2] * c1[0] + A1[3] * c1[1];
      r2[i] = A2[0] * c0[0] + A2[1] * c0[1] + A2[2] * c1[0] + A2[3] * c1[1];
    }
    const double lam = sh.p[g][0] * u[6] + sh.p[g][1] * u[7] + sh.p[g][2] * u[14];
    const double stretch =
        std::max(std::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]), kTinyStretch);
    const double wl = sh.wl[g];
    // coefficients of A_l (f0), A_l' (f1), A_l'' (f2) per component: internal minus external
    double f0[3] = {0.0, 0.0, rod.wet_weight_n_m}, f1[3], f2[3];
    for (int i = 0; i < 3; ++i) {
      f1[i] = lam * r1[i];
      f2[i] = ei * r2[i];
    }
    if (dynamics) {
      const double tau[3] = {r1[0] / stretch, r1[1] / stretch, r1[2] / stretch};
      double rt[3], rtt[3];
      for (int i = 0; i < 3; ++i) {
        const int i0 = 2 * i, i1 = 8 + 2 * i;
        rt[i] = A[0] * ud[i0] + A[1] * ud[i0 + 1] + A[2] * ud[i1] + A[3] * ud[i1 + 1];
        rtt[i] = A[0] * udd[i0] + A[1] * udd[i0 + 1] + A[2] * udd[i1] + A[3] * udd[i1 + 1];
      }
      double v[3], af[3] = {0.0, 0.0, 0.0};
      for (int i = 0; i < 3; ++i) {
        v[i] = (fluid ? fluid->velocity[g](i) : 0.0) - rt[i];
        if (fluid) af[i] = fluid->acceleration[g](i);
      }
      const double t_rtt = tau[0] * rtt[0] + tau[1] * rtt[1] + tau[2] * rtt[2];
      const double t_af = tau[0] * af[0] + tau[1] * af[1] + tau[2] * af[2];
      const double vt = tau[0] * v[0] + tau[1] * v[1] + tau[2] * v[2];
      double vn[3];
      for (int i = 0; i < 3; ++i) vn[i] = v[i] - vt * tau[i];
      const double vn_abs = std::sqrt(vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]);
      for (int i = 0; i < 3; ++i) {
        // M r_tt with M = m I + ma_n (I - tt) + ma_t tt, minus Froude-Krylov + added mass of
        // the fluid's acceleration, minus drag
        const double inertia = (mass + ma_n) * rtt[i] + (ma_t - ma_n) * tau[i] * t_rtt;
        const double fluid_inertia = fk_n * (af[i] - t_af * tau[i]) + fk_t * t_af * tau[i];
        const double drag = c_n * vn_abs * vn[i] + c_t * std::abs(vt) * vt * tau[i];
        f0[i] += inertia - fluid_inertia - drag;
      }
    }
    for (int i = 0; i < 3; ++i) {
      double* c0 = r.data() + 2 * i;
      double* c1 = r.data() + 8 + 2 * i;
      const double w0 = wl * f0[i], w1 = wl * f1[i], w2 = wl * f2[i];
      c0[0] += w0 * A[0] + w1 * A1[0] + w2 * A2[0];
      c0[1] += w0 * A[1] + w1 * A1[1] + w2 * A2[1];
      c1[0] += w0 * A[2] + w1 * A1[2] + w2 * A2[2];
      c1[1] += w0 * A[3] + w1 * A1[3] + w2 * A2[3];
    }
    const double gv = wl * (stretch * (1 - lam / ea) - 1);
    r(6) += gv * sh.p[g][0];
    r(7) += gv * sh.p[g][1];
    r(14) += gv * sh.p[g][2];
  }
  if (seabed.enabled) add_seabed(sh.length_m, rod, seabed, state, dynamics, nullptr, &r);
  return r;
}

}  // namespace floatsweep::engine::lines
