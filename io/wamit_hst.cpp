// ROOT.hst: hydrostatic restoring coefficients (WAMIT User Manual v7, sections 3.1, 5.6).
//
// Row: I J Cbar(I,J). C = rho g L^k Cbar, k = 2 (heave-heave), 3 (heave-rotation), 4
// (rotation-rotation), by mode index modulo 6. The file holds the buoyancy terms, and the
// -m g z_G terms only for the centre of gravity WAMIT was given: none is added here.

#include <algorithm>
#include <cmath>

#include "io/wamit_internal.hpp"

namespace floatsweep::io::wamit {

void read_hydrostatics(const Table& t, engine::hydro::HydroDatabase& db) {
  const Eigen::Index n = db.dof_count();
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  std::vector<bool> seen(static_cast<std::size_t>(n * n), false);
  const double rho_g = db.rho_kg_m3 * db.g_m_s2;
  for (const Row& row : t.rows) {
    require_fields(t, row, 3, 3, "I J Cbar");
    const int i = mode_index(t, row, 0, "I", static_cast<int>(n));
    const int j = mode_index(t, row, 1, "J", static_cast<int>(n));
    const double cbar = number(t, row, 2, "Cbar");
    const auto key = static_cast<std::size_t>(i * n + j);
    if (seen[key])
      throw core::InputError(
          where(t, row), "one row per (I, J)",
          "a second row for I = " + std::to_string(i + 1) + ", J = " + std::to_string(j + 1));
    seen[key] = true;
    c(i, j) = rho_g * std::pow(db.ulen_m, hydrostatic_power(i, j)) * cbar;
  }
  // WAMIT writes every (I, J), zeros included: a row short is a truncated file.
  if (t.rows.empty())
    throw core::InputError(
        core::SourceLocation{t.path, 1, 0, ""},
        std::to_string(n * n) + " rows I J Cbar (I, J = 1.." + std::to_string(n) + ")",
        "an empty file");
  const auto found = std::count(seen.begin(), seen.end(), true);
  if (found < n * n) {
    const auto first = std::find(seen.begin(), seen.end(), false) - seen.begin();
    throw core::InputError(core::SourceLocation{t.path, t.rows.back().line + 1, 0, ""},
                           std::to_string(n * n) + " rows I J Cbar, one for every I, J = 1.." +
                               std::to_string(n) + " as WAMIT writes them",
                           std::to_string(found) + " (the file ends at line " +
                               std::to_string(t.rows.back().line) +
                               "; the first missing is I = " + std::to_string(first / n + 1) +
                               ", J = " + std::to_string(first % n + 1) + ": a truncated file?)");
  }
  db.hydrostatics_file = t.path;
  db.hydrostatics = std::move(c);
}

}  // namespace floatsweep::io::wamit
