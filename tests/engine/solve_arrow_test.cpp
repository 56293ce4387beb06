// The banded LU, the arrow matrix and its Schur-complement solver, checked against Eigen's
// dense partial-pivoting LU and SuiteSparse's UMFPACK on random matrices (with pivoting,
// saddle points, fixed coordinates and singular cases).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "engine/solve/arrow_matrix.hpp"
#include "engine/solve/arrow_solver.hpp"
#include "engine/solve/band_matrix.hpp"
#include "engine/solve/banded_lu.hpp"
#include "engine/solve/klu_solver.hpp"
#include "engine/solve/umfpack_solver.hpp"

namespace {

using floatsweep::core::MatX;
using floatsweep::core::VecX;
using floatsweep::engine::solve::ArrowBlockShape;
using floatsweep::engine::solve::ArrowMatrix;
using floatsweep::engine::solve::ArrowSolver;
using floatsweep::engine::solve::band_solve_aids;
using floatsweep::engine::solve::banded_lu_factor;
using floatsweep::engine::solve::banded_lu_solve;
using floatsweep::engine::solve::banded_lu_solve_many;
using floatsweep::engine::solve::BandMatrix;
using floatsweep::engine::solve::BandSolveAids;
using floatsweep::engine::solve::KluSolver;
using floatsweep::engine::solve::to_sparse;
using floatsweep::engine::solve::UmfpackSolver;

double uniform(std::mt19937& rng, double lo = -1.0, double hi = 1.0) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

VecX random_vector(int n, std::mt19937& rng) {
  VecX v(n);
  for (int i = 0; i < n; ++i) v(i) = uniform(rng);
  return v;
}

// Random non-symmetric band entries; no diagonal dominance, so pivoting happens.
BandMatrix random_band(int n, int kl, int ku, std::mt19937& rng) {
  BandMatrix a(n, kl, ku);
  for (int j = 0; j < n; ++j) {
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i) a(i, j) = uniform(rng);
  }
  return a;
}

int interchanges(const std::vector<int>& pivots) {
  int count = 0;
  for (std::size_t j = 0; j < pivots.size(); ++j) count += pivots[j] != static_cast<int>(j);
  return count;
}

double relative_residual(const MatX& a, const VecX& x, const VecX& b) {
  return (a * x - b).norm() / b.norm();
}

// Factors and solves with the banded LU and with Eigen's dense LU; returns the number of row
// interchanges the banded LU made.
int check_band_against_dense(const BandMatrix& a, std::mt19937& rng) {
  const MatX dense = a.to_dense();
  const VecX b = random_vector(a.size(), rng);
  BandMatrix lu = a;
  std::vector<int> pivots;
  const auto failed = banded_lu_factor(lu, pivots);
  EXPECT_FALSE(failed.has_value()) << "n " << a.size() << " kl " << a.lower() << " ku " << a.upper()
                                   << " column " << failed.value_or(-1);
  VecX x = b;
  banded_lu_solve(lu, pivots, x.data());
  const Eigen::PartialPivLU<MatX> ref(dense);
  const VecX x_ref = ref.solve(b);
  EXPECT_LT(relative_residual(dense, x, b), 1e-12) << "n " << a.size();
  EXPECT_LT(relative_residual(dense, x_ref, b), 1e-12) << "n " << a.size();
  // Forward error bounded by the condition number.
  EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-13 / ref.rcond()) << "n " << a.size();
  return interchanges(pivots);
}

TEST(SolveArrowBand, StorageAndProductsMatchDense) {
  std::mt19937 rng(11);
  const BandMatrix a = random_band(23, 3, 5, rng);
  const MatX dense = a.to_dense();
  for (int j = 0; j < a.size(); ++j) {
    for (int i = 0; i < a.size(); ++i) {
      if (a.in_band(i, j)) {
        EXPECT_EQ(a(i, j), dense(i, j));
        EXPECT_EQ(a.data()[(a.lower() + a.upper() + i - j) + j * a.leading()], a(i, j));
        EXPECT_NE(a(i, j), 0.0);
      } else {
        EXPECT_EQ(dense(i, j), 0.0);
      }
    }
  }
  const VecX x = random_vector(a.size(), rng);
  VecX y = VecX::Ones(a.size());
  a.multiply_add(x.data(), y.data());
  EXPECT_LT((y - (dense * x + VecX::Ones(a.size()))).norm(), 1e-14 * y.norm());

  BandMatrix c = random_band(23, 3, 5, rng);
  const MatX c_dense = c.to_dense();
  c.add_scaled(-2.5, a);
  EXPECT_LT((c.to_dense() - (c_dense - 2.5 * dense)).norm(), 1e-14);
  // the Newton matrix's one-pass combination of three bands, over whatever c held before
  const BandMatrix b = random_band(23, 3, 5, rng), d = random_band(23, 3, 5, rng);
  c.set_combination(0.5, a, -3.0, b, 2.0, d);
  EXPECT_LT((c.to_dense() - (0.5 * dense - 3.0 * b.to_dense() + 2.0 * d.to_dense())).norm(), 1e-13);
  c.set_zero();
  EXPECT_EQ(c.to_dense().norm(), 0.0);
}

