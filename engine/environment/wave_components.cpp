#include "engine/environment/wave_components.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "engine/core/errors.hpp"
#include "engine/environment/random_components.hpp"
#include "engine/environment/wave_spectrum.hpp"

namespace floatsweep::engine::environment {

std::vector<WaveComponent> discretise(const model::Waves& waves, double water_depth_m,
                                      double g_m_s2) {
  std::vector<WaveComponent> out;
  switch (waves.spectrum) {
    case model::WaveSpectrum::none:
      return out;
    case model::WaveSpectrum::regular: {
      if (!(waves.period_s > 0.0))
        throw core::InputError({{}, 0, 0, "environment.waves.period"}, "a positive period",
                               std::to_string(waves.period_s));
      const double omega = 2.0 * std::numbers::pi / waves.period_s;
      out.push_back({omega, 0.5 * waves.height_m, 0.0, wavenumber(omega, water_depth_m, g_m_s2)});
      return out;
    }
    case model::WaveSpectrum::jonswap:
    case model::WaveSpectrum::pierson_moskowitz:
      break;
  }
  if (!(waves.tp_s > 0.0))
    throw core::InputError({{}, 0, 0, "environment.waves.tp"}, "a positive peak period",
                           std::to_string(waves.tp_s));
  // Pierson-Moskowitz is gamma = 1, exact in both normalisations.
  const double gamma = waves.spectrum == model::WaveSpectrum::jonswap ? waves.gamma : 1.0;
  const JonswapSpectrum spectrum(waves.hs_m, waves.tp_s, gamma, waves.normalisation);
  const auto drawn = draw_components(waves.omega_min_rad_s, waves.omega_max_rad_s, waves.components,
                                     BinSpacing::linear, waves.seed);
  out.reserve(drawn.size());
  for (const auto& d : drawn) {
    const double s = spectrum(d.frequency);
    out.push_back({d.frequency, std::sqrt(2.0 * s * d.bin_width), d.phase_rad,
                   wavenumber(d.frequency, water_depth_m, g_m_s2)});
  }
  return out;
}

}  // namespace floatsweep::engine::environment
