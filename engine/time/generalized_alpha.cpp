#include "engine/time/generalized_alpha.hpp"

#include <cmath>
#include <sstream>

#include "engine/core/errors.hpp"
#include "engine/loads/applied_load.hpp"

namespace floatsweep::engine::time {
namespace {
// A Newton increment this small relative to the coordinates is at the limit of double
// precision: further iterations only stir round-off.
constexpr double kRoundOffStep = 1e-14;
}  // namespace

AlphaCoefficients AlphaCoefficients::from_rho_infinity(double rho) {
  AlphaCoefficients c;
  c.alpha_m = (2.0 * rho - 1.0) / (rho + 1.0);
  c.alpha_f = rho / (rho + 1.0);
  c.gamma = 0.5 - c.alpha_m + c.alpha_f;
  c.beta = 0.25 * (1.0 - c.alpha_m + c.alpha_f) * (1.0 - c.alpha_m + c.alpha_f);
  return c;
}

double scaled_residual(const system::Assembly& a, const std::vector<bool>& fixed, int* worst) {
  // A floor keeps rows where nothing acts (all forces zero) from dividing by zero.
  const double floor = 1e-12 * a.scale.maxCoeff() + 1e-300;
  double largest = 0.0;
  for (int i = 0; i < a.size(); ++i) {
    if (fixed[static_cast<std::size_t>(i)]) continue;
    const double r = std::abs(a.residual(i)) / (a.scale(i) + floor);
    if (!(r <= largest)) {  // also catches NaN
      largest = r;
      if (worst) *worst = i;
      if (std::isnan(r)) return r;
    }
  }
  return largest;
}

GeneralizedAlpha::GeneralizedAlpha(system::System& sys, StepperOptions options)
    : sys_(sys),
      options_(options),
      c_(AlphaCoefficients::from_rho_infinity(options.rho_infinity)),
      assembly_(sys.size()) {
  block_.assign(static_cast<std::size_t>(sys.size()), static_cast<int>(sys.bodies().size()));
  for (std::size_t b = 0; b < sys.bodies().size(); ++b) {
    for (int k = 0; k < 6; ++k) {
      block_[static_cast<std::size_t>(sys.bodies()[b]->offset() + k)] = static_cast<int>(b);
    }
  }
}

core::VecX GeneralizedAlpha::initial_acceleration(const core::VecX& q, const core::VecX& v,
                                                  double t_s) {
  const core::VecX zero = core::VecX::Zero(sys_.size());
  assembly_.reset(true);
  sys_.assemble({q, v, zero, t_s, loads::ramp_factor(t_s, options_.ramp_s), false}, assembly_);
  // Coordinates without inertia (a line's tension multipliers) are algebraic: their
  // acceleration is immaterial and is started at zero.
  std::vector<bool> held = sys_.fixed();
  for (Eigen::Index i = 0; i < assembly_.M.rows(); ++i) {
    if (assembly_.M.row(i).isZero(0.0) && assembly_.M.col(i).isZero(0.0)) {
      held[static_cast<std::size_t>(i)] = true;
    }
  }
  if (auto bad = solver_.factor(assembly_.M, held)) {
    throw core::NumericalError(t_s, sys_.dof_name(*bad), "no mass or inertia in this coordinate");
  }
  return solver_.solve(-assembly_.residual);
}

int GeneralizedAlpha::step(Kinematics& s, double h) {
  const double am = c_.alpha_m, af = c_.alpha_f, beta = c_.beta, gamma = c_.gamma;
  const core::VecX q_n = s.q, v_n = s.v, a_n = s.a;
  const double t_f = s.t_s + (1.0 - af) * h;
  const double ramp = loads::ramp_factor(t_f, options_.ramp_s);
  sys_.begin_step(s.t_s, h, af);
  // Predictor: constant acceleration.
  core::VecX q = q_n + h * v_n + 0.5 * h * h * a_n;
  core::VecX v(q.size()), a(q.size());
  const double dv_dq = gamma / (beta * h), da_dq = 1.0 / (beta * h * h);
  double residual = 0.0;
  double last_step = 1.0;  // largest relative size of the last Newton increment
  int worst = 0;
  for (int it = 0; it <= options_.max_iterations; ++it) {
    a = da_dq * (q - q_n - h * v_n) - (0.5 / beta - 1.0) * a_n;
    v = v_n + h * ((1.0 - gamma) * a_n + gamma * a);
    const core::VecX q_f = (1.0 - af) * q + af * q_n;
    const core::VecX v_f = (1.0 - af) * v + af * v_n;
    const core::VecX a_m = (1.0 - am) * a + am * a_n;
    assembly_.reset(true);
    sys_.assemble({q_f, v_f, a_m, t_f, ramp, false}, assembly_);
    residual = scaled_residual(assembly_, sys_.fixed(), &worst);
    if (!std::isfinite(residual)) {
      throw core::NumericalError(s.t_s + h, sys_.dof_name(worst),
                                 "the state is no longer finite (NaN or infinity)");
    }
    // Converged, or the increments have reached round-off and cannot improve the residual.
    if (residual <= options_.tolerance || last_step < kRoundOffStep) {
      s.q = q;
      s.v = v;
      s.a = a;
      s.t_s += h;
      total_iterations_ += it;
      sys_.end_step(s.t_s, s.q, s.v);
      return it;
    }
    if (it == options_.max_iterations) break;
    const core::MatX tangent = (1.0 - am) * da_dq * assembly_.M + (1.0 - af) * dv_dq * assembly_.C +
                               (1.0 - af) * assembly_.K;
    if (auto bad = solver_.factor(tangent, sys_.fixed())) {
      throw core::NumericalError(s.t_s + h, sys_.dof_name(*bad), "singular Newton matrix");
    }
    const core::VecX dq = solver_.solve(assembly_.residual);
    last_step =
        (dq.cwiseAbs().array() / (q.cwiseAbs().array() + (q - q_n).cwiseAbs().array() + 1e-300))
            .maxCoeff();
    q -= dq;
  }
  std::ostringstream detail;
  detail << "Newton did not converge in " << options_.max_iterations
         << " iterations (scaled residual " << residual << ", tolerance " << options_.tolerance
         << ")";
  throw core::NumericalError(s.t_s + h, sys_.dof_name(worst), detail.str());
}

}  // namespace floatsweep::engine::time
