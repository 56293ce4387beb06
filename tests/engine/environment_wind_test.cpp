// Wind spectra and gust records. References: the API spectrum's closed-form integral
// sigma^2, the NPD spectrum's value at f = 0 and its integral as a Beta function, the
// profiles' reference values, and the sample variance of long synthesised records.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "engine/environment/wind.hpp"

namespace fe = floatsweep::engine::environment;
namespace fm = floatsweep::model;

namespace {

constexpr double kPi = std::numbers::pi;

// Integral over f in (lo, hi) by Simpson's rule in u = ln f (the spectra span decades).
double log_integral(const std::function<double(double)>& s, double lo, double hi, int n = 20000) {
  const double a = std::log(lo), b = std::log(hi), h = (b - a) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double f = std::exp(a + i * h);
    sum += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * s(f) * f;
  }
  return sum * h / 3.0;
}

fm::Wind wind(fm::WindSpectrum kind, double speed, double height = 10.0, std::uint64_t seed = 2) {
  fm::Wind w;
  w.spectrum = kind;
  w.speed_m_s = speed;
  w.reference_height_m = height;
  w.heading_deg = 210.0;
  w.seed = seed;
  return w;
}

TEST(WindSpectrum, ApiIntegratesToSigmaSquared) {
  for (double z : {10.0, 20.0, 45.0}) {
    for (double u : {10.0, 41.12}) {
      const double sigma = fe::api_turbulence_intensity(z) * u;
      const double fp = fe::kApiPeakFactorTypical * u / z;
      auto s = [&](double f) { return fe::api_spectrum(f, u, z); };
      // Below 1e-6 f_p: S is flat, S(0) 1e-6 f_p; above 1e6 f_p: (1 + 1.5e6)^(-2/3) sigma^2.
      const double lo = 1e-6 * fp, hi = 1e6 * fp;
      const double var = log_integral(s, lo, hi) + s(lo) * lo +
                         sigma * sigma * std::pow(1.0 + 1.5 * hi / fp, -2.0 / 3.0);
      EXPECT_NEAR(var / (sigma * sigma), 1.0, 0.005) << z << " " << u;
    }
  }
}

TEST(WindSpectrum, ApiIntensityAndProfile) {
  EXPECT_DOUBLE_EQ(fe::api_turbulence_intensity(20.0), 0.15);
  EXPECT_DOUBLE_EQ(fe::api_turbulence_intensity(10.0), 0.15 * std::pow(0.5, -0.125));
  EXPECT_DOUBLE_EQ(fe::api_turbulence_intensity(40.0), 0.15 * std::pow(2.0, -0.275));
  EXPECT_DOUBLE_EQ(fe::api_mean_speed(41.12, 10.0), 41.12);
  EXPECT_DOUBLE_EQ(fe::api_mean_speed(10.0, 80.0), 10.0 * std::pow(8.0, 0.125));
}

TEST(WindSpectrum, NpdValueAtZeroAndIntegral) {
  EXPECT_DOUBLE_EQ(fe::npd_spectrum(0.0, 10.0, 10.0), 320.0);
  EXPECT_DOUBLE_EQ(fe::npd_spectrum(0.0, 20.0, 10.0), 320.0 * 4.0);
  EXPECT_DOUBLE_EQ(fe::npd_spectrum(0.0, 10.0, 100.0), 320.0 * std::pow(10.0, 0.45));
  // Integral: S(0) / (172 (z/10)^(2/3) (U0/10)^-0.75) * (1/n) B(1/n, 2/(3n)), from
  // x = f~ and int_0^inf (1 + x^n)^-p dx = Gamma(1/n) Gamma(p - 1/n) / (n Gamma(p)).
  const double n = 0.468, p = 5.0 / (3.0 * n);
  const double shape = std::tgamma(1 / n) * std::tgamma(p - 1 / n) / (n * std::tgamma(p));
  for (double u0 : {10.0, 30.0}) {
    for (double z : {10.0, 50.0}) {
      const double scale = 172.0 * std::pow(z / 10, 2.0 / 3.0) * std::pow(u0 / 10, -0.75);
      const double expected = fe::npd_spectrum(0.0, u0, z) / scale * shape;
      auto s = [&](double f) { return fe::npd_spectrum(f, u0, z); };
      // (1 + x^n)^(-5/(3n)) ~ x^(-5/3) beyond 1e8: tail (3/2) x^(-2/3) S(0)/scale, added.
      const double hi = 1e8 / scale, lo = 1e-8 / scale;
      const double tail = 1.5 * std::pow(1e8, -2.0 / 3.0) * fe::npd_spectrum(0.0, u0, z) / scale;
      const double var = log_integral(s, lo, hi, 40000) + s(0.0) * lo + tail;
      EXPECT_NEAR(var / expected, 1.0, 0.005) << u0 << " " << z;
    }
  }
}

