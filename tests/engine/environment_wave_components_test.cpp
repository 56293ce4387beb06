// Discretised wave records. References: the target variance Hs^2/16, the reproducibility
// rules of random_components.hpp, and a Welch spectrum (Hann window, FFTW) of a long
// synthesised elevation record compared with the target JONSWAP spectrum.
#include <fftw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/environment/random_components.hpp"
#include "engine/environment/wave_components.hpp"
#include "engine/environment/wave_kinematics.hpp"
#include "engine/environment/wave_spectrum.hpp"

namespace fe = floatsweep::engine::environment;
namespace fm = floatsweep::model;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.80665;

fm::Waves jonswap_sea(std::uint64_t seed, int n = 200) {
  fm::Waves w;
  w.spectrum = fm::WaveSpectrum::jonswap;
  w.hs_m = 4.0;
  w.tp_s = 10.0;
  w.gamma = 3.3;
  w.omega_min_rad_s = 0.2;
  w.omega_max_rad_s = 3.0;
  w.components = n;
  w.seed = seed;
  return w;
}

double record_variance(const std::vector<fe::WaveComponent>& c) {
  double v = 0.0;
  for (const auto& x : c) v += 0.5 * x.amplitude_m * x.amplitude_m;
  return v;
}

TEST(WaveComponents, VarianceIsHsSquaredOver16) {
  // [0.2, 3] rad/s holds all but 3e-5 of a Tp = 10 s JONSWAP; the in-bin random frequencies
  // make sum S(w_j) dw an unbiased estimate of the integral.
  for (std::uint64_t seed : {1u, 2u, 77u}) {
    for (double gamma : {1.0, 3.3}) {
      auto w = jonswap_sea(seed, 300);
      w.gamma = gamma;
      const auto c = fe::discretise(w, 1000.0, kG);
      ASSERT_EQ(c.size(), 300u);
      EXPECT_NEAR(record_variance(c) / (w.hs_m * w.hs_m / 16.0), 1.0, 0.01)
          << "seed " << seed << " gamma " << gamma;
    }
  }
}

TEST(WaveComponents, NormalisationScalesTheAmplitudesOnly) {
  // dnv against exact: the same frequencies and phases, amplitudes in the ratio
  // sqrt(A_dnv / A_exact); Pierson-Moskowitz is the same in both.
  for (double gamma : {1.0, 3.3, 7.0}) {
    auto w = jonswap_sea(9);
    w.gamma = gamma;
    if (gamma == 1.0) w.spectrum = fm::WaveSpectrum::pierson_moskowitz;
    const auto exact = fe::discretise(w, 1000.0, kG);
    w.normalisation = fm::WaveNormalisation::dnv;
    const auto dnv = fe::discretise(w, 1000.0, kG);
    const double ratio =
        std::sqrt(fe::jonswap_dnv_normalisation(gamma) / fe::jonswap_exact_normalisation(gamma));
    ASSERT_EQ(exact.size(), dnv.size());
    for (std::size_t j = 0; j < exact.size(); ++j) {
      EXPECT_EQ(exact[j].omega_rad_s, dnv[j].omega_rad_s);
      EXPECT_EQ(exact[j].phase_rad, dnv[j].phase_rad);
      EXPECT_NEAR(dnv[j].amplitude_m, ratio * exact[j].amplitude_m, 1e-13 * exact[j].amplitude_m)
          << "gamma " << gamma << " component " << j;
    }
  }
}

TEST(WaveComponents, SameSeedSameRecordOtherSeedAnother) {
  const auto a = fe::discretise(jonswap_sea(5), 300.0, kG);
  const auto b = fe::discretise(jonswap_sea(5), 300.0, kG);
  const auto c = fe::discretise(jonswap_sea(6), 300.0, kG);
  ASSERT_EQ(a.size(), b.size());
  int differing = 0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    EXPECT_EQ(a[j].omega_rad_s, b[j].omega_rad_s);
    EXPECT_EQ(a[j].phase_rad, b[j].phase_rad);
    EXPECT_EQ(a[j].amplitude_m, b[j].amplitude_m);
    if (a[j].phase_rad != c[j].phase_rad && a[j].omega_rad_s != c[j].omega_rad_s) ++differing;
  }
  EXPECT_EQ(differing, static_cast<int>(a.size()));
}

