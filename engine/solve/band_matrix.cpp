#include "engine/solve/band_matrix.hpp"

#include <algorithm>
#include <cassert>

namespace floatsweep::engine::solve {

BandMatrix::BandMatrix(int n, int kl, int ku)
    : n_(n),
      kl_(kl),
      ku_(ku),
      data_(static_cast<std::size_t>(2 * kl + ku + 1) * static_cast<std::size_t>(n), 0.0) {
  assert(n >= 0 && kl >= 0 && ku >= 0);
}

void BandMatrix::set_zero() {
  std::fill(data_.begin(), data_.end(), 0.0);
}

void BandMatrix::add_scaled(double c, const BandMatrix& other) {
  assert(other.n_ == n_ && other.kl_ == kl_ && other.ku_ == ku_);
  // The fill rows and the corners outside the matrix are zero in both: no need to skip them.
  const std::size_t m = data_.size();
  const double* o = other.data_.data();
  double* d = data_.data();
  for (std::size_t k = 0; k < m; ++k) d[k] += c * o[k];
}

void BandMatrix::set_combination(double a, const BandMatrix& x, double b, const BandMatrix& y,
                                 double c, const BandMatrix& z) {
  assert(x.data_.size() == data_.size() && y.data_.size() == data_.size() &&
         z.data_.size() == data_.size());
  const std::size_t m = data_.size();
  const double *px = x.data_.data(), *py = y.data_.data(), *pz = z.data_.data();
  double* d = data_.data();
  for (std::size_t k = 0; k < m; ++k) d[k] = a * px[k] + b * py[k] + c * pz[k];
}

void BandMatrix::multiply_add(const double* x, double* y) const {
  const int ld = leading();
  const int kv = kl_ + ku_;
  for (int j = 0; j < n_; ++j) {
    const double xj = x[j];
    const int i0 = std::max(0, j - ku_);
    const int i1 = std::min(n_ - 1, j + kl_);
    const double* col = data_.data() + static_cast<std::size_t>(j) * ld + kv - j;
    for (int i = i0; i <= i1; ++i) y[i] += col[i] * xj;
  }
}

core::MatX BandMatrix::to_dense() const {
  core::MatX a = core::MatX::Zero(n_, n_);
  for (int j = 0; j < n_; ++j) {
    const int i0 = std::max(0, j - ku_);
    const int i1 = std::min(n_ - 1, j + kl_);
    for (int i = i0; i <= i1; ++i) a(i, j) = (*this)(i, j);
  }
  return a;
}

}  // namespace floatsweep::engine::solve
