#include "engine/hydro/wave_loads.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "engine/hydro/hydro_interpolation.hpp"

namespace floatsweep::engine::hydro {
namespace {

using Complex = std::complex<double>;
constexpr double kDeg = 180.0 / std::numbers::pi;

std::string range_text(const std::vector<double>& v) {
  std::ostringstream s;
  s << v.front() << " to " << v.back();
  return s.str();
}

void check_frequencies(const std::vector<environment::WaveComponent>& comp,
                       const std::vector<double>& omega, const std::string& what,
                       const core::SourceLocation& where) {
  // Clamping an excitation or drift coefficient at the end of its table would invent a load:
  // refuse a record that reaches outside the data.
  const double lo = omega.front(), hi = omega.back();
  for (const auto& c : comp) {
    if (c.omega_rad_s < lo * (1.0 - 1e-9) || c.omega_rad_s > hi * (1.0 + 1e-9)) {
      std::ostringstream found;
      found << "a wave component at " << c.omega_rad_s << " rad/s; the " << what << " covers "
            << range_text(omega) << " rad/s (narrow environment.waves.omega_min/omega_max)";
      throw core::InputError(where, "wave frequencies inside the hydrodynamic data", found.str());
    }
  }
}

}  // namespace

WaveLoads::WaveLoads(const HydroDatabase& db, std::vector<int> set_bodies,
                     std::vector<Eigen::Vector2d> phase_origin_m,
                     std::vector<environment::WaveComponent> components, double heading_deg,
                     model::WaveDrift drift, const core::SourceLocation& where,
                     std::vector<double> initial_yaw_rad)
    : db_(db),
      set_bodies_(std::move(set_bodies)),
      comp_(std::move(components)),
      heading_deg_(heading_deg),
      drift_(drift),
      where_(where) {
  const std::size_t nb = set_bodies_.size();
  if (!db_.excitation) {
    throw core::InputError(where_, "a data set with first-order excitation (ROOT.3 or ROOT.2)",
                           "none in " + db_.root);
  }
  check_frequencies(comp_, db_.excitation->omega_rad_s, "excitation data", where_);
  if (drift_ != model::WaveDrift::none && !db_.mean_drift && !db_.difference_qtf) {
    throw core::InputError(where_, "mean drift data (ROOT.8, .9 or .12d) for wave_drift",
                           "none in " + db_.root);
  }
  if (drift_ == model::WaveDrift::full_qtf && !db_.difference_qtf) {
    throw core::InputError(where_, "a difference-frequency QTF (ROOT.12d) for full_qtf",
                           "none in " + db_.root);
  }
  if (drift_ == model::WaveDrift::mean || drift_ == model::WaveDrift::newman) {
    const auto& md_omega =
        db_.mean_drift ? db_.mean_drift->omega_rad_s : db_.difference_qtf->omega_rad_s;
    check_frequencies(comp_, md_omega, "mean drift data", where_);
  }
  if (drift_ == model::WaveDrift::full_qtf) {
    check_frequencies(comp_, db_.difference_qtf->omega_rad_s, "QTF", where_);
  }
  const double cb = std::cos(heading_deg_ / kDeg), sb = std::sin(heading_deg_ / kDeg);
  amp_.resize(nb);
  x_.resize(nb);
  d_.resize(nb);
  yaw_cached_deg_.assign(nb, 0.0);
  for (std::size_t i = 0; i < nb && i < initial_yaw_rad.size(); ++i) {
    yaw_cached_deg_[i] = initial_yaw_rad[i] * kDeg;
  }
  mean_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * nb));
  if (drift_ == model::WaveDrift::full_qtf) {
    qtf_block_.assign(nb, std::vector<Eigen::MatrixXcd>(6));
    qtf_tabulated_.assign(
        static_cast<std::size_t>(db_.body_count),
        std::vector<std::vector<Eigen::MatrixXcd>>(db_.difference_qtf->headings_deg.size()));
  }
  sqrt_d_.resize(nb);
  signed_sqrt_d_.resize(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    const Eigen::Vector2d o = phase_origin_m[i];
    amp_[i].resize(static_cast<Eigen::Index>(comp_.size()));
    for (std::size_t j = 0; j < comp_.size(); ++j) {
      const auto& c = comp_[j];
      const double phase = c.phase_rad - c.wavenumber_rad_m * (o.x() * cb + o.y() * sb);
      amp_[i](static_cast<Eigen::Index>(j)) = std::polar(c.amplitude_m, phase);
    }
    const double beta_rel = heading_deg_ - yaw_cached_deg_[i];
    interpolate_body(static_cast<int>(i), beta_rel);
    if (drift_ == model::WaveDrift::full_qtf) build_qtf(static_cast<int>(i), beta_rel);
  }
}