TEST(WindSpectrum, NpdProfile) {
  EXPECT_DOUBLE_EQ(fe::npd_mean_speed(10.0, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(fe::npd_mean_speed(41.12, 10.0), 41.12);
  const double u0 = 30.0, c = 0.0573 * std::sqrt(1.0 + 0.148 * u0);
  EXPECT_NEAR(fe::npd_mean_speed(u0, 50.0), u0 * (1.0 + c * std::log(5.0)), 1e-13);
  for (double z : {2.0, 10.0, 35.0, 120.0}) {
    EXPECT_NEAR(fe::npd_u0_from_mean_speed(fe::npd_mean_speed(u0, z), z), u0, 1e-12) << z;
  }
}

TEST(WindRecord, DiscretisedVarianceMatchesTheSpectrumOverItsRange) {
  for (auto kind : {fm::WindSpectrum::api, fm::WindSpectrum::npd}) {
    for (double zr : {10.0, 30.0}) {
      const fe::WindRecord r(wind(kind, 25.0, zr));
      const fe::WindRecordOptions o;
      ASSERT_EQ(r.components().size(), static_cast<std::size_t>(o.components));
      const double target =
          log_integral([&](double f) { return r.spectrum(f); }, o.f_min_hz, o.f_max_hz);
      // 200 logarithmic bins (4.7 % wide) with random in-bin frequencies: within 1 %.
      EXPECT_NEAR(r.discretised_variance() / target, 1.0, 0.01)
          << static_cast<int>(kind) << " " << zr;
    }
  }
  // API at z = 10 m, U = 25 m/s: the default range keeps all but
  // (1 + 1.5 f_max/f_p)^(-2/3) + f_min/f_p = 11.9 % of sigma^2 (nearly all above 1 Hz).
  const fe::WindRecord api(wind(fm::WindSpectrum::api, 25.0));
  const double sigma = 0.15 * std::pow(0.5, -0.125) * 25.0, fp = 0.025 * 25.0 / 10.0;
  const double kept = 1.0 - std::pow(1.0 + 1.5 / fp, -2.0 / 3.0) - 1e-4 / fp;
  EXPECT_NEAR(api.discretised_variance() / (sigma * sigma), kept, 0.01);
}

TEST(WindRecord, SampleVarianceAndMeanOfALongRecord) {
  // A 1e5 s record whose lowest frequency is 0.005 Hz: the time average of the cross terms
  // between neighbouring components (beat periods up to 7400 s) is about 1 % of the variance.
  fe::WindRecordOptions o;
  o.f_min_hz = 0.005;
  for (auto kind : {fm::WindSpectrum::api, fm::WindSpectrum::npd}) {
    const fe::WindRecord r(wind(kind, 20.0, 10.0, 7), o);
    const double dt = 0.37, duration = 1.0e5;
    double sum = 0.0, sum2 = 0.0;
    const int n = static_cast<int>(duration / dt);
    for (int i = 0; i < n; ++i) {
      const double u = r.speed(i * dt);
      sum += u;
      sum2 += u * u;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    EXPECT_NEAR(mean, 20.0, 0.02);
    EXPECT_NEAR(var / r.discretised_variance(), 1.0, 0.03) << static_cast<int>(kind);
  }
}

TEST(WindRecord, SeedsProfilesConstantAndDirection) {
  const fe::WindRecord a(wind(fm::WindSpectrum::api, 30.0, 10.0, 4));
  const fe::WindRecord b(wind(fm::WindSpectrum::api, 30.0, 10.0, 4));
  const fe::WindRecord c(wind(fm::WindSpectrum::api, 30.0, 10.0, 5));
  EXPECT_EQ(a.speed(123.4), b.speed(123.4));
  EXPECT_NE(a.speed(123.4), c.speed(123.4));
  for (std::size_t j = 1; j < a.components().size(); ++j)
    EXPECT_LT(a.components()[j - 1].frequency_hz, a.components()[j].frequency_hz);

  // A speed given at 30 m: the record's mean is that speed; the profile passes through it
  // and gives the standard's 10 m speed.
  const fe::WindRecord api30(wind(fm::WindSpectrum::api, 30.0, 30.0));
  EXPECT_DOUBLE_EQ(api30.mean_speed(), 30.0);
  EXPECT_NEAR(api30.mean_speed_at(30.0), 30.0, 1e-13);
  EXPECT_NEAR(api30.mean_speed_at(10.0), 30.0 * std::pow(1.0 / 3.0, 0.125), 1e-13);
  const fe::WindRecord npd30(wind(fm::WindSpectrum::npd, 30.0, 30.0));
  EXPECT_NEAR(npd30.mean_speed_at(30.0), 30.0, 1e-12);
  EXPECT_NEAR(fe::npd_mean_speed(npd30.mean_speed_at(10.0), 30.0), 30.0, 1e-12);

  const fe::WindRecord constant(wind(fm::WindSpectrum::constant, 12.0));
  EXPECT_TRUE(constant.components().empty());
  EXPECT_EQ(constant.speed(0.0), 12.0);
  EXPECT_EQ(constant.speed(999.0), 12.0);
  const auto v = constant.velocity(5.0);  // heading 210 deg: towards -x, -y
  EXPECT_NEAR(v.x(), 12.0 * std::cos(210.0 * kPi / 180.0), 1e-13);
  EXPECT_NEAR(v.y(), 12.0 * std::sin(210.0 * kPi / 180.0), 1e-13);
  EXPECT_EQ(v.z(), 0.0);
  EXPECT_EQ(fe::WindRecord().speed(3.0), 0.0);
  EXPECT_EQ(fe::WindRecord(wind(fm::WindSpectrum::none, 12.0)).speed(3.0), 0.0);
}

}  // namespace