TEST(WaveComponents, DrawOrderIsTheDocumentedOne) {
  // Recompute the first two components from std::mt19937_64 by hand.
  const auto w = jonswap_sea(42, 100);
  const auto c = fe::discretise(w, 1000.0, kG);
  std::mt19937_64 engine(42);
  const double dw = (w.omega_max_rad_s - w.omega_min_rad_s) / 100.0;
  for (int j = 0; j < 2; ++j) {
    const double u1 = (static_cast<double>(engine() >> 12) + 0.5) / 4503599627370496.0;
    const double u2 = (static_cast<double>(engine() >> 12) + 0.5) / 4503599627370496.0;
    EXPECT_NEAR(c[j].omega_rad_s, w.omega_min_rad_s + (j + u1) * dw, 1e-14);
    EXPECT_NEAR(c[j].phase_rad, 2.0 * kPi * u2, 1e-14);
  }
  // The 10000th output of a default-seeded mt19937_64 is fixed by the C++ standard: the
  // platform's generator is the standard's.
  std::mt19937_64 reference;
  reference.discard(9999);
  EXPECT_EQ(reference(), 9981545732273789042ull);
}

TEST(WaveComponents, FrequenciesAreDistinctIncreasingAndInsideTheirBins) {
  const auto w = jonswap_sea(3, 500);
  const auto c = fe::discretise(w, 1000.0, kG);
  const double dw = (w.omega_max_rad_s - w.omega_min_rad_s) / 500.0;
  for (std::size_t j = 0; j < c.size(); ++j) {
    const double lo = w.omega_min_rad_s + j * dw;
    EXPECT_GT(c[j].omega_rad_s, lo - 1e-12);
    EXPECT_LT(c[j].omega_rad_s, lo + dw + 1e-12);
    if (j > 0) {
      EXPECT_LT(c[j - 1].omega_rad_s, c[j].omega_rad_s);
    }
    EXPECT_GE(c[j].phase_rad, 0.0);
    EXPECT_LT(c[j].phase_rad, 2.0 * kPi);
    EXPECT_DOUBLE_EQ(c[j].wavenumber_rad_m, fe::wavenumber(c[j].omega_rad_s, 1000.0, kG));
  }
  // Not on a regular grid: the offsets inside the bins are spread over (0, 1).
  double min_offset = 1.0, max_offset = 0.0;
  for (std::size_t j = 0; j < c.size(); ++j) {
    const double off = (c[j].omega_rad_s - w.omega_min_rad_s) / dw - j;
    min_offset = std::min(min_offset, off);
    max_offset = std::max(max_offset, off);
  }
  EXPECT_LT(min_offset, 0.05);
  EXPECT_GT(max_offset, 0.95);
}

TEST(WaveComponents, RegularAndNone) {
  fm::Waves w;
  w.spectrum = fm::WaveSpectrum::regular;
  w.height_m = 2.0;
  w.period_s = 12.0;
  const auto c = fe::discretise(w, 200.0, kG);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].amplitude_m, 1.0);
  EXPECT_DOUBLE_EQ(c[0].omega_rad_s, 2.0 * kPi / 12.0);
  EXPECT_EQ(c[0].phase_rad, 0.0);
  EXPECT_DOUBLE_EQ(c[0].wavenumber_rad_m, fe::wavenumber(2.0 * kPi / 12.0, 200.0, kG));
  w.spectrum = fm::WaveSpectrum::none;
  EXPECT_TRUE(fe::discretise(w, 200.0, kG).empty());
}

// One-sided Welch estimate in rad/s (Hann window, 50 % overlap): integral over omega of the
// estimate equals the record's variance.
std::vector<double> welch(const std::vector<double>& x, double dt, int segment, double* d_omega) {
  const int half = segment / 2;
  std::vector<double> window(segment), buf(segment), psd(half + 1, 0.0);
  double w2 = 0.0;
  for (int i = 0; i < segment; ++i) {
    window[i] = 0.5 * (1.0 - std::cos(2.0 * kPi * i / segment));
    w2 += window[i] * window[i];
  }
  fftw_complex* out = fftw_alloc_complex(half + 1);
  fftw_plan plan = fftw_plan_dft_r2c_1d(segment, buf.data(), out, FFTW_ESTIMATE);
  int count = 0;
  for (std::size_t start = 0; start + segment <= x.size(); start += half, ++count) {
    for (int i = 0; i < segment; ++i) buf[i] = x[start + i] * window[i];
    fftw_execute(plan);
    for (int k = 0; k <= half; ++k) psd[k] += out[k][0] * out[k][0] + out[k][1] * out[k][1];
  }
  fftw_destroy_plan(plan);
  fftw_free(out);
  *d_omega = 2.0 * kPi / (segment * dt);
  // |X_k|^2 dt / (sum w^2) is the two-sided density in Hz; one-sided and per rad/s.
  for (int k = 0; k <= half; ++k) {
    const double one_sided = (k == 0 || k == half) ? 1.0 : 2.0;
    psd[k] *= one_sided * dt / w2 / (2.0 * kPi) / count;
  }
  return psd;
}

