#pragma once
// The static offset test: the equilibrium of the whole system with one body held at each of a
// list of offsets from its equilibrium, in one DOF or horizontally in one direction. What it
// gives is the restoring curve (the force the system exerts against the offset) and every
// line's and spring's tension at each offset.

#include "engine/analysis/statics.hpp"
#include "engine/build/system.hpp"
#include "engine/core/results.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::analysis {

/// The table "offset": index `offset` (m, or rad for a rotational DOF), columns
/// `restoring_force` (N or N m: along the offset, positive against a positive offset), the
/// body's six coordinates at each offset, each line's `lines/<line>/tension_a|b` (N) and each
/// spring's `connections/<name>/tension` (N). Offsets are taken in order, each from the last
/// solution. Throws core::NumericalError naming the offset where the equilibrium fails.
core::Table offset_test(const build::System& sys, const model::Case& c,
                        const core::VecX& q_equilibrium, StaticOptions options);

}  // namespace floatsweep::engine::analysis
