#include "engine/bodies/added_mass_coupling.hpp"

#include "engine/bodies/rigid_body.hpp"

namespace floatsweep::engine::bodies {
namespace {

// Forward-difference step for the small velocity- and angle-dependent terms of the tangent.
constexpr double kFdStep = 1e-7;

}  // namespace

AddedMassCoupling::AddedMassCoupling(std::string name, int offset_a, int offset_b,
                                     const core::Mat6& a_ab)
    : name_(std::move(name)), offset_a_(offset_a), offset_b_(offset_b), a_ab_(a_ab) {}

Eigen::Matrix<double, 12, 1> AddedMassCoupling::forces(
    const Eigen::Matrix<double, 12, 1>& q, const Eigen::Matrix<double, 12, 1>& v,
    const Eigen::Matrix<double, 12, 1>& a) const {
  const BodyVelocityMap ma = body_velocity_map(q.head<6>(), v.head<6>());
  const BodyVelocityMap mb = body_velocity_map(q.tail<6>(), v.tail<6>());
  const core::Vec6 nudot_a = ma.J * a.head<6>() + ma.jdot_qdot;
  const core::Vec6 nudot_b = mb.J * a.tail<6>() + mb.jdot_qdot;
  Eigen::Matrix<double, 12, 1> f;
  f.head<6>() = ma.J.transpose() * (a_ab_ * nudot_b);
  f.tail<6>() = mb.J.transpose() * (a_ab_.transpose() * nudot_a);
  return f;
}

void AddedMassCoupling::assemble(const system::State& s, system::Assembly& out) const {
  if (s.statics) return;
  using Vec12 = Eigen::Matrix<double, 12, 1>;
  Vec12 q, v, a;
  q << s.q.segment<6>(offset_a_), s.q.segment<6>(offset_b_);
  v << s.v.segment<6>(offset_a_), s.v.segment<6>(offset_b_);
  a << s.a.segment<6>(offset_a_), s.a.segment<6>(offset_b_);
  const Vec12 f = forces(q, v, a);
  out.add_residual(offset_a_, f.head<6>());
  out.add_residual(offset_b_, f.tail<6>());
  if (!out.body_tangent()) return;
  const int offs[2] = {offset_a_, offset_b_};
  const core::Mat6 ja = body_velocity_map(q.head<6>(), v.head<6>()).J;
  const core::Mat6 jb = body_velocity_map(q.tail<6>(), v.tail<6>()).J;
  out.M.body.block<6, 6>(offset_a_, offset_b_) += ja.transpose() * a_ab_ * jb;
  out.M.body.block<6, 6>(offset_b_, offset_a_) += jb.transpose() * a_ab_.transpose() * ja;
  for (int k = 0; k < 12; ++k) {
    const int col = offs[k / 6] + k % 6;
    Vec12 vp = v;
    const double hv = kFdStep * (1.0 + std::abs(v(k)));
    vp(k) += hv;
    const Vec12 dfv = (forces(q, vp, a) - f) / hv;
    out.C.body.block<6, 1>(offset_a_, col) += dfv.head<6>();
    out.C.body.block<6, 1>(offset_b_, col) += dfv.tail<6>();
    if (k % 6 < 3) continue;  // the forces depend on the angles only
    Vec12 qp = q;
    const double hq = kFdStep * (1.0 + std::abs(q(k)));
    qp(k) += hq;
    const Vec12 dfq = (forces(qp, v, a) - f) / hq;
    out.K.body.block<6, 1>(offset_a_, col) += dfq.head<6>();
    out.K.body.block<6, 1>(offset_b_, col) += dfq.tail<6>();
  }
}

}  // namespace floatsweep::engine::bodies
