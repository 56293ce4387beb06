// ROOT.3 (diffraction) / ROOT.2 (Haskind): first-order exciting forces per unit wave
// amplitude (WAMIT User Manual v7, sections 3.3, 5.2).
//
// Row: PER BETA I Mod(Xbar) Pha(Xbar, deg) Re(Xbar) Im(Xbar). X = rho g L^m (Re + i Im),
// m = 2 forces, 3 moments, for the signal Re{X e^{i omega t}} with the phase relative to the
// incident-wave elevation at the global origin. Re and Im are read (not Mod and Pha): they
// carry the same information without the rounding of the phase. WAMIT writes every mode it
// computed at every (PER, BETA): a heading missing at some period, or a (PER, BETA) short of
// the modes the others have, is a truncated or edited file and an error at its last row.

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "io/wamit_internal.hpp"

namespace floatsweep::io::wamit {

namespace {

struct ExcitationRow {
  const Row* row = nullptr;
  double per = 0.0, beta = 0.0;
  int i = 0;
  double re = 0.0, im = 0.0;
};

std::string shortest(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// Every (PER, BETA) has a row, and each has every mode that any has (see the header).
void check_complete(const Table& t, const PeriodHeadingGrid& grid,
                    const std::vector<std::vector<bool>>& modes,
                    const std::vector<const Row*>& last,
                    const std::vector<const Row*>& last_of_frequency,
                    const std::vector<bool>& any_mode) {
  const auto omega = grid.omega_rad_s();
  for (std::size_t f = 0; f < grid.frequencies(); ++f)
    for (std::size_t h = 0; h < grid.headings(); ++h) {
      const std::size_t cell = f * grid.headings() + h;
      const std::string at = "PER = " + shortest(2.0 * std::numbers::pi / omega[f]) +
                             " s, BETA = " + shortest(grid.headings_deg()[h]) + " deg";
      if (!last[cell])
        throw core::InputError(where(t, *last_of_frequency[f]),
                               "rows for every heading of the file at every period",
                               "none at " + at + " (a truncated file?)");
      std::string missing;
      for (std::size_t i = 0; i < any_mode.size(); ++i)
        if (any_mode[i] && !modes[cell][i])
          missing += (missing.empty() ? "" : ", ") + std::to_string(i + 1);
      if (!missing.empty())
        throw core::InputError(where(t, *last[cell]),
                               "the same modes at every (PER, BETA), as WAMIT writes them",
                               "no I = " + missing + " at " + at + " (a truncated file?)");
    }
}

}  // namespace

void read_excitation(const Table& t, engine::hydro::ExcitationSource source,
                     engine::hydro::HydroDatabase& db) {
  const std::string layout = "PER BETA I Mod Pha Re Im";
  const int n = db.dof_count();
  std::vector<ExcitationRow> rows;
  rows.reserve(t.rows.size());
  std::size_t limit_rows = 0;
  for (const Row& row : t.rows) {
    require_fields(t, row, 7, 7, layout);
    ExcitationRow r;
    r.row = &row;
    r.per = number(t, row, 0, "PER");
    r.beta = number(t, row, 1, "BETA");
    r.i = mode_index(t, row, 2, "I", n);
    number(t, row, 3, "Mod");
    number(t, row, 4, "Pha");
    r.re = number(t, row, 5, "Re");
    r.im = number(t, row, 6, "Im");
    if (r.per <= 0.0) {
      ++limit_rows;  // omega = 0 or inf: nothing to interpolate, skipped
      continue;
    }
    rows.push_back(r);
  }
  if (rows.empty())
    throw core::InputError(core::SourceLocation{t.path, 0, 0, ""},
                           "rows " + layout + " at a finite period", "no data");

  PeriodHeadingGrid grid(rows, n);
  engine::hydro::Excitation ex;
  ex.source = source;
  ex.file = t.path;
  ex.omega_rad_s = grid.omega_rad_s();
  ex.headings_deg = grid.headings_deg();
  ex.x.assign(grid.frequencies(),
              std::vector<Eigen::VectorXcd>(grid.headings(), Eigen::VectorXcd::Zero(n)));
  const double rho_g = db.rho_kg_m3 * db.g_m_s2;
  // per (frequency, heading): the modes given, and the last row giving one
  const std::size_t cells = grid.frequencies() * grid.headings();
  std::vector<std::vector<bool>> modes(cells, std::vector<bool>(static_cast<std::size_t>(n)));
  std::vector<const Row*> last(cells, nullptr);
  std::vector<const Row*> last_of_frequency(grid.frequencies(), nullptr);
  std::vector<bool> any_mode(static_cast<std::size_t>(n), false);
  for (const auto& r : rows) {
    const auto [f, h] = grid.claim(t, r);
    const double scale = rho_g * std::pow(db.ulen_m, excitation_power(r.i));
    ex.x[f][h](r.i) = scale * std::complex<double>(r.re, r.im);
    const std::size_t cell = f * grid.headings() + h;
    modes[cell][static_cast<std::size_t>(r.i)] = true;
    any_mode[static_cast<std::size_t>(r.i)] = true;
    last[cell] = last_of_frequency[f] = r.row;
  }
  check_complete(t, grid, modes, last, last_of_frequency, any_mode);
  if (limit_rows > 0)
    db.notes.push_back(t.path + ": " + std::to_string(limit_rows) +
                       " rows at PER <= 0 (zero or infinite period) skipped");
  db.excitation = std::move(ex);
}

}  // namespace floatsweep::io::wamit
