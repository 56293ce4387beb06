#include "engine/environment/current_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/core/errors.hpp"

namespace floatsweep::engine::environment {

CurrentProfile::CurrentProfile(const model::Current& current) : heading_deg_(current.heading_deg) {
  for (std::size_t i = 0; i < current.profile.size(); ++i) {
    const auto& p = current.profile[i];
    if (i > 0 && !(p.depth_m > depths_m_.back()))
      throw core::InputError({{}, 0, 0, "environment.current.profile[" + std::to_string(i) + "]"},
                             "depths strictly increasing", std::to_string(p.depth_m) + " m");
    depths_m_.push_back(p.depth_m);
    speeds_m_s_.push_back(p.speed_m_s);
  }
  const double beta = heading_deg_ * std::numbers::pi / 180.0;
  cos_heading_ = std::cos(beta);
  sin_heading_ = std::sin(beta);
}

double CurrentProfile::speed_at_depth(double depth_m) const {
  if (depths_m_.empty()) return 0.0;
  if (depth_m <= depths_m_.front()) return speeds_m_s_.front();
  if (depth_m >= depths_m_.back()) return speeds_m_s_.back();
  // First point strictly deeper than depth_m; its predecessor is at or above it.
  const auto upper = std::upper_bound(depths_m_.begin(), depths_m_.end(), depth_m);
  const auto i = static_cast<std::size_t>(upper - depths_m_.begin());
  const double d0 = depths_m_[i - 1], d1 = depths_m_[i];
  const double s = (depth_m - d0) / (d1 - d0);
  return speeds_m_s_[i - 1] + s * (speeds_m_s_[i] - speeds_m_s_[i - 1]);
}

core::Vec3 CurrentProfile::velocity(double z_m) const {
  // Above the mean surface the surface speed (depth clamped to 0).
  const double v = speed_at_depth(std::max(0.0, -z_m));
  return core::Vec3(v * cos_heading_, v * sin_heading_, 0.0);
}

}  // namespace floatsweep::engine::environment
