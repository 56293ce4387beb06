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

// The blocked solve (BandSolveAids). Each substitution is a chain of dependent updates of
// only 14 to 20 rows: in memory, a column's loads wait for the previous column's stores (a
// vector load over two earlier stores is not forwarded from the store buffer), which loops
// of a fixed, padded width in memory do not avoid. Here the rows a column touches stay in
// registers, 4 to a block, in a window moving by a block every 4 columns. The
// window's other rows get zero coefficients, b - 0 x: unchanged (for a finite x).
// GCC's (and clang's) vector extension: one ymm register in the AVX2 clone, two xmm in the
// baseline.
typedef double Block __attribute__((vector_size(32)));
typedef long long BlockMask __attribute__((vector_size(32)));
typedef double BlockInMemory __attribute__((vector_size(32), aligned(8), may_alias));
constexpr int kMaxBlocks = 8;  // the window: 8 of AVX2's 16 vector registers

// Block k of b, zero outside b[0 .. n). The blocks at the ends go through an array: a vector
// indexed at run time would leave the registers for memory.
[[gnu::always_inline]] inline void load_block(Block& v, const double* b, int k, int n) {
  const int i0 = 4 * k;
  if (i0 >= 0 && i0 + 4 <= n) {
    v = *reinterpret_cast<const BlockInMemory*>(b + i0);
    return;
  }
  double part[4] = {0.0, 0.0, 0.0, 0.0};
  for (int l = 0; l < 4; ++l) {
    if (i0 + l >= 0 && i0 + l < n) part[l] = b[i0 + l];
  }
  v = *reinterpret_cast<const BlockInMemory*>(part);
}
[[gnu::always_inline]] inline void store_block(const Block& v, double* b, int k, int n) {
  const int i0 = 4 * k;
  if (i0 >= 0 && i0 + 4 <= n) {
    *reinterpret_cast<BlockInMemory*>(b + i0) = v;
    return;
  }
  double part[4];
  *reinterpret_cast<BlockInMemory*>(part) = v;
  for (int l = 0; l < 4; ++l) {
    if (i0 + l >= 0 && i0 + l < n) b[i0 + l] = part[l];
  }
}
// Lane r of v in every lane (and no vectors by value: GCC warns of the ABI without AVX).
template <int r>
[[gnu::always_inline]] inline void broadcast(Block& to, const Block& v) {
#if defined(__clang__)
  to = __builtin_shufflevector(v, v, r, r, r, r);
#else
  to = __builtin_shuffle(v, BlockMask{r, r, r, r});
#endif
}
template <int r>
inline constexpr BlockMask kLane = {r == 0 ? -1 : 0, r == 1 ? -1 : 0, r == 2 ? -1 : 0,
                                    r == 3 ? -1 : 0};

// Column 4 k + r of L on the window w (blocks k ..); p: its pivot row less 4 k.
template <int NB, int r>
[[gnu::always_inline]] inline void forward_column(Block (&w)[NB], const double* c, int p) {
  Block bj;
  if (p == r) {
    broadcast<r>(bj, w[0]);
  } else {
    // The interchange in the registers: row p picked out by masks (bits, not arithmetic, so
    // exact), then spread to all lanes.
    Block old;
    broadcast<r>(old, w[0]);
    const BlockMask lanes = {0, 1, 2, 3};
    BlockMask t = {0, 0, 0, 0};
    for (int q = 0; q < NB; ++q) {
      const BlockMask m = lanes + 4 * q == p;
      t |= (BlockMask)w[q] & m;
      w[q] = m ? old : w[q];
    }
#if defined(__clang__)
    t |= __builtin_shufflevector(t, t, 2, 3, 0, 1);
    t |= __builtin_shufflevector(t, t, 1, 0, 3, 2);
#else
    t |= __builtin_shuffle(t, BlockMask{2, 3, 0, 1});
    t |= __builtin_shuffle(t, BlockMask{1, 0, 3, 2});
#endif
    bj = (Block)t;
    w[0] = kLane<r> ? bj : w[0];
  }
  if (bj[0] == 0.0) return;
  for (int q = 0; q < NB; ++q) w[q] -= *reinterpret_cast<const BlockInMemory*>(c + 4 * q) * bj;
}

