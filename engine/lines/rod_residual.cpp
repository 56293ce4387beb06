#include "engine/lines/rod_residual.hpp"

#include <stdexcept>

#include "engine/core/clones.hpp"
#include "engine/lines/rod_terms.hpp"

namespace floatsweep::engine::lines {

ElementShapes::ElementShapes(double length) : length_m(length) {
  const double L = length;
  for (int g = 0; g < kGaussPoints; ++g) {
    const ShapeValues v = shape_values(L, gauss_xi()[g]);
    a[g] = v.a;
    a1[g] = v.a1;
    a2[g] = v.a2;
    p[g] = v.p;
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
  const rod_terms::Coefficients c(rod);
  const bool bending = c.ei_n_m2 != 0.0;
  // Gathered once: component i's 4 Hermite unknowns and their rates, and the 3 lambdas; every
  // field is then held at all Gauss points at once.
  double x[3][4], xd[3][4], xdd[3][4], lam_nodes[3];
  for (int i = 0; i < 3; ++i) {
    for (int l = 0; l < 4; ++l) {
      x[i][l] = state.u(position_index(i, l));
      xd[i][l] = state.u_dot(position_index(i, l));
      xdd[i][l] = state.u_ddot(position_index(i, l));
    }
  }
  for (int m = 0; m < 3; ++m) lam_nodes[m] = state.u(lambda_index(m));
  PerGauss r1[3], r2[3] = {}, lam, stretch;
  for (int i = 0; i < 3; ++i) at_gauss(sh.a1t, x[i], r1[i]);
  if (bending)
    for (int i = 0; i < 3; ++i) at_gauss(sh.a2t, x[i], r2[i]);
  at_gauss(sh.pt, lam_nodes, lam);
  // The points' resultants (rod_terms.hpp) on A_l (f0), and times ds on A_l' (f1), A_l'' (f2)
  // and P_m (gv)
  PerGauss f0[3], f1[3], f2[3], gv;
  for (int g = 0; g < G; ++g) {
    const double r1g[3] = {r1[0][g], r1[1][g], r1[2][g]};
    const double r2g[3] = {r2[0][g], r2[1][g], r2[2][g]};
    stretch[g] = rod_terms::stretch(r1g);
    const rod_terms::Section s = rod_terms::section<false>(c, r1g, r2g, lam[g], stretch[g]);
    for (int i = 0; i < 3; ++i) {
      f0[i][g] = i == 2 ? s.f0_z : 0.0;
      f1[i][g] = sh.wl[g] * s.f1[i];
      f2[i][g] = sh.wl[g] * s.f2[i];
    }
    gv[g] = sh.wl[g] * s.g;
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
      const double tau_g[3] = {tau[0][g], tau[1][g], tau[2][g]};
      const double rtt_g[3] = {rtt[0][g], rtt[1][g], rtt[2][g]};
      const double v_g[3] = {v[0][g], v[1][g], v[2][g]};
      const double af_g[3] = {af[0][g], af[1][g], af[2][g]};
      double f[3];
      rod_terms::dynamic<false>(c, tau_g, stretch[g], rtt_g, v_g, af_g, f);
      for (int i = 0; i < 3; ++i) f0[i][g] += f[i];
    }
  }
  ElementVector r;
  for (int i = 0; i < 3; ++i) {
    for (int l = 0; l < 4; ++l) {
      double sum = 0.0;
      for (int g = 0; g < G; ++g) {
        sum += sh.wl[g] * f0[i][g] * sh.at[l][g] + f1[i][g] * sh.a1t[l][g];
        if (bending) sum += f2[i][g] * sh.a2t[l][g];
      }
      r(position_index(i, l)) = sum;
    }
  }
  for (int m = 0; m < 3; ++m) {
    double sum = 0.0;
    for (int g = 0; g < G; ++g) sum += gv[g] * sh.pt[m][g];
    r(lambda_index(m)) = sum;
  }
  if (!seabed.enabled) return r;
  const ContactIntervals parts = contact_intervals(sh.length_m, state.u, seabed.depth_m);
  if (parts.empty()) return r;  // clear of the floor: most of a line
  const bool whole = parts.size() == 1 && parts.front().first == 0.0 && parts.front().second == 1.0;
  if (!whole) {
    add_seabed(sh.length_m, rod, seabed, state, dynamics, nullptr, &r);  // a touchdown
    return r;
  }
  // Lying on the floor over its whole length: the spring's and the friction's Gauss points
  // are the element's own, so add_seabed's terms come from the shapes at hand (the same sums);
  // the damper takes its own rule.
  const rod_terms::FloorCoefficients fc(seabed, rod);
  const bool friction = dynamics && seabed.friction > 0.0;
  PerGauss z, fz, vh[2] = {}, fh[2];
  at_gauss(sh.at, x[2], z);
  if (friction)
    for (int h = 0; h < 2; ++h) at_gauss(sh.at, xd[h], vh[h]);
  if (dynamics) add_floor_damper(sh.length_m, rod, seabed, state, parts, r);
  for (int g = 0; g < G; ++g) {
    const double vh_g[2] = {vh[0][g], vh[1][g]};
    const double delta = -seabed.depth_m - z[g];
    const rod_terms::Floor f = rod_terms::floor_contact<false>(fc, delta, vh_g, friction);
    fz[g] = sh.wl[g] * f.fz_static;
    for (int h = 0; h < 2; ++h) fh[h][g] = sh.wl[g] * f.fh[h];
  }
  for (int l = 0; l < 4; ++l) {
    double sum = 0.0;
    for (int g = 0; g < G; ++g) sum += fz[g] * sh.at[l][g];
    r(position_index(2, l)) += sum;
  }
  if (!friction) return r;
  for (int h = 0; h < 2; ++h) {
    for (int l = 0; l < 4; ++l) {
      double sum = 0.0;
      for (int g = 0; g < G; ++g) sum += fh[h][g] * sh.at[l][g];
      r(position_index(h, l)) += sum;
    }
  }
  return r;
}

}  // namespace floatsweep::engine::lines