TEST(SolveArrowBand, MatchesDenseLuOnRandomBands) {
  std::mt19937 rng(1);
  struct Shape {
    int n, kl, ku;
  };
  const Shape shapes[] = {{1, 0, 0},  {2, 1, 1},   {5, 2, 1},    {30, 0, 3},    {30, 4, 0},
                          {50, 3, 7}, {80, 20, 5}, {10, 14, 14}, {167, 14, 14}, {167, 14, 14}};
  int swaps = 0;
  for (const Shape& s : shapes) {
    BandMatrix a = random_band(s.n, s.kl, s.ku, rng);
    // A random triangular matrix is ill-conditioned exponentially in n.
    if (s.kl == 0 || s.ku == 0) {
      for (int j = 0; j < s.n; ++j) a(j, j) += a(j, j) > 0.0 ? 2.0 : -2.0;
    }
    swaps += check_band_against_dense(a, rng);
  }
  // The matrices are not diagonally dominant: partial pivoting must have been exercised.
  EXPECT_GT(swaps, 50);
}

TEST(SolveArrowBand, PivotsThroughZeroDiagonal) {
  std::mt19937 rng(2);
  BandMatrix a = random_band(40, 2, 3, rng);
  for (int j = 0; j < a.size(); j += 3) a(j, j) = 0.0;  // incl. (0, 0): no LU without pivoting
  const int swaps = check_band_against_dense(a, rng);
  EXPECT_GT(swaps, 0);
}

TEST(SolveArrowBand, SaddlePointInBandForm) {
  // [[K, G^T], [G, 0]]: a chain of springs K (tridiagonal, SPD) and constraints G, each on
  // three consecutive displacements; every multiplier placed right after its displacements,
  // so the matrix is banded with zero diagonal entries that only pivoting gets past.
  std::mt19937 rng(3);
  const int nu = 60, nc = nu / 3;
  MatX k = MatX::Zero(nu, nu);
  for (int i = 0; i < nu; ++i) {
    k(i, i) = 2.0 + uniform(rng, 0.0, 1.0);
    if (i + 1 < nu) k(i, i + 1) = k(i + 1, i) = -1.0;
  }
  MatX g = MatX::Zero(nc, nu);
  for (int r = 0; r < nc; ++r) {
    for (int c = 3 * r; c < 3 * r + 3; ++c) g(r, c) = uniform(rng);
  }
  MatX kkt = MatX::Zero(nu + nc, nu + nc);
  kkt.topLeftCorner(nu, nu) = k;
  kkt.topRightCorner(nu, nc) = g.transpose();
  kkt.bottomLeftCorner(nc, nu) = g;
  std::vector<int> order;  // new position -> original coordinate
  for (int r = 0; r < nc; ++r) {
    for (int c = 3 * r; c < 3 * r + 3; ++c) order.push_back(c);
    order.push_back(nu + r);
  }
  const int n = nu + nc;
  MatX m(n, n);
  int bw = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      m(i, j) = kkt(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
      if (m(i, j) != 0.0) bw = std::max(bw, std::abs(i - j));
    }
  }
  ASSERT_LE(bw, 5);
  BandMatrix a(n, bw, bw);
  for (int j = 0; j < n; ++j) {
    for (int i = std::max(0, j - bw); i <= std::min(n - 1, j + bw); ++i) a(i, j) = m(i, j);
  }
  ASSERT_EQ((a.to_dense() - m).norm(), 0.0);
  EXPECT_EQ(m(3, 3), 0.0);
  const int swaps = check_band_against_dense(a, rng);
  EXPECT_GT(swaps, 0);
}

TEST(SolveArrowBand, MultipleRightHandSidesAndLeadingZeros) {
  std::mt19937 rng(4);
  const BandMatrix a = random_band(167, 14, 14, rng);
  BandMatrix lu = a;
  std::vector<int> pivots;
  ASSERT_FALSE(banded_lu_factor(lu, pivots).has_value());
  const int nrhs = 4;
  MatX b = MatX::Zero(167, nrhs);
  for (int r = 0; r < nrhs; ++r) {
    for (int i = 0; i < 6; ++i) b(160 - 40 * r + i, r) = uniform(rng);  // a connection's rows
  }
  MatX x = b;
  banded_lu_solve_many(lu, pivots, x.data(), nrhs, static_cast<int>(x.rows()));
  EXPECT_LT((a.to_dense() * x - b).norm() / b.norm(), 1e-12);
  for (int r = 0; r < nrhs; ++r) {
    // Skipping the leading zeros changes nothing, not even the rounding.
    VecX xr = b.col(r);
    banded_lu_solve(lu, pivots, xr.data(), 160 - 40 * r);
    for (int i = 0; i < 167; ++i) EXPECT_EQ(xr(i), x(i, r));
  }
}

TEST(SolveArrowBand, ReportsSingularColumn) {
  std::mt19937 rng(5);
  {
    BandMatrix a = random_band(50, 4, 6, rng);
    for (int i = 17 - 6; i <= 17 + 4; ++i) a(i, 17) = 0.0;
    std::vector<int> pivots;
    EXPECT_EQ(banded_lu_factor(a, pivots), std::optional<int>(17));
  }
  {
    // Numerically singular: the second column equals the first to 1e-15.
    BandMatrix a(2, 1, 1);
    a(0, 0) = 1.0;
    a(1, 0) = 1.0;
    a(0, 1) = 1.0;
    a(1, 1) = 1.0 + 1e-15;
    std::vector<int> pivots;
    EXPECT_EQ(banded_lu_factor(a, pivots), std::optional<int>(1));
  }
  {
    // A column in tiny units is not singular: the test is relative to the column.
    BandMatrix a = random_band(30, 2, 2, rng);
    for (int i = 10 - 2; i <= 10 + 2; ++i) a(i, 10) *= 1e-30;
    std::vector<int> pivots;
    EXPECT_FALSE(banded_lu_factor(a, pivots).has_value());
  }
}

