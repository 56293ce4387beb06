#include "engine/solve/banded_lu.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "engine/core/clones.hpp"

namespace floatsweep::engine::solve {

namespace {
// y[0 .. n) -= a * x[0 .. n): the inner loop of the elimination and of both substitutions, on
// storage that does not overlap (two columns of the band, a column and a piece of the right-hand
// side)
inline void subtract_scaled(double* __restrict y, const double* __restrict x, double a, int n) {
  for (int i = 0; i < n; ++i) y[i] -= x[i] * a;
}
}  // namespace

// Compiled for AVX2 and the baseline, chosen when the program loads (rod_residual.cpp).
FLOATSWEEP_VECTOR_CLONES std::optional<int> banded_lu_factor(BandMatrix& a,
                                                             std::vector<int>& pivots,
                                                             std::vector<double>& work,
                                                             double tolerance) {
  const int n = a.size();
  const int kl = a.lower();
  const int ku = a.upper();
  const int kv = kl + ku;
  const int ld = a.leading();
  double* ab = a.data();
  pivots.resize(static_cast<std::size_t>(n));
  work.resize(static_cast<std::size_t>(n));
  // Element (i, j) of the matrix: column j's storage shifted so that row i indexes it.
  auto column = [&](int j) { return ab + static_cast<std::size_t>(j) * ld + kv - j; };

  // Scale of each column before elimination changes it: the pivot test is relative to it,
  // so a column of small units is not called singular.
  for (int j = 0; j < n; ++j) {
    const double* col = column(j);
    double m = 0.0;
    const int i0 = std::max(0, j - ku), i1 = std::min(n - 1, j + kl);
    for (int i = i0; i <= i1; ++i) m = std::max(m, std::abs(col[i]));
    work[static_cast<std::size_t>(j)] = m;
    // The fill rows may hold an earlier factorisation's U.
    std::fill(ab + static_cast<std::size_t>(j) * ld, ab + static_cast<std::size_t>(j) * ld + kl,
              0.0);
  }

  int ju = 0;  // last column touched by the interchanges so far
  for (int j = 0; j < n; ++j) {
    double* cj = column(j);
    const int km = std::min(kl, n - 1 - j);
    int p = j;
    double big = std::abs(cj[j]);
    for (int i = j + 1; i <= j + km; ++i) {
      const double v = std::abs(cj[i]);
      if (v > big) {
        big = v;
        p = i;
      }
    }
    pivots[static_cast<std::size_t>(j)] = p;
    // Written so that NaN and infinities fail too.
    if (!(big > tolerance * work[static_cast<std::size_t>(j)]) || !std::isfinite(big)) return j;
    ju = std::max(ju, std::min(p + ku, n - 1));
    if (p != j) {
      for (int c = j; c <= ju; ++c) {
        double* cc = column(c);
        std::swap(cc[j], cc[p]);
      }
    }
    if (km > 0) {
      const double r = 1.0 / cj[j];
      for (int i = j + 1; i <= j + km; ++i) cj[i] *= r;
      for (int c = j + 1; c <= ju; ++c) {
        double* cc = column(c);
        const double u = cc[j];
        if (u == 0.0) continue;
        subtract_scaled(cc + j + 1, cj + j + 1, u, km);
      }
    }
  }
  return std::nullopt;
}

std::optional<int> banded_lu_factor(BandMatrix& a, std::vector<int>& pivots) {
  std::vector<double> work;
  return banded_lu_factor(a, pivots, work);
}

void band_solve_aids(const BandMatrix& lu, const std::vector<int>& pivots, BandSolveAids& aids) {
  const int n = lu.size(), kv = lu.lower() + lu.upper(), ld = lu.leading();
  aids.inverse_diagonal.resize(static_cast<std::size_t>(n));
  int reach = 0;  // an interchange of rows j and p moves U's row j out to column p + ku
  for (int j = 0; j < n; ++j) {
    aids.inverse_diagonal[static_cast<std::size_t>(j)] =
        1.0 / lu.data()[static_cast<std::size_t>(j) * ld + kv];
    reach = std::max(reach, pivots[static_cast<std::size_t>(j)] - j);
  }
  aids.upper = std::min(kv, lu.upper() + reach);
}

// AVX2 and baseline clones, as banded_lu_factor.
FLOATSWEEP_VECTOR_CLONES void banded_lu_solve(const BandMatrix& lu, const std::vector<int>& pivots,
                                              double* b, int first, const BandSolveAids* aids) {
  const int n = lu.size();
  const int kl = lu.lower();
  const int kv_storage = kl + lu.upper();
  const int ld = lu.leading();
  const double* ab = lu.data();
  assert(static_cast<int>(pivots.size()) == n);
  auto column = [&](int j) { return ab + static_cast<std::size_t>(j) * ld + kv_storage - j; };
  const int kv = aids ? aids->upper : kv_storage;

  // L: interchanges and multipliers in order. A zero b[j] whose swap partner is zero too
  // changes nothing, which holds for every j + kl < first.
  for (int j = std::max(0, first - kl); j < n - 1; ++j) {
    const int p = pivots[static_cast<std::size_t>(j)];
    if (p != j) std::swap(b[j], b[p]);
    const double bj = b[j];
    if (bj == 0.0) continue;
    const int i1 = std::min(n - 1, j + kl);
    subtract_scaled(b + j + 1, column(j) + j + 1, bj, i1 - j);
  }
  // U (kl + ku super-diagonals), column by column from the bottom.
  for (int j = n - 1; j >= 0; --j) {
    const double* cj = column(j);
    const double bj =
        aids ? b[j] * aids->inverse_diagonal[static_cast<std::size_t>(j)] : b[j] / cj[j];
    b[j] = bj;
    if (bj == 0.0) continue;
    const int i0 = std::max(0, j - kv);
    subtract_scaled(b + i0, cj + i0, bj, j - i0);
  }
}

void banded_lu_solve_many(const BandMatrix& lu, const std::vector<int>& pivots, double* b, int nrhs,
                          int ldb) {
  for (int r = 0; r < nrhs; ++r) {
    banded_lu_solve(lu, pivots, b + static_cast<std::size_t>(r) * ldb);
  }
}

}  // namespace floatsweep::engine::solve
