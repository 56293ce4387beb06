#pragma once
// Where a line end is held on a body: on the hull itself, or on the turntable of the hull's
// turret (docs/theory.md section 5b). A turntable turns about the turret's vertical axis (the
// hull's z axis through the turret point c, body axes) by the bearing angle
// theta = phi - psi, phi its own yaw unknown and psi the hull's yaw; everything else is
// rigid with the hull. A point p of the turntable (turntable axes, from c; they coincide with
// the hull's axes at theta = 0) is at
//   r = x + R(roll, pitch, psi) (c + Rz(theta) p)
// and a direction d of the turntable at R Rz(theta) d. The mount's coordinates are the
// hull's six and, on a turntable, phi as a seventh: column 6 of the Jacobians below.

#include <optional>

#include "engine/bodies/kinematics.hpp"
#include "engine/core/types.hpp"

namespace floatsweep::engine::bodies {

/// d r / d(hull's 6 coordinates, turntable yaw): 3 x 7 (column 6 zero on the hull itself).
using MountJacobian = Eigen::Matrix<double, 3, 7>;
/// sum_k f_k d2 r_k / dq dq over the same 7 coordinates.
using MountHessian = Eigen::Matrix<double, 7, 7>;

/// The coordinates a mount reads.
struct Mount {
  int body_offset = 0;               ///< the hull's first coordinate in the system
  std::optional<int> turret_offset;  ///< the turntable's yaw coordinate (turret mounts)
  core::Vec3 turret_point_m = core::Vec3::Zero();  ///< c, body axes (turret mounts)
  /// The mount's coordinates (6, or 7 on a turntable); column k's system coordinate.
  int columns() const { return turret_offset ? 7 : 6; }
  int column(int k) const { return k < 6 ? body_offset + k : *turret_offset; }
};

/// A mount's pose in one state: the hull's, and the bearing angle's rotation.
struct MountPose {
  Pose hull;
  bool turret = false;
  core::Vec3 c = core::Vec3::Zero();  ///< turret point, body axes (m)
  double theta = 0.0;                 ///< bearing angle phi - psi (rad)
  core::Mat3 rz = core::Mat3::Identity(), drz = core::Mat3::Zero(), d2rz = core::Mat3::Zero();
};

/// The mount's pose in the system state q.
MountPose make_mount_pose(const Mount& m, const core::VecX& q);

/// Body-axes position of turntable point p: c + Rz(theta) p (p itself on the hull), m.
core::Vec3 mount_body_point(const MountPose& mp, const core::Vec3& p);
/// Global position of the mount's point p, m.
core::Vec3 mount_point_position(const MountPose& mp, const core::Vec3& p);
/// d r / dq of point p (point = true) or of direction p (point = false: no translation, no c).
MountJacobian mount_jacobian(const MountPose& mp, const core::Vec3& p, bool point = true);
/// sum_k f_k d2 r_k / dq dq of the same (geometric stiffness of a force f, global, held there).
MountHessian mount_hessian(const MountPose& mp, const core::Vec3& p, const core::Vec3& f,
                           bool point = true);
/// The convergence yardstick (system::Assembly::scale) of a force f held at mount point p, per
/// mount coordinate: as point_force_yardstick at the arm |c + p| on the hull's rows, and |f| |p|
/// (its largest moment about the turret axis) on the turntable's.
Eigen::Matrix<double, 7, 1> mount_force_yardstick(const MountPose& mp, const core::Vec3& p,
                                                  const core::Vec3& f);

}  // namespace floatsweep::engine::bodies
