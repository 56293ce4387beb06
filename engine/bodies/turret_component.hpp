#pragma once
// The turret's bearing and the turntable's own inertia (docs/theory.md section 5b). The
// turntable's yaw phi (rad) is one unknown of the bodies' block; its lines act on it through
// their mounts (mount.hpp). The bearing joins it to the hull about the turret's vertical axis
// with the moment, on the turntable (the hull gets its reaction),
//   M_b = c theta' + M_f theta' / sqrt(theta'^2 + w_e^2),   theta = phi - psi
// (linear damping c, N m s/rad; friction moment M_f, N m, regularised below the slip rate
// w_e = kBearingSlipRate_rad_s as the sea floor's friction is), in dynamics only: in statics
// the bearing turns freely, as the floor's friction is left out of statics. Residuals:
//   row phi:  I_t phi'' + M_b       row psi (the hull's yaw):  -M_b
// with I_t the turntable's yaw inertia about its axis (its mass and the rest of its inertia
// belong to the hull's). Exact virtual work of the bearing's pair of moments: it acts
// through the bearing angle theta, whatever the hull's roll and pitch.

#include <string>

#include "engine/system/component.hpp"

namespace floatsweep::engine::bodies {

/// Relative rate below which the bearing's friction is regularised (viscous), rad/s: a
/// tenth of the ~1e-2 rad/s of a hull weathervaning in a slowly varying storm (99.5 % of the
/// friction moment at 1e-2 rad/s). A sharper law starves Newton: at 1e-4 rad/s a light
/// turntable's row is a near step in its rate, and Newton from the predictor overshoots it
/// (docs/validation.md, turret); `bearing.slip_rate` sets another.
inline constexpr double kBearingSlipRate_rad_s = 1e-3;

struct BearingProperties {
  double inertia_zz_kg_m2 = 0.0;     ///< I_t, >= 0 (0: the turntable's row is algebraic)
  double damping_n_m_s_rad = 0.0;    ///< c, >= 0
  double friction_moment_n_m = 0.0;  ///< M_f, >= 0
  double slip_rate_rad_s = kBearingSlipRate_rad_s;  ///< w_e, > 0
};

class TurretComponent : public system::Component {
 public:
  /// hull_offset: the hull's first coordinate; turret_offset: the turntable's yaw.
  /// Throws std::invalid_argument for a negative property.
  TurretComponent(std::string name, int hull_offset, int turret_offset, BearingProperties p);

  const std::string& name() const override { return name_; }
  void assemble(const system::State& s, system::Assembly& out) const override;

  int hull_offset() const { return hull_offset_; }
  int turret_offset() const { return turret_offset_; }
  /// The bearing's moment on the turntable at the rates v (N m): M_b above (0 at rest).
  double bearing_moment(const core::VecX& v) const;

 private:
  std::string name_;
  int hull_offset_, turret_offset_;
  BearingProperties p_;
};

}  // namespace floatsweep::engine::bodies