// The Hann periodogram's kernel in rad/s: E[estimate](omega) = int S(w') K(omega - w') dw' for
// a process of one-sided spectrum S (away from 0), with int K = 1.
double hann_kernel(double delta, int segment, double dt) {
  double re = 0.0, im = 0.0, w2 = 0.0;
  for (int i = 0; i < segment; ++i) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * kPi * i / segment));
    re += w * std::cos(delta * i * dt);
    im -= w * std::sin(delta * i * dt);
    w2 += w * w;
  }
  return dt / (2.0 * kPi * w2) * (re * re + im * im);
}

TEST(WaveComponents, WelchSpectrumOfTheRecordMatchesTheTarget) {
  // 800 components over [0.3, 1.5] rad/s (bins of 0.0015 rad/s); a record of 2^17 samples of
  // 0.25 s (9.1 h); 255 Hann segments of 512 s (resolution 0.0123 rad/s, against a JONSWAP
  // peak width of 0.07 omega_p = 0.044 rad/s).
  auto w = jonswap_sea(11, 800);
  w.omega_min_rad_s = 0.3;
  w.omega_max_rad_s = 1.5;
  const fe::WaveField field(fe::discretise(w, 1000.0, kG), 0.0, 1000.0);
  const double dt = 0.25;
  const int segment = 2048;
  std::vector<double> eta(1 << 17);
  for (std::size_t i = 0; i < eta.size(); ++i) eta[i] = field.elevation(0.0, 0.0, i * dt);
  double d_omega = 0.0;
  const auto psd = welch(eta, dt, segment, &d_omega);
  const double wp = 2.0 * kPi / w.tp_s;
  const fe::JonswapSpectrum target(w.hs_m, w.tp_s, w.gamma, w.normalisation);

  // (1) The band 0.8..1.25 omega_p (58 % of the variance): band sums agree within 3 %. The
  // record's variance in the band is fixed by the amplitudes (within 0.5 % of the target);
  // the rest is Hann leakage across the steep band edges (about 1 %).
  double band_est = 0.0, band_target = 0.0;
  for (std::size_t k = 0; k < psd.size(); ++k) {
    const double om = k * d_omega;
    if (om < 0.8 * wp || om > 1.25 * wp) continue;
    band_est += psd[k] * d_omega;
    band_target += target(om) * d_omega;
  }
  EXPECT_NEAR(band_est / band_target, 1.0, 0.03);

  // (2) Point by point within +-10 % of omega_p, a 3-bin running mean of the estimate against
  // the target seen through the same window (the Hann kernel and the 3-bin mean, which on
  // their own flatten this peak by 4 to 5 %): within 8 %. What remains is statistical: each
  // smoothed value covers about 25 components with random in-bin frequencies, and the
  // beating of neighbours averages over 255 segments to a scatter of about 2 % rms (the
  // largest deviation over seeds 11 to 18 was 7 %). A wrong factor in the amplitudes or the
  // density (2, 2 pi, a one- versus two-sided spectrum) is far outside.
  const double step = 0.0005;
  const int half_width = 300;  // the kernel over +-0.15 rad/s, about 12 bins each side
  std::vector<double> kernel(2 * half_width + 1);
  for (int j = -half_width; j <= half_width; ++j)
    kernel[j + half_width] = hann_kernel(j * step, segment, dt);
  for (std::size_t k = 1; k + 1 < psd.size(); ++k) {
    const double om = k * d_omega;
    if (std::abs(om - wp) > 0.1 * wp) continue;
    const double est = (psd[k - 1] + psd[k] + psd[k + 1]) / 3.0;
    double seen = 0.0;
    for (int m = -1; m <= 1; ++m)
      for (int j = -half_width; j <= half_width; ++j)
        seen += target(om + m * d_omega - j * step) * kernel[j + half_width] * step / 3.0;
    EXPECT_NEAR(est / seen, 1.0, 0.08) << "omega " << om;
  }

  // (3) The whole estimate integrates to the record's mean square within 2 %: it is the
  // Hann-weighted mean of the segments' energies, which differs from the plain mean square of
  // this realisation by about 1 % (slow beating of the record's local variance).
  double total = 0.0, mean_sq = 0.0;
  for (double p : psd) total += p * d_omega;
  for (double e : eta) mean_sq += e * e;
  mean_sq /= static_cast<double>(eta.size());
  EXPECT_NEAR(total / mean_sq, 1.0, 0.02);
}

TEST(WaveComponents, BadInputsThrow) {
  auto w = jonswap_sea(1, 0);
  EXPECT_THROW(fe::discretise(w, 100.0, kG), floatsweep::core::InputError);
  w = jonswap_sea(1);
  w.omega_max_rad_s = w.omega_min_rad_s;
  EXPECT_THROW(fe::discretise(w, 100.0, kG), floatsweep::core::InputError);
}

}  // namespace
