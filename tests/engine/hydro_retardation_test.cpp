// Retardation functions against an analytic cosine-transform pair. For B(w) = w^2 exp(-w^2),
//   K(t) = (2/pi) int_0^inf B cos(w t) dw = exp(-t^2/4) (1 - t^2/2) / (2 sqrt(pi))
// (differentiate the Gaussian's transform with respect to its width), and
//   int_0^inf K(t) cos(w t) dt = B(w) closes the loop.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/hydro/retardation.hpp"

namespace fh = floatsweep::engine::hydro;

namespace {

double b_exact(double w) {
  return w * w * std::exp(-w * w);
}
double k_exact(double t) {
  return std::exp(-t * t / 4.0) * (1.0 - t * t / 2.0) / (2.0 * std::sqrt(std::numbers::pi));
}

struct Data {
  std::vector<double> omega;
  std::vector<Eigen::MatrixXd> damping;
};

Data sampled(double dw) {
  Data d;
  for (double w = dw; w <= 7.0; w += dw) {
    d.omega.push_back(w);
    d.damping.push_back(Eigen::MatrixXd::Constant(1, 1, b_exact(w)));
  }
  return d;
}

TEST(Retardation, MatchesAnalyticTransformPair) {
  const Data d = sampled(0.02);
  const double kmax = k_exact(0.0);
  for (double t : {0.0, 0.3, 1.0, 2.0, 3.5, 6.0, 20.0, 60.0}) {
    EXPECT_NEAR(fh::retardation_at(d.omega, d.damping, t)(0, 0), k_exact(t), 1e-4 * kmax)
        << "t = " << t;
  }
}

TEST(Retardation, ErrorFallsAsFrequencyStepSquared) {
  // Piecewise-linear B: the transform's error is O(dw^2).
  std::vector<double> err;
  for (double dw : {0.2, 0.1, 0.05}) {
    const Data d = sampled(dw);
    double e = 0.0;
    for (double t = 0.0; t <= 8.0; t += 0.25) {
      e = std::max(e, std::abs(fh::retardation_at(d.omega, d.damping, t)(0, 0) - k_exact(t)));
    }
    err.push_back(e);
  }
  EXPECT_NEAR(std::log2(err[0] / err[1]), 2.0, 0.3);
  EXPECT_NEAR(std::log2(err[1] / err[2]), 2.0, 0.3);
}

TEST(Retardation, TransformedBackReproducesDamping) {
  const Data d = sampled(0.02);
  const auto k = fh::retardation_functions(d.omega, d.damping, 0.01, 30.0);
  for (double w : {0.3, 0.8, 1.0, 1.5, 2.5}) {
    EXPECT_NEAR(fh::damping_from_retardation(k, w)(0, 0), b_exact(w), 1e-3 * b_exact(1.0))
        << "w = " << w;
  }
}

}  // namespace
