#include "engine/post/fatigue_curves.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace floatsweep::engine::post {

namespace {

// API RP 2SK, "Design and Analysis of Stationkeeping Systems for Floating Structures", 3rd
// edition, October 2005, section 7 (fatigue), the T-N curves N R^M = K with R the tension
// range over the reference breaking strength.
constexpr const char* kApi2sk = "API RP 2SK";
constexpr const char* kApi2skEdition = "3rd edition, October 2005";
constexpr double kApiChainM = 3.0;            // common studlink and studless chain
constexpr double kApiStudlinkK = 1000.0;      // common studlink chain
constexpr double kApiStudlessK = 316.0;       // common studless (open link) chain
constexpr double kApiSixStrandM = 4.09;       // six/multi-strand wire rope
constexpr double kApiSixStrandLog10K = 3.20;  //   log10 K = 3.20 - 2.79 Lm
constexpr double kApiSixStrandSlope = -2.79;
constexpr double kApiSpiralM = 5.05;       // spiral-strand wire rope
constexpr double kApiSpiralLog10K = 3.25;  //   log10 K = 3.25 - 3.43 Lm
constexpr double kApiSpiralSlope = -3.43;
// Polyester rope: API RP 2SM, 1st edition, March 2001, figure 4.6.7.2, the curve API RP
// 2SK's polyester moorings refer to.
constexpr double kApiPolyesterM = 5.20;
constexpr double kApiPolyesterK = 25000.0;

// DNV-OS-E301 "Position Mooring", October 2010, Ch.2 Sec.2 (fatigue limit state): the S-N
// curves N = a_D S^-m of chain, S the nominal stress range in MPa.
constexpr const char* kDnvE301 = "DNV-OS-E301";
constexpr const char* kDnvE301Edition = "October 2010";
constexpr double kDnvChainM = 3.0;
constexpr double kDnvStudlinkAd = 1.2e11;  // stud chain
constexpr double kDnvStudlessAd = 6.0e10;  // studless chain

}  // namespace

double log10_k(const FatigueCurve& curve, double mean_ratio) {
  return curve.log10_k + curve.log10_k_per_mean_ratio * mean_ratio;
}

double cycles_to_failure(const FatigueCurve& curve, double range, double mean_ratio) {
  if (!(range > 0.0)) return std::numeric_limits<double>::infinity();
  return std::pow(10.0, log10_k(curve, mean_ratio) - curve.m * std::log10(range));
}

const std::vector<FatigueCurve>& standard_curves() {
  static const std::vector<FatigueCurve> curves = [] {
    const auto tn = CurveMeasure::tension_ratio;
    const auto sn = CurveMeasure::stress_mpa;
    return std::vector<FatigueCurve>{
        {"api-2sk-studlink-chain", tn, kApiChainM, std::log10(kApiStudlinkK), 0.0, kApi2sk,
         kApi2skEdition},
        {"api-2sk-studless-chain", tn, kApiChainM, std::log10(kApiStudlessK), 0.0, kApi2sk,
         kApi2skEdition},
        {"api-2sk-six-strand-wire", tn, kApiSixStrandM, kApiSixStrandLog10K, kApiSixStrandSlope,
         kApi2sk, kApi2skEdition},
        {"api-2sk-spiral-strand-wire", tn, kApiSpiralM, kApiSpiralLog10K, kApiSpiralSlope, kApi2sk,
         kApi2skEdition},
        {"api-2sk-polyester", tn, kApiPolyesterM, std::log10(kApiPolyesterK), 0.0, kApi2sk,
         std::string(kApi2skEdition) + " (curve of API RP 2SM, 1st edition, March 2001)"},
        {"dnv-os-e301-studlink-chain", sn, kDnvChainM, std::log10(kDnvStudlinkAd), 0.0, kDnvE301,
         kDnvE301Edition},
        {"dnv-os-e301-studless-chain", sn, kDnvChainM, std::log10(kDnvStudlessAd), 0.0, kDnvE301,
         kDnvE301Edition},
    };
  }();
  return curves;
}

const FatigueCurve* find_curve(std::span<const FatigueCurve> curves, const std::string& name) {
  for (const auto& c : curves)
    if (c.name == name) return &c;
  return nullptr;
}

double chain_nominal_area_m2(double nominal_diameter_m) {
  return 2.0 * std::numbers::pi * nominal_diameter_m * nominal_diameter_m / 4.0;
}

}  // namespace floatsweep::engine::post
