#pragma once
// Rigid-body kinematics in FloatSweep's generalised coordinates
// q = (x, y, z, roll, pitch, yaw): the reference point's global position (m) and Z-Y-X Euler
// angles (rad, see rotation.hpp). Points move exactly as a rigid body for any yaw; the
// generalised force of a point load follows from virtual work, Q = G^T f.

#include "engine/bodies/rotation.hpp"
#include "engine/core/types.hpp"

namespace floatsweep::engine::bodies {

/// Everything about a body's pose that several loads need; computed once per evaluation.
struct Pose {
  core::Vec6 q;             ///< generalised coordinates (m, rad)
  RotationDerivatives rot;  ///< R and its derivatives
};

Pose make_pose(const core::Vec6& q);

/// Global position (m) of body point p (body axes, m, relative to the reference point).
core::Vec3 point_position(const Pose& pose, const core::Vec3& p);

/// G = d(point position)/dq (3 x 6): [I, dR/droll p, dR/dpitch p, dR/dyaw p].
/// The point's velocity is exactly G qdot.
core::Mat36 point_jacobian(const Pose& pose, const core::Vec3& p);

/// sum_k f_k d2(r_k)/dq dq (6 x 6): the geometric stiffness of a force f (global, N) held at
/// point p while the body rotates; only the angle block is non-zero.
core::Mat6 point_hessian(const Pose& pose, const core::Vec3& p, const core::Vec3& f);

/// A moment m (global, N m) has the generalised force (R E_b)^T m on the angles (virtual work
/// with omega_global = R E_b angle-rates).
core::Vec3 generalised_moment(const Pose& pose, const core::Vec3& m_global);

/// d((R E_b)^T m)/d(roll, pitch, yaw) for a fixed global moment m (N m/rad): column k is
/// (d(R E_b)/d angle_k)^T m. The stiffness of a moment that does not turn with the body.
core::Mat3 generalised_moment_derivative(const Pose& pose, const core::Vec3& m_global);

/// The convergence yardstick (system::Assembly::scale) of a force f (global, N) held at body
/// point p (body axes, m): |f| on each translation row and |f| |p| on each angle row, the
/// largest moment f can have about the reference point. Unlike the components of G^T f it
/// does not vanish when the force is parallel to an axis or to its arm (a radial mooring
/// line has no yaw moment: the yaw row's terms are round-off, and so would be its yardstick).
core::Vec6 point_force_yardstick(const core::Vec3& p, const core::Vec3& f);

/// The same for a moment m (global, N m): |m| on each angle row.
core::Vec6 moment_yardstick(const core::Vec3& m);

}  // namespace floatsweep::engine::bodies
