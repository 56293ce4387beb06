#include "engine/hydro/hydro_describe.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "engine/hydro/hydro_interpolation.hpp"

namespace floatsweep::engine::hydro {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kMaxIterations = 200;
constexpr double kRelTol = 1e-9;

const char* excitation_name(ExcitationSource s) {
  return s == ExcitationSource::diffraction ? "diffraction" : "Haskind";
}

const char* drift_name(MeanDriftSource s) {
  switch (s) {
    case MeanDriftSource::momentum:
      return "momentum";
    case MeanDriftSource::pressure:
      return "pressure";
    case MeanDriftSource::difference_qtf_diag:
      return "QTF diagonal";
  }
  return "?";
}

void frequency_range(std::ostringstream& out, const std::vector<double>& omega) {
  out << omega.size() << " frequencies";
  if (!omega.empty())
    out << " " << omega.front() << " ... " << omega.back() << " rad/s (periods "
        << kTwoPi / omega.back() << " ... " << kTwoPi / omega.front() << " s)";
}

void heading_range(std::ostringstream& out, const std::vector<double>& h) {
  if (h.size() == 1) {
    out << ", 1 heading " << h.front() << " deg";
    return;
  }
  out << ", " << h.size() << " headings";
  if (!h.empty()) out << " " << h.front() << " ... " << h.back() << " deg";
}

}  // namespace

std::vector<NaturalPeriod> estimate_natural_periods(const HydroDatabase& db,
                                                    const Eigen::MatrixXd& mass) {
  const Eigen::Index n = db.dof_count();
  if (mass.rows() != n || mass.cols() != n)
    throw std::invalid_argument("natural periods: the mass matrix must be " + std::to_string(n) +
                                " x " + std::to_string(n));
  std::vector<NaturalPeriod> out;
  if (!db.hydrostatics || db.omega_rad_s.empty()) return out;
  const Eigen::MatrixXd& c = *db.hydrostatics;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!(c(k, k) > 0.0)) continue;
    NaturalPeriod p;
    p.body = static_cast<int>(k / 6);
    p.mode = static_cast<int>(k % 6);
    const double a_start =
        db.added_mass_inf_freq ? (*db.added_mass_inf_freq)(k, k) : db.added_mass.back()(k, k);
    if (!(mass(k, k) + a_start > 0.0)) continue;
    double t = kTwoPi * std::sqrt((mass(k, k) + a_start) / c(k, k));
    for (p.iterations = 1; p.iterations <= kMaxIterations; ++p.iterations) {
      const RadiationSample r = interpolate_radiation(db, kTwoPi / t);
      const double m_total = mass(k, k) + r.added_mass(k, k);
      if (!(m_total > 0.0)) break;
      const double t_next = kTwoPi * std::sqrt(m_total / c(k, k));
      p.outside_range = r.clamped;
      const bool done = std::abs(t_next - t) <= kRelTol * t;
      t = t_next;
      if (done) {
        p.converged = true;
        break;
      }
    }
    p.period_s = t;
    out.push_back(p);
  }
  return out;
}

std::string describe(const HydroDatabase& db, const std::optional<Eigen::MatrixXd>& mass) {
  std::ostringstream out;
  out << "WAMIT data set " << db.root << ": " << db.body_count
      << (db.body_count == 1 ? " body" : " bodies") << " (" << db.dof_count()
      << " modes); rho = " << db.rho_kg_m3 << " kg/m^3, g = " << db.g_m_s2
      << " m/s^2, ULEN = " << db.ulen_m << " m\n";
  out << "  radiation (" << db.radiation_file << "): ";
  frequency_range(out, db.omega_rad_s);
  out << "; A(0) " << (db.added_mass_zero_freq ? "yes" : "no") << ", A(inf) "
      << (db.added_mass_inf_freq ? "yes" : "no") << "\n";
  if (db.excitation) {
    out << "  excitation, " << excitation_name(db.excitation->source) << " (" << db.excitation->file
        << "): ";
    frequency_range(out, db.excitation->omega_rad_s);
    heading_range(out, db.excitation->headings_deg);
    out << "\n";
  } else {
    out << "  excitation: none (no .3 or .2)\n";
  }
  if (db.hydrostatics) {
    out << "  hydrostatics (" << db.hydrostatics_file << "): diagonal";
    for (Eigen::Index k = 0; k < db.hydrostatics->rows(); ++k)
      out << " " << (*db.hydrostatics)(k, k);
    out << " (N/m, N m/rad; buoyancy terms as in the file)\n";
  } else {
    out << "  hydrostatics: none (no .hst)\n";
  }
  if (db.mean_drift) {
    out << "  mean drift, " << drift_name(db.mean_drift->source) << " (" << db.mean_drift->file
        << "): ";
    frequency_range(out, db.mean_drift->omega_rad_s);
    heading_range(out, db.mean_drift->headings_deg);
    out << "\n";
  } else {
    out << "  mean drift: none (no .9 or .8)\n";
  }
  for (const auto* q : {&db.difference_qtf, &db.sum_qtf}) {
    const bool diff = q == &db.difference_qtf;
    if (!*q) {
      out << "  " << (diff ? "difference" : "sum") << " QTF: none (no " << (diff ? ".12d" : ".12s")
          << ")\n";
      continue;
    }
    out << "  " << (diff ? "difference" : "sum") << " QTF (" << (*q)->file << "): ";
    frequency_range(out, (*q)->omega_rad_s);
    heading_range(out, (*q)->headings_deg);
    out << "\n";
  }
  if (mass) {
    const auto periods = estimate_natural_periods(db, *mass);
    out << "  natural periods (M given, A(2 pi/T), C from the file, C > 0 only):";
    if (periods.empty()) out << " none";
    out << "\n";
    for (const auto& p : periods) {
      out << "    body " << p.body + 1 << " " << mode_name(p.mode) << ": T = " << p.period_s
          << " s (" << 1.0 / p.period_s << " Hz)";
      if (!p.converged) out << " [not converged]";
      if (p.outside_range) out << " [A clamped: outside the frequency range]";
      out << "\n";
    }
  }
  for (const auto& note : db.notes) out << "  note: " << note << "\n";
  return out.str();
}

}  // namespace floatsweep::engine::hydro
