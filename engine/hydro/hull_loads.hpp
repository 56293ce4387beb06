#pragma once
// Wind and current loads on a hull, from the relative velocity of the fluid past the body's
// slow horizontal motion (docs/theory.md section 10):
// - table model (OCIMF style), with the relative heading theta of the flow in body axes
//   (the direction the fluid moves, counter-clockwise from the body's x axis) and |V| its speed:
//     wind:    Fx = q Cx(theta) A_frontal, Fy = q Cy(theta) A_lateral, Mz = q Cmz(theta) A_lateral
//     L current: Fx = q Cx(theta) L T,       Fy = q Cy(theta) L T,       Mz = q Cmz(theta) L^2 T
//   with q = rho |V|^2 / 2 (the dissertation's eqs. 9.4-9.5 for the current); a table from 0 to
//   180 deg is mirrored for a hull symmetric about its centreline (Cx even, Cy and Cmz odd);
// - coefficient model: F = c |V| V along the relative flow, applied at `centre` (body axes);
// - morison model (current only): normal drag on strips along the body's z axis, from the
//   profile at each point's depth and the point's own velocity (hydro/morison_strips.hpp).
// Wind speed: the gust record at the reference height (environment/wind.hpp); current speed:
// the profile's surface value (environment/current_profile.hpp), or its value at each strip
// point's depth. The current is steady: no ramp, and statics see all of it. Body axes force, mapped
// to the generalised coordinates by virtual work.

#include <optional>
#include <string>

#include "engine/environment/current_profile.hpp"
#include "engine/environment/wind.hpp"
#include "engine/model/model.hpp"
#include "engine/system/component.hpp"

namespace floatsweep::engine::hydro {

/// Coefficients (cx, cy, cmz) at relative heading theta (deg, any value), linear in angle.
Eigen::Vector3d hull_coefficients(const model::HullLoad& h, double theta_deg);

/// Body-axes surge, sway force and yaw moment (N, N m) for a relative flow velocity
/// (m/s, body axes, horizontal) of a fluid of density rho (kg/m^3), for wind (`is_wind`) or
/// current scaling of the table model.
Eigen::Vector3d hull_table_load(const model::HullLoad& h, bool is_wind, double rho_kg_m3,
                                const Eigen::Vector2d& v_rel_body_m_s);

class HullLoadComponent : public system::Component {
 public:
  HullLoadComponent(std::string name, int offset, const model::Body& body,
                    const model::Environment& env);
  const std::string& name() const override { return name_; }
  void assemble(const system::State& s, system::Assembly& out) const override;

 private:
  core::Vec6 generalised_load(const core::Vec6& q, const core::Vec6& v, double t_s, double ramp,
                              bool statics) const;

  std::string name_;
  int offset_;
  model::HullLoad wind_, current_;
  double rho_air_, rho_water_;
  std::optional<environment::WindRecord> wind_record_;
  std::optional<environment::CurrentProfile> current_profile_;
};

}  // namespace floatsweep::engine::hydro
