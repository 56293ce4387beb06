#pragma once
// Reads the WAMIT data sets a case names (io/wamit_reader.hpp) and checks the case's use of
// them: the engine's build_system takes the result.

#include "engine/hydro/hydro_database.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::io {

/// Every data set of the case's `hydro` list, re-dimensionalised with the case's water
/// density and gravity. Throws core::FileError / core::InputError naming the WAMIT file, and
/// core::InputError at the body's key for a body index beyond its data set or
/// `hydrostatics: wamit` on a data set without ROOT.hst.
engine::hydro::HydroLibrary load_hydro(const model::Case& c);

}  // namespace floatsweep::io
