#pragma once
// Gauss elimination of the arrow-structured Newton matrix (arrow_matrix.hpp) by the Schur
// complement on the bodies:
//   1. factor every line block A_k by banded LU with partial pivoting (in parallel over the
//      lines: they are independent);
//   2. S = B - sum_k U_k A_k^-1 L_k (only the body columns a line actually touches): each
//      line's term with its block (in parallel), their sum in line order;
//   3. factor S (dense, nb x nb);
//   solve: y_k = A_k^-1 r_k; x_b = S^-1 (r_b - sum_k U_k y_k); x_k = y_k - A_k^-1 L_k x_b.
// Cost linear in the number of lines and in each line's length, against the cube of the
// whole size for a dense LU. Rows and columns are first equilibrated by the square root of
// the diagonal's magnitude: a body mixes N/m with N m/rad.
// Checked against SuiteSparse's UMFPACK (umfpack_solver.hpp) in tests/engine.

#include <optional>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/solve/arrow_matrix.hpp"
#include "engine/solve/banded_lu.hpp"

namespace floatsweep::engine::solve {

class ArrowSolver {
 public:
  /// Factorises A with the rows and columns of `fixed` replaced by the identity. Returns the
  /// index of a coordinate that makes A (numerically) singular, or nothing on success.
  /// `threads` > 1 factors the line blocks in parallel (OpenMP).
  std::optional<int> factor(const ArrowMatrix& a, const std::vector<bool>& fixed, int threads = 1);
  /// After factor(): factorises again only the line blocks marked in `blocks` (one flag per
  /// block), from their values in a (the shape and fixed coordinates of the last factor());
  /// the bodies' block and the other lines keep the values they were factorised with. The
  /// equilibration of the body coordinates is kept, so the kept factors stay consistent.
  /// Returns a coordinate that makes the matrix singular, or nothing on success.
  std::optional<int> refactor_blocks(const ArrowMatrix& a, const std::vector<char>& blocks);
  /// After factor(): the bodies' block and every line's couplings with the bodies have
  /// changed in a, the lines' bands have not: S is formed again from them with the kept LU
  /// of every line block (no band is factorised) and the kept equilibration.
  std::optional<int> refactor_bodies(const ArrowMatrix& a);
  /// Solves A x = b (fixed rows of b are ignored and their x is 0). Requires factor().
  core::VecX solve(const core::VecX& b) const;

 private:
  // state of the factorisation: equilibration, the LU of each block with its pivots,
  // A_k^-1 L_k, the LU of S
  struct BlockFactor {
    BandMatrix lu;
    std::vector<int> pivots;
    core::MatX inv_lower;         ///< A_k^-1 L_k (scaled), n_k x nb
    std::vector<int> touched;     ///< body columns where L_k is non-zero
    std::vector<int> upper_cols;  ///< line columns where U_k is non-zero
    std::vector<int> rows;        ///< line rows where L_k is non-zero
    core::MatX unit_solves;       ///< A_k^-1 e_r for those rows (when fewer than touched)
    std::vector<int> unit_rows;   ///< the rows unit_solves holds, with this LU (empty: none)
    /// U_k A_k^-1 L_k (scaled) in the touched columns, in their order (nb x touched): the
    /// line's term of S, formed with the block's factors (in parallel) and summed in line
    /// order by factor_schur (the same sum for any number of threads)
    core::MatX schur_part;
    std::vector<double> work;  ///< scratch of the banded LU
    BandSolveAids aids;        ///< inverse diagonal and U's used bandwidth
    int failure = -1;          ///< coordinate of a failed pivot, or -1
  };
  /// Sizes the storage for a's shape; allocates only when the shape changed.
  void reshape(const ArrowMatrix& a);
  /// Scales, fixes and factors block k, then couple_block.
  void factor_block(const ArrowBlock& src, std::size_t k);
  /// A_k^-1 L_k, the scaled U_k and the block's Schur term, with its LU.
  void couple_block(const ArrowBlock& src, std::size_t k);
  /// body_: the scaled B, fixed rows and columns the identity.
  void scale_body(const ArrowMatrix& a);
  /// The equilibration of block k's coordinates; false if its diagonal is not finite (the
  /// coordinate in *bad).
  bool scale_block(const ArrowBlock& blk, int* bad);
  /// Factors the marked blocks (all when `which` is null) in parallel; the first failure.
  std::optional<int> factor_blocks(const ArrowMatrix& a, const std::vector<char>* which);
  /// S = B - sum_k U_k A_k^-1 L_k from the kept scaled B and every block's schur_part, summed
  /// in block order; its LU.
  std::optional<int> factor_schur();

  int nb_ = 0, n_ = 0;
  int threads_ = 1;
  double solve_work_ = 0.0;  ///< multiply-adds of the block solves (is solve() worth forking?)
  core::VecX scale_;
  std::vector<char> fixed_;        ///< per coordinate: held (a byte each: read in inner loops)
  std::vector<ArrowBlock> shape_;  ///< offsets and U_k of the (scaled) blocks (no band, no L_k)
  std::vector<BlockFactor> factors_;
  std::vector<int> todo_;  ///< the blocks factor_blocks() factors (kept: no allocation)
  core::MatX body_;        ///< B scaled, fixed rows and columns the identity (refactor_blocks)
  core::MatX s_;           ///< S before its LU (kept to reuse the storage)
  Eigen::PartialPivLU<core::MatX> schur_;
};

}  // namespace floatsweep::engine::solve
