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
  if (drift_ != model::WaveDrift::none) {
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
  if (drift_ != model::WaveDrift::none) {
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
  // The tabulated heading (interpolate_qtf throws a located error for any other).
  (void)interpolate_qtf(qtf, beta_rel_deg, qtf.omega_rad_s.front(), qtf.omega_rad_s.front());
  std::size_t h = 0;
  for (std::size_t k = 0; k < qtf.headings_deg.size(); ++k) {
    if (std::abs(std::remainder(beta_rel_deg - qtf.headings_deg[k], 360.0)) <
        std::abs(std::remainder(beta_rel_deg - qtf.headings_deg[h], 360.0)))
      h = k;
  }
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
  const Eigen::Index g = qtf_grid_;
  const Eigen::Index m0 = 6 * set_bodies_[ii];
  qtf_block_.resize(set_bodies_.size());
  qtf_block_[ii].assign(6, Eigen::MatrixXcd());
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(6);
  for (int m = 0; m < 6; ++m) {
    const Eigen::MatrixXcd& full = qtf.q[h][static_cast<std::size_t>(m0 + m)];
    Eigen::MatrixXcd block(g, g);
    for (Eigen::Index a = 0; a < g; ++a) {
      for (Eigen::Index b = 0; b < g; ++b) {
        block(a, b) = full(static_cast<Eigen::Index>(qtf_used_[static_cast<std::size_t>(a)]),
                           static_cast<Eigen::Index>(qtf_used_[static_cast<std::size_t>(b)]));
      }
    }
    if (block.isZero()) continue;  // a mode the heading does not load
    // The mean of the model is sum_j |A_j|^2 Q(w_j, w_j), the same bilinear form on the diagonal.
    for (std::size_t j = 0; j < comp_.size(); ++j) {
      const auto& wj = qtf_weights_[j];
      const double qjj = (wj.w_lo * wj.w_lo * block(wj.lo, wj.lo) +
                          wj.w_lo * wj.w_hi * (block(wj.lo, wj.hi) + block(wj.hi, wj.lo)) +
                          wj.w_hi * wj.w_hi * block(wj.hi, wj.hi))
                             .real();
      mean(m) += std::norm(amp_[ii](static_cast<Eigen::Index>(j))) * qjj;
    }
    qtf_block_[ii][static_cast<std::size_t>(m)] = std::move(block);
  }
  mean_.segment<6>(6 * i) = mean;
}

void WaveLoads::update_heading(int i, double yaw_rad) {
  const std::size_t ii = static_cast<std::size_t>(i);
  const double yaw_deg = yaw_rad * kDeg;
  if (std::abs(yaw_deg - yaw_cached_deg_[ii]) <= kHeadingRefreshDeg) return;
  yaw_cached_deg_[ii] = yaw_deg;
  const Eigen::VectorXd keep_mean = mean_;
  interpolate_body(i, heading_deg_ - yaw_deg);
  if (drift_ == model::WaveDrift::full_qtf) {
    // The QTF keeps its initial heading; so does its mean.
    mean_.segment<6>(6 * i) = keep_mean.segment<6>(6 * i);
  }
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
