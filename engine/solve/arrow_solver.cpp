#include "engine/solve/arrow_solver.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "engine/core/parallel.hpp"
#include "engine/solve/banded_lu.hpp"

namespace floatsweep::engine::solve {
namespace {
// Reciprocal condition number of the equilibrated S below which it is taken as singular
// (a few hundred times double-precision epsilon).
constexpr double kMinRcond = 1e-13;
// Multiply-adds of the block solves below which solve() stays serial: forking threads costs
// more than a few microseconds of work (factor() always forks when asked, its work is ~10x).
constexpr double kParallelSolveWork = 2e5;
}  // namespace

void ArrowSolver::reshape(const ArrowMatrix& a) {
  nb_ = a.body_size();
  n_ = a.size();
  scale_.resize(n_);
  const std::size_t nblocks = a.blocks.size();
  factors_.resize(nblocks);
  shape_.resize(nblocks);
  // Eigen's and std::vector's resize keep the storage when the size is unchanged.
  for (std::size_t k = 0; k < nblocks; ++k) {
    const BandMatrix& band = a.blocks[k].band;
    const int n = band.size();
    BlockFactor& f = factors_[k];
    if (f.lu.size() != n || f.lu.lower() != band.lower() || f.lu.upper() != band.upper()) {
      f.lu = BandMatrix(n, band.lower(), band.upper());
    }
    f.pivots.resize(static_cast<std::size_t>(n));
    f.work.resize(static_cast<std::size_t>(n));
    f.inv_lower.resize(n, nb_);
    f.unit_solves.resize(n, nb_);   // used only for fewer than nb_ rows
    f.schur_part.resize(nb_, nb_);  // the first touched.size() columns in use
    f.rows.reserve(static_cast<std::size_t>(n));
    f.unit_rows.reserve(static_cast<std::size_t>(n));
    f.touched.reserve(static_cast<std::size_t>(nb_));
    f.upper_cols.reserve(static_cast<std::size_t>(n));
    shape_[k].upper_coupling.resize(nb_, n);
  }
  s_.resize(nb_, nb_);
}

void ArrowSolver::factor_block(const ArrowBlock& src, std::size_t k) {
  BlockFactor& f = factors_[k];
  ArrowBlock& dst = shape_[k];
  const int n = src.band.size();
  const int kl = src.band.lower();
  const int ku = src.band.upper();
  const int kv = kl + ku;
  const int ld = src.band.leading();
  const int off = src.offset;
  dst.offset = off;
  const double* s = scale_.data() + off;
  const auto fixed = [&](int i) { return static_cast<bool>(fixed_[static_cast<std::size_t>(i)]); };

  // Scaled copy with the fixed rows and columns replaced by the identity. The storage outside
  // the matrix is never read; the fill rows are cleared by the factorisation.
  for (int j = 0; j < n; ++j) {
    const double* ac = src.band.data() + static_cast<std::size_t>(j) * ld + kv - j;
    double* lc = f.lu.data() + static_cast<std::size_t>(j) * ld + kv - j;
    const int i0 = std::max(0, j - ku), i1 = std::min(n - 1, j + kl);
    if (fixed(off + j)) {
      for (int i = i0; i <= i1; ++i) lc[i] = 0.0;
      lc[j] = 1.0;
      continue;
    }
    const double sj = s[j];
    for (int i = i0; i <= i1; ++i) lc[i] = fixed(off + i) ? 0.0 : ac[i] * s[i] * sj;
  }
  f.failure = -1;
  f.unit_rows.clear();  // a new LU: the unit solves are to be done again
  if (const auto col = banded_lu_factor(f.lu, f.pivots, f.work)) {
    f.failure = off + *col;
    return;
  }
  band_solve_aids(f.lu, f.pivots, f.aids);
  couple_block(src, k);
}

void ArrowSolver::couple_block(const ArrowBlock& src, std::size_t k) {
  BlockFactor& f = factors_[k];
  ArrowBlock& dst = shape_[k];
  const int n = src.band.size();
  const int off = src.offset;
  const double* s = scale_.data() + off;
  const auto fixed = [&](int i) { return static_cast<bool>(fixed_[static_cast<std::size_t>(i)]); };

  // A_k^-1 L_k, only for the body columns the line touches. First the scaled L_k and the
  // rows where it is non-zero (the line's coordinates at its connections, among the block's
  // coupled rows).
  f.touched.clear();
  f.rows.clear();
  double* row_used = f.work.data();  // free once the LU is done
  std::fill(row_used, row_used + n, 0.0);
  for (int c = 0; c < nb_; ++c) {
    double* xc = f.inv_lower.col(c).data();
    std::fill(xc, xc + n, 0.0);
    if (fixed(c)) continue;
    const double* lc = src.lower_coupling.col(c).data();
    const double sc = scale_(c);
    bool any = false;
    for (const int i : src.coupled) {
      const double v = fixed(off + i) ? 0.0 : lc[i] * s[i] * sc;
      xc[i] = v;
      if (v != 0.0) {
        any = true;
        row_used[i] = 1.0;
      }
    }
    if (any) f.touched.push_back(c);
  }
  for (const int i : src.coupled) {
    if (row_used[i] != 0.0) f.rows.push_back(i);
  }
  if (f.rows.size() < f.touched.size()) {
    // Fewer coupled rows than columns (a fairlead: three positions, six body DOFs): solve for
    // the unit vectors of those rows, Z = A_k^-1 E, and combine, A_k^-1 L_k = Z (E^T L_k).
    // Z depends on the LU and the rows only: kept through refactor_bodies.
    const int nr = static_cast<int>(f.rows.size());
    if (f.unit_rows != f.rows) {
      for (int q = 0; q < nr; ++q) {
        double* z = f.unit_solves.col(q).data();
        const int r = f.rows[static_cast<std::size_t>(q)];
        std::fill(z, z + n, 0.0);
        z[r] = 1.0;
        banded_lu_solve(f.lu, f.pivots, z, r, &f.aids);
      }
      f.unit_rows = f.rows;
    }
    for (const int c : f.touched) {
      double* xc = f.inv_lower.col(c).data();
      for (int q = 0; q < nr; ++q) row_used[q] = xc[f.rows[static_cast<std::size_t>(q)]];
      std::fill(xc, xc + n, 0.0);
      for (int q = 0; q < nr; ++q) {
        const double l = row_used[q];
        if (l == 0.0) continue;
        const double* z = f.unit_solves.col(q).data();
        for (int i = 0; i < n; ++i) xc[i] += z[i] * l;
      }
    }
  } else {
    for (const int c : f.touched) {
      double* xc = f.inv_lower.col(c).data();
      int first = 0;
      while (xc[first] == 0.0) ++first;
      banded_lu_solve(f.lu, f.pivots, xc, first, &f.aids);
    }
  }

  // Scaled U_k and its non-zero columns (read only there).
  f.upper_cols.clear();
  for (const int i : src.coupled) {
    double* uc = dst.upper_coupling.col(i).data();
    if (fixed(off + i)) {
      std::fill(uc, uc + nb_, 0.0);
      continue;
    }
    const double* sc = src.upper_coupling.col(i).data();
    bool any = false;
    for (int r = 0; r < nb_; ++r) {
      const double v = fixed(r) ? 0.0 : sc[r] * scale_(r) * s[i];
      uc[r] = v;
      any = any || v != 0.0;
    }
    if (any) f.upper_cols.push_back(i);
  }

  // The line's term of S: U_k (A_k^-1 L_k) in the columns it touches.
  for (std::size_t q = 0; q < f.touched.size(); ++q) {
    auto part = f.schur_part.col(static_cast<Eigen::Index>(q));
    part.setZero();
    const int c = f.touched[q];
    for (const int i : f.upper_cols) {
      const double xic = f.inv_lower(i, c);
      if (xic != 0.0) part += dst.upper_coupling.col(i) * xic;
    }
  }
}

namespace {
// Equilibration by the diagonal; a zero diagonal (a constraint's multiplier, or a coordinate
// only pivoting can reach) keeps its units and is left to the pivot test.
bool set_scale(core::VecX& scale, const std::vector<char>& fixed, int i, double diagonal) {
  const double d = fixed[static_cast<std::size_t>(i)] ? 1.0 : std::abs(diagonal);
  scale(i) = d > 0.0 ? 1.0 / std::sqrt(d) : 1.0;
  return std::isfinite(d);
}
}  // namespace

bool ArrowSolver::scale_block(const ArrowBlock& blk, int* bad) {
  for (int j = 0; j < blk.band.size(); ++j) {
    if (!set_scale(scale_, fixed_, blk.offset + j, blk.band(j, j))) {
      *bad = blk.offset + j;
      return false;
    }
  }
  return true;
}

std::optional<int> ArrowSolver::factor(const ArrowMatrix& a, const std::vector<bool>& fixed,
                                       int threads) {
  reshape(a);
  threads_ = std::max(1, threads);
  fixed_.assign(fixed.begin(), fixed.end());
  fixed_.resize(static_cast<std::size_t>(n_), 0);
  for (int i = 0; i < nb_; ++i) {
    if (!set_scale(scale_, fixed_, i, a.body(i, i))) return i;
  }
  int bad = 0;
  for (const ArrowBlock& blk : a.blocks) {
    if (!scale_block(blk, &bad)) return bad;
  }
  if (auto failed = factor_blocks(a, nullptr)) return failed;
  if (nb_ == 0) return std::nullopt;
  scale_body(a);
  return factor_schur();
}

void ArrowSolver::scale_body(const ArrowMatrix& a) {
  body_.resize(nb_, nb_);
  for (int c = 0; c < nb_; ++c) {
    const bool fc = fixed_[static_cast<std::size_t>(c)];
    for (int r = 0; r < nb_; ++r) {
      body_(r, c) = (fc || fixed_[static_cast<std::size_t>(r)])
                        ? (r == c ? 1.0 : 0.0)
                        : a.body(r, c) * scale_(r) * scale_(c);
    }
  }
}

std::optional<int> ArrowSolver::refactor_bodies(const ArrowMatrix& a) {
  assert(a.size() == n_ && a.body_size() == nb_ && a.blocks.size() == factors_.size());
  if (nb_ == 0) return std::nullopt;
  scale_body(a);
  // each line's couplings with its kept LU; its Schur term with them (as factor_blocks). The
  // work is that of a few block solves: forked only where solve() would fork.
  const int count = static_cast<int>(factors_.size());
  const bool parallel = threads_ > 1 && count > 1 && solve_work_ > kParallelSolveWork;
  core::parallel_for(count, threads_, parallel, [&](int k) {
    couple_block(a.blocks[static_cast<std::size_t>(k)], static_cast<std::size_t>(k));
  });
  return factor_schur();
}

std::optional<int> ArrowSolver::refactor_blocks(const ArrowMatrix& a,
                                                const std::vector<char>& which) {
  assert(a.size() == n_ && a.body_size() == nb_ && a.blocks.size() == factors_.size() &&
         which.size() == factors_.size());
  int bad = 0;
  for (std::size_t k = 0; k < which.size(); ++k) {
    if (which[k] && !scale_block(a.blocks[k], &bad)) return bad;
  }
  if (auto failed = factor_blocks(a, &which)) return failed;
  if (nb_ == 0) return std::nullopt;
  return factor_schur();
}

std::optional<int> ArrowSolver::factor_blocks(const ArrowMatrix& a,
                                              const std::vector<char>* which) {
  // The lines are independent; each writes only its own factors, so the result does not
  // depend on the number of threads.
  todo_.clear();
  for (std::size_t k = 0; k < a.blocks.size(); ++k) {
    if (!which || (*which)[k]) todo_.push_back(static_cast<int>(k));
  }
  const std::vector<int>& todo = todo_;
  const int count = static_cast<int>(todo.size());
  core::parallel_for(count, threads_, true, [&](int q) {
    const auto k = static_cast<std::size_t>(todo[static_cast<std::size_t>(q)]);
    factor_block(a.blocks[k], k);
  });
  solve_work_ = 0.0;
  for (const int k : todo) {
    if (factors_[static_cast<std::size_t>(k)].failure >= 0)
      return factors_[static_cast<std::size_t>(k)].failure;
  }
  for (const BlockFactor& f : factors_) {
    solve_work_ += static_cast<double>(f.lu.size()) *
                   (2.0 * f.lu.lower() + f.lu.upper() + static_cast<double>(f.touched.size()));
  }
  return std::nullopt;
}

std::optional<int> ArrowSolver::factor_schur() {
  // S = B - sum_k U_k (A_k^-1 L_k), the lines' terms (factor_block) summed in block order.
  s_ = body_;
  for (const BlockFactor& f : factors_) {
    for (std::size_t q = 0; q < f.touched.size(); ++q) {
      s_.col(f.touched[q]) -= f.schur_part.col(static_cast<Eigen::Index>(q));
    }
  }
  schur_.compute(s_);
  // Eigen's estimate breaks down on an exactly zero pivot (it then reports a healthy rcond):
  // check the pivots of U too.
  const auto pivots = schur_.matrixLU().diagonal().cwiseAbs();
  if (!(pivots.minCoeff() > kMinRcond * pivots.maxCoeff()) || !(schur_.rcond() > kMinRcond)) {
    // Name the body coordinate that carries the (near) null space: the largest component of
    // the right singular vector of the smallest singular value (only on failure: cost moot).
    const Eigen::JacobiSVD<core::MatX> svd(s_, Eigen::ComputeFullV);
    Eigen::Index worst = 0;
    svd.matrixV().col(nb_ - 1).cwiseAbs().maxCoeff(&worst);
    return static_cast<int>(worst);
  }
  return std::nullopt;
}

core::VecX ArrowSolver::solve(const core::VecX& b) const {
  assert(b.size() == n_);
  core::VecX x(n_);
  for (int i = 0; i < n_; ++i) x(i) = fixed_[static_cast<std::size_t>(i)] ? 0.0 : scale_(i) * b(i);

  // y_k = A_k^-1 r_k
  const int nblocks = static_cast<int>(factors_.size());
  const bool parallel = threads_ > 1 && nblocks > 1 && solve_work_ > kParallelSolveWork;
  core::parallel_for(nblocks, threads_, parallel, [&](int k) {
    const BlockFactor& f = factors_[static_cast<std::size_t>(k)];
    banded_lu_solve(f.lu, f.pivots, x.data() + shape_[static_cast<std::size_t>(k)].offset, 0,
                    &f.aids);
  });

  if (nb_ > 0) {
    // x_b = S^-1 (r_b - sum_k U_k y_k), in place.
    auto xb = x.head(nb_);
    for (std::size_t k = 0; k < factors_.size(); ++k) {
      const core::MatX& u = shape_[k].upper_coupling;
      const int off = shape_[k].offset;
      for (const int i : factors_[k].upper_cols) {
        const double yi = x(off + i);
        if (yi != 0.0) xb -= u.col(i) * yi;
      }
    }
    // Row interchanges of S, through a stack buffer for the usual few bodies.
    std::array<double, 64> small;
    core::VecX large;
    if (nb_ > static_cast<int>(small.size())) large.resize(nb_);
    double* tmp = nb_ > static_cast<int>(small.size()) ? large.data() : small.data();
    const auto& perm = schur_.permutationP().indices();
    for (int i = 0; i < nb_; ++i) tmp[perm(i)] = xb(i);
    for (int i = 0; i < nb_; ++i) xb(i) = tmp[i];
    schur_.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(xb);
    schur_.matrixLU().triangularView<Eigen::Upper>().solveInPlace(xb);

    // x_k = y_k - (A_k^-1 L_k) x_b
    core::parallel_for(nblocks, threads_, parallel, [&](int k) {
      const BlockFactor& f = factors_[static_cast<std::size_t>(k)];
      const int n = f.lu.size();
      auto xk = x.segment(shape_[static_cast<std::size_t>(k)].offset, n);
      for (const int c : f.touched) {
        const double xc = x(c);
        if (xc != 0.0) xk -= f.inv_lower.col(c) * xc;
      }
    });
  }

  for (int i = 0; i < n_; ++i) x(i) = fixed_[static_cast<std::size_t>(i)] ? 0.0 : scale_(i) * x(i);
  return x;
}

}  // namespace floatsweep::engine::solve
