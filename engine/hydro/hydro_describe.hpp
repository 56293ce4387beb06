#pragma once
// A human-readable summary of a HydroDatabase, with natural periods estimated from it.

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "engine/hydro/hydro_database.hpp"

namespace floatsweep::engine::hydro {

/// The undamped natural period of one diagonal mode, uncoupled from the others.
struct NaturalPeriod {
  int body = 0;                ///< 0-based body
  int mode = 0;                ///< 0-based mode in the body: 0 surge ... 5 yaw
  double period_s = 0.0;       ///< T, s
  int iterations = 0;          ///< fixed-point iterations used
  bool converged = false;      ///< |T_{n+1} - T_n| <= 1e-9 T_n within 200 iterations
  bool outside_range = false;  ///< 2 pi / T fell outside the radiation frequencies (A clamped)
};

/// Estimates T = 2 pi sqrt((M_kk + A_kk(2 pi / T)) / C_kk) by fixed-point iteration for every
/// mode k with C_kk > 0, starting from A(inf) (or the highest tabulated frequency). `mass` is
/// the 6N x 6N rigid-body mass matrix (kg, kg m, kg m^2) about the WAMIT origins; C is the
/// file's hydrostatics, so buoyancy only: add mooring or gravity terms before trusting roll,
/// pitch or horizontal modes. Empty without ROOT.hst. Throws std::invalid_argument when `mass`
/// is not 6N x 6N.
std::vector<NaturalPeriod> estimate_natural_periods(const HydroDatabase& db,
                                                    const Eigen::MatrixXd& mass);

/// Bodies, frequency count and range, headings, the files read, notes, and (when `mass` is
/// given, 6N x 6N, kg, kg m, kg m^2) the natural periods of estimate_natural_periods.
std::string describe(const HydroDatabase& db,
                     const std::optional<Eigen::MatrixXd>& mass = std::nullopt);

}  // namespace floatsweep::engine::hydro
