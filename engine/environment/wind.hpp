#pragma once
// Wind speed records at the reference height: a mean plus a random-phase sum of gust
// harmonics drawn from the API or NPD spectrum (docs/environment.md, "Wind").

#include <vector>

#include "engine/core/types.hpp"
#include "engine/environment/random_components.hpp"
#include "engine/environment/wind_spectrum.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::environment {

/// How a gust record is discretised. The defaults cover periods from about 3 hours to 1 s.
struct WindRecordOptions {
  int components = 200;      ///< number of harmonics
  double f_min_hz = 1.0e-4;  ///< lower end of the range, Hz
  double f_max_hz = 1.0;     ///< upper end of the range, Hz
  /// Logarithmic bins by default: the gust spectra span four decades and the slow-drift
  /// resonances of moored bodies (periods of 100 to 300 s) need fine low-frequency bins.
  BinSpacing spacing = BinSpacing::logarithmic;
  double api_peak_factor = kApiPeakFactorTypical;  ///< a in f_p = a U(z)/z (api only)
};

/// One gust harmonic: amplitude cos(2 pi f t + phase).
struct WindComponent {
  double frequency_hz = 0.0;   ///< f_j, Hz, inside its bin
  double amplitude_m_s = 0.0;  ///< sqrt(2 S(f_j) df_j), m/s
  double phase_rad = 0.0;      ///< phase at t = 0, rad
};

/// The longitudinal wind speed at the reference height, as a function of time:
///   U(t) = U_mean + sum_j b_j cos(2 pi f_j t + phase_j),
/// with U_mean = model::Wind::speed_m_s (the 1-hour mean at reference_height_m). Frequencies
/// and phases are drawn as for the waves (random_components.hpp, seeded by Wind::seed), one
/// frequency uniformly inside each bin. `constant`: U(t) = U_mean; `none`: U(t) = 0.
class WindRecord {
 public:
  /// No wind.
  WindRecord() = default;
  /// Throws core::InputError on a bad range or count in `options`.
  explicit WindRecord(const model::Wind& wind, const WindRecordOptions& options = {});

  /// Wind speed at the reference height, m/s, at time t (s).
  double speed(double t_s) const;
  /// speed(t) along the heading (towards which the wind blows), horizontal, m/s.
  core::Vec3 velocity(double t_s) const;

  /// The 1-hour mean at the reference height, m/s.
  double mean_speed() const { return mean_speed_m_s_; }
  /// The 1-hour mean at height z (m > 0), m/s, by the spectrum's own standard: API RP 2A-WSD
  /// power law for `api`, ISO 19901-1 log law for `npd`, uniform for `constant`.
  double mean_speed_at(double z_m) const;
  /// The target one-sided spectrum at the reference height, m^2/s^2/Hz (0 unless api/npd).
  double spectrum(double f_hz) const;
  /// Variance of the discretised gust, sum b_j^2 / 2, m^2/s^2.
  double discretised_variance() const;

  /// The gust harmonics, in increasing frequency (empty for constant and none).
  const std::vector<WindComponent>& components() const { return components_; }
  /// The spectrum the record was made from.
  model::WindSpectrum kind() const { return kind_; }
  /// Height of the record, m above the mean surface.
  double reference_height_m() const { return reference_height_m_; }
  /// Direction towards which the wind blows, degrees CCW from +x.
  double heading_deg() const { return heading_deg_; }

 private:
  model::WindSpectrum kind_ = model::WindSpectrum::none;
  double mean_speed_m_s_ = 0.0;
  double reference_height_m_ = 10.0;
  double heading_deg_ = 0.0;
  double u10_m_s_ = 0.0;  ///< the profile's speed at 10 m (U10 for api, U0 for npd)
  double api_peak_factor_ = kApiPeakFactorTypical;
  double cos_heading_ = 1.0;
  double sin_heading_ = 0.0;
  std::vector<WindComponent> components_;
};

}  // namespace floatsweep::engine::environment
