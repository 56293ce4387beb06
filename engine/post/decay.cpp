#include "engine/post/decay.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace floatsweep::engine::post {
namespace {

struct Extremum {
  double t_s, value;  ///< value about the equilibrium
};

// The turning points of y, each refined by the parabola through its sample and the two
// neighbours (a sampled peak is off by O(dt^2) otherwise).
std::vector<Extremum> extrema(std::span<const double> x, double dt_s, double equilibrium,
                              double noise) {
  std::vector<Extremum> out;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double a = x[i - 1] - equilibrium, b = x[i] - equilibrium, c = x[i + 1] - equilibrium;
    const bool peak = b > a && b >= c && b > 0;
    const bool trough = b < a && b <= c && b < 0;
    if (!peak && !trough) continue;
    const double curvature = a - 2 * b + c;
    double shift = 0.0, value = b;
    if (curvature != 0.0) {
      shift = 0.5 * (a - c) / curvature;  // in samples, within (-1, 1)
      value = b - 0.25 * (a - c) * shift;
    }
    if (std::abs(value) <= noise) break;
    // alternate signs only: a second turning point of the same sign (noise near a crest)
    // keeps the larger
    if (!out.empty() && (out.back().value > 0) == (value > 0)) {
      if (std::abs(value) > std::abs(out.back().value)) out.back() = {(i + shift) * dt_s, value};
      continue;
    }
    out.push_back({(static_cast<double>(i) + shift) * dt_s, value});
  }
  return out;
}

}  // namespace

DecayAnalysis analyse_decay(std::span<const double> x, double dt_s, double equilibrium,
                            double noise) {
  if (!(dt_s > 0)) throw std::invalid_argument("analyse_decay: dt_s must be > 0");
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto e = extrema(x, dt_s, equilibrium, noise);
  DecayAnalysis out;
  double period_sum = 0.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t n = 1; n + 1 < e.size(); ++n) {
    DecayCycle c;
    c.time_s = e[n].t_s;
    c.period_s = e[n + 1].t_s - e[n - 1].t_s;
    c.amplitude = std::abs(e[n].value);
    const double d = std::log(std::abs(e[n - 1].value) / std::abs(e[n + 1].value));
    c.damping_ratio = d / std::sqrt(4 * std::numbers::pi * std::numbers::pi + d * d);
    out.cycles.push_back(c);
    period_sum += c.period_s;
    const double xn = (16.0 / 3.0) * c.amplitude / c.period_s, yn = 2.0 * d / c.period_s;
    sx += xn;
    sy += yn;
    sxx += xn * xn;
    sxy += xn * yn;
  }
  const auto m = static_cast<double>(out.cycles.size());
  out.mean_period_s = m > 0 ? period_sum / m : kNaN;
  const double det = m * sxx - sx * sx;
  if (m >= 2 && det > 1e-12 * (m * sxx)) {
    out.p2 = (m * sxy - sx * sy) / det;
    out.p1_1_s = (sy - out.p2 * sx) / m;
  } else if (m >= 1) {
    out.p2 = 0.0;  // one cycle (or equal amplitudes): the decrement as linear damping
    out.p1_1_s = sy / m;
  } else {
    out.p1_1_s = out.p2 = kNaN;
  }
  // p1 = 2 zeta omega_n and omega_d^2 = omega_n^2 - (p1 / 2)^2: exact for linear damping
  const double omega_d = 2 * std::numbers::pi / out.mean_period_s;
  const double omega_n = std::sqrt(omega_d * omega_d + 0.25 * out.p1_1_s * out.p1_1_s);
  out.damping_ratio = m > 0 ? out.p1_1_s / (2 * omega_n) : kNaN;
  return out;
}

}  // namespace floatsweep::engine::post
