#pragma once
// Current drag on Morison strips along a body's z axis: a spar's current load
// (docs/theory.md section 10). A strip is the cylinder segment p(s) = (c_x, c_y, s),
// z_bottom <= s <= z_top (body axes, m, from the reference point; c = HullLoad::centre_m) of
// diameter D and normal drag coefficient Cd. At a point of it, r = x + R p globally, the
// water's velocity relative to the body is, in body axes,
//   w = R^T u(r_z) - (v_b + omega_b x p),
// with u the current profile at depth -r_z and nu = (v_b, omega_b) the body-axes velocity of
// the reference point. Its part normal to the strip axis, w_n = (w_x, w_y, 0), drags the strip
// with f = 1/2 rho Cd D |w_n| w_n per unit length (N/m, body axes), on the submerged part
// (r_z < 0, below the mean surface) only. The wrench is the integral of (f, p x f) over s.
// Not modelled: tangential drag, the strips' added mass and inertia, wave kinematics.

#include "engine/bodies/kinematics.hpp"
#include "engine/environment/current_profile.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::hydro {

/// Body-axes wrench (N; N m about the reference point) of the normal drag on the strips of
/// `h` (model morison) for a body at `pose` moving with body-axes velocity nu (m/s, rad/s)
/// through water of density rho_kg_m3 flowing with `profile` (empty: still water).
core::Vec6 morison_strip_wrench(const model::HullLoad& h, const bodies::Pose& pose,
                                const core::Vec6& nu, const environment::CurrentProfile& profile,
                                double rho_kg_m3);

}  // namespace floatsweep::engine::hydro
