#include "engine/panel/free_surface_panel.hpp"

#include "engine/panel/source_panel.hpp"

namespace floatsweep::engine::panel {

WaveGreen wave_panel_integral(const std::array<core::Vec3, 4>& c, const PanelGeometry& panel,
                              const core::Vec3& x, double k) {
  WaveGreen out{Complex(0.0), Vec3c::Zero()};
  if (!(k > 0.0)) return out;
  const core::Vec3 image(x.x(), x.y(), -x.z());
  const PanelMap map(c);
  const int split = (image - panel.centroid).norm() < kWaveNear * panel.radius_m ? 2 : 1;
  const double part = 1.0 / split;
  for (int a = 0; a < split; ++a)
    for (int b = 0; b < split; ++b)
      for (double gu : kGauss2)
        for (double gv : kGauss2) {
          const double u = (a + gu) * part, v = (b + gv) * part;
          const double ds = 0.25 * part * part * map.area_vector(u, v).norm();
          const WaveGreen g = wave_green(x, map.point(u, v), k);
          out.value += ds * g.value;
          out.gradient += ds * g.gradient;
        }
  return out;
}

FreeSurfaceInfluence free_surface_influence(const std::array<core::Vec3, 4>& c,
                                            const PanelGeometry& panel, const core::Vec3& x,
                                            double k, bool own) {
  const SourceInfluence rankine = rankine_with_image(c, x, 1.0, own ? &panel : nullptr);
  const WaveGreen wave = wave_panel_integral(c, panel, x, k);
  return {rankine.potential + wave.value, rankine.velocity.cast<Complex>() + wave.gradient};
}

}  // namespace floatsweep::engine::panel
