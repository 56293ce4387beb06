// The radiation memory force (hydro/radiation_memory.hpp) against the truncated trapezoidal
// convolution written out directly,
//   mu_{n+1} = h [ K_0 nu_{n+1} / 2 + sum_{k=1}^{M-1} K_k nu_{n+1-k} + K_M nu_{n+1-M} / 2 ],
// velocities before t = 0 zero, and at the generalised-alpha point
//   mu_f = (1 - alpha_f) mu_{n+1} + alpha_f mu_n,
// over more steps than the memory holds (its window wraps several times), for two bodies'
// 12 x 12 kernels.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/hydro/radiation_memory.hpp"

namespace fh = floatsweep::engine::hydro;

namespace {

// K(t) sampled at t_k = k h: a different matrix at every sample (decaying, oscillating).
fh::RetardationFunctions kernel(int samples, int n, double h) {
  fh::RetardationFunctions k;
  k.dt_s = h;
  for (int s = 0; s < samples; ++s) {
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        m(i, j) = std::exp(-0.05 * s) * std::cos(0.3 * s + i - 0.5 * j) * (1.0 + 0.1 * i * j);
    k.k.push_back(m);
  }
  return k;
}

Eigen::VectorXd velocity(int step, int n) {
  Eigen::VectorXd nu(n);
  for (int i = 0; i < n; ++i) nu(i) = std::sin(0.17 * step + 0.7 * i) + 0.01 * step;
  return nu;
}

// mu at step m (t = m h) by the trapezoid over the last M samples, written out; at t = 0 the
// integral has no width (mu = 0), and from the first step on nu_0 weighs in full (the rest
// before it is the trapezoid's other half).
Eigen::VectorXd direct(const fh::RetardationFunctions& k, int m, int n) {
  const int big_m = static_cast<int>(k.k.size()) - 1;
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(n);
  if (m == 0) return mu;
  for (int j = 0; j <= big_m; ++j) {
    const int step = m - j;
    if (step < 0) break;  // rest before t = 0
    const double w = (j == 0 || j == big_m) ? 0.5 : 1.0;
    mu += w * k.k[static_cast<std::size_t>(j)] * velocity(step, n);
  }
  return k.dt_s * mu;
}

}  // namespace

TEST(RadiationMemory, MatchesTheTrapezoidalConvolution) {
  const int n = 12, samples = 8;  // M = 7 steps of memory
  const double h = 0.1, alpha_f = 0.4;
  const auto k = kernel(samples, n, h);
  fh::RadiationMemory memory(k);
  memory.start(velocity(0, n));
  EXPECT_LT(memory.force(velocity(0, n)).norm(), 1e-12);  // mu(0) = 0
  double worst = 0.0;
  for (int step = 0; step < 40; ++step) {
    memory.begin_step(h, alpha_f);
    const Eigen::VectorXd nu_next = velocity(step + 1, n);
    const Eigen::VectorXd nu_f = (1 - alpha_f) * nu_next + alpha_f * velocity(step, n);
    // mu is linear in the velocity: at nu_f the force is that of the alpha point
    const Eigen::VectorXd expected =
        (1 - alpha_f) * direct(k, step + 1, n) + alpha_f * direct(k, step, n);
    Eigen::VectorXd got;
    memory.force(nu_f, got);
    worst = std::max(worst, (got - expected).norm() / expected.norm());
    EXPECT_LT((memory.force(nu_f) - got).norm(), 1e-15 * got.norm() + 1e-300);
    memory.end_step(nu_next);
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(RadiationMemory, OneStepOfMemory) {
  // M = 1: mu_{n+1} = h (K_0 nu_{n+1} + K_1 nu_n) / 2
  const int n = 6;
  const auto k = kernel(2, n, 0.2);
  fh::RadiationMemory memory(k);
  memory.start(velocity(0, n));
  for (int step = 0; step < 5; ++step) {
    memory.begin_step(0.2, 0.0);
    const Eigen::VectorXd expected = direct(k, step + 1, n);
    EXPECT_LT((memory.force(velocity(step + 1, n)) - expected).norm(), 1e-13 * expected.norm());
    memory.end_step(velocity(step + 1, n));
  }
}