void WaveLoads::interpolate_body(int i, double beta_rel_deg) {
  const std::size_t ii = static_cast<std::size_t>(i);
  const Eigen::Index m0 = 6 * set_bodies_[ii];
  const Eigen::Index n = static_cast<Eigen::Index>(comp_.size());
  x_[ii].resize(n, 6);
  d_[ii] = Eigen::MatrixXd::Zero(n, 6);
  Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
  MeanDrift from_qtf;
  const MeanDrift* md = nullptr;
  // With the full QTF the mean is its own diagonal, at the same heading (build_qtf).
  if (drift_ == model::WaveDrift::mean || drift_ == model::WaveDrift::newman) {
    if (db_.mean_drift) {
      md = &*db_.mean_drift;
    } else {
      from_qtf = mean_drift_from_difference_qtf(*db_.difference_qtf);
      md = &from_qtf;
    }
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double w = comp_[static_cast<std::size_t>(j)].omega_rad_s;
    x_[ii].row(j) =
        interpolate_excitation(*db_.excitation, w, beta_rel_deg).x.segment<6>(m0).transpose();
    if (md)
      d_[ii].row(j) = interpolate_mean_drift(*md, w, beta_rel_deg).f.segment<6>(m0).transpose();
    mean += std::norm(amp_[ii](j)) * d_[ii].row(j).transpose();
  }
  sqrt_d_[ii] = d_[ii].cwiseAbs().cwiseSqrt();
  signed_sqrt_d_[ii] = d_[ii].cwiseSign().cwiseProduct(sqrt_d_[ii]);
  mean_.segment<6>(6 * i) = mean;
}

void WaveLoads::build_qtf(int i, double beta_rel_deg) {
  const std::size_t ii = static_cast<std::size_t>(i);
  const Qtf& qtf = *db_.difference_qtf;
  // The two tabulated headings that bracket beta_rel (a located InputError outside the table).
  const GridPoint h = locate_qtf_heading(qtf, beta_rel_deg);
  if (qtf_weights_.empty()) {
    // Interpolation weights of each component on the QTF grid, with the grid compacted to
    // the frequencies actually touched.
    std::vector<int> compact(qtf.omega_rad_s.size(), -1);
    std::vector<std::size_t> used;
    auto index_of = [&](std::size_t g) {
      if (compact[g] < 0) {
        compact[g] = static_cast<int>(used.size());
        used.push_back(g);
      }
      return compact[g];
    };
    for (const auto& c : comp_) {
      const GridPoint g = locate(qtf.omega_rad_s, c.omega_rad_s);
      qtf_weights_.push_back({index_of(g.lo), index_of(g.hi), 1.0 - g.t, g.t});
    }
    qtf_grid_ = static_cast<int>(used.size());
    qtf_used_ = used;
  }
  const std::size_t set_body = static_cast<std::size_t>(set_bodies_[ii]);
  const auto& lo = tabulated_qtf(set_body, h.lo);
  const auto& hi = tabulated_qtf(set_body, h.hi);
  const double w_lo = 1.0 - h.t, w_hi = h.t;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(6);
  for (std::size_t m = 0; m < 6; ++m) {
    // Linear in heading: a weighted sum of the two headings' blocks (an empty one is zero).
    const bool use_lo = w_lo != 0.0 && lo[m].size() > 0;
    const bool use_hi = w_hi != 0.0 && hi[m].size() > 0;
    Eigen::MatrixXcd& block = qtf_block_[ii][m];
    if (use_lo && use_hi) {
      block = w_lo * lo[m] + w_hi * hi[m];
    } else if (use_lo) {
      block = w_lo * lo[m];
    } else if (use_hi) {
      block = w_hi * hi[m];
    } else {
      block.resize(0, 0);  // a mode neither heading loads
      continue;
    }
    // The mean of the model is sum_j |A_j|^2 Q(w_j, w_j), the same bilinear form on the
    // diagonal of the block in use: the time average of F2 at this heading.
    for (std::size_t j = 0; j < comp_.size(); ++j) {
      const auto& wj = qtf_weights_[j];
      const double qjj = (wj.w_lo * wj.w_lo * block(wj.lo, wj.lo) +
                          wj.w_lo * wj.w_hi * (block(wj.lo, wj.hi) + block(wj.hi, wj.lo)) +
                          wj.w_hi * wj.w_hi * block(wj.hi, wj.hi))
                             .real();
      mean(static_cast<Eigen::Index>(m)) += std::norm(amp_[ii](static_cast<Eigen::Index>(j))) * qjj;
    }
  }
  mean_.segment<6>(6 * i) = mean;
}

