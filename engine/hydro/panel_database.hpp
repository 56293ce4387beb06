#pragma once
// A HydroDatabase from the panel method's coefficients (engine/panel/coefficient_set.hpp), as
// io::read_wamit would give it for the same data: frequencies ascending, headings in degrees
// ascending, A(0) and A(inf) set, the diffraction excitation, the hydrostatics.

#include <vector>

#include "engine/hydro/hydro_database.hpp"
#include "engine/panel/coefficient_set.hpp"

namespace floatsweep::engine::hydro {

/// `set` solved for `request` (whose frequencies and headings it holds in that order); rho
/// and g are the request's, ulen_m is what the WAMIT files will be scaled with (m). Throws
/// std::invalid_argument for a repeated frequency or heading.
HydroDatabase panel_database(const panel::CoefficientSet& set,
                             const panel::CoefficientRequest& request, double ulen_m = 1.0);

}  // namespace floatsweep::engine::hydro