// A random arrow matrix: blocks coupled to the bodies through their first and last three
// rows/columns (end connections), symmetric scaling over six decades (units), optionally
// zero diagonal entries (pivoting, saddle points).
ArrowMatrix random_arrow(int nb, const std::vector<ArrowBlockShape>& shapes, std::mt19937& rng,
                         bool zero_diagonals) {
  ArrowMatrix a(nb, shapes);
  VecX d(a.size());
  for (int i = 0; i < a.size(); ++i) d(i) = std::pow(10.0, uniform(rng, -3.0, 3.0));
  for (int j = 0; j < nb; ++j) {
    for (int i = 0; i < nb; ++i) a.body(i, j) = (uniform(rng) + (i == j ? 8.0 : 0.0)) * d(i) * d(j);
  }
  if (zero_diagonals && nb > 0) a.body(nb - 1, nb - 1) = 0.0;
  for (std::size_t k = 0; k < a.blocks.size(); ++k) {
    auto& blk = a.blocks[k];
    const int n = blk.band.size(), off = blk.offset;
    for (int j = 0; j < n; ++j) {
      for (int i = std::max(0, j - blk.band.upper()); i <= std::min(n - 1, j + blk.band.lower());
           ++i) {
        double v = uniform(rng) + (i == j ? 3.0 : 0.0);
        // (a triangular block with a zero diagonal would be singular)
        if (zero_diagonals && i == j && j % 7 == 3 && blk.band.lower() > 0 &&
            blk.band.upper() > 0) {
          v = 0.0;
        }
        blk.band(i, j) = v * d(off + i) * d(off + j);
      }
    }
    if (nb == 0) continue;
    // Two ends, each tied to six body coordinates (a body's six DOFs, wrapping around).
    for (int end = 0; end < 2; ++end) {
      const int c0 = static_cast<int>((2 * k + static_cast<std::size_t>(end)) * 6) % nb;
      for (int r = 0; r < std::min(3, n); ++r) {
        const int row = end == 0 ? r : n - 1 - r;
        for (int c = c0; c < c0 + std::min(6, nb); ++c) {
          const int col = c % nb;
          blk.lower_coupling(row, col) = uniform(rng) * d(off + row) * d(col);
          blk.upper_coupling(col, row) = uniform(rng) * d(col) * d(off + row);
        }
      }
    }
  }
  return a;
}

std::vector<bool> some_fixed(const ArrowMatrix& a) {
  std::vector<bool> fixed(static_cast<std::size_t>(a.size()), false);
  if (a.body_size() > 1) fixed[1] = true;
  for (const auto& blk : a.blocks) {
    if (blk.band.size() > 4) fixed[static_cast<std::size_t>(blk.offset + 1)] = true;  // coupled
  }
  for (int i = 0; i < a.size(); ++i) {
    if (i % 29 == 7) fixed[static_cast<std::size_t>(i)] = true;
  }
  return fixed;
}

// Dense reference: fixed rows and columns replaced by the identity.
MatX fixed_dense(const ArrowMatrix& a, const std::vector<bool>& fixed) {
  MatX m = a.to_dense();
  for (int i = 0; i < a.size(); ++i) {
    if (!fixed[static_cast<std::size_t>(i)]) continue;
    m.row(i).setZero();
    m.col(i).setZero();
    m(i, i) = 1.0;
  }
  return m;
}

VecX fixed_rhs(const VecX& b, const std::vector<bool>& fixed) {
  VecX r = b;
  for (int i = 0; i < r.size(); ++i) {
    if (fixed[static_cast<std::size_t>(i)]) r(i) = 0.0;
  }
  return r;
}

// Normwise relative backward error, insensitive to the units of the coordinates. Bounded by
// about n eps times the growth of the elimination: 1e-13 for n up to ~700. (The arrow solver
// eliminates the lines before the bodies, without pivoting between them, and keeps the units
// of zero-diagonal coordinates: up to 1e-14 on these random matrices, UMFPACK ~1e-16.)
double backward_error(const MatX& m, const VecX& x, const VecX& b) {
  return (m * x - b).cwiseAbs().maxCoeff() /
         ((m.cwiseAbs() * x.cwiseAbs() + b.cwiseAbs()).maxCoeff());
}

// The same without the dense matrix (long lines): the fixed coordinates' x are 0, so the
// other rows of A x are those of the fixed-replaced matrix.
double arrow_backward_error(const ArrowMatrix& a, const std::vector<bool>& fixed, const VecX& x,
                            const VecX& b) {
  ArrowMatrix abs = a;
  abs.body = abs.body.cwiseAbs();
  for (auto& blk : abs.blocks) {
    double* d = blk.band.data();
    for (int k = 0; k < blk.band.leading() * blk.band.size(); ++k) d[k] = std::abs(d[k]);
    blk.lower_coupling = blk.lower_coupling.cwiseAbs();
    blk.upper_coupling = blk.upper_coupling.cwiseAbs();
  }
  const VecX r = fixed_rhs(a.multiply(x) - b, fixed);
  const VecX m = abs.multiply(x.cwiseAbs()) + fixed_rhs(b, fixed).cwiseAbs();
  return r.cwiseAbs().maxCoeff() / m.maxCoeff();
}