const std::vector<Eigen::MatrixXcd>& WaveLoads::tabulated_qtf(std::size_t set_body, std::size_t h) {
  std::vector<Eigen::MatrixXcd>& modes = qtf_tabulated_[set_body][h];
  if (!modes.empty()) return modes;
  // First use of this heading: gather the compacted grid of each mode once.
  const Qtf& qtf = *db_.difference_qtf;
  const Eigen::Index g = qtf_grid_;
  const std::size_t m0 = 6 * set_body;
  modes.assign(6, Eigen::MatrixXcd());
  for (std::size_t m = 0; m < 6; ++m) {
    const Eigen::MatrixXcd& full = qtf.q[h][m0 + m];
    Eigen::MatrixXcd block(g, g);
    for (Eigen::Index a = 0; a < g; ++a) {
      for (Eigen::Index b = 0; b < g; ++b) {
        block(a, b) = full(static_cast<Eigen::Index>(qtf_used_[static_cast<std::size_t>(a)]),
                           static_cast<Eigen::Index>(qtf_used_[static_cast<std::size_t>(b)]));
      }
    }
    if (!block.isZero()) modes[m] = std::move(block);  // empty: a mode the heading does not load
  }
  return modes;
}

void WaveLoads::update_heading(int i, double yaw_rad) {
  const std::size_t ii = static_cast<std::size_t>(i);
  const double yaw_deg = yaw_rad * kDeg;
  if (std::abs(yaw_deg - yaw_cached_deg_[ii]) <= kHeadingRefreshDeg) return;
  yaw_cached_deg_[ii] = yaw_deg;
  const double beta_rel = heading_deg_ - yaw_deg;
  interpolate_body(i, beta_rel);
  // The full QTF and its mean follow the same heading: two precomputed blocks blended.
  if (drift_ == model::WaveDrift::full_qtf) build_qtf(i, beta_rel);
}

void WaveLoads::evaluate(double t, Eigen::VectorXd& first, Eigen::VectorXd& second) const {
  const std::size_t nb = set_bodies_.size();
  const Eigen::Index n = static_cast<Eigen::Index>(comp_.size());
  first.resize(static_cast<Eigen::Index>(6 * nb));
  second = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * nb));
  Eigen::VectorXcd e(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    e(j) = std::polar(1.0, comp_[static_cast<std::size_t>(j)].omega_rad_s * t);
  }
  for (std::size_t i = 0; i < nb; ++i) {
    const Eigen::Index row = static_cast<Eigen::Index>(6 * i);
    const Eigen::VectorXcd z = amp_[i].cwiseProduct(e);
    first.segment<6>(row) = (x_[i].transpose() * z).real();
    switch (drift_) {
      case model::WaveDrift::none:
        break;
      case model::WaveDrift::mean:
        second.segment<6>(row) = mean_.segment<6>(row);
        break;
      case model::WaveDrift::newman: {
        const Eigen::Matrix<std::complex<double>, 6, 1> p =
            signed_sqrt_d_[i].transpose().cast<std::complex<double>>() * z;
        const Eigen::Matrix<std::complex<double>, 6, 1> pt =
            sqrt_d_[i].transpose().cast<std::complex<double>>() * z;
        second.segment<6>(row) = p.cwiseProduct(pt.conjugate()).real();
        break;
      }
      case model::WaveDrift::full_qtf: {
        Eigen::VectorXcd y = Eigen::VectorXcd::Zero(qtf_grid_);
        for (Eigen::Index j = 0; j < n; ++j) {
          const auto& w = qtf_weights_[static_cast<std::size_t>(j)];
          y(w.lo) += w.w_lo * z(j);
          y(w.hi) += w.w_hi * z(j);
        }
        const Eigen::VectorXcd yc = y.conjugate();
        for (int m = 0; m < 6; ++m) {
          const auto& block = qtf_block_[i][static_cast<std::size_t>(m)];
          if (block.size() == 0) continue;
          second(row + m) = (y.transpose() * (block * yc)).real()(0, 0);
        }
        break;
      }
    }
  }
}

}  // namespace floatsweep::engine::hydro
