#include "engine/solve/klu_solver.hpp"

#include <klu.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floatsweep::engine::solve {
namespace {
// As the arrow and UMFPACK solvers (an estimate of the reciprocal condition number).
constexpr double kMinRcond = 1e-13;
}  // namespace

struct KluSolver::Handles {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
};

KluSolver::KluSolver() : h_(std::make_unique<Handles>()) {
  klu_defaults(&h_->common);
}

KluSolver::~KluSolver() {
  release();
}

void KluSolver::release_numeric() {
  if (h_->numeric != nullptr) klu_free_numeric(&h_->numeric, &h_->common);
  h_->numeric = nullptr;
}

void KluSolver::release() {
  release_numeric();
  if (h_->symbolic != nullptr) klu_free_symbolic(&h_->symbolic, &h_->common);
  h_->symbolic = nullptr;
  pattern_outer_.clear();
  pattern_inner_.clear();
}

bool KluSolver::same_pattern(const Eigen::SparseMatrix<double>& a) const {
  const auto n = static_cast<std::size_t>(a.cols()) + 1;
  const auto nnz = static_cast<std::size_t>(a.nonZeros());
  return h_->symbolic != nullptr && pattern_outer_.size() == n && pattern_inner_.size() == nnz &&
         std::equal(pattern_outer_.begin(), pattern_outer_.end(), a.outerIndexPtr()) &&
         std::equal(pattern_inner_.begin(), pattern_inner_.end(), a.innerIndexPtr());
}

std::optional<int> KluSolver::factor(const Eigen::SparseMatrix<double>& a,
                                     const std::vector<bool>& fixed) {
  if (const auto bad = sparse_form(a, fixed, form_)) {
    release_numeric();
    return bad;
  }
  const int n = static_cast<int>(form_.a.rows());
  if (n == 0) {
    release();
    return std::nullopt;
  }
  int* ap = form_.a.outerIndexPtr();
  int* ai = form_.a.innerIndexPtr();
  double* ax = form_.a.valuePtr();
  klu_common& c = h_->common;
  // The same pattern with a kept factorisation: refactorised in the last pivot order, the
  // pivots checked by the condition estimate below (a full factorisation if it fails).
  bool done = false;
  if (h_->numeric != nullptr && same_pattern(form_.a)) {
    done = klu_refactor(ap, ai, ax, h_->symbolic, h_->numeric, &c) == 1 && c.status == KLU_OK;
  }
  if (!done) {
    release_numeric();
    if (!same_pattern(form_.a)) {
      release();
      h_->symbolic = klu_analyze(n, ap, ai, &c);
      if (h_->symbolic == nullptr)
        throw std::runtime_error("KLU analysis failed, status " + std::to_string(c.status));
      pattern_outer_.assign(ap, ap + n + 1);
      pattern_inner_.assign(ai, ai + form_.a.nonZeros());
    }
    h_->numeric = klu_factor(ap, ai, ax, h_->symbolic, &c);
    if (h_->numeric == nullptr && c.status != KLU_SINGULAR)
      throw std::runtime_error("KLU factorisation failed, status " + std::to_string(c.status));
  }
  const bool singular = h_->numeric == nullptr || c.status == KLU_SINGULAR ||
                        klu_rcond(h_->symbolic, h_->numeric, &c) != 1 || !(c.rcond > kMinRcond);
  if (singular) {
    // KLU names the first singular column it met; else the smallest pivot's column.
    int worst = c.singular_col >= 0 && c.singular_col < n ? static_cast<int>(c.singular_col) : 0;
    if (h_->numeric != nullptr && c.status != KLU_SINGULAR) {
      // U's diagonal in KLU's column order (its Udiag) and that order (Q)
      const double* udiag = static_cast<const double*>(h_->numeric->Udiag);
      const int* qo = h_->symbolic->Q;
      std::size_t k = 0;
      for (std::size_t m = 1; m < static_cast<std::size_t>(n); ++m)
        if (!(std::abs(udiag[m]) >= std::abs(udiag[k]))) k = m;
      worst = qo != nullptr ? qo[k] : static_cast<int>(k);
    }
    release_numeric();
    return worst;
  }
  return std::nullopt;
}

std::optional<int> KluSolver::factor(const ArrowMatrix& a, const std::vector<bool>& fixed) {
  return factor(to_sparse(a), fixed);
}

core::VecX KluSolver::solve(const core::VecX& b) const {
  const Eigen::Index n = form_.a.rows();
  assert(b.size() == n);
  core::VecX x = form_.scaled(b);
  if (n == 0) return x;
  if (h_->numeric == nullptr) throw std::logic_error("KluSolver::solve without a factorisation");
  klu_common c = h_->common;
  if (klu_solve(h_->symbolic, h_->numeric, static_cast<int>(n), 1, x.data(), &c) != 1)
    throw std::runtime_error("KLU solve failed, status " + std::to_string(c.status));
  form_.unscale(x);
  return x;
}

}  // namespace floatsweep::engine::solve
