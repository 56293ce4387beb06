#include "engine/bodies/mount.hpp"

#include <cmath>

namespace floatsweep::engine::bodies {

MountPose make_mount_pose(const Mount& m, const core::VecX& q) {
  MountPose mp;
  mp.hull = make_pose(q.segment<6>(m.body_offset));
  if (!m.turret_offset) return mp;
  mp.turret = true;
  mp.c = m.turret_point_m;
  mp.theta = q(*m.turret_offset) - q(m.body_offset + 5);
  const double c = std::cos(mp.theta), s = std::sin(mp.theta);
  mp.rz << c, -s, 0, s, c, 0, 0, 0, 1;
  mp.drz << -s, -c, 0, c, -s, 0, 0, 0, 0;
  mp.d2rz << -c, s, 0, -s, -c, 0, 0, 0, 0;
  return mp;
}

core::Vec3 mount_body_point(const MountPose& mp, const core::Vec3& p) {
  return mp.turret ? core::Vec3(mp.c + mp.rz * p) : p;
}

core::Vec3 mount_point_position(const MountPose& mp, const core::Vec3& p) {
  return point_position(mp.hull, mount_body_point(mp, p));
}

namespace {

// d theta / d(roll, pitch, yaw, phi): the bearing angle is phi - psi
constexpr double kThetaRate[4] = {0.0, 0.0, -1.0, 1.0};

}  // namespace

MountJacobian mount_jacobian(const MountPose& mp, const core::Vec3& p, bool point) {
  MountJacobian g = MountJacobian::Zero();
  const core::Vec3 b = point ? mount_body_point(mp, p) : core::Vec3(mp.rz * p);
  if (point) g.leftCols<3>().setIdentity();
  for (int i = 0; i < 3; ++i) g.col(3 + i) = mp.hull.rot.dR[i] * b;
  if (!mp.turret) return g;
  const core::Vec3 ru = mp.hull.rot.R * (mp.drz * p);  // d r / d theta
  for (int k = 0; k < 4; ++k) g.col(3 + k) += kThetaRate[k] * ru;
  return g;
}

MountHessian mount_hessian(const MountPose& mp, const core::Vec3& p, const core::Vec3& f,
                           bool point) {
  MountHessian h = MountHessian::Zero();
  const core::Vec3 b = point ? mount_body_point(mp, p) : core::Vec3(mp.rz * p);
  const auto& rot = mp.hull.rot;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) h(3 + i, 3 + j) = f.dot(rot.d2R[i][j] * b);
  if (!mp.turret) return h;
  // d2 r = d2R_kl b + dR_k u e_l + dR_l u e_k + R w e_k e_l (u = Rz' p, w = Rz'' p, e the
  // rates of theta; dR of phi is zero)
  const core::Vec3 u = mp.drz * p, w = mp.d2rz * p;
  const double fw = f.dot(rot.R * w);
  double fdu[4] = {0, 0, 0, 0};
  for (int k = 0; k < 3; ++k) fdu[k] = f.dot(rot.dR[k] * u);
  for (int k = 0; k < 4; ++k) {
    for (int l = 0; l < 4; ++l) {
      h(3 + k, 3 + l) +=
          fdu[k] * kThetaRate[l] + fdu[l] * kThetaRate[k] + fw * kThetaRate[k] * kThetaRate[l];
    }
  }
  return h;
}

Eigen::Matrix<double, 7, 1> mount_force_yardstick(const MountPose& mp, const core::Vec3& p,
                                                  const core::Vec3& f) {
  Eigen::Matrix<double, 7, 1> s = Eigen::Matrix<double, 7, 1>::Zero();
  // the arm's largest length at any bearing angle
  const core::Vec3 arm = mp.turret ? core::Vec3(mp.c.norm() + p.norm(), 0.0, 0.0) : p;
  s.head<6>() = point_force_yardstick(arm, f);
  if (mp.turret) s(6) = f.norm() * p.norm();
  return s;
}

}  // namespace floatsweep::engine::bodies
