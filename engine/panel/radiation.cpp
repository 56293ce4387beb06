#include "engine/panel/radiation.hpp"

#include <complex>
#include <stdexcept>

#include "engine/panel/frequency_system.hpp"
#include "engine/panel/modes.hpp"

namespace floatsweep::engine::panel {

RadiationCoefficients radiation_coefficients(const Mesh& mesh, double omega, double g, double rho,
                                             const std::vector<core::Vec3>& refs) {
  if (!(omega > 0.0) || !(g > 0.0))
    throw std::invalid_argument("radiation_coefficients: omega and g must be positive");
  const PanelModes modes = panel_modes(mesh, refs);
  const FrequencySystem system(mesh, modes, omega * omega / g);
  const Eigen::MatrixXcd normals = modes.normals.cast<std::complex<double>>();
  const Eigen::MatrixXcd phi = system.potentials(system.sources(normals));
  core::MatX weighted = modes.normals;
  for (int p = 0; p < mesh.size(); ++p)
    weighted.row(p) *= modes.geometry[static_cast<std::size_t>(p)].area_m2;
  const Eigen::MatrixXcd z = -rho * weighted.transpose().cast<std::complex<double>>() * phi;
  return {z.real(), -omega * z.imag()};
}

}  // namespace floatsweep::engine::panel