// L: the interchanges and multipliers of the columns j0 .. n - 2.
template <int NB>
[[gnu::always_inline]] inline void forward_blocked(const BandSolveAids& aids, double* b, int n,
                                                   int j0) {
  constexpr int width = 4 * NB;
  int k = j0 / 4;
  const int k_end = (n + 2) / 4;  // past the block of column n - 2
  if (k >= k_end) return;
  Block w[NB];
  for (int q = 0; q < NB; ++q) load_block(w[q], b, k + q, n);
  for (; k < k_end; ++k) {
    const double* c = aids.lower_rows.data() + static_cast<std::size_t>(4 * k) * width;
    const int* p = aids.pivot_lanes.data() + 4 * k;
    forward_column<NB, 0>(w, c, p[0]);
    forward_column<NB, 1>(w, c + width, p[1]);
    forward_column<NB, 2>(w, c + 2 * width, p[2]);
    forward_column<NB, 3>(w, c + 3 * width, p[3]);
    store_block(w[0], b, k, n);
    for (int q = 0; q + 1 < NB; ++q) w[q] = w[q + 1];
    load_block(w[NB - 1], b, k + NB, n);
  }
  for (int q = 0; q + 1 < NB; ++q) store_block(w[q], b, k + q, n);
}

// Column 4 k + r of U on the window w (blocks k, k - 1, ..); its solved entry goes to lane r
// of x (w[0]'s lane r is not read again). v: its entry b_j as the later columns left it, in
// every lane; on return the next column's. That entry is taken from the window before this
// column's update and updated by itself, the same operation as in the window: the next
// column then waits for one multiply-add instead of the whole update and a shuffle.
template <int NB, int r>
[[gnu::always_inline]] inline void backward_column(Block (&w)[NB], Block& x, Block& v,
                                                   const double* c) {
  const Block xj = v * c[4 * (NB - 1) + r];
  x = kLane<r> ? xj : x;
  Block next = v;
  if constexpr (r > 0) {
    broadcast<r - 1>(next, w[0]);
  } else if constexpr (NB > 1) {
    broadcast<3>(next, w[1]);
  }
  if (xj[0] == 0.0) {
    v = next;
    return;
  }
  if constexpr (r > 0 || NB > 1) v = next - c[4 * (NB - 1) + r - 1] * xj;
  for (int q = 0; q < NB; ++q) {
    w[q] -= *reinterpret_cast<const BlockInMemory*>(c + 4 * (NB - 1 - q)) * xj;
  }
}

