#include "engine/panel/incident_wave.hpp"

#include <cmath>

namespace floatsweep::engine::panel {

IncidentWave incident_wave(const core::Vec3& x, double omega, double g, double beta) {
  const double k = omega * omega / g;
  const double c = std::cos(beta), s = std::sin(beta);
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> phi =
      i * (g / omega) * std::exp(std::complex<double>(k * x.z(), -k * (x.x() * c + x.y() * s)));
  IncidentWave out;
  out.potential = phi;
  out.velocity = Eigen::Vector3cd(-i * k * c * phi, -i * k * s * phi, k * phi);
  return out;
}

}  // namespace floatsweep::engine::panel
