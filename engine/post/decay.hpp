#pragma once
// The free-decay analysis of one recorded coordinate: its cycles, their periods and
// amplitudes, and the linear and quadratic damping fitted to the decrement. For
//   (M + A) x'' + B1 x' + B2 x' |x'| + C x = 0,
// with p1 = B1 / (M + A) (1/s) and p2 = B2 / (M + A) (1/m, or 1/rad), the decrement between
// two extrema of the same sign, X_{n-1} and X_{n+1}, around the extremum X_n between them
// (all as magnitudes about the equilibrium) is, to first order in the damping,
//   (2 / T) ln(X_{n-1} / X_{n+1}) = p1 + (16 / 3) (X_n / T) p2
// (Faltinsen, Sea Loads on Ships and Offshore Structures, 1990, section 5.6: the quadratic
// term's equivalent linear damping (8 / 3 pi) omega X B2 over a cycle). A least-squares line
// through the points (x_n, y_n) = ((16/3) X_n / T_n, (2 / T_n) ln(X_{n-1} / X_{n+1})) gives p1
// (intercept) and p2 (slope).

#include <span>
#include <vector>

namespace floatsweep::engine::post {

struct DecayCycle {
  double time_s = 0.0;         ///< time of the middle extremum X_n
  double period_s = 0.0;       ///< time from X_{n-1} to X_{n+1}
  double amplitude = 0.0;      ///< |X_n| about the equilibrium (units of the record)
  double damping_ratio = 0.0;  ///< from this cycle's log decrement d: d / sqrt(4 pi^2 + d^2)
};

struct DecayAnalysis {
  std::vector<DecayCycle> cycles;
  double mean_period_s = 0.0;  ///< NaN with fewer than one cycle
  double p1_1_s = 0.0;         ///< linear damping over mass, 1/s (NaN with < 2 cycles)
  double p2 = 0.0;             ///< quadratic damping over mass, 1/(units of the record)
  /// Linear damping ratio p1 / (2 omega_n) (-), omega_n the undamped natural frequency from
  /// the damped one 2 pi / mean_period_s and p1.
  double damping_ratio = 0.0;
};

/// The cycles of x (sampled every dt_s, decaying about `equilibrium`): the extrema are the
/// turning points of the sampled record, refined by a parabola through the three samples
/// around each; extrema smaller than `noise` (units of x) about the equilibrium end the
/// analysis (the decay has died out). Throws std::invalid_argument for dt_s <= 0.
DecayAnalysis analyse_decay(std::span<const double> x, double dt_s, double equilibrium,
                            double noise = 0.0);

}  // namespace floatsweep::engine::post
