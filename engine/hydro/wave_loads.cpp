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
// Share of sum |lambda| that the dropped QTF eigenvalues may hold.
constexpr double kQtfDroppedShare = 1e-6;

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
                     model::WaveDrift drift, const core::SourceLocation& where)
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
  qtf_lambda_.resize(nb);
  qtf_c_.resize(nb);
  qtf_rank_.assign(6 * nb, 0);
  yaw_cached_deg_.assign(nb, 0.0);
  mean_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * nb));
  for (std::size_t i = 0; i < nb; ++i) {
    const Eigen::Vector2d o = phase_origin_m[i];
    for (const auto& c : comp_) {
      const double phase = c.phase_rad - c.wavenumber_rad_m * (o.x() * cb + o.y() * sb);
      amp_[i].push_back(std::polar(c.amplitude_m, phase));
    }
    interpolate_body(static_cast<int>(i), heading_deg_);
    if (drift_ == model::WaveDrift::full_qtf) build_qtf(static_cast<int>(i), heading_deg_);
  }
}

void WaveLoads::interpolate_body(int i, double beta_rel_deg) {
  const std::size_t ii = static_cast<std::size_t>(i);
  const Eigen::Index m0 = 6 * set_bodies_[ii];
  x_[ii].clear();
  d_[ii].clear();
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
  for (std::size_t j = 0; j < comp_.size(); ++j) {
    const double w = comp_[j].omega_rad_s;
    x_[ii].push_back(interpolate_excitation(*db_.excitation, w, beta_rel_deg).x.segment<6>(m0));
    Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
    if (md) d = interpolate_mean_drift(*md, w, beta_rel_deg).f.segment<6>(m0);
    d_[ii].push_back(d);
    mean += std::norm(amp_[ii][j]) * d;
  }
  mean_.segment<6>(6 * i) = mean;
}

void WaveLoads::build_qtf(int i, double beta_rel_deg) {
  const std::size_t ii = static_cast<std::size_t>(i);
  const Eigen::Index n = static_cast<Eigen::Index>(comp_.size());
  const Eigen::Index m0 = 6 * set_bodies_[ii];
  std::vector<Eigen::MatrixXcd> q(6, Eigen::MatrixXcd::Zero(n, n));
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto s = interpolate_qtf(*db_.difference_qtf, beta_rel_deg,
                                     comp_[static_cast<std::size_t>(j)].omega_rad_s,
                                     comp_[static_cast<std::size_t>(k)].omega_rad_s);
      for (int m = 0; m < 6; ++m) q[static_cast<std::size_t>(m)](j, k) = s.q(m0 + m);
    }
  }
  qtf_lambda_[ii].assign(6, Eigen::VectorXd());
  qtf_c_[ii].assign(6, Eigen::MatrixXcd());
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(6);
  for (int m = 0; m < 6; ++m) {
    const std::size_t mm = static_cast<std::size_t>(m);
    const Eigen::MatrixXcd h = 0.5 * (q[mm] + q[mm].adjoint());  // Hermitian by construction
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(h);
    const Eigen::VectorXd lambda = eig.eigenvalues();
    std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
    for (Eigen::Index r = 0; r < n; ++r) order[static_cast<std::size_t>(r)] = r;
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
      return std::abs(lambda(a)) > std::abs(lambda(b));
    });
    const double total = lambda.cwiseAbs().sum();
    double kept = 0.0;
    std::vector<Eigen::Index> keep;
    for (Eigen::Index r : order) {
      if (total <= 0.0 || total - kept <= kQtfDroppedShare * total) break;
      keep.push_back(r);
      kept += std::abs(lambda(r));
    }
    const Eigen::Index rank = static_cast<Eigen::Index>(keep.size());
    qtf_lambda_[ii][mm].resize(rank);
    qtf_c_[ii][mm].resize(n, rank);
    for (Eigen::Index r = 0; r < rank; ++r) {
      qtf_lambda_[ii][mm](r) = lambda(keep[static_cast<std::size_t>(r)]);
      for (Eigen::Index j = 0; j < n; ++j) {
        qtf_c_[ii][mm](j, r) =
            eig.eigenvectors()(j, keep[static_cast<std::size_t>(r)]) * amp_[ii][static_cast<std::size_t>(j)];
      }
    }
    qtf_rank_[6 * ii + mm] = static_cast<int>(rank);
    // The mean of the QTF model is sum_j |A_j|^2 Q_jj: use it, so statics and the dynamic
    // record agree exactly.
    for (Eigen::Index j = 0; j < n; ++j) {
      mean(m) += std::norm(amp_[ii][static_cast<std::size_t>(j)]) * h(j, j).real();
    }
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
  const std::size_t nb = set_bodies_.size(), n = comp_.size();
  first = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * nb));
  second = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * nb));
  std::vector<Complex> e(n);
  for (std::size_t j = 0; j < n; ++j) e[j] = std::polar(1.0, comp_[j].omega_rad_s * t);
  for (std::size_t i = 0; i < nb; ++i) {
    Eigen::Matrix<Complex, 6, 1> f1 = Eigen::Matrix<Complex, 6, 1>::Zero();
    Eigen::Matrix<Complex, 6, 1> p = Eigen::Matrix<Complex, 6, 1>::Zero(), pt = p;
    for (std::size_t j = 0; j < n; ++j) {
      const Complex z = amp_[i][j] * e[j];
      f1 += x_[i][j] * z;
      if (drift_ == model::WaveDrift::newman) {
        for (int m = 0; m < 6; ++m) {
          const double d = d_[i][j](m);
          const double s = std::sqrt(std::abs(d));
          p(m) += (d < 0.0 ? -s : s) * z;
          pt(m) += s * z;
        }
      }
    }
    first.segment<6>(static_cast<Eigen::Index>(6 * i)) = f1.real();
    switch (drift_) {
      case model::WaveDrift::none:
        break;
      case model::WaveDrift::mean:
        second.segment<6>(static_cast<Eigen::Index>(6 * i)) =
            mean_.segment<6>(static_cast<Eigen::Index>(6 * i));
        break;
      case model::WaveDrift::newman:
        for (int m = 0; m < 6; ++m) second(static_cast<Eigen::Index>(6 * i) + m) = (p(m) * std::conj(pt(m))).real();
        break;
      case model::WaveDrift::full_qtf:
        for (int m = 0; m < 6; ++m) {
          const auto& c = qtf_c_[i][static_cast<std::size_t>(m)];
          const auto& lambda = qtf_lambda_[i][static_cast<std::size_t>(m)];
          double f = 0.0;
          for (Eigen::Index r = 0; r < c.cols(); ++r) {
            Complex s = 0.0;
            for (std::size_t j = 0; j < n; ++j) s += c(static_cast<Eigen::Index>(j), r) * e[j];
            f += lambda(r) * std::norm(s);
          }
          second(static_cast<Eigen::Index>(6 * i) + m) = f;
        }
        break;
    }
  }
}

}  // namespace floatsweep::engine::hydro
