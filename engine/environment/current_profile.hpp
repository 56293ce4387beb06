#pragma once
// Current speed against depth, piecewise linear, one heading (docs/input-reference.md `current`).

#include <vector>

#include "engine/core/types.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::environment {

/// A current profile: linear interpolation of [depth, speed] points, depth positive down.
/// Above the first point (and above z = 0) the first point's speed (the surface speed when
/// the profile starts at depth 0); below the last point the last speed. No points: no current.
class CurrentProfile {
 public:
  /// No current.
  CurrentProfile() = default;
  /// Throws core::InputError if the depths are not strictly increasing (the case reader
  /// checks this first).
  explicit CurrentProfile(const model::Current& current);

  /// Speed, m/s, at a depth below the surface (m, positive down; negative = above z = 0).
  double speed_at_depth(double depth_m) const;
  /// Current velocity, m/s, at global height z (m, up; z = 0 the mean surface): horizontal,
  /// along the heading (towards which the current flows, CCW from +x).
  core::Vec3 velocity(double z_m) const;

  /// The profile's depths (m, positive down, strictly increasing): where its slope changes.
  const std::vector<double>& depths_m() const { return depths_m_; }
  /// True without points (no current).
  bool empty() const { return depths_m_.empty(); }
  /// Direction towards which the current flows, degrees CCW from +x.
  double heading_deg() const { return heading_deg_; }

 private:
  std::vector<double> depths_m_;
  std::vector<double> speeds_m_s_;
  double heading_deg_ = 0.0;
  double cos_heading_ = 1.0;
  double sin_heading_ = 0.0;
};

}  // namespace floatsweep::engine::environment
