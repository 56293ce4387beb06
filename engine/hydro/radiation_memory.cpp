#include "engine/hydro/radiation_memory.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace floatsweep::engine::hydro {

RadiationMemory::RadiationMemory(RetardationFunctions k) : k_(std::move(k)) {
  if (k_.k.size() < 2) throw std::invalid_argument("RadiationMemory: memory shorter than a step");
  half_h_k0_ = 0.5 * k_.dt_s * k_.k.front();
  history_.assign(k_.k.size(), Eigen::VectorXd::Zero(k_.k.front().rows()));
}

void RadiationMemory::start(const Eigen::VectorXd& nu0) {
  for (auto& h : history_) h.setZero();
  head_ = 0;
  history_[0] = nu0;
  filled_ = 1;
  nu_n_ = nu0;
  // At t = 0 only the half-weighted K_0 nu_0 term of the trapezoid over [0, 0] remains: zero
  // width, so no memory yet.
  mu_n_ = Eigen::VectorXd::Zero(nu0.size());
  sum_ = Eigen::VectorXd::Zero(nu0.size());
  // Until the first step begins, force(nu0) must be mu(0) = 0 (for the initial acceleration).
  constant_ = -(half_h_k0_ * nu0);
}

void RadiationMemory::begin_step(double h_s, double alpha_f) {
  // the same step up to the round-off of t / n (the clock is n h, not a sum of steps)
  if (!(std::abs(h_s - k_.dt_s) <= 1e-12 * k_.dt_s)) {
    throw std::logic_error("radiation memory: a step of " + std::to_string(h_s) +
                           " s, the kernel is sampled at " + std::to_string(k_.dt_s) + " s");
  }
  alpha_f_ = alpha_f;
  const std::size_t m = k_.k.size() - 1;  // K_0 .. K_M
  const std::size_t size = history_.size();
  sum_ = Eigen::VectorXd::Zero(nu_n_.size());
  // sum_{k=1}^{M-1} K_k nu_{n+1-k} + K_M nu_{n+1-M} / 2, nu_{n+1-k} = history (k - 1) back;
  // velocities before t = 0 are zero and are skipped.
  for (std::size_t k = 1; k <= m && k - 1 < filled_; ++k) {
    const Eigen::VectorXd& nu = history_[(head_ + size - (k - 1)) % size];
    const double w = (k == m) ? 0.5 : 1.0;
    sum_.noalias() += w * (k_.k[k] * nu);
  }
  sum_ *= k_.dt_s;
  constant_ = -alpha_f_ * (half_h_k0_ * nu_n_) + (1.0 - alpha_f_) * sum_ + alpha_f_ * mu_n_;
}

Eigen::VectorXd RadiationMemory::force(const Eigen::VectorXd& nu_f) const {
  return half_h_k0_ * nu_f + constant_;
}

void RadiationMemory::end_step(const Eigen::VectorXd& nu_next) {
  mu_n_ = half_h_k0_ * nu_next + sum_;
  head_ = (head_ + 1) % history_.size();
  history_[head_] = nu_next;
  filled_ = std::min(filled_ + 1, history_.size());
  nu_n_ = nu_next;
}

}  // namespace floatsweep::engine::hydro
