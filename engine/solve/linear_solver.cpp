#include "engine/solve/linear_solver.hpp"

#include <algorithm>

#include "engine/solve/klu_solver.hpp"
#include "engine/solve/umfpack_solver.hpp"

namespace floatsweep::engine::solve {

LinearSolver::LinearSolver(SolverKind kind, int threads) : kind_(kind), threads_(threads) {
  if (kind_ == SolverKind::sparse_lu) sparse_ = std::make_unique<UmfpackSolver>();
  if (kind_ == SolverKind::klu) klu_ = std::make_unique<KluSolver>();
}
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;
LinearSolver::~LinearSolver() = default;

std::optional<int> LinearSolver::factor(const ArrowMatrix& a, const std::vector<bool>& fixed) {
  factored_ = false;
  std::optional<int> bad;
  switch (kind_) {
    case SolverKind::arrow:
      bad = arrow_.factor(a, fixed, threads_);
      break;
    case SolverKind::sparse_lu:
      bad = sparse_->factor(a, fixed);
      break;
    case SolverKind::klu:
      bad = klu_->factor(a, fixed);
  }
  factored_ = !bad;
  return bad;
}

std::optional<int> LinearSolver::refactor_blocks(const ArrowMatrix& a,
                                                 const std::vector<bool>& fixed,
                                                 const std::vector<char>& blocks) {
  if (!factored_ || kind_ != SolverKind::arrow) return factor(a, fixed);
  factored_ = false;
  auto bad = arrow_.refactor_blocks(a, blocks);
  factored_ = !bad;
  return bad;
}

std::optional<int> LinearSolver::refactor_bodies(const ArrowMatrix& a,
                                                 const std::vector<bool>& fixed) {
  if (!factored_ || kind_ != SolverKind::arrow) return factor(a, fixed);
  factored_ = false;
  auto bad = arrow_.refactor_bodies(a);
  factored_ = !bad;
  return bad;
}

core::VecX LinearSolver::solve(const core::VecX& b) const {
  switch (kind_) {
    case SolverKind::sparse_lu:
      return sparse_->solve(b);
    case SolverKind::klu:
      return klu_->solve(b);
    default:
      return arrow_.solve(b);
  }
}

std::vector<bool> empty_rows_and_columns(const ArrowMatrix& a) {
  const int nb = a.body_size();
  std::vector<bool> empty(static_cast<std::size_t>(a.size()), true);
  auto mark = [&](int i) { empty[static_cast<std::size_t>(i)] = false; };
  for (int i = 0; i < nb; ++i) {
    for (int j = 0; j < nb; ++j) {
      if (a.body(i, j) != 0.0) {
        mark(i);
        mark(j);
      }
    }
  }
  for (const ArrowBlock& blk : a.blocks) {
    const BandMatrix& band = blk.band;
    for (int j = 0; j < band.size(); ++j) {
      for (int i = std::max(0, j - band.upper()); i <= std::min(band.size() - 1, j + band.lower());
           ++i) {
        if (band(i, j) != 0.0) {
          mark(blk.offset + i);
          mark(blk.offset + j);
        }
      }
      for (int b = 0; b < nb; ++b) {
        if (blk.lower_coupling(j, b) != 0.0 || blk.upper_coupling(b, j) != 0.0) {
          mark(blk.offset + j);
          mark(b);
        }
      }
    }
  }
  return empty;
}

}  // namespace floatsweep::engine::solve
