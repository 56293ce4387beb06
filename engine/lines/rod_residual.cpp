#include "engine/lines/rod_residual.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/core/clones.hpp"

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
  for (int g = 0; g < kGaussPoints; ++g) {
    for (int l = 0; l < 4; ++l) {
      at[l][g] = a[g][l];
      a1t[l][g] = a1[g][l];
      a2t[l][g] = a2[g][l];
    }
    for (int m = 0; m < 3; ++m) pt[m][g] = p[g][m];
  }
}

namespace {
constexpr int G = kGaussPoints;
using PerGauss = std::array<double, G>;

// out[g] = sum_l shape[l][g] c[l]: a field's value at every Gauss point from its 4 Hermite
// (or 3 Lagrange) unknowns
template <std::size_t N>
inline void at_gauss(const std::array<PerGauss, N>& shape, const double* c, PerGauss& out) {
  for (int g = 0; g < G; ++g) out[g] = 0.0;
  for (std::size_t l = 0; l < N; ++l)
    for (int g = 0; g < G; ++g) out[g] += shape[l][g] * c[l];
}
}  // namespace

// Compiled twice (AVX2 with FMA, and the baseline), chosen when the program loads: the
// Gauss-point loops run 4 wide where the processor can.
FLOATSWEEP_VECTOR_CLONES ElementVector
rod_element_residual(const ElementShapes& sh, const RodProperties& rod, const SeabedContact& seabed,
                     const ElementState& state, const FluidAtGauss* fluid, bool dynamics) {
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
  // Gathered once: component i's 4 Hermite unknowns (u[2i], u[2i + 1], u[8 + 2i],
  // u[9 + 2i]) and their rates; every field is then held at all Gauss points at once.
  double x[3][4], xd[3][4], xdd[3][4];
  for (int i = 0; i < 3; ++i) {
    const int idx[4] = {2 * i, 2 * i + 1, 8 + 2 * i, 9 + 2 * i};
    for (int l = 0; l < 4; ++l) {
      x[i][l] = state.u(idx[l]);
      xd[i][l] = state.u_dot(idx[l]);
      xdd[i][l] = state.u_ddot(idx[l]);
    }
  }
  const double lam_nodes[3] = {state.u(6), state.u(7), state.u(14)};
  PerGauss r1[3], lam, stretch;
  for (int i = 0; i < 3; ++i) at_gauss(sh.a1t, x[i], r1[i]);
  at_gauss(sh.pt, lam_nodes, lam);
  for (int g = 0; g < G; ++g) {
    stretch[g] = std::max(
        std::sqrt(r1[0][g] * r1[0][g] + r1[1][g] * r1[1][g] + r1[2][g] * r1[2][g]), kTinyStretch);
  }
  // weighted coefficients of A_l (w0), A_l' (w1), A_l'' (w2) per component: internal minus
  // external
  PerGauss w0[3], w1[3], w2[3] = {};
  for (int i = 0; i < 3; ++i) {
    for (int g = 0; g < G; ++g) {
      w0[i][g] = i == 2 ? rod.wet_weight_n_m : 0.0;
      w1[i][g] = sh.wl[g] * lam[g] * r1[i][g];
    }
  }
  if (ei != 0.0) {
    for (int i = 0; i < 3; ++i) {
      at_gauss(sh.a2t, x[i], w2[i]);
      for (int g = 0; g < G; ++g) w2[i][g] *= sh.wl[g] * ei;
    }
  }
  if (dynamics) {
    PerGauss tau[3], rtt[3], v[3], af[3];
    for (int i = 0; i < 3; ++i) {
      at_gauss(sh.at, xd[i], v[i]);  // r_t, then the relative velocity
      at_gauss(sh.at, xdd[i], rtt[i]);
      for (int g = 0; g < G; ++g) {
        tau[i][g] = r1[i][g] / stretch[g];
        v[i][g] = (fluid ? fluid->velocity[static_cast<std::size_t>(g)](i) : 0.0) - v[i][g];
        af[i][g] = fluid ? fluid->acceleration[static_cast<std::size_t>(g)](i) : 0.0;
      }
    }
    for (int g = 0; g < G; ++g) {
      const double t_rtt = tau[0][g] * rtt[0][g] + tau[1][g] * rtt[1][g] + tau[2][g] * rtt[2][g];
      const double t_af = tau[0][g] * af[0][g] + tau[1][g] * af[1][g] + tau[2][g] * af[2][g];
      const double vt = tau[0][g] * v[0][g] + tau[1][g] * v[1][g] + tau[2][g] * v[2][g];
      const double vn[3] = {v[0][g] - vt * tau[0][g], v[1][g] - vt * tau[1][g],
                            v[2][g] - vt * tau[2][g]};
      const double vn_abs = std::sqrt(vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]);
      // M r_tt with M = m I + ma_n (I - tt) + ma_t tt, minus Froude-Krylov + added mass of
      // the fluid's acceleration, minus drag; `along` gathers the terms along tau
      const double along = (ma_t - ma_n) * t_rtt + (fk_n - fk_t) * t_af - c_t * std::abs(vt) * vt;
      for (int i = 0; i < 3; ++i) {
        w0[i][g] +=
            (mass + ma_n) * rtt[i][g] - fk_n * af[i][g] - c_n * vn_abs * vn[i] + along * tau[i][g];
      }
    }
  }
  ElementVector r;
  for (int i = 0; i < 3; ++i) {
    double res[4];
    for (int l = 0; l < 4; ++l) {
      double sum = 0.0;
      for (int g = 0; g < G; ++g) {
        sum += sh.wl[g] * w0[i][g] * sh.at[l][g] + w1[i][g] * sh.a1t[l][g];
        if (ei != 0.0) sum += w2[i][g] * sh.a2t[l][g];
      }
      res[l] = sum;
    }
    r(2 * i) = res[0];
    r(2 * i + 1) = res[1];
    r(8 + 2 * i) = res[2];
    r(9 + 2 * i) = res[3];
  }
  PerGauss gv;
  for (int g = 0; g < G; ++g) gv[g] = sh.wl[g] * (stretch[g] * (1 - lam[g] / ea) - 1);
  const int lam_rows[3] = {6, 7, 14};
  for (int m = 0; m < 3; ++m) {
    double sum = 0.0;
    for (int g = 0; g < G; ++g) sum += gv[g] * sh.pt[m][g];
    r(lam_rows[m]) = sum;
  }
  if (!seabed.enabled) return r;
  const ContactIntervals parts = contact_intervals(sh.length_m, state.u, seabed.depth_m);
  if (parts.empty()) return r;  // clear of the floor: most of a line
  const bool whole = parts.size() == 1 && parts.front().first == 0.0 && parts.front().second == 1.0;
  if (!whole || (dynamics && seabed.friction > 0.0)) {
    add_seabed(sh.length_m, rod, seabed, state, dynamics, nullptr, &r);  // a touchdown
    return r;
  }
  // Lying on the floor over its whole length: the floor's Gauss points are the element's
  // own, so add_seabed's terms come from the shapes at hand (the same sums).
  const double kd = seabed.stiffness_pa_per_m * d, cd = seabed.damping_pa_s_per_m * d;
  PerGauss z, z_t, f;
  at_gauss(sh.at, x[2], z);
  at_gauss(sh.at, xd[2], z_t);
  for (int g = 0; g < G; ++g) {
    const double delta = -seabed.depth_m - z[g];
    f[g] = sh.wl[g] * (-kd * delta + (dynamics ? cd * z_t[g] : 0.0));
  }
  const int z_rows[4] = {4, 5, 12, 13};
  for (int l = 0; l < 4; ++l) {
    double sum = 0.0;
    for (int g = 0; g < G; ++g) sum += f[g] * sh.at[l][g];
    r(z_rows[l]) += sum;
  }
  return r;
}

}  // namespace floatsweep::engine::lines
