#pragma once
// The start of a free decay, as OrcaFlex and OpenFAST users expect it: the offset
// coordinate is moved from the static equilibrium and held there while the rest of the
// system (its lines, the body's other coordinates, other bodies) finds its own equilibrium;
// the time integration then releases everything at rest.

#include "engine/analysis/statics.hpp"
#include "engine/build/system.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::analysis {

/// The system coordinate the case's decay offsets (6 b + dof of the decay body b).
/// Throws std::invalid_argument when the case names no such body (io has checked it).
int decay_coordinate(const model::Case& c);

/// The held equilibrium: q_equilibrium with the decay coordinate moved by the case's
/// offset, then the static equilibrium of everything else with it held (options as for the
/// first equilibrium). Throws core::NumericalError as solve_statics does.
StaticResult decay_start_held(const build::System& sys, const model::Case& c,
                              const core::VecX& q_equilibrium, StaticOptions options);

}  // namespace floatsweep::engine::analysis
