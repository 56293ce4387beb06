#include "engine/hydro/retardation.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace floatsweep::engine::hydro {
namespace {

// int_a^b (c0 + c1 w) cos(w t) dw in closed form; the plain area for t ~ 0.
double segment_cosine_integral(double a, double b, double c0, double c1, double t) {
  if (std::abs(t) * b < 1e-3) {
    // cos(w t) ~ 1 - (w t)^2 / 2 on the segment (next term below 1e-13 relative); the closed
    // form would cancel catastrophically here.
    const auto area = [&](double w) {
      return c0 * w + 0.5 * c1 * w * w - t * t * (c0 * w * w * w / 6.0 + c1 * w * w * w * w / 8.0);
    };
    return area(b) - area(a);
  }
  const auto prim = [&](double w) {
    return (c0 + c1 * w) * std::sin(w * t) / t + c1 * std::cos(w * t) / (t * t);
  };
  return prim(b) - prim(a);
}

}  // namespace

Eigen::MatrixXd retardation_at(const std::vector<double>& omega,
                               const std::vector<Eigen::MatrixXd>& damping, double t) {
  if (omega.empty() || omega.size() != damping.size()) {
    throw std::invalid_argument("retardation_at: frequencies and damping do not match");
  }
  const Eigen::Index n = damping.front().rows();
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  double w0 = 0.0;
  Eigen::MatrixXd b0 = Eigen::MatrixXd::Zero(n, n);  // B(0) = 0 for a floating body
  for (std::size_t f = 0; f < omega.size(); ++f) {
    const double w1 = omega[f];
    const Eigen::MatrixXd& b1 = damping[f];
    if (w1 > w0) {
      for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
          const double slope = (b1(i, j) - b0(i, j)) / (w1 - w0);
          const double c0 = b0(i, j) - slope * w0;
          if (b0(i, j) != 0.0 || b1(i, j) != 0.0) {
            k(i, j) += segment_cosine_integral(w0, w1, c0, slope, t);
          }
        }
      }
    }
    w0 = w1;
    b0 = b1;
  }
  return (2.0 / std::numbers::pi) * k;
}

RetardationFunctions retardation_functions(const std::vector<double>& omega,
                                           const std::vector<Eigen::MatrixXd>& damping, double dt_s,
                                           double memory_s) {
  RetardationFunctions r;
  r.dt_s = dt_s;
  const long count = std::lround(memory_s / dt_s) + 1;
  r.k.reserve(static_cast<std::size_t>(count));
  for (long i = 0; i < count; ++i) {
    r.k.push_back(retardation_at(omega, damping, static_cast<double>(i) * dt_s));
  }
  return r;
}

Eigen::MatrixXd damping_from_retardation(const RetardationFunctions& k, double w) {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(k.k.front().rows(), k.k.front().cols());
  for (std::size_t i = 0; i < k.k.size(); ++i) {
    const double weight = (i == 0 || i + 1 == k.k.size()) ? 0.5 : 1.0;
    b += weight * k.k[i] * std::cos(w * static_cast<double>(i) * k.dt_s);
  }
  return b * k.dt_s;
}

Eigen::MatrixXd ogilvie_infinite_added_mass(const RetardationFunctions& k,
                                            const Eigen::MatrixXd& added_mass_at_w, double w) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(k.k.front().rows(), k.k.front().cols());
  for (std::size_t i = 0; i < k.k.size(); ++i) {
    const double weight = (i == 0 || i + 1 == k.k.size()) ? 0.5 : 1.0;
    s += weight * k.k[i] * std::sin(w * static_cast<double>(i) * k.dt_s);
  }
  return added_mass_at_w + s * k.dt_s / w;
}

}  // namespace floatsweep::engine::hydro
