#pragma once
// A general sparse LU (SuiteSparse UMFPACK) of the same Newton matrix: the reference the
// arrow solver is checked against, and a fallback for structures it does not cover.

#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/solve/arrow_matrix.hpp"
#include "engine/solve/sparse_form.hpp"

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
  SparseForm form_;  ///< the factorised matrix
  void* numeric_ = nullptr;
};

}  // namespace floatsweep::engine::solve
