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

}  // namespace floatsweep::engine::bodies
