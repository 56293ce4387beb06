#include "engine/post/damage.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace floatsweep::engine::post {

bool reference_fits(const FatigueCurve& curve, const CurveReference& ref) {
  return curve.measure == CurveMeasure::tension_ratio ? ref.breaking_strength_n > 0.0
                                                      : ref.area_m2 > 0.0;
}

double curve_range(const FatigueCurve& curve, const CurveReference& ref, double range_n) {
  if (!reference_fits(curve, ref))
    throw std::invalid_argument("fatigue curve " + curve.name + " needs " +
                                (curve.measure == CurveMeasure::tension_ratio
                                     ? "a positive reference breaking strength"
                                     : "a positive nominal area"));
  // S-N curves take MPa: N / m^2 * 1e-6.
  return curve.measure == CurveMeasure::tension_ratio ? range_n / ref.breaking_strength_n
                                                      : range_n / ref.area_m2 * 1e-6;
}

double mean_ratio(const FatigueCurve& curve, const CurveReference& ref) {
  if (curve.measure != CurveMeasure::tension_ratio || !(ref.breaking_strength_n > 0.0)) return 0.0;
  return ref.mean_tension_n / ref.breaking_strength_n;
}

double miner_damage(std::span<const RainflowCycle> cycles_n, const FatigueCurve& curve,
                    const CurveReference& ref) {
  const double scale = curve_range(curve, ref, 1.0);
  const double lk = log10_k(curve, mean_ratio(curve, ref));
  // n / N = n R^m / K, summed with one pow per cycle and K divided once.
  double sum = 0.0;
  for (const auto& c : cycles_n) {
    if (c.range > 0.0) sum += c.count * std::pow(c.range * scale, curve.m);
  }
  return sum * std::pow(10.0, -lk);
}

double narrow_band_damage(double m0_n2, double m2_n2_rad2_s2, double duration_s,
                          const FatigueCurve& curve, const CurveReference& ref) {
  if (!(m0_n2 > 0.0) || !(m2_n2_rad2_s2 > 0.0)) return 0.0;
  const double nu0_hz = std::sqrt(m2_n2_rad2_s2 / m0_n2) / (2.0 * std::numbers::pi);
  const double sigma_r = curve_range(curve, ref, std::sqrt(m0_n2));
  const double expected_rm =
      std::pow(2.0 * std::sqrt(2.0) * sigma_r, curve.m) * std::tgamma(1.0 + curve.m / 2.0);
  return nu0_hz * duration_s * expected_rm *
         std::pow(10.0, -log10_k(curve, mean_ratio(curve, ref)));
}

double life_years(double damage, double duration_s) {
  if (!(damage > 0.0)) return std::numeric_limits<double>::infinity();
  return duration_s / damage / kSecondsPerYear;
}

}  // namespace floatsweep::engine::post
