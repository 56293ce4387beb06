#include "engine/environment/wind.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "engine/core/errors.hpp"

namespace floatsweep::engine::environment {

WindRecord::WindRecord(const model::Wind& wind, const WindRecordOptions& options)
    : kind_(wind.spectrum),
      mean_speed_m_s_(wind.spectrum == model::WindSpectrum::none ? 0.0 : wind.speed_m_s),
      reference_height_m_(wind.reference_height_m),
      heading_deg_(wind.heading_deg),
      api_peak_factor_(options.api_peak_factor) {
  if (!(reference_height_m_ > 0.0))
    throw core::InputError({{}, 0, 0, "environment.wind.reference_height"}, "a positive height",
                           std::to_string(reference_height_m_));
  const double beta = heading_deg_ * std::numbers::pi / 180.0;
  cos_heading_ = std::cos(beta);
  sin_heading_ = std::sin(beta);
  switch (kind_) {
    case model::WindSpectrum::none:
    case model::WindSpectrum::constant:
      u10_m_s_ = mean_speed_m_s_;
      return;
    case model::WindSpectrum::api:
      // U(z_r) = U10 (z_r/10)^0.125 inverted; api_mean_speed(x, 10) == x, so this is exact.
      u10_m_s_ = mean_speed_m_s_ / api_mean_speed(1.0, reference_height_m_);
      break;
    case model::WindSpectrum::npd:
      u10_m_s_ = npd_u0_from_mean_speed(mean_speed_m_s_, reference_height_m_);
      break;
  }
  const auto drawn = draw_components(options.f_min_hz, options.f_max_hz, options.components,
                                     options.spacing, wind.seed);
  components_.reserve(drawn.size());
  for (const auto& d : drawn)
    components_.push_back(
        {d.frequency, std::sqrt(2.0 * spectrum(d.frequency) * d.bin_width), d.phase_rad});
}

double WindRecord::speed(double t_s) const {
  double u = mean_speed_m_s_;
  for (const auto& c : components_)
    u += c.amplitude_m_s * std::cos(2.0 * std::numbers::pi * c.frequency_hz * t_s + c.phase_rad);
  return u;
}

core::Vec3 WindRecord::velocity(double t_s) const {
  const double u = speed(t_s);
  return core::Vec3(u * cos_heading_, u * sin_heading_, 0.0);
}

double WindRecord::mean_speed_at(double z_m) const {
  switch (kind_) {
    case model::WindSpectrum::api:
      return api_mean_speed(u10_m_s_, z_m);
    case model::WindSpectrum::npd:
      return npd_mean_speed(u10_m_s_, z_m);
    case model::WindSpectrum::none:
    case model::WindSpectrum::constant:
      break;
  }
  return mean_speed_m_s_;
}

double WindRecord::spectrum(double f_hz) const {
  switch (kind_) {
    case model::WindSpectrum::api:
      return api_spectrum(f_hz, mean_speed_m_s_, reference_height_m_, api_peak_factor_);
    case model::WindSpectrum::npd:
      return npd_spectrum(f_hz, u10_m_s_, reference_height_m_);
    case model::WindSpectrum::none:
    case model::WindSpectrum::constant:
      break;
  }
  return 0.0;
}

double WindRecord::discretised_variance() const {
  double v = 0.0;
  for (const auto& c : components_) v += 0.5 * c.amplitude_m_s * c.amplitude_m_s;
  return v;
}

}  // namespace floatsweep::engine::environment
