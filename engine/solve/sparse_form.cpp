#include "engine/solve/sparse_form.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace floatsweep::engine::solve {

std::optional<int> sparse_form(const Eigen::SparseMatrix<double>& a, const std::vector<bool>& fixed,
                               SparseForm& out) {
  const int n = static_cast<int>(a.rows());
  assert(a.cols() == n);
  out.fixed = fixed;
  out.fixed.resize(static_cast<std::size_t>(n), false);
  const auto is_fixed = [&](Eigen::Index i) { return out.fixed[static_cast<std::size_t>(i)]; };
  out.scale = core::VecX::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (is_fixed(i)) continue;
    const double d = std::abs(a.coeff(i, i));
    if (!std::isfinite(d)) return static_cast<int>(i);
    if (d > 0.0) out.scale(i) = 1.0 / std::sqrt(d);
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(a.nonZeros()) + static_cast<std::size_t>(n));
  for (int j = 0; j < a.outerSize(); ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it) {
      if (is_fixed(it.row()) || is_fixed(it.col())) continue;
      entries.emplace_back(it.row(), it.col(),
                           it.value() * out.scale(it.row()) * out.scale(it.col()));
    }
  }
  for (int i = 0; i < n; ++i) {
    if (is_fixed(i)) entries.emplace_back(i, i, 1.0);
  }
  out.a.resize(n, n);
  out.a.setFromTriplets(entries.begin(), entries.end());
  out.a.makeCompressed();
  return std::nullopt;
}

core::VecX SparseForm::scaled(const core::VecX& b) const {
  core::VecX rhs(b.size());
  for (Eigen::Index i = 0; i < b.size(); ++i)
    rhs(i) = fixed[static_cast<std::size_t>(i)] ? 0.0 : scale(i) * b(i);
  return rhs;
}

void SparseForm::unscale(core::VecX& y) const {
  for (Eigen::Index i = 0; i < y.size(); ++i)
    y(i) = fixed[static_cast<std::size_t>(i)] ? 0.0 : scale(i) * y(i);
}

Eigen::SparseMatrix<double> to_sparse(const ArrowMatrix& a) {
  const int nb = a.body_size();
  std::vector<Eigen::Triplet<double>> entries;
  const auto add = [&](int i, int j, double v) {
    if (v != 0.0) entries.emplace_back(i, j, v);
  };
  for (int j = 0; j < nb; ++j) {
    for (int i = 0; i < nb; ++i) add(i, j, a.body(i, j));
  }
  for (const ArrowBlock& b : a.blocks) {
    const int n = b.band.size();
    for (int j = 0; j < n; ++j) {
      const int i0 = std::max(0, j - b.band.upper()), i1 = std::min(n - 1, j + b.band.lower());
      for (int i = i0; i <= i1; ++i) add(b.offset + i, b.offset + j, b.band(i, j));
    }
    for (int j = 0; j < nb; ++j) {
      for (int i = 0; i < n; ++i) add(b.offset + i, j, b.lower_coupling(i, j));
    }
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < nb; ++i) add(i, b.offset + j, b.upper_coupling(i, j));
    }
  }
  Eigen::SparseMatrix<double> s(a.size(), a.size());
  s.setFromTriplets(entries.begin(), entries.end());
  s.makeCompressed();
  return s;
}

}  // namespace floatsweep::engine::solve
