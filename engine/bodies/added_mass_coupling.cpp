#include "engine/bodies/added_mass_coupling.hpp"

#include "engine/bodies/rigid_body.hpp"

namespace floatsweep::engine::bodies {

AddedMassCoupling::AddedMassCoupling(std::string name, int offset_a, int offset_b,
                                     const core::Mat6& a_ab)
    : name_(std::move(name)), offset_a_(offset_a), offset_b_(offset_b), a_ab_(a_ab) {}

void AddedMassCoupling::assemble(const system::State& s, system::Assembly& out) const {
  if (s.statics) return;
  const core::Vec6 qa = s.q.segment<6>(offset_a_), va = s.v.segment<6>(offset_a_);
  const core::Vec6 qb = s.q.segment<6>(offset_b_), vb = s.v.segment<6>(offset_b_);
  const BodyVelocityMap ma = body_velocity_map(qa, va), mb = body_velocity_map(qb, vb);
  const core::Vec6 nudot_a = ma.J * s.a.segment<6>(offset_a_) + ma.jdot_qdot;
  const core::Vec6 nudot_b = mb.J * s.a.segment<6>(offset_b_) + mb.jdot_qdot;
  out.add_residual(offset_a_, ma.J.transpose() * (a_ab_ * nudot_b));
  out.add_residual(offset_b_, mb.J.transpose() * (a_ab_.transpose() * nudot_a));
  if (!out.with_tangent()) return;
  out.M.block<6, 6>(offset_a_, offset_b_) += ma.J.transpose() * a_ab_ * mb.J;
  out.M.block<6, 6>(offset_b_, offset_a_) += mb.J.transpose() * a_ab_.transpose() * ma.J;
}

}  // namespace floatsweep::engine::bodies
