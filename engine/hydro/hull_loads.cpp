#include "engine/hydro/hull_loads.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/bodies/kinematics.hpp"
#include "engine/bodies/rigid_body.hpp"
#include "engine/hydro/morison_strips.hpp"

namespace floatsweep::engine::hydro {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
// Forward-difference step for the velocity and yaw tangents (the load is smooth in both).
constexpr double kFdStep = 1e-6;

}  // namespace

Eigen::Vector3d hull_coefficients(const model::HullLoad& h, double theta_deg) {
  const auto& t = h.table;
  const bool half = t.back()[0] < 359.0;  // 0..180: mirror the other side
  double a = std::fmod(theta_deg, 360.0);
  if (a < 0.0) a += 360.0;
  double sign = 1.0;
  if (half && a > 180.0) {
    a = 360.0 - a;
    sign = -1.0;  // Cy and Cmz are odd about the centreline, Cx even
  }
  std::size_t i = 1;
  while (i + 1 < t.size() && t[i][0] < a) ++i;
  const double w = (a - t[i - 1][0]) / (t[i][0] - t[i - 1][0]);
  Eigen::Vector3d c;
  for (int k = 0; k < 3; ++k) c(k) = (1.0 - w) * t[i - 1][1 + k] + w * t[i][1 + k];
  c(1) *= sign;
  c(2) *= sign;
  return c;
}

Eigen::Vector3d hull_table_load(const model::HullLoad& h, bool is_wind, double rho,
                                const Eigen::Vector2d& v) {
  const double speed2 = v.squaredNorm();
  if (speed2 == 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d c = hull_coefficients(h, std::atan2(v.y(), v.x()) * kDeg);
  const double q = 0.5 * rho * speed2;
  if (is_wind) {
    return {q * c(0) * h.frontal_area_m2, q * c(1) * h.lateral_area_m2,
            q * c(2) * h.lateral_area_m2 * h.length_m};
  }
  const double lt = h.length_m * h.draft_m;
  return {q * c(0) * lt, q * c(1) * lt, q * c(2) * h.length_m * lt};
}

HullLoadComponent::HullLoadComponent(std::string name, int offset, const model::Body& body,
                                     const model::Environment& env)
    : name_(std::move(name)),
      offset_(offset),
      wind_(body.wind),
      current_(body.current),
      rho_air_(env.air_density_kg_m3),
      rho_water_(env.water_density_kg_m3) {
  if (wind_.model != model::HullLoadModel::none && env.wind.spectrum != model::WindSpectrum::none) {
    wind_record_.emplace(env.wind);
  }
  // Morison strips drag on the body's own motion in still water too (an empty profile).
  if (current_.model == model::HullLoadModel::morison ||
      (current_.model != model::HullLoadModel::none && !env.current.profile.empty())) {
    current_profile_.emplace(env.current);
  }
}

core::Vec6 HullLoadComponent::generalised_load(const core::Vec6& q, const core::Vec6& v, double t_s,
                                               double ramp, bool statics) const {
  const bodies::Pose pose = bodies::make_pose(q);
  const core::Mat6 j = bodies::body_velocity_map(q, v).J;
  const core::Vec6 nu = j * v;  // body-axes velocity: the hull's own motion through the fluid
  core::Vec6 wrench = core::Vec6::Zero();  // body axes at the reference point
  auto add = [&](const model::HullLoad& h, bool is_wind, double rho, const core::Vec3& u_global) {
    const core::Vec3 u_body = pose.rot.R.transpose() * u_global;
    const Eigen::Vector2d rel(u_body.x() - nu(0), u_body.y() - nu(1));
    if (h.model == model::HullLoadModel::table) {
      const Eigen::Vector3d f = hull_table_load(h, is_wind, rho, rel);
      wrench(0) += f(0);
      wrench(1) += f(1);
      wrench(5) += f(2);
    } else {
      const core::Vec3 f(h.coefficient * rel.norm() * rel.x(), h.coefficient * rel.norm() * rel.y(),
                         0.0);
      wrench.head<3>() += f;
      wrench.tail<3>() += h.centre_m.cross(f);
    }
  };
  if (wind_record_) {
    const double mean = wind_record_->mean_speed();
    const double speed = statics ? mean : mean + ramp * (wind_record_->speed(t_s) - mean);
    const double b = wind_record_->heading_deg() / kDeg;
    add(wind_, true, rho_air_, core::Vec3(speed * std::cos(b), speed * std::sin(b), 0.0));
  }
  if (current_.model == model::HullLoadModel::morison) {
    wrench += morison_strip_wrench(current_, pose, nu, *current_profile_, rho_water_);
  } else if (current_profile_) {
    add(current_, false, rho_water_, current_profile_->velocity(0.0));
  }
  return j.transpose() * wrench;
}

void HullLoadComponent::assemble(const system::State& s, system::Assembly& out) const {
  const core::Vec6 q = s.q.segment<6>(offset_);
  const core::Vec6 v = s.statics ? core::Vec6::Zero() : core::Vec6(s.v.segment<6>(offset_));
  const core::Vec6 f = generalised_load(q, v, s.t_s, s.ramp, s.statics);
  out.add_residual(offset_, -f);
  if (!out.body_tangent()) return;
  // The load depends on the velocities (relative flow), on the angles (relative heading) and,
  // on Morison strips, on heave (their depth and submergence); not on x and y (the current is
  // horizontally uniform).
  const int first_pose_dof = current_.model == model::HullLoadModel::morison ? 2 : 3;
  for (int k = 0; k < 6; ++k) {
    if (!s.statics) {
      core::Vec6 vp = v;
      const double h = kFdStep * (1.0 + std::abs(v(k)));
      vp(k) += h;
      out.C.body.block<6, 1>(offset_, offset_ + k) -=
          (generalised_load(q, vp, s.t_s, s.ramp, false) - f) / h;
    }
    if (k >= first_pose_dof) {
      core::Vec6 qp = q;
      const double h = kFdStep * (1.0 + std::abs(q(k)));
      qp(k) += h;
      out.K.body.block<6, 1>(offset_, offset_ + k) -=
          (generalised_load(qp, v, s.t_s, s.ramp, s.statics) - f) / h;
    }
  }
}

}  // namespace floatsweep::engine::hydro
