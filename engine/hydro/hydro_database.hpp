#pragma once
// The dimensional hydrodynamic data of one WAMIT data set (one run, N bodies, 6N modes).
//
// Everything here is in SI units and per unit wave amplitude; io/wamit_reader.hpp fills it
// from the non-dimensional WAMIT numeric output files (docs/hydro-data.md). Mode index k runs
// 0..6N-1: body b = k / 6 owns modes 6b..6b+5 (surge, sway, heave, roll, pitch, yaw about that
// body's own WAMIT origin XBODY). Complex amplitudes follow WAMIT's convention: a quantity
// X stands for the signal Re{X e^{i omega t}}, the phase measured against the incident-wave
// elevation at the global origin (WAMIT User Manual v7, section 3 / eq. 3.1).

#include <Eigen/Dense>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace floatsweep::engine::hydro {

/// Which WAMIT file the first-order excitation came from.
enum class ExcitationSource {
  diffraction,  ///< ROOT.3: diffraction (pressure integration) forces
  haskind,      ///< ROOT.2: Haskind relations (from the radiation potentials)
};

/// Which WAMIT file the mean drift came from.
enum class MeanDriftSource {
  momentum,             ///< ROOT.8: far-field momentum conservation (surge, sway, yaw only)
  pressure,             ///< ROOT.9: near-field pressure integration (all modes)
  difference_qtf_diag,  ///< the diagonal of ROOT.12d (mean_drift_from_difference_qtf)
};

/// Difference- or sum-frequency quadratic transfer function.
enum class QtfKind {
  difference,  ///< ROOT.12d: F(t) = Re{A_i A_j^* Q(w_i, w_j) e^{i (w_i - w_j) t}}
  sum,         ///< ROOT.12s: F(t) = Re{A_i A_j Q(w_i, w_j) e^{i (w_i + w_j) t}}
};

/// First-order wave excitation per unit wave amplitude.
struct Excitation {
  ExcitationSource source = ExcitationSource::diffraction;
  std::string file;                  ///< the WAMIT file it was read from
  std::vector<double> omega_rad_s;   ///< wave frequencies, rad/s, strictly ascending
  std::vector<double> headings_deg;  ///< wave headings beta, deg, strictly ascending
  /// x[f][h]: complex [6N] at omega_rad_s[f], headings_deg[h]; N/m (forces), N m/m (moments).
  std::vector<std::vector<Eigen::VectorXcd>> x;
};

/// Mean (second-order, zero-frequency) drift load per unit wave amplitude squared, for
/// unidirectional waves (WAMIT BETA1 == BETA2 only).
struct MeanDrift {
  MeanDriftSource source = MeanDriftSource::pressure;
  std::string file;                  ///< the WAMIT file it was read from
  std::vector<double> omega_rad_s;   ///< wave frequencies, rad/s, strictly ascending
  std::vector<double> headings_deg;  ///< wave headings, deg, strictly ascending
  /// f[f][h]: real [6N]; N/m^2 (forces), N m/m^2 (moments). Modes the file omits are 0.
  std::vector<std::vector<Eigen::VectorXd>> f;
};

/// Full second-order QTF for unidirectional waves (WAMIT BETA_i == BETA_j only).
struct Qtf {
  QtfKind kind = QtfKind::difference;
  std::string file;                  ///< the WAMIT file it was read from
  std::vector<double> omega_rad_s;   ///< the QTF's own frequency list, rad/s, ascending
  std::vector<double> headings_deg;  ///< wave headings, deg, strictly ascending
  /// q[h][k](i, j) = Q(omega_i, omega_j) of mode k at headings_deg[h], the whole square:
  /// N/m^2 (forces), N m/m^2 (moments). The triangle the file omits is filled by Hermitian
  /// symmetry (difference: Q(j, i) = conj Q(i, j)) or plain symmetry (sum).
  std::vector<std::vector<Eigen::MatrixXcd>> q;
};

/// One WAMIT data set in SI units.
struct HydroDatabase {
  std::string root;          ///< the WAMIT file root (path without extension)
  double ulen_m = 1.0;       ///< WAMIT length scale ULEN used to re-dimensionalise, m
  double rho_kg_m3 = 1025.;  ///< water density used to re-dimensionalise, kg/m^3
  double g_m_s2 = 9.80665;   ///< gravity used to re-dimensionalise, m/s^2
  int body_count = 0;        ///< N, inferred from the mode indices of ROOT.1

  /// 6N, the number of modes.
  int dof_count() const { return 6 * body_count; }

  std::string radiation_file;       ///< ROOT.1 as opened
  std::vector<double> omega_rad_s;  ///< finite radiation frequencies, rad/s, ascending
  /// added_mass[f]: A(omega_rad_s[f]) [6N x 6N]; kg, kg m, kg m^2 (translation-translation,
  /// mixed, rotation-rotation).
  std::vector<Eigen::MatrixXd> added_mass;
  /// damping[f]: B(omega_rad_s[f]) [6N x 6N]; N s/m, N s, N m s (as for added_mass).
  std::vector<Eigen::MatrixXd> damping;
  std::optional<Eigen::MatrixXd> added_mass_zero_freq;  ///< A(0), WAMIT PER = -1; kg ...
  std::optional<Eigen::MatrixXd> added_mass_inf_freq;   ///< A(inf), WAMIT PER = 0; kg ...

  std::optional<Excitation> excitation;  ///< from ROOT.3, else ROOT.2

  std::string hydrostatics_file;  ///< ROOT.hst as opened (empty when absent)
  /// C [6N x 6N] from ROOT.hst: N/m, N, N m/rad. Only what the file holds: buoyancy terms,
  /// plus -m g z_G only for a centre of gravity WAMIT was given (none for the NREL sets).
  std::optional<Eigen::MatrixXd> hydrostatics;

  std::optional<MeanDrift> mean_drift;  ///< from ROOT.9 (pressure), else ROOT.8 (momentum)
  std::optional<Qtf> difference_qtf;    ///< from ROOT.12d
  std::optional<Qtf> sum_qtf;           ///< from ROOT.12s

  /// Warnings found while reading (swapped PER codes, dropped rows ...), never printed here.
  std::vector<std::string> notes;
};

/// The mean drift implied by a difference-frequency QTF: Re Q(w, w) on its diagonal, per
/// heading (N/m^2, N m/m^2). Throws std::invalid_argument for a sum-frequency QTF.
MeanDrift mean_drift_from_difference_qtf(const Qtf& qtf);

/// The WAMIT data sets of a case, by their name in the case's `hydro` list. io reads them
/// (io/hydro_library.hpp), so that the engine itself never touches a file.
using HydroLibrary = std::map<std::string, std::shared_ptr<const HydroDatabase>>;

/// Short names of the six modes of a body: "surge", "sway", "heave", "roll", "pitch", "yaw".
const char* mode_name(int mode_in_body);

}  // namespace floatsweep::engine::hydro
