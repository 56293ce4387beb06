#include "engine/loads/applied_load.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace floatsweep::engine::loads {

double ramp_factor(double t_s, double ramp_s) {
  if (ramp_s <= 0.0 || t_s >= ramp_s) return 1.0;
  if (t_s <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t_s / ramp_s));
}

AppliedLoad::AppliedLoad(const model::AppliedLoad& spec, double duration_s) : spec_(spec) {
  switch (spec_.kind) {
    case model::AppliedLoadKind::constant:
      mean_ = spec_.value;
      break;
    case model::AppliedLoadKind::harmonic:
      mean_.setZero();
      break;
    case model::AppliedLoadKind::time_series: {
      const auto& t = spec_.time_s;
      if (t.size() < 2) {
        throw core::InputError(spec_.where, "a time series of at least 2 rows",
                               std::to_string(t.size()) + " rows");
      }
      // A silent hold or extrapolation past the data would invent a load: refuse it.
      const double tol = 1e-9 * std::max(1.0, duration_s);
      if (t.front() > tol || t.back() < duration_s - tol) {
        std::ostringstream found;
        found << "a series from " << t.front() << " s to " << t.back() << " s";
        std::ostringstream expected;
        expected << "a time series covering the analysis, 0 s to " << duration_s << " s";
        throw core::InputError(spec_.where, expected.str(), found.str());
      }
      core::Vec6 integral = core::Vec6::Zero();
      for (std::size_t i = 1; i < t.size(); ++i) {
        integral += 0.5 * (t[i] - t[i - 1]) * (spec_.series[i] + spec_.series[i - 1]);
      }
      mean_ = integral / (t.back() - t.front());
      break;
    }
  }
}

core::Vec6 AppliedLoad::at(double t_s) const {
  switch (spec_.kind) {
    case model::AppliedLoadKind::constant:
      return spec_.value;
    case model::AppliedLoadKind::harmonic:
      return spec_.value *
             std::cos(2.0 * std::numbers::pi * t_s / spec_.period_s + spec_.phase_rad);
    case model::AppliedLoadKind::time_series: {
      const auto& t = spec_.time_s;
      if (t_s <= t.front()) return spec_.series.front();
      if (t_s >= t.back()) return spec_.series.back();
      const auto it = std::upper_bound(t.begin(), t.end(), t_s);
      const std::size_t i = static_cast<std::size_t>(it - t.begin());
      const double w = (t_s - t[i - 1]) / (t[i] - t[i - 1]);
      return (1.0 - w) * spec_.series[i - 1] + w * spec_.series[i];
    }
  }
  return core::Vec6::Zero();
}

core::Vec6 total_load(const std::vector<AppliedLoad>& loads, double t_s, double ramp) {
  core::Vec6 sum = core::Vec6::Zero();
  for (const auto& l : loads) sum += l.mean() + ramp * (l.at(t_s) - l.mean());
  return sum;
}

}  // namespace floatsweep::engine::loads
