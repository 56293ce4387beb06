#pragma once
// Inertia of a rigid body in generalised coordinates. The body-axes velocity at the reference
// point is nu = (v_b, omega_b) = J(q) qdot with J = diag(R^T, E_b). The kinetic energy
// 1/2 nu^T M_b nu with a constant body-axes mass matrix M_b (rigid body plus constant added mass)
// gives Kirchhoff's equations in body axes,
//   M_b nudot + [omega x p ; omega x h + v x p] = wrench,  (p; h) = M_b nu,
// and the generalised inertial force J^T (M_b (J qddot + Jdot qdot) + gyroscopic terms).
// Its power is d/dt (1/2 nu^T M_b nu): energy is conserved exactly by the continuous model.

#include "engine/core/types.hpp"

namespace floatsweep::engine::bodies {

/// Rigid-body mass matrix about the reference point, body axes (kg, kg m, kg m^2):
/// [[m I, -m [c]x], [m [c]x, I_c - m [c]x [c]x]] for cog c (m) and inertia I_c about the cog.
core::Mat6 rigid_body_mass_matrix(double mass_kg, const core::Vec3& cog_m,
                                  const core::Mat3& inertia_cog_kg_m2);

/// nu = J qdot and nudot = J qddot + Jdot qdot.
struct BodyVelocityMap {
  core::Mat6 J;          ///< diag(R^T, E_b)
  core::Vec6 jdot_qdot;  ///< Jdot qdot (m/s^2, rad/s^2)
};

BodyVelocityMap body_velocity_map(const core::Vec6& q, const core::Vec6& qdot);

/// Generalised inertial force J^T (M_b nudot + gyroscopic terms) (N, N m).
core::Vec6 inertial_force(const core::Mat6& mass_body, const core::Vec6& q, const core::Vec6& qdot,
                          const core::Vec6& qddot);

/// Kinetic energy 1/2 nu^T M_b nu (J).
double kinetic_energy(const core::Mat6& mass_body, const core::Vec6& q, const core::Vec6& qdot);

}  // namespace floatsweep::engine::bodies
