#pragma once
// The free-surface Green function of linear water waves in infinite depth, for time
// dependence Re{phi e^{i omega t}} (WAMIT's convention, its manual's chapter 15):
//   G(x, xi) = 1/r + 1/r' + G_w,
//   G_w = 2K PV int_0^inf e^{k v} J0(k R) / (k - K) dk - 2 pi i K e^{K v} J0(K R),
// K = omega^2 / g (1/m), R the horizontal distance between x and xi, v = z + zeta <= 0,
// r' = |x - xi'| with xi' = (xi_x, xi_y, -zeta). G meets G_z = K G on z = 0 and radiates: far
// away G_w -> -2 pi i K e^{K v} H0^(2)(K R), an outgoing ring wave. G(x, xi) = G(xi, x).
//
// In the variables X = K R >= 0, Y = K v <= 0 (h = -Y, r1 = sqrt(X^2 + Y^2)) the principal
// value F(X, Y) = PV int_0^inf e^{t Y} J0(t X) / (t - 1) dt meets F_Y - F = 1/r1, whence
//   F = -pi e^Y Y0(X) - L,   L = int_0^inf e^{-s} ds / sqrt(X^2 + (s - h)^2),
//   F_X = pi e^Y Y1(X) + X M, M = int_0^inf e^{-s} ds / (X^2 + (s - h)^2)^{3/2},
// (at h = 0 the first is Newman's (1985) -pi/2 (H0 + Y0)). wave_integral_direct evaluates L
// and M:
//   - far (r1 >= kFarField): by their asymptotic series int e^{-s} f = sum_n f^(n)(0), which
//     here is sum_n n! P_n(h / r1) / r1^{n+1} (the Legendre generating function), truncated at
//     its smallest term (relative error ~ sqrt(2 pi r1) e^{-r1}, 5e-10 at r1 = 24);
//   - on the vertical axis (X < 1e-6 h): F = -e^{-h} Ei(h) - (X^2/4) c, F_X = -(X/2) c with
//     c = 1/h^2 + 1/h - e^{-h} Ei(h) (the series of J0 to X^2);
//   - elsewhere by Gauss-Legendre panels graded away from the near-singular point s = h; when
//     X < min(h, 1) the window |s - h| < a = min(h, 1) is done analytically (its log and 1/X
//     parts cancel against those of Y0 and Y1, combined through their small-argument series).
// wave_integral (and so wave_green) reads a table of the regular part F + e^Y (ln(r1 + h) +
// r1) and its X derivative, with e^Y J0 and e^Y J1, over 0 <= X, h <= kFarField (Delhommeau's
// way), filled once from the direct evaluation; directly beyond and below r1 = kTableNear.
// Accuracy: the direct evaluation 1e-9 relative to max(|F|, 1/r1) over the quarter plane, the
// table 2e-6 (tests/engine/panel_green_test.cpp checks 1e-8 and 5e-6 against direct quadrature
// of the defining integral). Limits: infinite depth; singular only at X = Y = 0 (both points on
// the free surface, above each other), where F ~ -ln r1.

#include <complex>

#include "engine/core/types.hpp"

namespace floatsweep::engine::panel {

using Complex = std::complex<double>;
using Vec3c = Eigen::Vector3cd;

/// Distance r1 (in 1/K) beyond which the far-field series is used.
inline constexpr double kFarField = 24.0;

/// The non-dimensional principal value F(X, Y) and its X derivative (F_Y = F + 1/r1), for
/// X >= 0, Y <= 0, not both zero.
struct WaveIntegral {
  double f = 0.0, f_x = 0.0;
};
WaveIntegral wave_integral(double x, double y);

/// The same without the table: what fills it, and the reference its tests read.
WaveIntegral wave_integral_direct(double x, double y);

/// Below this r1 (and at r1 >= kFarField) wave_integral evaluates directly.
inline constexpr double kTableNear = 0.01;

/// Fills the table (once; half a second of work, parallel): call it before a parallel
/// region that evaluates G, where a first use would fill it on one thread.
void prepare_wave_table();

/// The wave part G_w (1/m) and its gradient in x (1/m^2), for wavenumber K = omega^2/g (1/m),
/// x and xi at or below z = 0 (m).
struct WaveGreen {
  Complex value;
  Vec3c gradient;
};
WaveGreen wave_green(const core::Vec3& x, const core::Vec3& xi, double k_per_m);

/// The whole of G = 1/r + 1/r' + G_w and its gradient in x.
WaveGreen free_surface_green(const core::Vec3& x, const core::Vec3& xi, double k_per_m);

}  // namespace floatsweep::engine::panel
