#pragma once
// The contract between the time integrator and the parts of a model: a component adds its
// forces to the Newton system (assemble) and may keep a memory through the integrator's
// calls. Every component sees the same step context.

#include <string>

#include "engine/core/types.hpp"
#include "engine/system/assembly.hpp"

namespace floatsweep::engine::system {

/// One time step as every component sees it: from t_n_s to t_n_s + h_s, with the residual
/// evaluated at t_f = t_n + (1 - alpha_f) h (time/generalized_alpha.hpp), where the loads'
/// ramp is `ramp`. At the start of a run (Component::start) h_s = 0 and t_f = t_n.
struct StepContext {
  double t_n_s = 0.0;
  double h_s = 0.0;
  double alpha_f = 0.0;
  double ramp = 1.0;  ///< 0..1 at t_f (loads/applied_load.hpp ramp_factor)
  double t_f_s() const { return t_n_s + (1.0 - alpha_f) * h_s; }
};

/// A part of the model that contributes forces: a body, a spring, a line ...
class Component {
 public:
  virtual ~Component() = default;
  virtual const std::string& name() const = 0;
  virtual void assemble(const State& s, Assembly& out) const = 0;

  // A component with memory (radiation convolution, a wave record's clock ...) keeps it
  // through these calls of the time integrator; most components have none.

  /// The converged state at the start of a time-domain run (`at.h_s` = 0; at rest or offset).
  virtual void start(const StepContext& /*at*/, const core::VecX& /*q*/, const core::VecX& /*v*/) {}
  /// Before the Newton iterations of the step `step`.
  virtual void begin_step(const StepContext& /*step*/) {}
  /// After the time integrator's own predictor of the step: a component may replace the
  /// prediction q of unknowns it knows better than their Taylor series (a line end tied to
  /// its target by a stiff spring). q_n: the state at t_n.
  virtual void predict(const StepContext& /*step*/, const core::VecX& /*q_n*/, core::VecX& /*q*/) {}
  /// After the step converged, with the state at its end (t_s = t_n + h).
  virtual void end_step(double /*t_s*/, const core::VecX& /*q*/, const core::VecX& /*v*/) {}
};

}  // namespace floatsweep::engine::system
