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
/// as zero (the dense solver's reciprocal-condition threshold).
inline constexpr double kBandPivotTolerance = 1e-13;

/// Factorises `a` in place. pivots[j] is the row interchanged with row j at step j.
/// `work` is scratch of a.size() doubles (kept by the caller to avoid reallocation).
/// Returns the column of the first pivot that fails the tolerance, or nothing.
std::optional<int> banded_lu_factor(BandMatrix& a, std::vector<int>& pivots,
                                    std::vector<double>& work,
                                    double tolerance = kBandPivotTolerance);
/// As above with its own scratch.
std::optional<int> banded_lu_factor(BandMatrix& a, std::vector<int>& pivots);

/// Solves A x = b in place with the factors of banded_lu_factor. b[0 .. first) must be zero:
/// the forward substitution skips them (a line's coupling to a body sits at its ends).
void banded_lu_solve(const BandMatrix& lu, const std::vector<int>& pivots, double* b,
                     int first = 0);
/// The same for nrhs right-hand sides, column r at b + r * ldb.
void banded_lu_solve_many(const BandMatrix& lu, const std::vector<int>& pivots, double* b, int nrhs,
                          int ldb);

}  // namespace floatsweep::engine::solve
