// ROOT.12d / ROOT.12s: full difference- and sum-frequency QTFs from WAMIT's second-order
// module (WAMIT User Manual v7, chapter 11, and section 3.8 for the normalisation).
//
// Row: PER_i PER_j BETA_i BETA_j I Mod Pha Re Im. Q = rho g L^m (Re + i Im) per unit
// amplitudes squared, m = 1 forces, 2 moments. Only unidirectional rows (BETA_i == BETA_j)
// are kept for now. A file normally stores one triangle (here .12d: PER_i <= PER_j, .12s
// the reverse): the other is filled by Hermitian symmetry, Q(j, i) = conj Q(i, j), for the
// difference QTF and by plain symmetry for the sum QTF. Entries the file gives are kept.

#include <cmath>
#include <complex>

#include "io/wamit_internal.hpp"

namespace floatsweep::io::wamit {

namespace {

struct QtfRow {
  const Row* row = nullptr;
  double per_i = 0.0, per_j = 0.0, beta = 0.0;
  int k = 0;
  double re = 0.0, im = 0.0;
};

}  // namespace

void read_qtf(const Table& t, engine::hydro::QtfKind kind, engine::hydro::HydroDatabase& db) {
  using engine::hydro::QtfKind;
  const std::string layout = "PER_i PER_j BETA_i BETA_j I Mod Pha Re Im";
  const int n = db.dof_count();
  std::vector<QtfRow> rows;
  rows.reserve(t.rows.size());
  std::size_t bidirectional = 0, limit_rows = 0;
  for (const Row& row : t.rows) {
    require_fields(t, row, 9, 9, layout);
    QtfRow r;
    r.row = &row;
    r.per_i = number(t, row, 0, "PER_i");
    r.per_j = number(t, row, 1, "PER_j");
    r.beta = number(t, row, 2, "BETA_i");
    const double beta_j = number(t, row, 3, "BETA_j");
    r.k = mode_index(t, row, 4, "I", n);
    number(t, row, 5, "Mod");
    number(t, row, 6, "Pha");
    r.re = number(t, row, 7, "Re");
    r.im = number(t, row, 8, "Im");
    if (std::abs(r.beta - beta_j) > 1e-6) {
      ++bidirectional;
      continue;
    }
    if (r.per_i <= 0.0 || r.per_j <= 0.0) {
      ++limit_rows;
      continue;
    }
    rows.push_back(r);
  }
  if (rows.empty())
    throw core::InputError(core::SourceLocation{t.path, 0, 0, ""},
                           "rows " + layout + " with BETA_i = BETA_j at finite periods", "none");
  Axis periods, headings;
  for (const auto& r : rows) {
    periods.add(r.per_i);
    periods.add(r.per_j);
    headings.add(r.beta);
  }
  periods.finish();
  headings.finish();

  engine::hydro::Qtf qtf;
  qtf.kind = kind;
  qtf.file = t.path;
  qtf.omega_rad_s = omegas_of_periods(periods);
  qtf.headings_deg = headings.values();
  const auto nf = static_cast<Eigen::Index>(periods.size());
  const std::size_t nh = headings.size();
  qtf.q.assign(nh, std::vector<Eigen::MatrixXcd>(static_cast<std::size_t>(n),
                                                 Eigen::MatrixXcd::Zero(nf, nf)));
  using Given = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;
  std::vector<std::vector<Given>> given(
      nh, std::vector<Given>(static_cast<std::size_t>(n), Given::Constant(nf, nf, false)));
  const double rho_g = db.rho_kg_m3 * db.g_m_s2;
  for (const auto& r : rows) {
    const std::size_t h = headings.index(r.beta);
    const auto k = static_cast<std::size_t>(r.k);
    const auto a = static_cast<Eigen::Index>(omega_index(periods, r.per_i));
    const auto b = static_cast<Eigen::Index>(omega_index(periods, r.per_j));
    if (given[h][k](a, b))
      throw core::InputError(where(t, *r.row), "one row per (PER_i, PER_j, BETA, I)",
                             "a second row for I = " + std::to_string(r.k + 1));
    given[h][k](a, b) = true;
    qtf.q[h][k](a, b) =
        rho_g * std::pow(db.ulen_m, second_order_power(r.k)) * std::complex<double>(r.re, r.im);
  }
  // Complete the square from the triangle the file holds.
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k)
      for (Eigen::Index a = 0; a < nf; ++a)
        for (Eigen::Index b = 0; b < nf; ++b) {
          if (given[h][k](a, b) || !given[h][k](b, a)) continue;
          const std::complex<double> v = qtf.q[h][k](b, a);
          qtf.q[h][k](a, b) = kind == QtfKind::difference ? std::conj(v) : v;
        }
  if (bidirectional > 0)
    db.notes.push_back(t.path + ": " + std::to_string(bidirectional) +
                       " rows with BETA_i != BETA_j (bidirectional, for crossing seas) not "
                       "used: this version takes the unidirectional rows only");
  if (limit_rows > 0)
    db.notes.push_back(t.path + ": " + std::to_string(limit_rows) + " rows at PER <= 0 skipped");
  (kind == QtfKind::difference ? db.difference_qtf : db.sum_qtf) = std::move(qtf);
}

}  // namespace floatsweep::io::wamit
