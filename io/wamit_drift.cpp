// ROOT.8 (momentum) / ROOT.9 (pressure): mean drift forces (WAMIT User Manual v7,
// sections 3.8, 5.2).
//
// Row: PER BETA1 BETA2 I Mod Pha Re Im. F = rho g L^m Fbar per unit amplitude squared,
// m = 1 forces, 2 moments. Only unidirectional rows (BETA1 == BETA2) are kept: their Re part
// is the mean drift (Im is zero there). The momentum method gives surge, sway and yaw only:
// the other modes stay 0.

#include <cmath>

#include "io/wamit_internal.hpp"

namespace floatsweep::io::wamit {

namespace {

struct DriftRow {
  const Row* row = nullptr;
  double per = 0.0, beta = 0.0;
  int i = 0;
  double re = 0.0;
};

}  // namespace

void read_mean_drift(const Table& t, engine::hydro::MeanDriftSource source,
                     engine::hydro::HydroDatabase& db) {
  const std::string layout = "PER BETA1 BETA2 I Mod Pha Re Im";
  const int n = db.dof_count();
  std::vector<DriftRow> rows;
  std::size_t bidirectional = 0, limit_rows = 0;
  for (const Row& row : t.rows) {
    require_fields(t, row, 8, 8, layout);
    DriftRow r;
    r.row = &row;
    r.per = number(t, row, 0, "PER");
    r.beta = number(t, row, 1, "BETA1");
    const double beta2 = number(t, row, 2, "BETA2");
    r.i = mode_index(t, row, 3, "I", n);
    number(t, row, 4, "Mod");
    number(t, row, 5, "Pha");
    r.re = number(t, row, 6, "Re");
    number(t, row, 7, "Im");
    if (std::abs(r.beta - beta2) > 1e-6) {
      ++bidirectional;
      continue;
    }
    if (r.per <= 0.0) {
      ++limit_rows;
      continue;
    }
    rows.push_back(r);
  }
  if (rows.empty())
    throw core::InputError(core::SourceLocation{t.path, 0, 0, ""},
                           "rows " + layout + " with BETA1 = BETA2 at a finite period", "none");
  PeriodHeadingGrid grid(rows, n);
  engine::hydro::MeanDrift md;
  md.source = source;
  md.file = t.path;
  md.omega_rad_s = grid.omega_rad_s();
  md.headings_deg = grid.headings_deg();
  md.f.assign(grid.frequencies(),
              std::vector<Eigen::VectorXd>(grid.headings(), Eigen::VectorXd::Zero(n)));
  const double rho_g = db.rho_kg_m3 * db.g_m_s2;
  for (const auto& r : rows) {
    const auto [f, h] = grid.claim(t, r);
    md.f[f][h](r.i) = rho_g * std::pow(db.ulen_m, second_order_power(r.i)) * r.re;
  }
  if (bidirectional > 0)
    db.notes.push_back(t.path + ": " + std::to_string(bidirectional) +
                       " rows with BETA1 != BETA2 (bidirectional, for crossing seas) not used: "
                       "this version takes the unidirectional rows only");
  if (limit_rows > 0)
    db.notes.push_back(t.path + ": " + std::to_string(limit_rows) + " rows at PER <= 0 skipped");
  db.mean_drift = std::move(md);
}

}  // namespace floatsweep::io::wamit
