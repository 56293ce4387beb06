#pragma once
// Orientation of a rigid body by Z-Y-X Euler angles (yaw psi about global z, then pitch theta
// about the new y, then roll phi about the body x): R = Rz(psi) Ry(theta) Rx(phi), so that a
// vector p in body axes is R p in global axes. Roll and pitch are therefore the body's own
// angles and yaw may be large (a weathervaning FPSO). Singular only at pitch = +-90 deg.

#include <Eigen/Dense>
#include <array>

#include "engine/core/types.hpp"

namespace floatsweep::engine::bodies {

using Mat3 = Eigen::Matrix3d;

/// Euler angles (rad): roll phi, pitch theta, yaw psi.
struct EulerAngles {
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
};

/// R and its first and second derivatives with respect to (roll, pitch, yaw).
struct RotationDerivatives {
  Mat3 R;
  std::array<Mat3, 3> dR;                  ///< dR/d(angle_i)
  std::array<std::array<Mat3, 3>, 3> d2R;  ///< d2R/d(angle_i)d(angle_j), symmetric in i, j
};

Mat3 rotation_matrix(const EulerAngles& a);
RotationDerivatives rotation_derivatives(const EulerAngles& a);

/// E_b: body-axes angular velocity omega_b = E_b(roll, pitch) * (roll', pitch', yaw')'.
Mat3 body_rate_matrix(const EulerAngles& a);
/// dE_b/d(roll) and dE_b/d(pitch) (E_b does not depend on yaw).
std::array<Mat3, 2> body_rate_matrix_derivatives(const EulerAngles& a);

/// Skew matrix: skew(a) b = a x b.
Mat3 skew(const core::Vec3& a);

}  // namespace floatsweep::engine::bodies
