#pragma once
// The linear solve of every Newton iteration, by the method the case asks for: the arrow
// (Schur complement) Gauss elimination (default), or SuiteSparse's general sparse LUs as an
// independent check of it (`analysis.newton.solver: sparse_lu` for UMFPACK, `klu` for KLU).

#include <memory>
#include <optional>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/solve/arrow_matrix.hpp"
#include "engine/solve/arrow_solver.hpp"

namespace floatsweep::engine::solve {

enum class SolverKind { arrow, sparse_lu, klu };

class UmfpackSolver;
class KluSolver;

class LinearSolver {
 public:
  explicit LinearSolver(SolverKind kind = SolverKind::arrow, int threads = 1);
  LinearSolver(LinearSolver&&) noexcept;
  LinearSolver& operator=(LinearSolver&&) noexcept;
  ~LinearSolver();

  /// Factorises A (fixed rows and columns replaced by the identity). Returns a coordinate
  /// that makes A singular, or nothing on success.
  std::optional<int> factor(const ArrowMatrix& a, const std::vector<bool>& fixed);
  /// After factor(): the line blocks marked in `blocks` have changed in a, nothing else has
  /// (ArrowSolver::refactor_blocks); the general sparse LU factorises the whole of a again.
  std::optional<int> refactor_blocks(const ArrowMatrix& a, const std::vector<bool>& fixed,
                                     const std::vector<char>& blocks);
  /// After factor(): only the bodies' block and the lines' couplings with it have changed in
  /// a (ArrowSolver::refactor_bodies); the general sparse LU factorises the whole of a again.
  std::optional<int> refactor_bodies(const ArrowMatrix& a, const std::vector<bool>& fixed);
  /// Solves A x = b with the last factorisation (fixed rows: x = 0).
  core::VecX solve(const core::VecX& b) const;
  bool factored() const { return factored_; }

 private:
  SolverKind kind_;
  int threads_;
  bool factored_ = false;
  ArrowSolver arrow_;
  std::unique_ptr<UmfpackSolver> sparse_;
  std::unique_ptr<KluSolver> klu_;
};

/// Coordinates whose row and column of A are exactly zero (no term at all acts on them).
std::vector<bool> empty_rows_and_columns(const ArrowMatrix& a);

}  // namespace floatsweep::engine::solve
