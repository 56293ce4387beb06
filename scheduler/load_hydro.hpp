#pragma once
// Reads the WAMIT data sets a case names (io/wamit_reader) for build_system.

#include "engine/model/model.hpp"
#include "engine/system/system.hpp"

namespace floatsweep::scheduler {

/// Every data set of the case's `hydro` list, re-dimensionalised with the case's water
/// density and gravity. Throws core::FileError / core::InputError naming the WAMIT file.
engine::system::HydroLibrary load_hydro(const model::Case& c);

/// build_system with the case's data sets loaded, refusing what the product does not offer
/// yet although the engine assembles it (line dynamics).
engine::system::System build_case_system(const model::Case& c);

}  // namespace floatsweep::scheduler
