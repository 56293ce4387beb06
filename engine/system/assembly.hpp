#pragma once
// The Newton system of the whole model. Every component adds its part of the residual
//   R(q, v, a, t) = inertial + internal forces - applied forces   (N, N m per coordinate)
// and of the tangents K = dR/dq, C = dR/dv, M = dR/da to the rows and columns of its own
// unknowns. The tangents have the arrow structure of solve/arrow_matrix.hpp: the bodies'
// block (dense, `K.body`), one band per line, and the couplings of each line's end
// connections with the bodies.

#include <string>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/solve/arrow_matrix.hpp"

namespace floatsweep::engine::system {

/// Where the system is evaluated. In statics v and a are zero, inertia and damping vanish,
/// and loads take their mean values.
struct State {
  const core::VecX& q;  ///< generalised coordinates (m, rad)
  const core::VecX& v;  ///< their rates (m/s, rad/s)
  const core::VecX& a;  ///< their second derivatives (m/s^2, rad/s^2)
  double t_s = 0.0;
  double ramp = 1.0;  ///< 0..1, multiplies the varying part of the loads
  bool statics = false;
};

class Assembly {
 public:
  /// n body coordinates and no line blocks.
  explicit Assembly(int n);
  /// nb body coordinates, then the line blocks in order.
  Assembly(int nb, const std::vector<solve::ArrowBlockShape>& blocks);
  int size() const { return static_cast<int>(residual.size()); }
  /// Zeroes everything; with_tangent = false skips the matrices (residual-only evaluations).
  void reset(bool with_tangent);
  /// Zeroes the residual and the tangents of the line blocks marked in `blocks` (one flag per
  /// block) only: the bodies' block and the other lines keep their last tangents. A partial
  /// refresh of a modified-Newton matrix (time/generalized_alpha.hpp).
  void reset_blocks(const std::vector<char>& blocks);
  /// Whether this evaluation adds to the bodies' block of K, C and M.
  bool body_tangent() const { return body_tangent_; }
  /// Whether this evaluation adds to line block k: its band and its couplings with the bodies.
  bool block_tangent(std::size_t k) const { return block_tangent_[k] != 0; }

  /// Adds r to the residual rows [offset, offset + r.size()) and |r| to their force scale.
  template <typename Derived>
  void add_residual(int offset, const Eigen::MatrixBase<Derived>& r) {
    residual.segment(offset, r.size()) += r;
    scale.segment(offset, r.size()) += r.cwiseAbs();
  }

  core::VecX residual;
  core::VecX scale;  ///< sum of |contributions| per row: the yardstick for convergence
  solve::ArrowMatrix K, C, M;

 private:
  bool body_tangent_ = true;
  std::vector<char> block_tangent_;  ///< one flag per line block
};

/// A part of the model that contributes forces: a body, a spring, a line ...
class Component {
 public:
  virtual ~Component() = default;
  virtual const std::string& name() const = 0;
  virtual void assemble(const State& s, Assembly& out) const = 0;

  // A component with memory (radiation convolution, a wave record's clock ...) keeps it
  // through these calls of the time integrator; most components have none.

  /// The converged state at the start of a time-domain run (t = 0, at rest or offset).
  virtual void start(double /*t_s*/, const core::VecX& /*q*/, const core::VecX& /*v*/) {}
  /// Before the Newton iterations of the step from t_n_s to t_n_s + h_s; the residual of
  /// that step is evaluated at t_n + (1 - alpha_f) h (time/generalized_alpha.hpp).
  virtual void begin_step(double /*t_n_s*/, double /*h_s*/, double /*alpha_f*/) {}
  /// After the time integrator's own predictor of the step from t_n_s (size h_s, residual
  /// at t_n + (1 - alpha_f) h, where the loads' ramp is `ramp`): a component may replace the
  /// prediction q of unknowns it knows better than their Taylor series (a line end tied to
  /// its target by a stiff spring). q_n: the state at t_n.
  virtual void predict(double /*t_n_s*/, double /*h_s*/, double /*alpha_f*/, double /*ramp*/,
                       const core::VecX& /*q_n*/, core::VecX& /*q*/) {}
  /// After the step converged, with the state at its end.
  virtual void end_step(double /*t_s*/, const core::VecX& /*q*/, const core::VecX& /*v*/) {}
};

}  // namespace floatsweep::engine::system
