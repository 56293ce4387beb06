#include "engine/lines/node_loads.hpp"

namespace floatsweep::engine::lines {

NodeLoadTerms node_load_terms(const NodeLoad& p, const Vec3& r_t, const Vec3& r_tt, const Vec3& u_f,
                              const Vec3& a_f, bool statics) {
  NodeLoadTerms out;
  out.residual = Vec3(0.0, 0.0, p.weight_in_water_n);
  if (!statics) {
    out.mass_kg = p.mass_kg + p.added_mass_kg;
    out.residual += out.mass_kg * r_tt - (p.added_mass_kg + p.displaced_mass_kg) * a_f;
  }
  if (p.drag_n_s2_m2 > 0.0) {
    const Vec3 u = statics ? u_f : Vec3(u_f - r_t);
    const double speed = u.norm();
    out.residual -= p.drag_n_s2_m2 * speed * u;
    // d(-k |u| u)/dr_t = k (|u| I + u u^T / |u|); zero at rest relative to the water
    if (!statics && speed > 0.0) {
      out.damping = p.drag_n_s2_m2 * (speed * core::Mat3::Identity() + (u / speed) * u.transpose());
    }
  }
  return out;
}

}  // namespace floatsweep::engine::lines
