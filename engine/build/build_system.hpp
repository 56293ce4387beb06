#pragma once
// Builds the Newton system of a case from its Model: the bodies, their hydrodynamics and hull
// loads, the added-mass couplings, springs and hawsers, then the lines, each a component on
// its own unknowns. The Model is valid (io/ validates every input); what the engine cannot
// run yet is refused here, located at the key.

#include "engine/build/system.hpp"
#include "engine/hydro/hydro_database.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::build {

/// `hydro` must hold every data set the case's bodies use (std::invalid_argument otherwise).
/// Throws core::InputError for what the Model allows but the engine cannot run yet.
System build_system(const model::Case& c, const hydro::HydroLibrary& hydro = {});

}  // namespace floatsweep::engine::build
