#include "engine/bodies/turret_component.hpp"

#include <cmath>
#include <stdexcept>

namespace floatsweep::engine::bodies {

TurretComponent::TurretComponent(std::string name, int hull_offset, int turret_offset,
                                 BearingProperties p)
    : name_(std::move(name)), hull_offset_(hull_offset), turret_offset_(turret_offset), p_(p) {
  if (!(p.inertia_zz_kg_m2 >= 0) || !(p.damping_n_m_s_rad >= 0) || !(p.friction_moment_n_m >= 0) ||
      !(p.slip_rate_rad_s > 0))
    throw std::invalid_argument("turret " + name_ +
                                ": inertia, damping and friction must be >= 0, the slip rate > 0");
}

double TurretComponent::bearing_moment(const core::VecX& v) const {
  const double w = v(turret_offset_) - v(hull_offset_ + 5);
  const double we = p_.slip_rate_rad_s;
  return p_.damping_n_m_s_rad * w + p_.friction_moment_n_m * w / std::sqrt(w * w + we * we);
}

void TurretComponent::assemble(const system::State& s, system::Assembly& out) const {
  if (s.statics) return;
  const int phi = turret_offset_, psi = hull_offset_ + 5;
  const double m_b = bearing_moment(s.v);
  const double inertia = p_.inertia_zz_kg_m2 * s.a(phi);
  out.residual(phi) += inertia + m_b;
  out.scale(phi) += std::abs(inertia) + std::abs(m_b);
  out.residual(psi) -= m_b;
  out.scale(psi) += std::abs(m_b);
  if (!out.body_tangent()) return;
  out.M.body(phi, phi) += p_.inertia_zz_kg_m2;
  const double w = s.v(phi) - s.v(psi), we = p_.slip_rate_rad_s;
  const double d =
      p_.damping_n_m_s_rad + p_.friction_moment_n_m * we * we / std::pow(w * w + we * we, 1.5);
  out.C.body(phi, phi) += d;
  out.C.body(phi, psi) -= d;
  out.C.body(psi, phi) -= d;
  out.C.body(psi, psi) += d;
}

}  // namespace floatsweep::engine::bodies
