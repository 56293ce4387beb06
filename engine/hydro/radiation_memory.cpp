#include "engine/hydro/radiation_memory.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace floatsweep::engine::hydro {

RadiationMemory::RadiationMemory(RetardationFunctions k) : k_(std::move(k)) {
  if (k_.k.size() < 2) throw std::invalid_argument("RadiationMemory: memory shorter than a step");
  half_h_k0_ = 0.5 * k_.dt_s * k_.k.front();
  const Eigen::Index n = k_.k.front().rows();
  const auto m = static_cast<Eigen::Index>(k_.k.size() - 1);  // K_0 .. K_M
  kernels_.resize(n, n * m);
  for (Eigen::Index k = 1; k <= m; ++k) {
    const double w = (k == m) ? 0.5 : 1.0;  // the trapezoid's end at the memory length
    kernels_.middleCols((k - 1) * n, n) = w * k_.k[static_cast<std::size_t>(k)];
  }
  window_ = Eigen::VectorXd::Zero(2 * n * m);
}

void RadiationMemory::push(const Eigen::VectorXd& nu) {
  const Eigen::Index n = nu.size(), m = kernels_.cols() / n;
  slot_ = (slot_ + m - 1) % m;
  window_.segment(slot_ * n, n) = nu;
  window_.segment((slot_ + m) * n, n) = nu;
}

void RadiationMemory::start(const Eigen::VectorXd& nu0) {
  window_.setZero();
  slot_ = 0;
  push(nu0);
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
  // sum_{k=1}^{M-1} K_k nu_{n+1-k} + K_M nu_{n+1-M} / 2 in one product: the window holds
  // nu_n ... nu_{n+1-M} (zero before t = 0)
  const Eigen::Index n = nu_n_.size();
  sum_.noalias() = kernels_ * window_.segment(slot_ * n, kernels_.cols());
  sum_ *= k_.dt_s;
  constant_.noalias() = -alpha_f_ * (half_h_k0_ * nu_n_);
  constant_ += (1.0 - alpha_f_) * sum_ + alpha_f_ * mu_n_;
}

Eigen::VectorXd RadiationMemory::force(const Eigen::VectorXd& nu_f) const {
  Eigen::VectorXd out;
  force(nu_f, out);
  return out;
}

void RadiationMemory::force(const Eigen::VectorXd& nu_f, Eigen::VectorXd& out) const {
  out.noalias() = half_h_k0_ * nu_f;
  out += constant_;
}

void RadiationMemory::end_step(const Eigen::VectorXd& nu_next) {
  mu_n_.noalias() = half_h_k0_ * nu_next;
  mu_n_ += sum_;
  push(nu_next);
  nu_n_ = nu_next;
}

}  // namespace floatsweep::engine::hydro
