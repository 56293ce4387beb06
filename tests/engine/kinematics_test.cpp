// Rigid-body kinematics at large yaw. References: properties of rotations (orthonormal, det 1,
// composition), finite differences of the position map for its Jacobian and Hessian, and the
// definition of angular velocity (R^T dR/dt = [omega_b]x).
#include "engine/bodies/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/bodies/rotation.hpp"

namespace fb = floatsweep::engine::bodies;
using floatsweep::core::Mat36;
using floatsweep::core::Mat6;
using floatsweep::core::Vec3;
using floatsweep::core::Vec6;

namespace {

constexpr double kPi = std::numbers::pi;

TEST(Kinematics, RotationIsOrthonormalAtAnyAttitude) {
  for (double yaw : {0.0, 0.5 * kPi, kPi, -2.5}) {
    const auto r = fb::rotation_matrix({0.1, -0.07, yaw});
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  }
}

TEST(Kinematics, NinetyDegreesOfYawAndBackMovesPointsAsARigidBody) {
  const std::vector<Vec3> points = {{155.0, 0.0, 2.0}, {-155.0, 7.0, -20.6}, {0.0, 0.0, -4.77}};
  Vec6 q0;
  q0 << 10.0, -3.0, 0.5, 0.0, 0.0, 0.0;
  Vec6 q90 = q0;
  q90(5) = 0.5 * kPi;
  const auto p0 = fb::make_pose(q0), p90 = fb::make_pose(q90);
  // Yaw 90 deg: body x points along global y, body y along global -x.
  const Vec3 bow = fb::point_position(p90, points[0]) - q90.head<3>();
  EXPECT_LT((bow - Vec3(0.0, 155.0, 2.0)).norm(), 1e-12);
  // Distances between points are preserved along the way, and turning back restores them.
  for (int k = 0; k <= 90; ++k) {
    Vec6 q = q0;
    q(5) = kPi * k / 180.0;
    const auto pose = fb::make_pose(q);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t j = i + 1; j < points.size(); ++j) {
        const double d =
            (fb::point_position(pose, points[i]) - fb::point_position(pose, points[j])).norm();
        EXPECT_NEAR(d, (points[i] - points[j]).norm(), 1e-10);
      }
    }
  }
  for (const auto& p : points) {
    EXPECT_LT((fb::point_position(fb::make_pose(q0), p) - (q0.head<3>() + p)).norm(), 1e-12);
  }
  (void)p0;
}

TEST(Kinematics, JacobianAndHessianMatchFiniteDifferences) {
  Vec6 q;
  q << 3.0, -2.0, 1.0, 0.2, -0.15, 2.1;
  const Vec3 p(40.0, -12.0, 5.0), f(1.0e5, -2.0e4, 3.0e4);
  const auto pose = fb::make_pose(q);
  const Mat36 g = fb::point_jacobian(pose, p);
  const Mat6 h = fb::point_hessian(pose, p, f);
  const double eps = 1e-6;
  for (int k = 0; k < 6; ++k) {
    Vec6 qp = q, qm = q;
    qp(k) += eps;
    qm(k) -= eps;
    const auto pp = fb::make_pose(qp), pm = fb::make_pose(qm);
    const Vec3 fd = (fb::point_position(pp, p) - fb::point_position(pm, p)) / (2 * eps);
    EXPECT_LT((fd - g.col(k)).norm(), 1e-6 * (1.0 + g.col(k).norm()));
    const Vec6 fd_h =
        (fb::point_jacobian(pp, p).transpose() * f - fb::point_jacobian(pm, p).transpose() * f) /
        (2 * eps);
    EXPECT_LT((fd_h - h.col(k)).norm(), 1e-5 * (1.0 + h.norm()));
  }
}

TEST(Kinematics, BodyRateMatrixIsTheAngularVelocity) {
  const fb::EulerAngles a{0.3, -0.2, 1.9};
  const Vec3 rates(0.05, -0.02, 0.11);
  const double dt = 1e-6;
  const fb::EulerAngles ap{a.roll + rates(0) * dt, a.pitch + rates(1) * dt, a.yaw + rates(2) * dt};
  const fb::EulerAngles am{a.roll - rates(0) * dt, a.pitch - rates(1) * dt, a.yaw - rates(2) * dt};
  const Eigen::Matrix3d rdot = (fb::rotation_matrix(ap) - fb::rotation_matrix(am)) / (2 * dt);
  const Eigen::Matrix3d w = fb::rotation_matrix(a).transpose() * rdot;  // [omega_b]x
  const Vec3 omega(w(2, 1), w(0, 2), w(1, 0));
  EXPECT_LT((omega - fb::body_rate_matrix(a) * rates).norm(), 1e-9);
  EXPECT_LT((w + w.transpose()).norm(), 1e-9);
}

}  // namespace
