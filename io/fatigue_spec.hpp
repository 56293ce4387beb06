#pragma once
// The `fatigue` mapping of a line type or connection (a case-file extension): which fatigue
// curve `floatsweep post fatigue` uses for it, and what turns its tension ranges into the
// curve's measure. Post-processing input only: the analysis never reads it.

#include <optional>
#include <string>

#include "engine/core/errors.hpp"

namespace floatsweep::io {

struct FatigueSpec {
  std::string curve;  ///< a built-in curve's name (engine/post/fatigue_curves) or a file's
  /// T-N curves: the reference breaking strength, N (default: the component's mbl).
  std::optional<double> reference_breaking_strength_n;
  /// S-N curves of chain: the nominal bar diameter, m (area 2 pi d^2 / 4).
  std::optional<double> nominal_diameter_m;
  /// S-N curves: the nominal area, m^2 (instead of nominal_diameter_m).
  std::optional<double> area_m2;
  core::SourceLocation where;
};

}  // namespace floatsweep::io
