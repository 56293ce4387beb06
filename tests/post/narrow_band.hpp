#pragma once
// A test signal: a stationary Gaussian process with a flat spectrum on a narrow band
// [w0 (1 - half_width), w0 (1 + half_width)], as a sum of cosines of random phases, each at
// a random frequency within its own slice of the band (so that the record never repeats).
// Its spectral moments are those of the cosines drawn, exactly.

#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

namespace floatsweep::engine::post::test {

struct NarrowBandRecord {
  std::vector<double> x;
  double m0 = 0.0;  ///< variance, sum a_k^2 / 2
  double m2 = 0.0;  ///< sum a_k^2 w_k^2 / 2 (rad^2/s^2 times units^2)
};

inline NarrowBandRecord narrow_band(double sigma, double w0_rad_s, double half_width, double dt_s,
                                    std::size_t samples, unsigned seed, int components = 64) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double band = 2.0 * half_width * w0_rad_s;
  const double a = sigma * std::sqrt(2.0 / components);  // sum a^2 / 2 = sigma^2
  NarrowBandRecord r;
  r.x.assign(samples, 0.0);
  for (int k = 0; k < components; ++k) {
    const double w = w0_rad_s * (1.0 - half_width) + band * (k + u(rng)) / components;
    const double phase = 2.0 * std::numbers::pi * u(rng);
    r.m0 += a * a / 2.0;
    r.m2 += a * a * w * w / 2.0;
    // a cos(w t + phase) by rotation: one complex product per sample
    const std::complex<double> step = std::polar(1.0, w * dt_s);
    std::complex<double> z = std::polar(a, phase);
    for (std::size_t i = 0; i < samples; ++i) {
      r.x[i] += z.real();
      z *= step;
    }
  }
  return r;
}

}  // namespace floatsweep::engine::post::test