// U, all columns from the last.
template <int NB>
[[gnu::always_inline]] inline void backward_blocked(const BandSolveAids& aids, double* b, int n) {
  constexpr int width = 4 * NB;
  int k = (n + 3) / 4 - 1;
  Block w[NB];
  for (int q = 0; q < NB; ++q) load_block(w[q], b, k - q, n);
  Block v;
  broadcast<3>(v, w[0]);
  for (; k >= 0; --k) {
    const double* c = aids.upper_rows.data() + static_cast<std::size_t>(4 * k) * width;
    Block x = {0.0, 0.0, 0.0, 0.0};
    backward_column<NB, 3>(w, x, v, c + 3 * width);
    backward_column<NB, 2>(w, x, v, c + 2 * width);
    backward_column<NB, 1>(w, x, v, c + width);
    backward_column<NB, 0>(w, x, v, c);
    store_block(x, b, k, n);
    for (int q = 0; q + 1 < NB; ++q) w[q] = w[q + 1];
    load_block(w[NB - 1], b, k - NB, n);
    if constexpr (NB == 1) broadcast<3>(v, w[0]);  // (U diagonal: no update to look ahead)
  }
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
  const int n = lu.size(), kl = lu.lower(), kv = kl + lu.upper(), ld = lu.leading();
  aids.inverse_diagonal.resize(static_cast<std::size_t>(n));
  int reach = 0;  // an interchange of rows j and p moves U's row j out to column p + ku
  for (int j = 0; j < n; ++j) {
    aids.inverse_diagonal[static_cast<std::size_t>(j)] =
        1.0 / lu.data()[static_cast<std::size_t>(j) * ld + kv];
    reach = std::max(reach, pivots[static_cast<std::size_t>(j)] - j);
  }
  aids.upper = std::min(kv, lu.upper() + reach);

  // Column j = 4 k + r reaches rows down to j + kl (block k + (r + kl) / 4) and up to
  // j - upper (block k - (upper - r + 3) / 4).
  const int lower_blocks = (kl + 3) / 4 + 1, upper_blocks = (aids.upper + 3) / 4 + 1;
  aids.lower_blocks = kl > 0 && lower_blocks <= kMaxBlocks ? lower_blocks : 0;
  aids.upper_blocks = upper_blocks <= kMaxBlocks ? upper_blocks : 0;
  const int columns = 4 * ((n + 3) / 4);
  const int lw = 4 * aids.lower_blocks, uw = 4 * aids.upper_blocks;
  // resize() keeps the capacity: no allocation when the shape repeats. Every row is written
  // whole below (zeros, then the column's contiguous piece of the band).
  aids.lower_rows.resize(static_cast<std::size_t>(columns) * lw);
  aids.upper_rows.resize(static_cast<std::size_t>(columns) * uw);
  aids.pivot_lanes.resize(static_cast<std::size_t>(columns));
  for (int j = 0; j < columns; ++j) {
    const int base = 4 * (j / 4);
    double* lrow = aids.lower_rows.data() + static_cast<std::size_t>(j) * lw;
    double* urow = aids.upper_rows.data() + static_cast<std::size_t>(j) * uw;
    std::fill(lrow, lrow + lw, 0.0);
    std::fill(urow, urow + uw, 0.0);
    if (j >= n) {
      aids.pivot_lanes[static_cast<std::size_t>(j)] = j - base;
      continue;
    }
    aids.pivot_lanes[static_cast<std::size_t>(j)] = pivots[static_cast<std::size_t>(j)] - base;
    const double* col = lu.data() + static_cast<std::size_t>(j) * ld + kv - j;
    if (lw > 0) {
      // rows j + 1 .. i1 at i - base
      const int i1 = std::min(n - 1, j + kl);
      std::copy(col + j + 1, col + i1 + 1, lrow + (j + 1 - base));
    }
    if (uw > 0) {
      // rows i0 .. j at i - base + uw - 4
      const int i0 = std::max(0, j - aids.upper), at = uw - 4 - base;
      std::copy(col + i0, col + j, urow + (i0 + at));
      urow[j + at] = aids.inverse_diagonal[static_cast<std::size_t>(j)];
    }
  }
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
  const int j0 = std::max(0, first - kl);
  switch (aids ? aids->lower_blocks : 0) {
    // One loop for each window: its registers are named at compile time.
    case 2:
      forward_blocked<2>(*aids, b, n, j0);
      break;
    case 3:
      forward_blocked<3>(*aids, b, n, j0);
      break;
    case 4:
      forward_blocked<4>(*aids, b, n, j0);
      break;
    case 5:
      forward_blocked<5>(*aids, b, n, j0);
      break;
    case 6:
      forward_blocked<6>(*aids, b, n, j0);
      break;
    case 7:
      forward_blocked<7>(*aids, b, n, j0);
      break;
    case 8:
      forward_blocked<8>(*aids, b, n, j0);
      break;
    default:
      for (int j = j0; j < n - 1; ++j) {
        const int p = pivots[static_cast<std::size_t>(j)];
        if (p != j) std::swap(b[j], b[p]);
        const double bj = b[j];
        if (bj == 0.0) continue;
        const int i1 = std::min(n - 1, j + kl);
        subtract_scaled(b + j + 1, column(j) + j + 1, bj, i1 - j);
      }
  }
  // U (kl + ku super-diagonals), column by column from the bottom.
  switch (aids ? aids->upper_blocks : 0) {
    case 1:
      backward_blocked<1>(*aids, b, n);
      break;
    case 2:
      backward_blocked<2>(*aids, b, n);
      break;
    case 3:
      backward_blocked<3>(*aids, b, n);
      break;
    case 4:
      backward_blocked<4>(*aids, b, n);
      break;
    case 5:
      backward_blocked<5>(*aids, b, n);
      break;
    case 6:
      backward_blocked<6>(*aids, b, n);
      break;
    case 7:
      backward_blocked<7>(*aids, b, n);
      break;
    case 8:
      backward_blocked<8>(*aids, b, n);
      break;
    default:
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
}

void banded_lu_solve_many(const BandMatrix& lu, const std::vector<int>& pivots, double* b, int nrhs,
                          int ldb) {
  for (int r = 0; r < nrhs; ++r) {
    banded_lu_solve(lu, pivots, b + static_cast<std::size_t>(r) * ldb);
  }
}

}  // namespace floatsweep::engine::solve
