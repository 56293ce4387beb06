// ROOT.1: added mass and radiation damping (WAMIT User Manual v7, sections 3.2, 3.9, 5.2).
//
// Row: PER I J Abar(I,J) [Bbar(I,J)]. PER is the wave period in s (the files here were
// written with periods; WAMIT's output option for frequencies would change column 1).
// PER < 0 codes the infinite period (omega = 0) and PER = 0 the zero period (omega = inf):
// those rows hold Abar only (damping vanishes at both limits), with the same factor rho L^k.
// A = rho L^k Abar, B = rho omega L^k Bbar, k = 3, 4, 5 (translation-translation, mixed,
// rotation-rotation, by mode index modulo 6). Rows are sparse: an omitted entry is 0.

#include <algorithm>
#include <cmath>
#include <map>

#include "io/wamit_internal.hpp"

namespace floatsweep::io::wamit {

namespace {

using engine::hydro::HydroDatabase;

struct RadiationRow {
  const Row* row = nullptr;
  double per = 0.0;
  int i = 0, j = 0;  // 0-based modes
  double a = 0.0, b = 0.0;
};

/// Number of bodies: ceil(largest index / 6), cut back to the leading bodies whose own
/// diagonal block has rows (a real N-body run always writes each body's own added mass),
/// so a stray index beyond them is reported at its line rather than inventing bodies.
int infer_body_count(const Table& t, const std::vector<RadiationRow>& rows) {
  int largest = 0;
  for (const auto& r : rows) largest = std::max({largest, r.i, r.j});
  const int guess = largest / 6 + 1;
  std::vector<bool> has_block(static_cast<std::size_t>(guess), false);
  for (const auto& r : rows)
    if (r.i / 6 == r.j / 6) has_block[static_cast<std::size_t>(r.i / 6)] = true;
  int n = 0;
  while (n < guess && has_block[static_cast<std::size_t>(n)]) ++n;
  if (n == 0)
    throw core::InputError(where(t, *rows.front().row), "rows of body 1 (modes 1..6)", "none");
  for (const auto& r : rows) {
    const int worst = std::max(r.i, r.j);
    if (worst < 6 * n) continue;
    const std::size_t k = r.i == worst ? 1 : 2;
    throw core::InputError(where(t, *r.row, k, k == 1 ? "I" : "J"),
                           "a mode index 1.." + std::to_string(6 * n) + " (the other rows imply " +
                               std::to_string(n) + (n == 1 ? " body)" : " bodies)"),
                           std::to_string(worst + 1));
  }
  return n;
}

/// Sum over diagonal entries of |x - y| relative to the entry's scale in the finite data.
double distance(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, const Eigen::MatrixXd& lo,
                const Eigen::MatrixXd& hi) {
  double d = 0.0;
  for (Eigen::Index k = 0; k < x.rows(); ++k) {
    const double scale = std::max(std::abs(lo(k, k)), std::abs(hi(k, k)));
    if (scale > 0.0) d += std::abs(x(k, k) - y(k, k)) / scale;
  }
  return d;
}

/// Capytaine's WAMIT export writes PER = 0 and PER = -1 the other way round: A(inf) must
/// resemble A at the highest tabulated frequency and A(0) the lowest.
void check_limit_codes(HydroDatabase& db) {
  if (db.omega_rad_s.size() < 2) return;
  const Eigen::MatrixXd& lo = db.added_mass.front();
  const Eigen::MatrixXd& hi = db.added_mass.back();
  const bool inf_looks_low =
      db.added_mass_inf_freq &&
      distance(*db.added_mass_inf_freq, hi, lo, hi) > distance(*db.added_mass_inf_freq, lo, lo, hi);
  const bool zero_looks_high =
      db.added_mass_zero_freq && distance(*db.added_mass_zero_freq, lo, lo, hi) >
                                     distance(*db.added_mass_zero_freq, hi, lo, hi);
  if (db.added_mass_inf_freq && db.added_mass_zero_freq && inf_looks_low && zero_looks_high) {
    std::swap(db.added_mass_inf_freq, db.added_mass_zero_freq);
    db.notes.push_back(db.radiation_file +
                       ": the PER = 0 row resembles the lowest frequency and PER = -1 the "
                       "highest (Capytaine's export swaps the codes): swapped, PER = 0 taken "
                       "as A(0) and PER = -1 as A(inf)");
  } else if (inf_looks_low) {
    db.notes.push_back(db.radiation_file +
                       ": the PER = 0 row (A at infinite frequency) is closer to A at the "
                       "lowest tabulated frequency than the highest; kept as A(inf), check "
                       "the period codes");
  } else if (zero_looks_high) {
    db.notes.push_back(db.radiation_file +
                       ": the PER = -1 row (A at zero frequency) is closer to A at the "
                       "highest tabulated frequency than the lowest; kept as A(0), check "
                       "the period codes");
  }
}

}  // namespace

void read_radiation(const Table& t, HydroDatabase& db) {
  db.radiation_file = t.path;
  if (t.rows.empty())
    throw core::InputError(core::SourceLocation{t.path, 0, 0, ""}, "rows PER I J Abar Bbar",
                           "no data");
  const std::string layout = "PER I J Abar Bbar; Bbar absent for PER <= 0";
  std::vector<RadiationRow> rows;
  rows.reserve(t.rows.size());
  for (const Row& row : t.rows) {
    require_fields(t, row, 4, 5, layout);
    RadiationRow r;
    r.row = &row;
    r.per = number(t, row, 0, "PER");
    r.i = mode_index(t, row, 1, "I", 0);
    r.j = mode_index(t, row, 2, "J", 0);
    r.a = number(t, row, 3, "Abar");
    if (r.per > 0.0) {
      require_fields(t, row, 5, 5, "PER I J Abar Bbar for a finite period");
      r.b = number(t, row, 4, "Bbar");
    } else if (row.fields.size() == 5) {
      number(t, row, 4, "Bbar");  // still checked; damping is zero at both limits
    }
    rows.push_back(r);
  }
  db.body_count = infer_body_count(t, rows);
  const Eigen::Index n = db.dof_count();

  Axis periods;
  for (const auto& r : rows)
    if (r.per > 0.0) periods.add(r.per);
  periods.finish();
  if (periods.size() == 0)
    throw core::InputError(core::SourceLocation{t.path, 0, 0, "PER"},
                           "at least one finite wave period", "only PER = -1 / 0 rows");
  db.omega_rad_s = omegas_of_periods(periods);
  const std::size_t nf = periods.size();
  db.added_mass.assign(nf, Eigen::MatrixXd::Zero(n, n));
  db.damping.assign(nf, Eigen::MatrixXd::Zero(n, n));

  // Seen entries per frequency slot (nf finite slots, then omega = 0, then omega = inf).
  std::vector<std::vector<bool>> seen(nf + 2, std::vector<bool>(static_cast<std::size_t>(n * n)));
  const double rho = db.rho_kg_m3, ulen = db.ulen_m;
  for (const auto& r : rows) {
    const double scale = rho * std::pow(ulen, radiation_power(r.i, r.j));
    std::size_t slot = 0;
    Eigen::MatrixXd* a = nullptr;
    if (r.per > 0.0) {
      slot = omega_index(periods, r.per);
      a = &db.added_mass[slot];
      db.damping[slot](r.i, r.j) = scale * db.omega_rad_s[slot] * r.b;
    } else if (r.per < 0.0) {
      slot = nf;
      if (!db.added_mass_zero_freq) db.added_mass_zero_freq = Eigen::MatrixXd::Zero(n, n);
      a = &*db.added_mass_zero_freq;
    } else {
      slot = nf + 1;
      if (!db.added_mass_inf_freq) db.added_mass_inf_freq = Eigen::MatrixXd::Zero(n, n);
      a = &*db.added_mass_inf_freq;
    }
    const auto key = static_cast<std::size_t>(r.i * n + r.j);
    if (seen[slot][key])
      throw core::InputError(
          where(t, *r.row), "one row per (PER, I, J)",
          "a second row for I = " + std::to_string(r.i + 1) + ", J = " + std::to_string(r.j + 1));
    seen[slot][key] = true;
    (*a)(r.i, r.j) = scale * r.a;
  }
  check_limit_codes(db);
}

}  // namespace floatsweep::io::wamit
