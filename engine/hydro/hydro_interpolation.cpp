#include "engine/hydro/hydro_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/errors.hpp"

namespace floatsweep::engine::hydro {

namespace {

std::string heading_list(const std::vector<double>& h) {
  std::ostringstream out;
  if (h.size() == 1) {
    out << h.front() << " deg only";
  } else {
    out << h.size() << " headings " << h.front() << " ... " << h.back() << " deg";
  }
  return out.str();
}

std::string degrees(double beta) {
  std::ostringstream out;
  out << beta << " deg";
  return out.str();
}

[[noreturn]] void heading_absent(const std::vector<double>& h, double beta, const std::string& file,
                                 const std::string& what) {
  throw core::InputError(core::SourceLocation{file, 0, 0, "heading"},
                         what + " (the file has " + heading_list(h) + ")", degrees(beta));
}

template <typename Grid>
void require_grid(const Grid& grid, const char* what) {
  if (grid.empty()) throw std::invalid_argument(std::string("empty grid: ") + what);
}

}  // namespace

GridPoint locate(const std::vector<double>& grid, double x) {
  require_grid(grid, "frequencies");
  GridPoint p;
  if (grid.size() == 1 || x <= grid.front()) {
    p.clamped = x < grid.front() || (grid.size() == 1 && x > grid.front());
    return p;
  }
  if (x >= grid.back()) {
    p.lo = p.hi = grid.size() - 1;
    p.clamped = x > grid.back();
    return p;
  }
  const auto it = std::upper_bound(grid.begin(), grid.end(), x);
  p.hi = static_cast<std::size_t>(it - grid.begin());
  p.lo = p.hi - 1;
  p.t = (x - grid[p.lo]) / (grid[p.hi] - grid[p.lo]);
  return p;
}

GridPoint locate_heading(const std::vector<double>& h, double heading_deg, const std::string& file,
                         double lone_heading_tol_deg) {
  require_grid(h, "headings");
  const std::size_t n = h.size();
  // Represent the query in [h0, h0 + 360) so that any multiple of 360 finds its heading.
  double b = h.front() + std::fmod(heading_deg - h.front(), 360.0);
  if (b < h.front()) b += 360.0;
  // Just below h0 + 360 is h0 itself (rounding of the modulo).
  if (h.front() + 360.0 - b < kHeadingMatchDeg) b = h.front();

  GridPoint p;
  if (n == 1) {
    // The distance round the circle: a query just below the heading is near it too.
    if (std::abs(std::remainder(heading_deg - h.front(), 360.0)) > lone_heading_tol_deg) {
      std::ostringstream what;
      what << "a heading within " << lone_heading_tol_deg
           << " deg of the one heading the file holds";
      heading_absent(h, heading_deg, file, what.str());
    }
    return p;
  }
  double widest_step = 0.0;
  for (std::size_t i = 1; i < n; ++i) widest_step = std::max(widest_step, h[i] - h[i - 1]);
  const double closing_gap = h.front() + 360.0 - h.back();
  const bool spans_circle = closing_gap <= widest_step + kHeadingMatchDeg;

  if (b <= h.back() + kHeadingMatchDeg) {
    GridPoint inside = locate(h, std::min(b, h.back()));
    inside.clamped = false;
    return inside;
  }
  if (!spans_circle) heading_absent(h, heading_deg, file, "a heading within the tabulated range");
  // In the gap from the last heading round to the first one + 360.
  p.lo = n - 1;
  p.hi = 0;
  p.t = closing_gap > 0.0 ? (b - h.back()) / closing_gap : 0.0;
  return p;
}

GridPoint locate_qtf_heading(const Qtf& qtf, double heading_deg) {
  return locate_heading(qtf.headings_deg, heading_deg, qtf.file, kQtfLoneHeadingTolDeg);
}

RadiationSample interpolate_radiation(const HydroDatabase& db, double omega_rad_s) {
  const GridPoint p = locate(db.omega_rad_s, omega_rad_s);
  RadiationSample s;
  s.added_mass = (1.0 - p.t) * db.added_mass[p.lo] + p.t * db.added_mass[p.hi];
  s.damping = (1.0 - p.t) * db.damping[p.lo] + p.t * db.damping[p.hi];
  s.clamped = p.clamped;
  return s;
}

ExcitationSample interpolate_excitation(const Excitation& ex, double omega_rad_s,
                                        double heading_deg) {
  const GridPoint w = locate(ex.omega_rad_s, omega_rad_s);
  const GridPoint b = locate_heading(ex.headings_deg, heading_deg, ex.file);
  const auto at = [&](std::size_t f, std::size_t h) -> const Eigen::VectorXcd& {
    return ex.x[f][h];
  };
  ExcitationSample s;
  s.x = (1.0 - w.t) * ((1.0 - b.t) * at(w.lo, b.lo) + b.t * at(w.lo, b.hi)) +
        w.t * ((1.0 - b.t) * at(w.hi, b.lo) + b.t * at(w.hi, b.hi));
  s.clamped = w.clamped;
  return s;
}

MeanDriftSample interpolate_mean_drift(const MeanDrift& md, double omega_rad_s,
                                       double heading_deg) {
  const GridPoint w = locate(md.omega_rad_s, omega_rad_s);
  const double lone_tol =
      md.source == MeanDriftSource::difference_qtf_diag ? kQtfLoneHeadingTolDeg : kHeadingMatchDeg;
  const GridPoint b = locate_heading(md.headings_deg, heading_deg, md.file, lone_tol);
  MeanDriftSample s;
  s.f = (1.0 - w.t) * ((1.0 - b.t) * md.f[w.lo][b.lo] + b.t * md.f[w.lo][b.hi]) +
        w.t * ((1.0 - b.t) * md.f[w.hi][b.lo] + b.t * md.f[w.hi][b.hi]);
  s.clamped = w.clamped;
  return s;
}

QtfSample interpolate_qtf(const Qtf& qtf, double heading_deg, double omega_i_rad_s,
                          double omega_j_rad_s) {
  const GridPoint b = locate_qtf_heading(qtf, heading_deg);
  const GridPoint wi = locate(qtf.omega_rad_s, omega_i_rad_s);
  const GridPoint wj = locate(qtf.omega_rad_s, omega_j_rad_s);
  const auto i0 = static_cast<Eigen::Index>(wi.lo), i1 = static_cast<Eigen::Index>(wi.hi);
  const auto j0 = static_cast<Eigen::Index>(wj.lo), j1 = static_cast<Eigen::Index>(wj.hi);
  const auto bilinear = [&](const Eigen::MatrixXcd& m) {
    return (1.0 - wi.t) * ((1.0 - wj.t) * m(i0, j0) + wj.t * m(i0, j1)) +
           wi.t * ((1.0 - wj.t) * m(i1, j0) + wj.t * m(i1, j1));
  };
  const std::size_t modes = qtf.q[b.lo].size();
  QtfSample s;
  s.q.resize(static_cast<Eigen::Index>(modes));
  for (std::size_t k = 0; k < modes; ++k) {
    s.q(static_cast<Eigen::Index>(k)) =
        (1.0 - b.t) * bilinear(qtf.q[b.lo][k]) + b.t * bilinear(qtf.q[b.hi][k]);
  }
  s.clamped = wi.clamped || wj.clamped;
  return s;
}

}  // namespace floatsweep::engine::hydro
