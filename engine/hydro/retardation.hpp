#pragma once
// Radiation memory (Cummins 1962): the retardation functions
//   K_ij(t) = (2/pi) int_0^inf B_ij(w) cos(w t) dw
// from the radiation damping B(w) of a WAMIT data set, and the infinite-frequency added mass
// from Ogilvie's relation A_inf = A(w) + (1/w) int_0^inf K(t) sin(w t) dt when the data set
// has no PER = 0 row.
//
// B(w) is taken piecewise linear through (0, 0) and the data's frequencies, and zero beyond the
// highest one (the tail is truncated; docs/theory.md says why that is acceptable and
// how it is checked). Each segment's cosine integral is done in closed form (a Filon-type rule),
// so K(t) is exact for the interpolated B at any t, with no aliasing at long times.

#include <Eigen/Dense>
#include <vector>

namespace floatsweep::engine::hydro {

/// K sampled at t_k = k dt, k = 0..count-1 (6N x 6N each; N/m for translation pairs ...).
struct RetardationFunctions {
  double dt_s = 0.0;
  std::vector<Eigen::MatrixXd> k;
};

/// K(t) at one time t (s) from B given at frequencies omega (rad/s, ascending, > 0).
Eigen::MatrixXd retardation_at(const std::vector<double>& omega_rad_s,
                               const std::vector<Eigen::MatrixXd>& damping, double t_s);

/// K(t) on the grid 0, dt, ..., memory (inclusive).
RetardationFunctions retardation_functions(const std::vector<double>& omega_rad_s,
                                           const std::vector<Eigen::MatrixXd>& damping, double dt_s,
                                           double memory_s);

/// B(w) recovered from K: int_0^T K(t) cos(w t) dt (trapezoid on the grid); for checks.
Eigen::MatrixXd damping_from_retardation(const RetardationFunctions& k, double omega_rad_s);

/// Ogilvie: A(w) + (1/w) int_0^T K(t) sin(w t) dt (trapezoid on the grid).
Eigen::MatrixXd ogilvie_infinite_added_mass(const RetardationFunctions& k,
                                            const Eigen::MatrixXd& added_mass_at_w,
                                            double omega_rad_s);

}  // namespace floatsweep::engine::hydro
