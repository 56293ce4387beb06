#pragma once
// Linear solves of the Newton system while it is small and dense (bodies only). Rows and
// columns are equilibrated by the square root of the diagonal first: a body's matrix mixes
// N/m with N m/rad (eight orders of magnitude for an FPSO), and an unscaled condition
// estimate would call a healthy system singular.

#include <optional>
#include <vector>

#include "engine/core/types.hpp"

namespace floatsweep::engine::solve {

class DenseSolver {
 public:
  /// Factorises S with the rows and columns of `fixed` replaced by the identity.
  /// Returns the index of a coordinate that makes S singular, or nothing on success.
  std::optional<int> factor(const core::MatX& s, const std::vector<bool>& fixed);
  /// Solves S x = b (fixed rows of b are ignored and their x is 0).
  core::VecX solve(const core::VecX& b) const;

 private:
  Eigen::PartialPivLU<core::MatX> lu_;
  core::VecX scale_;
  std::vector<bool> fixed_;
};

}  // namespace floatsweep::engine::solve
