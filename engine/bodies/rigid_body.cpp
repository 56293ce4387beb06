#include "engine/bodies/rigid_body.hpp"

#include "engine/bodies/rotation.hpp"

namespace floatsweep::engine::bodies {

core::Mat6 rigid_body_mass_matrix(double mass_kg, const core::Vec3& cog_m,
                                  const core::Mat3& inertia_cog_kg_m2) {
  const core::Mat3 c = skew(cog_m);
  core::Mat6 m;
  m.topLeftCorner<3, 3>() = mass_kg * core::Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass_kg * c;
  m.bottomLeftCorner<3, 3>() = mass_kg * c;
  m.bottomRightCorner<3, 3>() = inertia_cog_kg_m2 - mass_kg * c * c;
  return m;
}

BodyVelocityMap body_velocity_map(const core::Vec6& q, const core::Vec6& qdot) {
  const EulerAngles a{q(3), q(4), q(5)};
  const core::Mat3 rt = rotation_matrix(a).transpose();
  const core::Mat3 eb = body_rate_matrix(a);
  const auto deb = body_rate_matrix_derivatives(a);
  BodyVelocityMap map;
  map.J.setZero();
  map.J.topLeftCorner<3, 3>() = rt;
  map.J.bottomRightCorner<3, 3>() = eb;
  const core::Vec3 v_b = rt * qdot.head<3>();
  const core::Vec3 w_b = eb * qdot.tail<3>();
  // d(R^T)/dt xdot = -omega_b x v_b, because dR/dt = R [omega_b]x.
  map.jdot_qdot.head<3>() = -w_b.cross(v_b);
  map.jdot_qdot.tail<3>() = (deb[0] * qdot(3) + deb[1] * qdot(4)) * qdot.tail<3>();
  return map;
}

core::Vec6 inertial_force(const core::Mat6& mass_body, const core::Vec6& q, const core::Vec6& qdot,
                          const core::Vec6& qddot) {
  const BodyVelocityMap map = body_velocity_map(q, qdot);
  const core::Vec6 nu = map.J * qdot;
  const core::Vec6 nudot = map.J * qddot + map.jdot_qdot;
  const core::Vec6 momentum = mass_body * nu;
  const core::Vec3 v = nu.head<3>(), w = nu.tail<3>();
  const core::Vec3 p = momentum.head<3>(), h = momentum.tail<3>();
  core::Vec6 gyro;
  gyro.head<3>() = w.cross(p);
  gyro.tail<3>() = w.cross(h) + v.cross(p);
  return map.J.transpose() * (mass_body * nudot + gyro);
}

double kinetic_energy(const core::Mat6& mass_body, const core::Vec6& q, const core::Vec6& qdot) {
  const core::Vec6 nu = body_velocity_map(q, qdot).J * qdot;
  return 0.5 * nu.dot(mass_body * nu);
}

}  // namespace floatsweep::engine::bodies
