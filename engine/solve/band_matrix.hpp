#pragma once
// A square band matrix with kl sub-diagonals and ku super-diagonals, stored column by column
// as LAPACK's dgbtrf does (kl extra rows above the band for the fill-in of partial
// pivoting), so that the banded LU factorises it in place. One mooring line's Newton block
// (8 (N_E + 1) - 1 unknowns, an element couples 15 consecutive ones: kl = ku = 14).

#include <cassert>
#include <vector>

#include "engine/core/types.hpp"

namespace floatsweep::engine::solve {

class BandMatrix {
 public:
  BandMatrix() = default;
  /// n x n with kl sub- and ku super-diagonals, all zero.
  BandMatrix(int n, int kl, int ku);

  int size() const { return n_; }
  int lower() const { return kl_; }
  int upper() const { return ku_; }
  bool in_band(int i, int j) const { return i - j <= kl_ && j - i <= ku_; }

  void set_zero();
  /// Element (i, j) inside the band (i - j <= kl, j - i <= ku); debug builds assert it.
  // Inline: the tangent assembly calls it for every entry.
  double& operator()(int i, int j) {
    assert(i >= 0 && i < n_ && j >= 0 && j < n_ && in_band(i, j));
    return data_[static_cast<std::size_t>(kl_ + ku_ + i - j) +
                 static_cast<std::size_t>(j) * static_cast<std::size_t>(leading())];
  }
  double operator()(int i, int j) const {
    assert(i >= 0 && i < n_ && j >= 0 && j < n_ && in_band(i, j));
    return data_[static_cast<std::size_t>(kl_ + ku_ + i - j) +
                 static_cast<std::size_t>(j) * static_cast<std::size_t>(leading())];
  }
  /// this += c * other (same n, kl, ku).
  void add_scaled(double c, const BandMatrix& other);
  /// this = a * x + b * y + c * z (all of this one's shape), in one pass.
  void set_combination(double a, const BandMatrix& x, double b, const BandMatrix& y, double c,
                       const BandMatrix& z);
  /// y += A x.
  void multiply_add(const double* x, double* y) const;
  core::MatX to_dense() const;

  /// Raw storage: leading dimension 2 kl + ku + 1, element (i, j) at
  /// data()[(kl + ku + i - j) + j * leading()] (LAPACK band storage with fill rows).
  int leading() const { return 2 * kl_ + ku_ + 1; }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }

 private:
  int n_ = 0, kl_ = 0, ku_ = 0;
  std::vector<double> data_;
};

}  // namespace floatsweep::engine::solve