// Arrow solver against UMFPACK, KLU and Eigen's dense LU on one matrix.
void check_arrow(const ArrowMatrix& a, const std::vector<bool>& fixed, std::mt19937& rng,
                 const char* what) {
  SCOPED_TRACE(what);
  const VecX b = random_vector(a.size(), rng);  // fixed rows non-zero: must be ignored
  ArrowSolver arrow;
  const auto failed = arrow.factor(a, fixed);
  ASSERT_FALSE(failed.has_value()) << "coordinate " << *failed;
  const VecX x = arrow.solve(b);

  UmfpackSolver umf;
  ASSERT_FALSE(umf.factor(a, fixed).has_value());
  const VecX x_umf = umf.solve(b);

  KluSolver klu;
  ASSERT_FALSE(klu.factor(a, fixed).has_value());
  const VecX x_klu = klu.solve(b);
  // refactorised with the kept pattern and pivot order: the same solution
  ASSERT_FALSE(klu.factor(a, fixed).has_value());
  EXPECT_EQ((klu.solve(b) - x_klu).norm(), 0.0);

  const MatX m = fixed_dense(a, fixed);
  const VecX r = fixed_rhs(b, fixed);
  const Eigen::PartialPivLU<MatX> dense(m);
  const VecX x_dense = dense.solve(r);

  EXPECT_LT(backward_error(m, x, r), 1e-13);
  EXPECT_LT(backward_error(m, x_umf, r), 1e-13);
  EXPECT_LT(backward_error(m, x_klu, r), 1e-13);
  EXPECT_LT(backward_error(m, x_dense, r), 1e-13);
  // The coordinates span six decades of units: compare each in its own scale.
  const VecX scale =
      m.diagonal().cwiseAbs().cwiseSqrt().unaryExpr([](double v) { return v > 0.0 ? v : 1.0; });
  const VecX xs = x.cwiseProduct(scale), ds = x_dense.cwiseProduct(scale),
             us = x_umf.cwiseProduct(scale), ks = x_klu.cwiseProduct(scale);
  EXPECT_LT((xs - ds).norm() / ds.norm(), 1e-9);
  EXPECT_LT((xs - us).norm() / us.norm(), 1e-9);
  EXPECT_LT((xs - ks).norm() / ks.norm(), 1e-9);
  for (int i = 0; i < a.size(); ++i) {
    if (fixed[static_cast<std::size_t>(i)]) {
      EXPECT_EQ(x(i), 0.0) << "coordinate " << i;
    }
  }
}

std::vector<ArrowBlockShape> one_line() {
  return {{167, 14, 14}};
}
std::vector<ArrowBlockShape> three_lines() {
  return {{167, 14, 14}, {40, 3, 5}, {9, 2, 0}};
}
std::vector<ArrowBlockShape> thirteen_lines() {
  return {{167, 14, 14}, {1, 0, 0},  {2, 1, 1},   {5, 14, 14}, {31, 14, 14},
          {60, 7, 2},    {12, 0, 4}, {7, 3, 0},   {3, 1, 2},   {100, 14, 14},
          {15, 5, 5},    {4, 2, 2},  {23, 14, 14}};
}

TEST(SolveArrowSolver, MatchesUmfpackAndDenseLu) {
  std::mt19937 rng(6);
  for (const int nb : {0, 6, 12}) {
    for (const auto& shapes : {one_line(), three_lines(), thirteen_lines()}) {
      for (const bool zero_diagonals : {false, true}) {
        const ArrowMatrix a = random_arrow(nb, shapes, rng, zero_diagonals);
        const std::string what = "nb " + std::to_string(nb) + ", " + std::to_string(shapes.size()) +
                                 " blocks" + (zero_diagonals ? ", zero diagonals" : "");
        check_arrow(a, some_fixed(a), rng, (what + ", fixed").c_str());
        check_arrow(a, std::vector<bool>(static_cast<std::size_t>(a.size()), false), rng,
                    what.c_str());
      }
    }
  }
}

TEST(SolveArrowSolver, BodiesOnlyAndEmpty) {
  std::mt19937 rng(7);
  for (const int nb : {6, 12}) {
    const ArrowMatrix a = random_arrow(nb, {}, rng, true);
    check_arrow(a, some_fixed(a), rng, "bodies only");
  }
  const ArrowMatrix empty(0, {});
  ArrowSolver solver;
  EXPECT_FALSE(solver.factor(empty, {}).has_value());
  EXPECT_EQ(solver.solve(VecX()).size(), 0);
}

