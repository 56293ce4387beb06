#include "engine/hydro/hydro_database.hpp"

#include <stdexcept>

namespace floatsweep::engine::hydro {

MeanDrift mean_drift_from_difference_qtf(const Qtf& qtf) {
  if (qtf.kind != QtfKind::difference)
    throw std::invalid_argument("mean drift needs a difference-frequency QTF, not a sum one");
  MeanDrift out;
  out.source = MeanDriftSource::difference_qtf_diag;
  out.file = qtf.file;
  out.omega_rad_s = qtf.omega_rad_s;
  out.headings_deg = qtf.headings_deg;
  const std::size_t nf = qtf.omega_rad_s.size();
  const std::size_t nh = qtf.headings_deg.size();
  const Eigen::Index ndof = qtf.q.empty() ? 0 : static_cast<Eigen::Index>(qtf.q[0].size());
  out.f.assign(nf, std::vector<Eigen::VectorXd>(nh, Eigen::VectorXd::Zero(ndof)));
  for (std::size_t h = 0; h < nh; ++h)
    for (Eigen::Index k = 0; k < ndof; ++k)
      for (std::size_t i = 0; i < nf; ++i) {
        const auto ii = static_cast<Eigen::Index>(i);
        // The mean of a difference-frequency force in one regular wave is its diagonal.
        out.f[i][h](k) = qtf.q[h][static_cast<std::size_t>(k)](ii, ii).real();
      }
  return out;
}

const char* mode_name(int mode_in_body) {
  static const char* const names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  if (mode_in_body < 0 || mode_in_body > 5) return "?";
  return names[mode_in_body];
}

}  // namespace floatsweep::engine::hydro
