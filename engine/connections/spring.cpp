#include "engine/connections/spring.hpp"

#include <cmath>

#include "engine/bodies/kinematics.hpp"

namespace floatsweep::engine::connections {

Spring::Spring(const model::Connection& spec, SpringEnd a, SpringEnd b)
    : name_(spec.name),
      a_(std::move(a)),
      b_(std::move(b)),
      k_n_m_(spec.stiffness_n_m),
      l0_m_(spec.unstretched_length_m),
      c_n_s_m_(spec.damping_n_s_m),
      tension_only_(spec.tension_only) {}

Spring::EndKinematics Spring::end(const SpringEnd& e, const core::VecX& q,
                                  const core::VecX& v) const {
  EndKinematics k;
  if (!e.offset) {
    k.r = e.point_m;
    k.rdot.setZero();
    k.g.setZero();
    return k;
  }
  const bodies::Pose pose = bodies::make_pose(q.segment<6>(*e.offset));
  k.r = bodies::point_position(pose, e.point_m);
  k.g = bodies::point_jacobian(pose, e.point_m);
  k.rdot = k.g * v.segment<6>(*e.offset);
  return k;
}

double Spring::tension(const core::VecX& q, const core::VecX& v) const {
  const EndKinematics ka = end(a_, q, v), kb = end(b_, q, v);
  const core::Vec3 d = kb.r - ka.r;
  const double length = d.norm();
  if (length <= 0.0) return 0.0;
  const double rate = d.dot(kb.rdot - ka.rdot) / length;
  if (tension_only_ && length < l0_m_) return 0.0;
  const double t = k_n_m_ * (length - l0_m_) + c_n_s_m_ * rate;
  return tension_only_ ? std::max(t, 0.0) : t;
}

void Spring::assemble(const system::State& s, system::Assembly& out) const {
  const core::VecX& v = s.v;
  const EndKinematics ka = end(a_, s.q, v), kb = end(b_, s.q, v);
  const core::Vec3 d = kb.r - ka.r;
  const double length = d.norm();
  if (length <= 0.0) return;  // coincident ends: no direction, no force
  const core::Vec3 e = d / length;
  const core::Vec3 w = s.statics ? core::Vec3::Zero() : core::Vec3(kb.rdot - ka.rdot);
  const double rate = e.dot(w);
  if (tension_only_ && length < l0_m_) return;
  double t = k_n_m_ * (length - l0_m_) + c_n_s_m_ * rate;
  if (tension_only_ && t <= 0.0) return;

  // F: the force on end a (towards b); end b gets -F.
  const core::Vec3 f = t * e;
  const core::Mat3 proj = core::Mat3::Identity() - e * e.transpose();
  // dF/dd and dF/dw, d = r_b - r_a, w = rdot_b - rdot_a.
  const core::Mat3 df_dd =
      e * (k_n_m_ * e + c_n_s_m_ * proj * w / length).transpose() + (t / length) * proj;
  const core::Mat3 df_dw = c_n_s_m_ * e * e.transpose();

  // Residual = -generalised applied force: end a gets -G_a^T F, end b gets +G_b^T F.
  // Measured as a force at its arm (bodies::point_force_yardstick): a spring along an axis
  // or through the reference point still sets the scale of the other rows.
  if (a_.offset) {
    out.residual.segment<6>(*a_.offset) -= ka.g.transpose() * f;
    out.scale.segment<6>(*a_.offset) += bodies::point_force_yardstick(a_.point_m, f);
  }
  if (b_.offset) {
    out.residual.segment<6>(*b_.offset) += kb.g.transpose() * f;
    out.scale.segment<6>(*b_.offset) += bodies::point_force_yardstick(b_.point_m, f);
  }
  if (!out.body_tangent()) return;

  const SpringEnd* ends[2] = {&a_, &b_};
  const EndKinematics* kin[2] = {&ka, &kb};
  const double sign[2] = {-1.0, 1.0};  // residual sign at the end; also d(d)/d(r_end)
  for (int i = 0; i < 2; ++i) {
    if (!ends[i]->offset) continue;
    for (int j = 0; j < 2; ++j) {
      if (!ends[j]->offset) continue;
      // d(sign_i G_i^T F)/dq_j = sign_i G_i^T dF/dd sign_j G_j (+ geometric term when i == j)
      const double sij = sign[i] * sign[j];
      out.K.body.block<6, 6>(*ends[i]->offset, *ends[j]->offset) +=
          sij * kin[i]->g.transpose() * df_dd * kin[j]->g;
      out.C.body.block<6, 6>(*ends[i]->offset, *ends[j]->offset) +=
          sij * kin[i]->g.transpose() * df_dw * kin[j]->g;
    }
    const bodies::Pose pose = bodies::make_pose(s.q.segment<6>(*ends[i]->offset));
    out.K.body.block<6, 6>(*ends[i]->offset, *ends[i]->offset) +=
        sign[i] * bodies::point_hessian(pose, ends[i]->point_m, f);
  }
}

}  // namespace floatsweep::engine::connections
