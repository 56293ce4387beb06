#pragma once
// Fatigue curves of mooring components: the number of cycles N to failure at a constant
// range, N = K R^-m. A T-N curve (API RP 2SK) takes R = tension range / reference breaking
// strength (-); an S-N curve (DNV-OS-E301) takes R = S, the nominal stress range in MPa
// (tension range / nominal area). Each built-in curve records its standard and edition.

#include <span>
#include <string>
#include <vector>

namespace floatsweep::engine::post {

/// What a curve's R is.
enum class CurveMeasure {
  tension_ratio,  ///< T-N: tension range / reference breaking strength (-)
  stress_mpa      ///< S-N: tension range / nominal area, MPa
};

struct FatigueCurve {
  std::string name;  ///< e.g. "api-2sk-studless-chain"
  CurveMeasure measure = CurveMeasure::tension_ratio;
  double m = 3.0;  ///< inverse slope (-)
  /// log10 K at zero mean load: K in cycles (T-N) or cycles MPa^m (S-N, DNV's a_D).
  double log10_k = 0.0;
  /// d log10 K / d Lm, Lm the mean tension over the reference breaking strength (API RP 2SK
  /// wire ropes); 0 for curves without a mean-load effect.
  double log10_k_per_mean_ratio = 0.0;
  std::string standard;  ///< e.g. "API RP 2SK"; "user" for a curve from a file
  std::string edition;   ///< e.g. "3rd edition, October 2005"; the file for a user curve
};

/// log10 K at the mean-load ratio lm (-).
double log10_k(const FatigueCurve& curve, double mean_ratio);

/// Cycles to failure at a constant range R (curve units: see CurveMeasure) and mean-load
/// ratio lm; +infinity for R <= 0.
double cycles_to_failure(const FatigueCurve& curve, double range, double mean_ratio = 0.0);

/// The built-in curves: API RP 2SK T-N curves of studlink and studless chain, six-strand
/// and spiral-strand wire rope and polyester rope; DNV-OS-E301 S-N curves of studlink and
/// studless chain.
const std::vector<FatigueCurve>& standard_curves();

/// The curve named `name` among `curves`, or nullptr.
const FatigueCurve* find_curve(std::span<const FatigueCurve> curves, const std::string& name);

/// The nominal area of a chain of nominal (bar) diameter d_m for DNV-OS-E301's S-N curves:
/// both legs of a link, 2 pi d^2 / 4 (m^2).
double chain_nominal_area_m2(double nominal_diameter_m);

}  // namespace floatsweep::engine::post
