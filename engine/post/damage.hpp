#pragma once
// Palmgren-Miner damage of counted tension ranges on a fatigue curve, the narrow-band
// spectral damage of a Gaussian tension (Bendat 1964: Rayleigh amplitudes), and the fatigue
// life they give.

#include <limits>
#include <span>

#include "engine/post/fatigue_curves.hpp"
#include "engine/post/rainflow.hpp"

namespace floatsweep::engine::post {

/// A Julian year, 365.25 days (s): the year of fatigue lives.
inline constexpr double kSecondsPerYear = 365.25 * 86400.0;

/// What turns a tension range (N) into a curve's R.
struct CurveReference {
  /// T-N curves: the reference breaking strength (N), e.g. the line type's MBL.
  double breaking_strength_n = std::numeric_limits<double>::quiet_NaN();
  /// S-N curves: the nominal area (m^2), e.g. chain_nominal_area_m2(d).
  double area_m2 = std::numeric_limits<double>::quiet_NaN();
  /// The mean tension (N): the mean-load ratio Lm of wire-rope T-N curves.
  double mean_tension_n = 0.0;
};

/// Whether `ref` has what `curve` needs (a positive strength or area).
bool reference_fits(const FatigueCurve& curve, const CurveReference& ref);

/// R of a tension range (N) on `curve`. Throws std::invalid_argument when !reference_fits.
double curve_range(const FatigueCurve& curve, const CurveReference& ref, double range_n);

/// Lm = mean tension / breaking strength (-) for a T-N curve; 0 for an S-N curve.
double mean_ratio(const FatigueCurve& curve, const CurveReference& ref);

/// Miner's sum D = sum_i n_i / N(R_i) of counted tension ranges (N), n_i 1 or 1/2.
double miner_damage(std::span<const RainflowCycle> cycles_n, const FatigueCurve& curve,
                    const CurveReference& ref);

/// The narrow-band damage over duration_s of a stationary Gaussian tension with one-sided
/// spectral moments m0 (N^2) and m2 (N^2 rad^2/s^2): D = nu0 T E[R^m] / K, nu0 = sqrt(m2 /
/// m0) / 2 pi the mean up-crossing rate (1/s) and, ranges twice Rayleigh amplitudes,
/// E[S^m] = (2 sqrt(2 m0))^m Gamma(1 + m / 2) (Bendat 1964; DNV-RP-C203 2016, D.1).
double narrow_band_damage(double m0_n2, double m2_n2_rad2_s2, double duration_s,
                          const FatigueCurve& curve, const CurveReference& ref);

/// Fatigue life in years of a damage accumulated over duration_s: duration_s / damage,
/// +infinity for zero damage.
double life_years(double damage, double duration_s);

}  // namespace floatsweep::engine::post
