#pragma once
// The Newton matrix as the general sparse LUs take it (UMFPACK, KLU): compressed columns,
// equilibrated by its diagonal as the arrow solver is, fixed rows and columns replaced by the
// identity, so that every solver judges singularity on the same matrix.

#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/solve/arrow_matrix.hpp"

namespace floatsweep::engine::solve {

struct SparseForm {
  Eigen::SparseMatrix<double> a;  ///< D A D, compressed column (int indices)
  core::VecX scale;               ///< D: 1 / sqrt|A_ii| (1 where A_ii = 0 or fixed)
  std::vector<bool> fixed;

  /// D b with the fixed rows zero: the right-hand side of the equilibrated system.
  core::VecX scaled(const core::VecX& b) const;
  /// x = D y with the fixed rows zero, in place: the solution of the original system.
  void unscale(core::VecX& y) const;
};

/// A in that form. Returns a coordinate whose diagonal is not finite, or nothing.
std::optional<int> sparse_form(const Eigen::SparseMatrix<double>& a, const std::vector<bool>& fixed,
                               SparseForm& out);

/// The arrow matrix as a compressed sparse matrix (explicit zeros of the band dropped).
Eigen::SparseMatrix<double> to_sparse(const ArrowMatrix& a);

}  // namespace floatsweep::engine::solve
