#pragma once
// The radiation memory force of Cummins' equation, mu(t) = int_0^t K(t - tau) nu(tau) d tau,
// for the stacked body-axes velocities nu of the bodies of one data set, by the trapezoidal rule
// on the integrator's own time grid, truncated at the memory length T_m = M h:
//   mu_{n+1} = h [ K_0 nu_{n+1} / 2 + sum_{k=1}^{M-1} K_k nu_{n+1-k} + K_M nu_{n+1-M} / 2 ],
// with the bodies at rest before t = 0. The generalised-alpha integrator needs mu at
// t_n + (1 - alpha_f) h; mu is linear in the velocity history, so
//   mu_f = (1 - alpha_f) mu_{n+1} + alpha_f mu_n = (h/2) K_0 nu_f + c,
// where nu_f is the velocity at that instant and c is fixed for the step. The cost per step is
// one product of the 6n x 6nM kernel [K_1 ... K_M / 2] with the last M velocities, kept
// contiguous (newest first) in a doubled ring buffer.

#include <Eigen/Dense>

#include "engine/hydro/retardation.hpp"

namespace floatsweep::engine::hydro {

class RadiationMemory {
 public:
  /// k.dt_s must be the time step of the run; k.k.size() = M + 1.
  explicit RadiationMemory(RetardationFunctions k);

  /// The velocity at t = 0 (m/s, rad/s, body axes, stacked); everything before it is rest.
  void start(const Eigen::VectorXd& nu0);
  /// Prepares the step of size h_s from the last committed state. The kernel is sampled at
  /// one step: any other h_s is a std::logic_error (the run and its memory disagree).
  void begin_step(double h_s, double alpha_f);
  /// mu at the step's intermediate instant for the velocity nu_f there (N, N m).
  Eigen::VectorXd force(const Eigen::VectorXd& nu_f) const;
  /// The same into `out` (sized to nu_f's size; no allocation once it is).
  void force(const Eigen::VectorXd& nu_f, Eigen::VectorXd& out) const;
  /// d force / d nu_f = (h/2) K_0.
  const Eigen::MatrixXd& tangent() const { return half_h_k0_; }
  /// Commits the converged velocity at the end of the step.
  void end_step(const Eigen::VectorXd& nu_next);

  double memory_s() const { return k_.dt_s * static_cast<double>(k_.k.size() - 1); }

 private:
  /// Commits nu as the newest velocity of the window.
  void push(const Eigen::VectorXd& nu);

  RetardationFunctions k_;
  Eigen::MatrixXd half_h_k0_;
  /// [K_1, K_2, ..., K_{M-1}, K_M / 2] side by side: n x n M (n = 6 per body), row-major
  /// (its product is n long dot products)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> kernels_;
  /// The committed velocities in 2 M slots of n, each written twice (slots s and s + M), so
  /// that slots [slot_, slot_ + M) hold nu_n, nu_{n-1}, ..., nu_{n+1-M} contiguously; zero
  /// before t = 0 (rest).
  Eigen::VectorXd window_;
  Eigen::Index slot_ = 0;
  Eigen::VectorXd mu_n_, nu_n_, sum_, constant_;
  double alpha_f_ = 0.5;
};

}  // namespace floatsweep::engine::hydro
