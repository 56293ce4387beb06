#pragma once
// The interior lid that removes the irregular frequencies (docs/theory.md section 9a): panels
// over each body's water plane, on z = 0, carrying extra sources on which the vertical velocity
// of the interior is made to vanish (the lid's rows of FrequencySystem). With them the only
// source distribution that radiates nothing is zero at every frequency: the interior potential
// then vanishes on the hull and has no normal velocity on the lid, a mixed Laplace problem
// without eigenvalues (with phi = 0 on the lid instead, the interior data would jump at the
// waterline, and the solution converges badly). The exterior solution is the same; its
// discretisation is not, and its error stays first order in the panel size.

#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

/// The lid of each body of `mesh` (one body of the result per body of the mesh, in order), on
/// z = 0, from the body's waterline (its open edges on z = 0) fanned to the waterline's
/// centroid in rings of about `size` m: exact for star-shaped water planes (a column, a
/// hemisphere, a box, a ship). Throws std::invalid_argument for a body without a waterline (a
/// submerged body has no irregular frequencies of this kind and needs no lid).
Mesh waterplane_lid(const Mesh& mesh, double size_m);

}  // namespace floatsweep::engine::panel