TEST(SolveArrowSolver, ReportsSingularLineBlock) {
  std::mt19937 rng(8);
  {
    // Block 1's column 20 is zero (no coupling either): the whole system is singular there.
    ArrowMatrix a = random_arrow(6, three_lines(), rng, false);
    auto& blk = a.blocks[1];
    for (int i = std::max(0, 20 - blk.band.upper()); i <= 20 + blk.band.lower(); ++i) {
      blk.band(i, 20) = 0.0;
    }
    blk.upper_coupling.col(20).setZero();
    const std::vector<bool> none(static_cast<std::size_t>(a.size()), false);
    ArrowSolver arrow;
    EXPECT_EQ(arrow.factor(a, none), std::optional<int>(blk.offset + 20));
    EXPECT_EQ(arrow.factor(a, none, 2), std::optional<int>(blk.offset + 20));
    UmfpackSolver umf;
    EXPECT_EQ(umf.factor(a, none), std::optional<int>(blk.offset + 20));
    KluSolver klu;
    EXPECT_EQ(klu.factor(a, none), std::optional<int>(blk.offset + 20));
    // Fixing that coordinate removes the singularity.
    std::vector<bool> fixed = none;
    fixed[static_cast<std::size_t>(blk.offset + 20)] = true;
    check_arrow(a, fixed, rng, "singular coordinate fixed");
  }
  {
    // Block 0 (167, kl = ku = 14): column 52 = 2 column 50 (rows 38 ... 64, both bands).
    ArrowMatrix a = random_arrow(6, three_lines(), rng, false);
    auto& blk = a.blocks[0];
    for (int i = 36; i <= 64; ++i) blk.band(i, 50) = i < 38 ? 0.0 : blk.band(i, 50);
    for (int i = 38; i <= 66; ++i) blk.band(i, 52) = i <= 64 ? 2.0 * blk.band(i, 50) : 0.0;
    blk.upper_coupling.col(50).setZero();
    blk.upper_coupling.col(52).setZero();
    const std::vector<bool> none(static_cast<std::size_t>(a.size()), false);
    ArrowSolver arrow;
    const auto failed = arrow.factor(a, none);
    ASSERT_TRUE(failed.has_value());
    EXPECT_EQ(a.block_of(*failed), 0);
    UmfpackSolver umf;
    const auto umf_failed = umf.factor(a, none);
    ASSERT_TRUE(umf_failed.has_value());
    EXPECT_EQ(a.block_of(*umf_failed), 0);
  }
}

TEST(SolveArrowSolver, ReportsSingularBodyBlock) {
  std::mt19937 rng(9);
  {
    // Body coordinate 2 has no entry at all (B, L_k and U_k): reported, though lines couple.
    ArrowMatrix a = random_arrow(6, three_lines(), rng, false);
    a.body.row(2).setZero();
    a.body.col(2).setZero();
    for (auto& blk : a.blocks) {
      blk.lower_coupling.col(2).setZero();
      blk.upper_coupling.row(2).setZero();
    }
    const std::vector<bool> none(static_cast<std::size_t>(a.size()), false);
    ArrowSolver arrow;
    EXPECT_EQ(arrow.factor(a, none), std::optional<int>(2));
    UmfpackSolver umf;
    EXPECT_EQ(umf.factor(a, none), std::optional<int>(2));
    KluSolver klu;
    EXPECT_EQ(klu.factor(a, none), std::optional<int>(2));
  }
  {
    // B regular, the Schur complement singular: B = C + U A^-1 L with C's coordinate 4 empty.
    ArrowMatrix a = random_arrow(6, three_lines(), rng, false);
    const int nb = 6;
    MatX c = a.body;
    c.row(4).setZero();
    c.col(4).setZero();
    MatX ual = MatX::Zero(nb, nb);
    for (const auto& blk : a.blocks) {
      ual += blk.upper_coupling * blk.band.to_dense().partialPivLu().solve(blk.lower_coupling);
    }
    a.body = c + ual;
    ASSERT_GT(std::abs(a.body(4, 4)), 0.0);
    const std::vector<bool> none(static_cast<std::size_t>(a.size()), false);
    ArrowSolver arrow;
    EXPECT_EQ(arrow.factor(a, none), std::optional<int>(4));
  }
  {
    // Bodies only: column 7 = 3 column 5.
    ArrowMatrix a = random_arrow(12, {}, rng, false);
    a.body.col(7) = 3.0 * a.body.col(5);
    const std::vector<bool> none(12, false);
    ArrowSolver arrow;
    const auto failed = arrow.factor(a, none);
    ASSERT_TRUE(failed.has_value());
    EXPECT_TRUE(*failed == 5 || *failed == 7) << *failed;
  }
}

TEST(SolveArrowSolver, ThreadsGiveBitIdenticalSolution) {
  std::mt19937 rng(10);
  // Thirteen small lines (only the factorisation forks) and eight long ones (solve too).
  const std::vector<ArrowBlockShape> long_lines(8, ArrowBlockShape{1000, 14, 14});
  for (const auto& shapes : {thirteen_lines(), long_lines}) {
    const ArrowMatrix a = random_arrow(12, shapes, rng, true);
    const std::vector<bool> fixed = some_fixed(a);
    const VecX b = random_vector(a.size(), rng);
    ArrowSolver serial;
    ASSERT_FALSE(serial.factor(a, fixed, 1).has_value());
    const VecX x1 = serial.solve(b);
    const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(x1.size());
    for (const int threads : {2, 4}) {
      ArrowSolver parallel;
      ASSERT_FALSE(parallel.factor(a, fixed, threads).has_value());
      const VecX xt = parallel.solve(b);
      ASSERT_EQ(xt.size(), x1.size());
      EXPECT_EQ(std::memcmp(xt.data(), x1.data(), bytes), 0)
          << shapes.size() << " lines, " << threads << " threads";
      // The same solver switching thread counts.
      ASSERT_FALSE(serial.factor(a, fixed, threads).has_value());
      const VecX xs = serial.solve(b);
      EXPECT_EQ(std::memcmp(xs.data(), x1.data(), bytes), 0);
    }
    EXPECT_LT(arrow_backward_error(a, fixed, x1, b), 1e-13);
  }
}

