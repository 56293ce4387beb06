#include "engine/environment/wave_spectrum.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace floatsweep::engine::environment {

namespace {
constexpr double kDnvSigmaBelowPeak = 0.07;       // DNV-RP-C205 3.5.5.1, omega <= omega_p
constexpr double kDnvSigmaAbovePeak = 0.09;       // DNV-RP-C205 3.5.5.1, omega > omega_p
constexpr double kDnvNormalisationSlope = 0.287;  // DNV-RP-C205 3.5.5.2: A = 1 - 0.287 ln g

// Beyond 14 sigma from the peak, gamma^exp(-d^2/2) - 1 < ln(10) e^-98: nothing in double.
constexpr double kPeakHalfWidthSigmas = 14.0;
constexpr double kQuadratureTolerance = 1e-14;  // absolute, on a bracket of order 1
constexpr int kQuadratureMaxDepth = 40;

// Gauss-Kronrod (7, 15) on [-1, 1] (QUADPACK qk15): Kronrod nodes, descending, the last one
// 0; the Gauss nodes are the odd-indexed Kronrod nodes.
constexpr std::array<double, 8> kXgk = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kWgk = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// The peak term of the variance bracket, x = omega / omega_p, on one side of the peak.
struct PeakTerm {
  double log_gamma;
  double sigma;
  double operator()(double x) const {
    const double r4 = 1.0 / ((x * x) * (x * x));
    const double d = (x - 1.0) / sigma;
    return 5.0 * r4 / x * std::exp(-1.25 * r4) * std::expm1(log_gamma * std::exp(-0.5 * d * d));
  }
};

// Adaptive bisection until the Kronrod and Gauss estimates agree within tol (which halves
// with the interval, so the estimates over the leaves sum to at most the caller's tol).
double adaptive_gauss_kronrod(const PeakTerm& f, double a, double b, double tol, int depth) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double kronrod = kWgk[7] * f(c), gauss = kWg[3] * f(c);
  for (int i = 0; i < 7; ++i) {
    const double pair = f(c - h * kXgk[i]) + f(c + h * kXgk[i]);
    kronrod += kWgk[i] * pair;
    if (i % 2 == 1) gauss += kWg[i / 2] * pair;
  }
  kronrod *= h;
  gauss *= h;
  if (std::abs(kronrod - gauss) <= tol || depth >= kQuadratureMaxDepth) return kronrod;
  return adaptive_gauss_kronrod(f, a, c, 0.5 * tol, depth + 1) +
         adaptive_gauss_kronrod(f, c, b, 0.5 * tol, depth + 1);
}
}  // namespace

double jonswap_dnv_normalisation(double gamma) {
  return 1.0 - kDnvNormalisationSlope * std::log(gamma);
}

double jonswap_exact_normalisation(double gamma) {
  if (gamma == 1.0) return 1.0;
  const double lg = std::log(gamma);
  const PeakTerm below{lg, kDnvSigmaBelowPeak}, above{lg, kDnvSigmaAbovePeak};
  const double lo = 1.0 - kPeakHalfWidthSigmas * kDnvSigmaBelowPeak;
  const double hi = 1.0 + kPeakHalfWidthSigmas * kDnvSigmaAbovePeak;
  const double excess = adaptive_gauss_kronrod(below, lo, 1.0, 0.5 * kQuadratureTolerance, 0) +
                        adaptive_gauss_kronrod(above, 1.0, hi, 0.5 * kQuadratureTolerance, 0);
  return 1.0 / (1.0 + excess);
}

JonswapSpectrum::JonswapSpectrum(double hs_m, double tp_s, double gamma,
                                 model::WaveNormalisation normalisation)
    : hs_m_(hs_m),
      wp_(2.0 * std::numbers::pi / tp_s),
      gamma_(gamma),
      factor_(normalisation == model::WaveNormalisation::dnv ? jonswap_dnv_normalisation(gamma)
                                                             : jonswap_exact_normalisation(gamma)) {
}

double JonswapSpectrum::operator()(double omega_rad_s) const {
  if (!(omega_rad_s > 0.0)) return 0.0;
  const double r = wp_ / omega_rad_s;
  const double r4 = (r * r) * (r * r);
  // Pierson-Moskowitz, written with (wp/w)^4 so that small omega underflows cleanly to 0.
  const double pm = (5.0 / 16.0) * hs_m_ * hs_m_ * r4 / omega_rad_s * std::exp(-1.25 * r4);
  if (gamma_ == 1.0) return pm;
  const double sigma = omega_rad_s <= wp_ ? kDnvSigmaBelowPeak : kDnvSigmaAbovePeak;
  const double d = (omega_rad_s - wp_) / (sigma * wp_);
  return factor_ * pm * std::pow(gamma_, std::exp(-0.5 * d * d));
}

double pierson_moskowitz(double omega_rad_s, double hs_m, double tp_s) {
  return JonswapSpectrum(hs_m, tp_s, 1.0, model::WaveNormalisation::exact)(omega_rad_s);
}

}  // namespace floatsweep::engine::environment
