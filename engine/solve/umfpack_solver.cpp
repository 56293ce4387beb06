#include "engine/solve/umfpack_solver.hpp"

#include <umfpack.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floatsweep::engine::solve {
namespace {
// As the dense and arrow solvers; UMFPACK's estimate is min |U_kk| / max |U_kk|.
constexpr double kMinRcond = 1e-13;
}  // namespace

UmfpackSolver::~UmfpackSolver() {
  release();
}

void UmfpackSolver::release() {
  if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
  numeric_ = nullptr;
}

std::optional<int> UmfpackSolver::factor(const Eigen::SparseMatrix<double>& a,
                                         const std::vector<bool>& fixed) {
  release();
  const int n = static_cast<int>(a.rows());
  assert(a.cols() == n);
  fixed_ = fixed;
  fixed_.resize(static_cast<std::size_t>(n), false);
  const auto is_fixed = [&](Eigen::Index i) { return fixed_[static_cast<std::size_t>(i)]; };

  // Same equilibration as the arrow solver, so both judge singularity on the same matrix.
  scale_ = core::VecX::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (is_fixed(i)) continue;
    const double d = std::abs(a.coeff(i, i));
    if (!std::isfinite(d)) return static_cast<int>(i);
    if (d > 0.0) scale_(i) = 1.0 / std::sqrt(d);
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(a.nonZeros()) + static_cast<std::size_t>(n));
  for (int j = 0; j < a.outerSize(); ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it) {
      if (is_fixed(it.row()) || is_fixed(it.col())) continue;
      entries.emplace_back(it.row(), it.col(), it.value() * scale_(it.row()) * scale_(it.col()));
    }
  }
  for (int i = 0; i < n; ++i) {
    if (is_fixed(i)) entries.emplace_back(i, i, 1.0);
  }
  a_.resize(n, n);
  a_.setFromTriplets(entries.begin(), entries.end());
  a_.makeCompressed();
  if (n == 0) return std::nullopt;

  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  const int* ap = a_.outerIndexPtr();
  const int* ai = a_.innerIndexPtr();
  const double* ax = a_.valuePtr();
  void* symbolic = nullptr;
  int status = umfpack_di_symbolic(n, n, ap, ai, ax, &symbolic, control, info);
  if (status != UMFPACK_OK) {
    if (symbolic != nullptr) umfpack_di_free_symbolic(&symbolic);
    throw std::runtime_error("UMFPACK symbolic factorisation failed, status " +
                             std::to_string(status));
  }
  status = umfpack_di_numeric(ap, ai, ax, symbolic, &numeric_, control, info);
  umfpack_di_free_symbolic(&symbolic);
  if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix) {
    release();
    throw std::runtime_error("UMFPACK numeric factorisation failed, status " +
                             std::to_string(status));
  }
  if (status == UMFPACK_WARNING_singular_matrix || !(info[UMFPACK_RCOND] > kMinRcond)) {
    // The coordinate of the smallest pivot: U's diagonal, mapped back by the column order.
    std::vector<int> q(static_cast<std::size_t>(n));
    std::vector<double> udiag(static_cast<std::size_t>(n));
    int do_recip = 0;
    int worst = 0;
    if (umfpack_di_get_numeric(nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                               q.data(), udiag.data(), &do_recip, nullptr,
                               numeric_) == UMFPACK_OK) {
      std::size_t k = 0;
      for (std::size_t m = 1; m < udiag.size(); ++m) {
        // NaN compares false either way: prefer it as the worst.
        if (!(std::abs(udiag[m]) >= std::abs(udiag[k]))) k = m;
      }
      worst = q[k];
    }
    release();
    return worst;
  }
  return std::nullopt;
}

std::optional<int> UmfpackSolver::factor(const ArrowMatrix& a, const std::vector<bool>& fixed) {
  return factor(to_sparse(a), fixed);
}

core::VecX UmfpackSolver::solve(const core::VecX& b) const {
  const Eigen::Index n = a_.rows();
  assert(b.size() == n);
  core::VecX rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    rhs(i) = fixed_[static_cast<std::size_t>(i)] ? 0.0 : scale_(i) * b(i);
  }
  core::VecX x = core::VecX::Zero(n);
  if (n == 0) return x;
  if (numeric_ == nullptr) throw std::logic_error("UmfpackSolver::solve without a factorisation");
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  const int status = umfpack_di_solve(UMFPACK_A, a_.outerIndexPtr(), a_.innerIndexPtr(),
                                      a_.valuePtr(), x.data(), rhs.data(), numeric_, control, info);
  if (status != UMFPACK_OK) {
    throw std::runtime_error("UMFPACK solve failed, status " + std::to_string(status));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i) = fixed_[static_cast<std::size_t>(i)] ? 0.0 : scale_(i) * x(i);
  }
  return x;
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
