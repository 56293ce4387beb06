#include "engine/bodies/kinematics.hpp"

namespace floatsweep::engine::bodies {

Pose make_pose(const core::Vec6& q) {
  return Pose{q, rotation_derivatives(EulerAngles{q(3), q(4), q(5)})};
}

core::Vec3 point_position(const Pose& pose, const core::Vec3& p) {
  return pose.q.head<3>() + pose.rot.R * p;
}

core::Mat36 point_jacobian(const Pose& pose, const core::Vec3& p) {
  core::Mat36 g;
  g.leftCols<3>().setIdentity();
  for (int i = 0; i < 3; ++i) g.col(3 + i) = pose.rot.dR[i] * p;
  return g;
}

core::Mat6 point_hessian(const Pose& pose, const core::Vec3& p, const core::Vec3& f) {
  core::Mat6 h = core::Mat6::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) h(3 + i, 3 + j) = f.dot(pose.rot.d2R[i][j] * p);
  }
  return h;
}

core::Vec3 generalised_moment(const Pose& pose, const core::Vec3& m_global) {
  const Mat3 e_global = pose.rot.R * body_rate_matrix(EulerAngles{pose.q(3), pose.q(4), pose.q(5)});
  return e_global.transpose() * m_global;
}

core::Mat3 generalised_moment_derivative(const Pose& pose, const core::Vec3& m_global) {
  const EulerAngles angles{pose.q(3), pose.q(4), pose.q(5)};
  const Mat3 e = body_rate_matrix(angles);
  const auto de = body_rate_matrix_derivatives(angles);  // roll, pitch (E_b has no yaw)
  core::Mat3 d;
  for (int k = 0; k < 3; ++k) {
    Mat3 dg = pose.rot.dR[k] * e;
    if (k < 2) dg += pose.rot.R * de[k];
    d.col(k) = dg.transpose() * m_global;
  }
  return d;
}

core::Vec6 point_force_yardstick(const core::Vec3& p, const core::Vec3& f) {
  const double force = f.norm();
  core::Vec6 s;
  s.head<3>().setConstant(force);
  s.tail<3>().setConstant(force * p.norm());
  return s;
}

core::Vec6 moment_yardstick(const core::Vec3& m) {
  core::Vec6 s = core::Vec6::Zero();
  s.tail<3>().setConstant(m.norm());
  return s;
}

}  // namespace floatsweep::engine::bodies
