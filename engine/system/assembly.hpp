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

}  // namespace floatsweep::engine::system