TEST(SolveArrowMatrix, MultiplyToDenseAndBlockOf) {
  std::mt19937 rng(12);
  const ArrowMatrix a = random_arrow(6, thirteen_lines(), rng, false);
  ASSERT_EQ(a.size(), 6 + 167 + 1 + 2 + 5 + 31 + 60 + 12 + 7 + 3 + 100 + 15 + 4 + 23);
  const MatX dense = a.to_dense();
  const VecX x = random_vector(a.size(), rng);
  const VecX y = a.multiply(x);
  EXPECT_LT((y - dense * x).norm(), 1e-13 * (dense.cwiseAbs() * x.cwiseAbs()).norm());
  // Entries where they belong.
  const auto& blk = a.blocks[4];
  EXPECT_EQ(dense(blk.offset + 3, blk.offset + 10), blk.band(3, 10));
  EXPECT_EQ(dense(blk.offset + 30, 2), blk.lower_coupling(30, 2));
  EXPECT_EQ(dense(3, blk.offset + 30), blk.upper_coupling(3, 30));
  EXPECT_EQ(dense(blk.offset, blk.offset - 1), 0.0);  // two lines never couple
  // Offsets consecutive, block_of consistent with them.
  int offset = a.body_size();
  for (std::size_t k = 0; k < a.blocks.size(); ++k) {
    EXPECT_EQ(a.blocks[k].offset, offset);
    for (int i = 0; i < a.blocks[k].band.size(); ++i) {
      EXPECT_EQ(a.block_of(offset + i), static_cast<int>(k));
    }
    offset += a.blocks[k].band.size();
  }
  for (int i = 0; i < a.body_size(); ++i) EXPECT_EQ(a.block_of(i), -1);
  // Sparse copy: the same matrix.
  EXPECT_EQ((MatX(to_sparse(a)) - dense).norm(), 0.0);

  ArrowMatrix c = random_arrow(6, thirteen_lines(), rng, false);
  const MatX c_dense = c.to_dense();
  c.add_scaled(0.5, a);
  EXPECT_LT((c.to_dense() - (c_dense + 0.5 * dense)).norm(), 1e-14 * c_dense.norm());
  c.set_zero();
  EXPECT_EQ(c.to_dense().norm(), 0.0);
}

TEST(SolveArrowSolver, RefactorAfterSetZeroReusesStorage) {
  std::mt19937 rng(13);
  ArrowMatrix a = random_arrow(12, three_lines(), rng, true);
  ArrowSolver solver;
  ASSERT_FALSE(solver.factor(a, some_fixed(a)).has_value());
  for (int step = 0; step < 3; ++step) {
    // New values in the same storage, other fixed coordinates: the old factors must not leak.
    const ArrowMatrix next = random_arrow(12, three_lines(), rng, step % 2 == 0);
    a.set_zero();
    a.add_scaled(1.0, next);
    std::vector<bool> fixed(static_cast<std::size_t>(a.size()), false);
    fixed[static_cast<std::size_t>(5 + step)] = true;
    fixed[static_cast<std::size_t>(a.blocks[step].offset)] = true;
    ASSERT_FALSE(solver.factor(a, fixed, step == 1 ? 2 : 1).has_value());
    const VecX b = random_vector(a.size(), rng);
    const VecX x = solver.solve(b);
    const MatX m = fixed_dense(a, fixed);
    const VecX r = fixed_rhs(b, fixed);
    EXPECT_LT(backward_error(m, x, r), 1e-13) << "step " << step;
    const VecX x_ref = m.partialPivLu().solve(r);
    const VecX s =
        m.diagonal().cwiseAbs().cwiseSqrt().unaryExpr([](double v) { return v > 0.0 ? v : 1.0; });
    EXPECT_LT((x - x_ref).cwiseProduct(s).norm() / x_ref.cwiseProduct(s).norm(), 1e-9);
  }
  // A different shape, then back: the storage follows.
  for (const auto& shapes : {thirteen_lines(), three_lines()}) {
    const ArrowMatrix other = random_arrow(6, shapes, rng, false);
    const std::vector<bool> none(static_cast<std::size_t>(other.size()), false);
    ASSERT_FALSE(solver.factor(other, none).has_value());
    const VecX b = random_vector(other.size(), rng);
    EXPECT_LT(backward_error(other.to_dense(), solver.solve(b), b), 1e-13);
  }
}

