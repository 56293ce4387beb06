#pragma once
// LU factorisation with partial pivoting of a band matrix, in place in the BandMatrix
// storage (the layout and the algorithm of LAPACK's dgbtf2/dgbtrs, written here so the
// engine needs no LAPACK). P A = L U: row interchanges stay within kl rows below the
// diagonal, so U has kl + ku super-diagonals (the fill rows) and L's multipliers take the
// kl sub-diagonals.

#include <optional>
#include <vector>

#include "engine/solve/band_matrix.hpp"

namespace floatsweep::engine::solve {

/// A pivot at most this times the largest magnitude of its column's original band counts
/// as zero (about a thousand times double-precision epsilon).
inline constexpr double kBandPivotTolerance = 1e-13;

/// Factorises `a` in place. pivots[j] is the row interchanged with row j at step j.
/// `work` is scratch of a.size() doubles (kept by the caller to avoid reallocation).
/// Returns the column of the first pivot that fails the tolerance, or nothing.
std::optional<int> banded_lu_factor(BandMatrix& a, std::vector<int>& pivots,
                                    std::vector<double>& work,
                                    double tolerance = kBandPivotTolerance);
/// As above with its own scratch.
std::optional<int> banded_lu_factor(BandMatrix& a, std::vector<int>& pivots);

/// What speeds up repeated solves with one factorisation (band_solve_aids()).
struct BandSolveAids {
  std::vector<double> inverse_diagonal;  ///< 1 / U_jj: a multiplication instead of a division
  int upper = 0;  ///< super-diagonals U actually uses: ku + the farthest row interchange

  /// Copies of the factors for a solve that keeps the rows of b it works on in registers,
  /// as blocks of 4 rows (block k: rows 4k .. 4k + 3). Column j of L touches the
  /// lower_blocks blocks from j / 4 up, column j of U the upper_blocks blocks from j / 4
  /// down. A count of 0: too wide for the registers (or no L), that pass takes the plain
  /// loops. Both copies hold a row of 4 * blocks doubles for each of the 4 ceil(n / 4)
  /// columns (zero beyond n): the column's entries in the rows of those blocks, in order.
  int lower_blocks = 0, upper_blocks = 0;
  /// Row j: L(i, j) at i - 4 (j / 4), zero outside L.
  std::vector<double> lower_rows;
  /// Row j: U(i, j) above the diagonal at i - 4 (j / 4 - upper_blocks + 1), zero outside U;
  /// the diagonal's place holds 1 / U_jj.
  std::vector<double> upper_rows;
  /// pivots[j] - 4 (j / 4): the interchange of column j within its blocks (none beyond n).
  std::vector<int> pivot_lanes;
};
/// Computes the aids of a factorisation (after banded_lu_factor succeeded).
void band_solve_aids(const BandMatrix& lu, const std::vector<int>& pivots, BandSolveAids& aids);

/// Solves A x = b in place with the factors of banded_lu_factor. b[0 .. first) must be zero:
/// the forward substitution skips them (a line's coupling to a body sits at its ends).
/// With `aids` (of this factorisation) the back substitution skips the fill rows that no
/// interchange used and multiplies by the inverse diagonal, and both substitutions keep the
/// rows they work on in registers: the same x to round-off.
void banded_lu_solve(const BandMatrix& lu, const std::vector<int>& pivots, double* b, int first = 0,
                     const BandSolveAids* aids = nullptr);
/// The same for nrhs right-hand sides, column r at b + r * ldb.
void banded_lu_solve_many(const BandMatrix& lu, const std::vector<int>& pivots, double* b, int nrhs,
                          int ldb);

}  // namespace floatsweep::engine::solve
