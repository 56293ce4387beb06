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

/// What one line block adds to the bodies' rows: its end forces on the bodies (residual and
/// yardstick) and their tangent in the bodies' block of K. Kept apart while the lines assemble
/// in parallel, then added to the bodies' rows in line order (add_body_shares), so that the
/// sums, and every result, do not depend on the number of threads.
struct BodyShare {
  /// A mount's coordinates: the body's six from `offset`, and a turntable's yaw at `extra`
  /// (-1: none), in that order.
  struct Part {
    int offset = 0;  ///< the body's first coordinate
    int extra = -1;  ///< a seventh coordinate (a turret's turntable yaw), or -1
    Eigen::Matrix<double, 7, 1> residual = Eigen::Matrix<double, 7, 1>::Zero();   ///< N, N m
    Eigen::Matrix<double, 7, 1> scale = Eigen::Matrix<double, 7, 1>::Zero();      ///< N, N m
    Eigen::Matrix<double, 7, 7> stiffness = Eigen::Matrix<double, 7, 7>::Zero();  ///< dR/dq
    int columns() const { return extra < 0 ? 6 : 7; }
    int column(int k) const { return k < 6 ? offset + k : extra; }
  };
  /// One per mount the line's ends act on (one or two).
  std::vector<Part> parts;
  /// The part of the mount (body_offset, extra), appended (zero) if new.
  Part& at(int body_offset, int extra = -1);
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
  /// Zeroes the residual, the bodies' block and every line's couplings with the bodies: the
  /// lines' bands keep their last tangents. The refresh of a modified-Newton matrix in the
  /// bodies' rows and columns alone (time/generalized_alpha.hpp).
  void reset_bodies();
  /// Whether this evaluation adds to the bodies' block of K, C and M.
  bool body_tangent() const { return body_tangent_; }
  /// Whether this evaluation adds to line block k's band.
  bool block_tangent(std::size_t k) const { return block_tangent_[k] != 0; }
  /// Whether this evaluation adds to line block k's couplings with the bodies.
  bool coupling_tangent(std::size_t k) const { return couplings_ || block_tangent_[k] != 0; }

  /// Adds r to the residual rows [offset, offset + r.size()) and |r| to their force scale.
  template <typename Derived>
  void add_residual(int offset, const Eigen::MatrixBase<Derived>& r) {
    residual.segment(offset, r.size()) += r;
    scale.segment(offset, r.size()) += r.cwiseAbs();
  }

  /// Line block k's share of the bodies' rows (BodyShare), emptied by reset() and
  /// reset_blocks().
  BodyShare& body_share(std::size_t k) { return shares_[k]; }
  /// Adds the shares of blocks [first, last) to the bodies' rows, in block order (the bodies'
  /// block of K only when body_tangent()).
  void add_body_shares(std::size_t first, std::size_t last);

  core::VecX residual;
  core::VecX scale;  ///< sum of |contributions| per row: the yardstick for convergence
  solve::ArrowMatrix K, C, M;

 private:
  void clear_shares();
  bool body_tangent_ = true;
  bool couplings_ = false;           ///< every block's couplings (reset_bodies)
  std::vector<BodyShare> shares_;    ///< one per line block
  std::vector<char> block_tangent_;  ///< one flag per line block
};

}  // namespace floatsweep::engine::system
