#include "engine/hydro/panel_database.hpp"

#include <algorithm>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace floatsweep::engine::hydro {

namespace {

/// The indices of v in ascending order of value; a repeated value is refused.
std::vector<std::size_t> ascending(const std::vector<double>& v, const char* what) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (v[order[k]] == v[order[k - 1]])
      throw std::invalid_argument(std::string("panel_database: a repeated ") + what);
  return order;
}

}  // namespace

HydroDatabase panel_database(const panel::CoefficientSet& set, const panel::CoefficientRequest& rq,
                             double ulen_m) {
  HydroDatabase db;
  db.ulen_m = ulen_m;
  db.rho_kg_m3 = rq.rho_kg_m3;
  db.g_m_s2 = rq.g_m_s2;
  db.body_count = static_cast<int>(rq.reference_points_m.size());
  const auto by_omega = ascending(rq.omega_rad_s, "frequency");
  std::vector<double> headings_deg;
  for (double h : rq.headings_rad) headings_deg.push_back(h * 180.0 / std::numbers::pi);
  const auto by_heading = ascending(headings_deg, "heading");

  Excitation ex;
  ex.source = ExcitationSource::diffraction;
  for (std::size_t h : by_heading) ex.headings_deg.push_back(headings_deg[h]);
  for (std::size_t f : by_omega) {
    const panel::FrequencyResult& r = set.frequencies.at(f);
    db.omega_rad_s.push_back(rq.omega_rad_s[f]);
    db.added_mass.push_back(r.added_mass);
    db.damping.push_back(r.damping);
    ex.omega_rad_s.push_back(rq.omega_rad_s[f]);
    std::vector<Eigen::VectorXcd> row;
    for (std::size_t h : by_heading)
      row.emplace_back(r.excitation.col(static_cast<Eigen::Index>(h)));
    ex.x.push_back(std::move(row));
  }
  db.added_mass_zero_freq = set.added_mass_zero;
  db.added_mass_inf_freq = set.added_mass_infinite;
  if (!rq.headings_rad.empty()) db.excitation = std::move(ex);
  db.hydrostatics = set.restoring;
  return db;
}

}  // namespace floatsweep::engine::hydro
