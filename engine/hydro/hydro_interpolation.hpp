#pragma once
// Interpolation of a HydroDatabase between its tabulated frequencies and headings.
//
// All of it is piecewise linear (complex values linear in real and imaginary parts, not in
// modulus and phase), so a value at a tabulated point is returned exactly. Outside the
// frequency range a value is clamped to the nearest end and `clamped` is set: the caller
// decides whether that is acceptable (A(0) and A(inf) are not used to extend the range).

#include <Eigen/Dense>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/hydro/hydro_database.hpp"

namespace floatsweep::engine::hydro {

/// Where x lies on an ascending grid: value = (1 - t) v[lo] + t v[hi].
struct GridPoint {
  std::size_t lo = 0;
  std::size_t hi = 0;
  double t = 0.0;        ///< weight of v[hi], in [0, 1]
  bool clamped = false;  ///< x was outside [grid.front(), grid.back()]
};

/// Two headings closer than this (deg) are the same heading: WAMIT prints 7 digits.
inline constexpr double kHeadingMatchDeg = 1e-6;

/// A QTF tabulated at one heading only (the usual second-order run, and the public OC4 and
/// IEA-15 sets) stands for relative headings within this angle of it (deg): the small yaw of
/// a moored body, as the coefficients of one heading were used within 5 deg of it in the
/// reference dissertation (docs/hydro-data.md). Beyond it a lookup is an InputError, never an
/// extrapolation. The same holds for the mean drift taken from that QTF's diagonal.
inline constexpr double kQtfLoneHeadingTolDeg = 5.0;

/// Locates x (any unit) on `grid` (ascending, non-empty), clamping outside the range.
GridPoint locate(const std::vector<double>& grid, double x);

/// Locates a wave heading (deg) among `headings_deg` (ascending, non-empty). The headings
/// wrap around when they span the circle: either the last is the first + 360 (WAMIT's usual
/// -180 ... 180) or the gap closing the circle is no wider than the widest tabulated step
/// (0, 90, 180, 270). The query is taken modulo 360. A heading outside a set that does not
/// span the circle is an InputError naming `file` (the WAMIT file), expected and found. A
/// set of one heading accepts a query within `lone_heading_tol_deg` of it (round the circle),
/// with weight 1 on it.
GridPoint locate_heading(const std::vector<double>& headings_deg, double heading_deg,
                         const std::string& file, double lone_heading_tol_deg = kHeadingMatchDeg);

/// locate_heading on a QTF's headings, with kQtfLoneHeadingTolDeg for a QTF of one heading.
GridPoint locate_qtf_heading(const Qtf& qtf, double heading_deg);

/// Added mass (kg, kg m, kg m^2) and radiation damping (N s/m, N s, N m s) at one frequency.
struct RadiationSample {
  Eigen::MatrixXd added_mass;  ///< [6N x 6N]
  Eigen::MatrixXd damping;     ///< [6N x 6N]
  bool clamped = false;        ///< omega was outside the tabulated range (end value used)
};

/// A(omega) and B(omega), linear in omega (rad/s) between tabulated frequencies, clamped.
RadiationSample interpolate_radiation(const HydroDatabase& db, double omega_rad_s);

/// Excitation per unit wave amplitude (N/m, N m/m) at one frequency and heading.
struct ExcitationSample {
  Eigen::VectorXcd x;    ///< [6N], Re{x e^{i omega t}}
  bool clamped = false;  ///< omega was outside the tabulated range
};

/// X(omega, beta), bilinear in omega (rad/s, clamped) and heading (deg, with wrap-around).
ExcitationSample interpolate_excitation(const Excitation& ex, double omega_rad_s,
                                        double heading_deg);

/// Mean drift per unit amplitude squared (N/m^2, N m/m^2) at one frequency and heading.
struct MeanDriftSample {
  Eigen::VectorXd f;     ///< [6N]
  bool clamped = false;  ///< omega was outside the tabulated range
};

/// Mean drift, bilinear in omega (rad/s, clamped) and heading (deg, with wrap-around). A
/// drift from a QTF's diagonal (difference_qtf_diag) follows that QTF's heading rule
/// (locate_qtf_heading's kQtfLoneHeadingTolDeg for one heading).
MeanDriftSample interpolate_mean_drift(const MeanDrift& md, double omega_rad_s, double heading_deg);

/// QTF value per unit amplitudes squared (N/m^2, N m/m^2) at one frequency pair.
struct QtfSample {
  Eigen::VectorXcd q;    ///< [6N]
  bool clamped = false;  ///< a frequency was outside the QTF's own range
};

/// Q(omega_i, omega_j, beta) bilinear on the QTF's frequency square (rad/s, clamped) and
/// linear in heading between the two tabulated headings (BETA_i = BETA_j) that bracket beta
/// (deg), located by locate_qtf_heading: wrap-around for a set round the circle, an
/// InputError naming the QTF file outside the tabulated range.
QtfSample interpolate_qtf(const Qtf& qtf, double heading_deg, double omega_i_rad_s,
                          double omega_j_rad_s);

}  // namespace floatsweep::engine::hydro
