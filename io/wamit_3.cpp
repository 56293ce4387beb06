// ROOT.3 (diffraction) / ROOT.2 (Haskind): first-order exciting forces per unit wave
// amplitude (WAMIT User Manual v7, sections 3.3, 5.2).
//
// Row: PER BETA I Mod(Xbar) Pha(Xbar, deg) Re(Xbar) Im(Xbar). X = rho g L^m (Re + i Im),
// m = 2 forces, 3 moments, for the signal Re{X e^{i omega t}} with the phase relative to the
// incident-wave elevation at the global origin. Re and Im are read (not Mod and Pha): they
// carry the same information without the rounding of the phase. Omitted entries are 0.

#include <cmath>
#include <complex>

#include "io/wamit_internal.hpp"

namespace floatsweep::io::wamit {

namespace {

struct ExcitationRow {
  const Row* row = nullptr;
  double per = 0.0, beta = 0.0;
  int i = 0;
  double re = 0.0, im = 0.0;
};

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
  for (const auto& r : rows) {
    const auto [f, h] = grid.claim(t, r);
    const double scale = rho_g * std::pow(db.ulen_m, excitation_power(r.i));
    ex.x[f][h](r.i) = scale * std::complex<double>(r.re, r.im);
  }
  if (limit_rows > 0)
    db.notes.push_back(t.path + ": " + std::to_string(limit_rows) +
                       " rows at PER <= 0 (zero or infinite period) skipped");
  db.excitation = std::move(ex);
}

}  // namespace floatsweep::io::wamit