// A partial refresh: only the marked line blocks are factorised again from the new matrix;
// the bodies' block and the unmarked lines keep the values of the last factorisation, even
// where the matrix handed over has changed them.
TEST(SolveArrowSolver, RefactorBlocksUsesOnlyTheMarkedBlocks) {
  std::mt19937 rng(17);
  for (const int nb : {0, 12}) {
    for (const auto& shapes : {three_lines(), thirteen_lines()}) {
      for (const bool with_fixed : {false, true}) {
        SCOPED_TRACE("nb " + std::to_string(nb) + ", " + std::to_string(shapes.size()) + " blocks" +
                     (with_fixed ? ", fixed" : ""));
        ArrowMatrix kept = random_arrow(nb, shapes, rng, true);
        const std::vector<bool> fixed =
            with_fixed ? some_fixed(kept)
                       : std::vector<bool>(static_cast<std::size_t>(kept.size()), false);
        ArrowSolver solver;
        ASSERT_FALSE(solver.factor(kept, fixed).has_value());
        for (int round = 0; round < 3; ++round) {
          const ArrowMatrix next = random_arrow(nb, shapes, rng, round % 2 == 0);
          std::vector<char> which(shapes.size(), 0);
          for (std::size_t k = 0; k < which.size(); ++k) which[k] = (k + round) % 3 == 0;
          // what the solver must now factor: the kept matrix with the marked blocks replaced
          for (std::size_t k = 0; k < which.size(); ++k) {
            if (which[k]) kept.blocks[k] = next.blocks[k];
          }
          ASSERT_FALSE(solver.refactor_blocks(next, which).has_value()) << "round " << round;
          const VecX b = random_vector(kept.size(), rng);
          const VecX x = solver.solve(b);
          const MatX m = fixed_dense(kept, fixed);
          const VecX r = fixed_rhs(b, fixed);
          EXPECT_LT(backward_error(m, x, r), 1e-13) << "round " << round;
          const VecX x_ref = m.partialPivLu().solve(r);
          const VecX s = m.diagonal().cwiseAbs().cwiseSqrt().unaryExpr(
              [](double v) { return v > 0.0 ? v : 1.0; });
          EXPECT_LT((x - x_ref).cwiseProduct(s).norm() / x_ref.cwiseProduct(s).norm(), 1e-9)
              << "round " << round;
        }
      }
    }
  }
}

TEST(SolveArrowSolver, RefactorBlocksReportsASingularMarkedBlock) {
  std::mt19937 rng(19);
  ArrowMatrix a = random_arrow(6, three_lines(), rng, false);
  const std::vector<bool> none(static_cast<std::size_t>(a.size()), false);
  ArrowSolver solver;
  ASSERT_FALSE(solver.factor(a, none).has_value());
  // block 1's column 7 zero: that coordinate is named
  auto& blk = a.blocks[1];
  for (int i = std::max(0, 7 - blk.band.upper()); i <= 7 + blk.band.lower(); ++i) {
    blk.band(i, 7) = 0.0;
  }
  blk.upper_coupling.col(7).setZero();
  EXPECT_EQ(solver.refactor_blocks(a, {0, 1, 0}), std::optional<int>(blk.offset + 7));
  // unmarked, the same singular block is not looked at
  ArrowSolver other;
  ASSERT_FALSE(other.factor(random_arrow(6, three_lines(), rng, false), none).has_value());
  EXPECT_FALSE(other.refactor_blocks(a, {1, 0, 1}).has_value());
}

