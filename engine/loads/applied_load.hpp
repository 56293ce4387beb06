#pragma once
// Loads given in the case at a body's reference point, global axes (N, N m): constant,
// harmonic a cos(2 pi t / T + phase), or a time series interpolated linearly in time.
// The static equilibrium takes each load's mean; a dynamic run applies
// mean + ramp(t) (load(t) - mean), so the varying part is ramped in and the mean is not.

#include <vector>

#include "engine/core/types.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::loads {

/// Smooth ramp from 0 at t = 0 to 1 at t = ramp_s: 1/2 (1 - cos(pi t / ramp_s)); 1 if ramp_s = 0.
double ramp_factor(double t_s, double ramp_s);

class AppliedLoad {
 public:
  /// Throws core::InputError (at the load's location) when a time series does not cover
  /// [0, duration_s].
  AppliedLoad(const model::AppliedLoad& spec, double duration_s);

  /// Mean over the series (time series: trapezoidal over its span), N and N m.
  const core::Vec6& mean() const { return mean_; }
  /// The load at time t (s), before ramping.
  core::Vec6 at(double t_s) const;

 private:
  model::AppliedLoad spec_;
  core::Vec6 mean_ = core::Vec6::Zero();
};

/// Sum of a body's loads at t with the varying part scaled by ramp (0..1).
core::Vec6 total_load(const std::vector<AppliedLoad>& loads, double t_s, double ramp);

}  // namespace floatsweep::engine::loads
