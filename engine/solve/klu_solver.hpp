#pragma once
// SuiteSparse's KLU on the same Newton matrix (`analysis.newton.solver: klu`): the sparse LU
// made for circuit simulation, whose matrices, like this one, keep their pattern from one
// factorisation to the next. The pattern's ordering and symbolic analysis are kept, and a
// matrix of the same pattern is refactorised with the last pivot order (klu_refactor), so
// the arrow solver is measured against a general sparse LU at its fastest.

#include <Eigen/SparseCore>
#include <memory>
#include <optional>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/solve/arrow_matrix.hpp"
#include "engine/solve/sparse_form.hpp"

namespace floatsweep::engine::solve {

class KluSolver {
 public:
  KluSolver();
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;
  ~KluSolver();

  /// Factorises A (rows and columns of `fixed` replaced by the identity). Returns a
  /// coordinate that makes A singular, or nothing on success.
  std::optional<int> factor(const Eigen::SparseMatrix<double>& a, const std::vector<bool>& fixed);
  std::optional<int> factor(const ArrowMatrix& a, const std::vector<bool>& fixed);
  /// Solves A x = b (fixed rows ignored, their x = 0).
  core::VecX solve(const core::VecX& b) const;

 private:
  void release_numeric();
  void release();
  bool same_pattern(const Eigen::SparseMatrix<double>& a) const;
  SparseForm form_;                                 ///< the factorised matrix
  std::vector<int> pattern_outer_, pattern_inner_;  ///< the pattern symbolic_ was made for
  struct Handles;
  std::unique_ptr<Handles> h_;  ///< KLU's common, symbolic and numeric objects
};

}  // namespace floatsweep::engine::solve
