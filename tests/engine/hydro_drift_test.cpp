// Second-order wave loads on a synthetic data set (no files needed). References:
// - the time average of the slowly varying load equals the mean drift sum_j a_j^2 Re Q(w_j, w_j)
//   for Newman's approximation and for the full QTF (the cross terms average out);
// - when the QTF is constant (Q_jk = q for all j, k: "diagonal-constant"), Newman's
//   approximation sqrt(Q_jj Q_kk) is exact, so the two records coincide at every instant.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/environment/wave_components.hpp"
#include "engine/hydro/hydro_interpolation.hpp"
#include "engine/hydro/wave_loads.hpp"

namespace fh = floatsweep::engine::hydro;
namespace fm = floatsweep::model;

namespace {

// One body, a frequency grid of 0.1 .. 2.5 rad/s, headings -180 .. 180 (the full circle).
fh::HydroDatabase synthetic(bool constant_qtf) {
  fh::HydroDatabase db;
  db.root = "synthetic";
  db.body_count = 1;
  std::vector<double> w;
  for (double x = 0.1; x <= 2.5001; x += 0.1) w.push_back(x);
  const std::vector<double> headings = {-180.0, -90.0, 0.0, 90.0, 180.0};
  fh::Excitation ex;
  ex.omega_rad_s = w;
  ex.headings_deg = headings;
  ex.x.assign(w.size(), std::vector<Eigen::VectorXcd>(headings.size(), Eigen::VectorXcd::Zero(6)));
  db.excitation = ex;
  fh::Qtf q;
  q.kind = fh::QtfKind::difference;
  q.omega_rad_s = w;
  q.headings_deg = headings;
  const Eigen::Index n = static_cast<Eigen::Index>(w.size());
  q.q.assign(headings.size(), std::vector<Eigen::MatrixXcd>(6, Eigen::MatrixXcd::Zero(n, n)));
  for (auto& per_heading : q.q) {
    for (int m = 0; m < 6; ++m) {
      for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
          if (constant_qtf) {
            per_heading[static_cast<std::size_t>(m)](i, j) = 2.0e4 * (m + 1);
          } else {
            // A Hermitian QTF, bilinear in the two frequencies (so that interpolation is
            // exact): real part growing with frequency, odd imaginary part.
            const double wi = w[static_cast<std::size_t>(i)], wj = w[static_cast<std::size_t>(j)];
            per_heading[static_cast<std::size_t>(m)](i, j) =
                std::complex<double>(1.0e4 * (1.0 + wi + wj) * (m + 1), 3.0e3 * (wi - wj));
          }
        }
      }
    }
  }
  db.difference_qtf = q;
  return db;
}

std::vector<floatsweep::engine::environment::WaveComponent> record() {
  fm::Waves waves;
  waves.spectrum = fm::WaveSpectrum::jonswap;
  waves.hs_m = 6.0;
  waves.tp_s = 10.0;
  waves.gamma = 3.3;
  waves.heading_deg = 0.0;
  waves.omega_min_rad_s = 0.3;
  waves.omega_max_rad_s = 1.6;
  waves.components = 40;
  waves.seed = 5;
  return floatsweep::engine::environment::discretise(waves, 200.0, 9.80665);
}

// Sum a_j^2 Re Q(w_j, w_j) for the non-constant QTF above, from its closed-form diagonal.
double expected_mean(const std::vector<floatsweep::engine::environment::WaveComponent>& c,
                     int mode) {
  double sum = 0.0;
  for (const auto& k : c) {
    sum += k.amplitude_m * k.amplitude_m * 1.0e4 * (1.0 + 2.0 * k.omega_rad_s) * (mode + 1);
  }
  return sum;
}

TEST(WaveDrift, NewmanEqualsFullQtfWhenTheQtfIsConstant) {
  const auto db = synthetic(true);
  const auto comps = record();
  const fh::WaveLoads newman(db, {0}, {Eigen::Vector2d::Zero()}, comps, 0.0, fm::WaveDrift::newman,
                             {});
  const fh::WaveLoads full(db, {0}, {Eigen::Vector2d::Zero()}, comps, 0.0, fm::WaveDrift::full_qtf,
                           {});
  Eigen::VectorXd f1, fn, ff;
  for (double t = 0.0; t < 2000.0; t += 7.3) {
    newman.evaluate(t, f1, fn);
    full.evaluate(t, f1, ff);
    for (int m = 0; m < 6; ++m) EXPECT_NEAR(fn(m), ff(m), 1e-9 * std::abs(ff(m)) + 1e-6);
  }
  // The record (0.3 to 1.6 rad/s) touches at most the 14 QTF frequencies 0.3, 0.4 ... 1.6 of
  // the 25 on the 0.1 grid: the per-step cost scales with these, not with the 40 components.
  EXPECT_LE(full.qtf_grid_size(), 14);
}

TEST(WaveDrift, TimeAverageEqualsTheMeanDrift) {
  const auto db = synthetic(false);
  const auto comps = record();
  for (auto model : {fm::WaveDrift::newman, fm::WaveDrift::full_qtf}) {
    const fh::WaveLoads loads(db, {0}, {Eigen::Vector2d::Zero()}, comps, 0.0, model, {});
    Eigen::VectorXd f1, f2, sum = Eigen::VectorXd::Zero(6);
    const double dt = 0.5, duration = 60000.0;
    long count = 0;
    for (double t = 0.0; t < duration; t += dt, ++count) {
      loads.evaluate(t, f1, f2);
      sum += f2;
    }
    for (int m = 0; m < 6; ++m) {
      const double mean = expected_mean(comps, m);
      EXPECT_NEAR(sum(m) / count / mean, 1.0, 0.01) << "model " << static_cast<int>(model);
      EXPECT_NEAR(loads.mean()(m) / mean, 1.0, 1e-9);
    }
  }
}

TEST(WaveDrift, FullQtfEqualsTheDirectDoubleSum) {
  // Reference: Re sum_j sum_k A_j conj(A_k) Q(w_j, w_k) e^{i (w_j - w_k) t}, term by term, with
  // Q interpolated by the data set's own routine: the engine's grid rewriting must agree.
  const auto db = synthetic(false);
  const auto comps = record();
  const fh::WaveLoads full(db, {0}, {Eigen::Vector2d::Zero()}, comps, 0.0, fm::WaveDrift::full_qtf,
                           {});
  Eigen::VectorXd f1, f2;
  for (double t : {0.0, 13.7, 250.0, 1234.5}) {
    full.evaluate(t, f1, f2);
    Eigen::VectorXd ref = Eigen::VectorXd::Zero(6);
    for (const auto& a : comps) {
      for (const auto& b : comps) {
        const auto q = fh::interpolate_qtf(*db.difference_qtf, 0.0, a.omega_rad_s, b.omega_rad_s);
        const std::complex<double> za = std::polar(a.amplitude_m, a.omega_rad_s * t + a.phase_rad);
        const std::complex<double> zb = std::polar(b.amplitude_m, b.omega_rad_s * t + b.phase_rad);
        for (int m = 0; m < 6; ++m) ref(m) += (za * std::conj(zb) * q.q(m)).real();
      }
    }
    for (int m = 0; m < 6; ++m) EXPECT_NEAR(f2(m), ref(m), 1e-9 * ref.cwiseAbs().maxCoeff());
  }
}

}  // namespace
