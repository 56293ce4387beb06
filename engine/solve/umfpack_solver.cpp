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
  if (const auto bad = sparse_form(a, fixed, form_)) return bad;
  if (n == 0) return std::nullopt;

  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  const int* ap = form_.a.outerIndexPtr();
  const int* ai = form_.a.innerIndexPtr();
  const double* ax = form_.a.valuePtr();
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
  const Eigen::Index n = form_.a.rows();
  assert(b.size() == n);
  const core::VecX rhs = form_.scaled(b);
  core::VecX x = core::VecX::Zero(n);
  if (n == 0) return x;
  if (numeric_ == nullptr) throw std::logic_error("UmfpackSolver::solve without a factorisation");
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  const int status =
      umfpack_di_solve(UMFPACK_A, form_.a.outerIndexPtr(), form_.a.innerIndexPtr(),
                       form_.a.valuePtr(), x.data(), rhs.data(), numeric_, control, info);
  if (status != UMFPACK_OK) {
    throw std::runtime_error("UMFPACK solve failed, status " + std::to_string(status));
  }
  form_.unscale(x);
  return x;
}

}  // namespace floatsweep::engine::solve