// The solve with the aids (the blocked copies of the factors, the inverse diagonal, U's used
// bandwidth) against the plain solve and Eigen's dense LU, over shapes of every block count,
// bands wider than the matrix, pivoting, leading zeros (`first`) and zero entries. One aids
// object for all the shapes: nothing of an earlier factorisation may leak into a later one.
TEST(SolveArrowBand, SolveAidsMatchPlainSolveAndDenseLu) {
  std::mt19937 rng(12);
  struct Shape {
    int n, kl, ku;
  };
  std::vector<Shape> shapes;
  for (int kl = 0; kl <= 20; ++kl) {
    for (int ku = 0; ku <= 20; ++ku) {
      shapes.push_back({1 + static_cast<int>(rng() % 9), kl, ku});  // n below the block widths
      shapes.push_back({10 + static_cast<int>(rng() % 191), kl, ku});
    }
  }
  for (int n = 1; n <= 200; ++n) shapes.push_back({n, 14, 14});  // every n modulo 4
  for (int n = 1; n <= 40; ++n) shapes.push_back({n, 3, 5});
  shapes.push_back({120, 30, 2});  // wider than the registers: the plain loops
  shapes.push_back({120, 2, 30});

  BandSolveAids aids;
  int blocked_lower = 0, blocked_upper = 0, swaps = 0;
  for (const Shape& s : shapes) {
    BandMatrix a, lu;
    std::vector<int> pivots;
    Eigen::PartialPivLU<MatX> ref;
    // Random bands without diagonal dominance pivot a lot, but a long narrow one is often
    // ill-conditioned or numerically singular (a triangular one exponentially in n): then draw
    // another with a larger diagonal. The inverse diagonal of the aids rounds otherwise than
    // the division of the plain solve, which the condition number amplifies (to 1e-13 at an
    // rcond of 1e-8).
    bool conditioned = false;
    for (int attempt = 0; attempt < 20 && !conditioned; ++attempt) {
      a = random_band(s.n, s.kl, s.ku, rng);
      const double shift = (s.kl == 0 || s.ku == 0 ? 2.0 : 0.0) + 0.25 * attempt;
      for (int j = 0; j < s.n; ++j) a(j, j) += a(j, j) > 0.0 ? shift : -shift;
      lu = a;
      if (banded_lu_factor(lu, pivots).has_value()) continue;
      ref.compute(a.to_dense());
      conditioned = ref.rcond() > 1e-6;
    }
    ASSERT_TRUE(conditioned) << "n " << s.n << " kl " << s.kl << " ku " << s.ku;
    band_solve_aids(lu, pivots, aids);
    blocked_lower += aids.lower_blocks > 0;
    blocked_upper += aids.upper_blocks > 0;
    swaps += interchanges(pivots);
    // The same aids with the plain loops: the same arithmetic as the blocked passes.
    BandSolveAids unblocked = aids;
    unblocked.lower_blocks = unblocked.upper_blocks = 0;

    for (int kind = 0; kind < 3; ++kind) {
      // full; leading zeros and scattered exact zeros; a unit vector from its row on
      const int first = kind == 0 ? 0 : static_cast<int>(rng() % static_cast<unsigned>(s.n));
      VecX b = random_vector(s.n, rng);
      for (int i = 0; i < s.n; ++i) {
        if (i < first || (kind == 1 && i % 5 == 2) || (kind == 2 && i != first)) b(i) = 0.0;
      }
      if (kind == 2) b(first) = 1.0;
      VecX plain = b, loops = b, blocked = b, from_zero = b;
      banded_lu_solve(lu, pivots, plain.data(), first);
      banded_lu_solve(lu, pivots, loops.data(), first, &unblocked);
      banded_lu_solve(lu, pivots, blocked.data(), first, &aids);
      banded_lu_solve(lu, pivots, from_zero.data(), 0, &aids);
      const VecX x_ref = ref.solve(b);
      const double scale = x_ref.cwiseAbs().maxCoeff();
      // (in practice equal: the same operations in the same order)
      EXPECT_LE((blocked - loops).cwiseAbs().maxCoeff(), 1e-13 * scale)
          << "n " << s.n << " kl " << s.kl << " ku " << s.ku << " first " << first;
      EXPECT_LE((blocked - plain).cwiseAbs().maxCoeff(), 1e-13 * scale)
          << "n " << s.n << " kl " << s.kl << " ku " << s.ku << " first " << first;
      // Forward error bounded by the condition number.
      EXPECT_LE((blocked - x_ref).cwiseAbs().maxCoeff(), 1e-13 / ref.rcond() * scale)
          << "n " << s.n << " kl " << s.kl << " ku " << s.ku << " first " << first;
      // Skipping the leading zeros changes nothing, not even the rounding.
      for (int i = 0; i < s.n; ++i) ASSERT_EQ(blocked(i), from_zero(i)) << "n " << s.n;
    }
  }
  // Both blocked passes and the plain fallbacks ran, with pivoting.
  const int count = static_cast<int>(shapes.size());
  EXPECT_GT(blocked_lower, count - 100);
  EXPECT_LT(blocked_lower, count);
  EXPECT_GT(blocked_upper, count - 100);
  EXPECT_LT(blocked_upper, count);
  EXPECT_GT(swaps, 40000);
}

}  // namespace

// refactor_bodies: the bodies' block and the lines' couplings replaced, the bands kept (with
// every row coupled, and with the couplings' rows declared in the shapes, as the lines do):
// the solution is the dense LU's of the matrix so assembled.
TEST(SolveArrowSolver, RefactorBodiesKeepsTheBands) {
  std::mt19937 rng(23);
  auto declared = [](std::vector<ArrowBlockShape> shapes) {
    for (auto& s : shapes) {
      s.coupled.clear();
      for (int r = 0; r < s.size; ++r)
        if (r < 3 || r >= s.size - 3) s.coupled.push_back(r);
    }
    return shapes;
  };
  for (const auto& shapes : {three_lines(), thirteen_lines(), declared(thirteen_lines())}) {
    for (const bool with_fixed : {false, true}) {
      SCOPED_TRACE(std::to_string(shapes.size()) + " blocks" + (with_fixed ? ", fixed" : "") +
                   (shapes.front().coupled.empty() ? "" : ", coupled rows declared"));
      ArrowMatrix kept = random_arrow(12, shapes, rng, false);
      const std::vector<bool> fixed =
          with_fixed ? some_fixed(kept)
                     : std::vector<bool>(static_cast<std::size_t>(kept.size()), false);
      ArrowSolver solver;
      ASSERT_FALSE(solver.factor(kept, fixed, 2).has_value());
      for (int round = 0; round < 3; ++round) {
        // each entry moved by up to 30 % (the equilibration of the first factor() is kept)
        auto move = [&](MatX& m) {
          m = m.unaryExpr([&](double v) { return v * (1 + 0.3 * uniform(rng)); });
        };
        move(kept.body);
        for (auto& blk : kept.blocks) {
          move(blk.lower_coupling);
          move(blk.upper_coupling);
        }
        ASSERT_FALSE(solver.refactor_bodies(kept).has_value()) << "round " << round;
        const VecX b = random_vector(kept.size(), rng);
        const VecX x = solver.solve(b);
        const MatX m = fixed_dense(kept, fixed);
        const VecX r = fixed_rhs(b, fixed);
        EXPECT_LT(backward_error(m, x, r), 1e-13) << "round " << round;
      }
    }
  }
}
