#pragma once
// Linear (Airy) wave kinematics in finite depth, long-crested, for lines and Morison members.
//
// Frame (docs/environment.md): z up, z = 0 the mean free surface, sea floor at z = -h. The waves
// travel TOWARDS the heading beta, counter-clockwise from +x. Phase convention:
//   eta(x, y, t) = sum_j a_j cos(omega_j t - k_j (x cos beta + y sin beta) + phase_j),
// so at the origin eta = Re sum_j A_j e^{i omega_j t} with A_j = a_j e^{i phase_j}: the same
// complex amplitude the first-order force Re{A X e^{i omega t}} multiplies (X per unit
// amplitude, phase referred to the origin). Per component, with theta_j the argument above,
//   u_h = a omega cosh k(z+h) / sinh kh cos theta   (along the heading)
//   w   = -a omega sinh k(z+h) / sinh kh sin theta  (= d eta / dt at z = 0)
// and the local accelerations are their time derivatives. The depth factors are evaluated
// in exponential form (never overflowing, exact in deep water).
//
// velocity() and acceleration() apply Wheeler stretching over the whole wetted column
// (DNV-RP-C205 3.2.3): a point at -h <= z <= eta(x, y, t) takes the linear kinematics at
//   z' = h (z - eta) / (h + eta),
// which maps the instantaneous surface to z' = 0 and the sea floor to itself. Above eta (in
// air) and below the sea floor they are zero. linear_velocity() and linear_acceleration()
// are the plain, unstretched Airy field (the reference for tests and for z <= 0 uses).

#include <vector>

#include "engine/core/types.hpp"
#include "engine/environment/wave_components.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::environment {

/// Particle velocity (m/s) and local acceleration (m/s^2) at one point.
struct Kinematics {
  core::Vec3 velocity = core::Vec3::Zero();
  core::Vec3 acceleration = core::Vec3::Zero();
};

/// A long-crested linear wave field: its components, heading and water depth.
class WaveField {
 public:
  /// Calm water: no components, everything zero.
  WaveField() = default;
  /// @param components harmonics (discretise() makes them for a model::Waves)
  /// @param heading_deg direction of travel, degrees CCW from +x
  /// @param water_depth_m h, m (> 0; +infinity for deep water)
  WaveField(std::vector<WaveComponent> components, double heading_deg, double water_depth_m);

  /// Surface elevation, m, at horizontal position (x, y) m and time t s.
  double elevation(double x_m, double y_m, double t_s) const;
  /// Wheeler-stretched particle velocity, m/s; zero above the surface and below the floor.
  core::Vec3 velocity(double x_m, double y_m, double z_m, double t_s) const;
  /// Wheeler-stretched local particle acceleration (d/dt at a fixed point of the linear
  /// field), m/s^2; zero above the surface and below the floor.
  core::Vec3 acceleration(double x_m, double y_m, double z_m, double t_s) const;
  /// Both of the above in one pass (one elevation sum, one kinematics sum).
  Kinematics kinematics(double x_m, double y_m, double z_m, double t_s) const;

  /// Unstretched Airy velocity, m/s, at any z >= -h (above z = 0 the analytic continuation
  /// of the formulas, growing like e^{kz}); zero below the floor.
  core::Vec3 linear_velocity(double x_m, double y_m, double z_m, double t_s) const;
  /// Unstretched Airy local acceleration, m/s^2; as linear_velocity for the range of z.
  core::Vec3 linear_acceleration(double x_m, double y_m, double z_m, double t_s) const;

  /// The harmonics, in the order given.
  const std::vector<WaveComponent>& components() const { return components_; }
  /// Direction of travel, degrees CCW from +x.
  double heading_deg() const { return heading_deg_; }
  /// h, m.
  double water_depth_m() const { return depth_m_; }
  /// True without components (no waves).
  bool calm() const { return components_.empty(); }

 private:
  /// Velocity and acceleration of the linear field at z in [-h, ...), in one pass.
  void linear_kinematics(double x_m, double y_m, double z_m, double t_s, core::Vec3* velocity,
                         core::Vec3* acceleration) const;
  /// z' of Wheeler stretching; false when the point is dry or below the floor.
  bool stretched_z(double x_m, double y_m, double z_m, double t_s, double* z_stretched) const;

  std::vector<WaveComponent> components_;
  double heading_deg_ = 0.0;
  double depth_m_ = 1.0;
  double cos_heading_ = 1.0;
  double sin_heading_ = 0.0;
};

/// The wave field of an environment: discretise(env.waves, ...) at env.waves.heading_deg.
WaveField make_wave_field(const model::Environment& env);

}  // namespace floatsweep::engine::environment
