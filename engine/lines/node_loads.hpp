#pragma once
// A point attachment at a line node (a clump weight, a buoyancy module, a marker buoy): its
// inertia, its weight in water, and, like a Morison member reduced to a point, its added
// mass, the Froude-Krylov force of the fluid's acceleration and a quadratic drag:
//   F = -w e_z - m r_tt + m_a (a_f - r_tt) + rho V a_f + 1/2 rho Cd A |u| u,   u = u_f - r_t,
// with u_f, a_f the fluid's velocity and acceleration at the node (current and waves), and
// rho V = m - w / g the mass of the water it displaces (Archimedes: w = (m - rho V) g).
// The residual (internal minus external, as everywhere) is -F on the node's position rows.

#include "engine/core/types.hpp"
#include "engine/lines/rod_element.hpp"

namespace floatsweep::engine::lines {

/// A point mass and weight (or buoyancy) at a node, with its hydrodynamics.
struct NodeLoad {
  int node = 0;
  double mass_kg = 0.0;            ///< inertia in x, y, z
  double weight_in_water_n = 0.0;  ///< down positive, N
  double added_mass_kg = 0.0;      ///< isotropic added mass m_a, kg
  double displaced_mass_kg = 0.0;  ///< rho V, kg: the Froude-Krylov inertia of the fluid
  double drag_n_s2_m2 = 0.0;       ///< 1/2 rho Cd A, N s^2/m^2
};

/// The attachment's part of the residual on the node's three position rows and its
/// tangents: M = (m + m_a) I and C = dR/dr_t (the drag's). r_t, r_tt: the node's velocity
/// (m/s) and acceleration (m/s^2); u_f, a_f: the fluid's at the node. In statics the rates
/// are zero and only the weight and the drag of the current u_f remain.
struct NodeLoadTerms {
  Vec3 residual = Vec3::Zero();             ///< N
  double mass_kg = 0.0;                     ///< on each of x, y, z
  core::Mat3 damping = core::Mat3::Zero();  ///< N s/m
};
NodeLoadTerms node_load_terms(const NodeLoad& p, const Vec3& r_t, const Vec3& r_tt, const Vec3& u_f,
                              const Vec3& a_f, bool statics);

}  // namespace floatsweep::engine::lines
