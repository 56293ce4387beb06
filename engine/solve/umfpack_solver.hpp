#pragma once
// A general sparse LU (SuiteSparse UMFPACK) of the same Newton matrix: the reference the
// arrow solver is checked against, and a fallback for structures it does not cover.

#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/solve/arrow_matrix.hpp"

namespace floatsweep::engine::solve {

class UmfpackSolver {
 public:
  UmfpackSolver() = default;
  UmfpackSolver(const UmfpackSolver&) = delete;
  UmfpackSolver& operator=(const UmfpackSolver&) = delete;
  ~UmfpackSolver();

  /// Factorises A (rows and columns of `fixed` replaced by the identity). Returns a
  /// coordinate that makes A singular, or nothing on success.
  std::optional<int> factor(const Eigen::SparseMatrix<double>& a, const std::vector<bool>& fixed);
  std::optional<int> factor(const ArrowMatrix& a, const std::vector<bool>& fixed);
  /// Solves A x = b (fixed rows ignored, their x = 0).
  core::VecX solve(const core::VecX& b) const;

 private:
  void release();
  Eigen::SparseMatrix<double> a_;  ///< the factorised matrix, compressed column (UMFPACK's form)
  std::vector<bool> fixed_;
  core::VecX scale_;  ///< equilibration by the diagonal, as the arrow solver
  void* numeric_ = nullptr;
};

/// The arrow matrix as a compressed sparse matrix (explicit zeros of the band dropped).
Eigen::SparseMatrix<double> to_sparse(const ArrowMatrix& a);

}  // namespace floatsweep::engine::solve
