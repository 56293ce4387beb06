#include "engine/solve/dense_solver.hpp"

#include <cmath>

namespace floatsweep::engine::solve {
namespace {
// Reciprocal condition number below which the equilibrated matrix is taken as singular:
// a few hundred times double-precision epsilon.
constexpr double kMinRcond = 1e-13;
}  // namespace

std::optional<int> DenseSolver::factor(const core::MatX& s, const std::vector<bool>& fixed) {
  const Eigen::Index n = s.rows();
  fixed_ = fixed;
  core::MatX a = s;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (fixed_[static_cast<std::size_t>(i)]) {
      a.row(i).setZero();
      a.col(i).setZero();
      a(i, i) = 1.0;
    }
  }
  scale_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = std::abs(a(i, i));
    if (!(d > 0.0) || !std::isfinite(d)) return static_cast<int>(i);
    scale_(i) = 1.0 / std::sqrt(d);
  }
  a = scale_.asDiagonal() * a * scale_.asDiagonal();
  lu_.compute(a);
  if (!(lu_.rcond() > kMinRcond)) {
    // Name the coordinate that carries the null space.
    Eigen::FullPivLU<core::MatX> full(a);
    const core::MatX kernel = full.kernel();
    Eigen::Index worst = 0;
    if (kernel.cols() > 0) {
      kernel.col(0).cwiseAbs().maxCoeff(&worst);
    } else {
      a.diagonal().cwiseAbs().minCoeff(&worst);
    }
    return static_cast<int>(worst);
  }
  return std::nullopt;
}

core::VecX DenseSolver::solve(const core::VecX& b) const {
  core::VecX rhs = b;
  for (Eigen::Index i = 0; i < rhs.size(); ++i) {
    if (fixed_[static_cast<std::size_t>(i)]) rhs(i) = 0.0;
  }
  core::VecX x = scale_.asDiagonal() * lu_.solve(scale_.asDiagonal() * rhs);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (fixed_[static_cast<std::size_t>(i)]) x(i) = 0.0;
  }
  return x;
}

}  // namespace floatsweep::engine::solve
