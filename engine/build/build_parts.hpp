#pragma once
// The parts of build_system (build_system.hpp), one file each: the hydrodynamic components of
// the case's data sets and the lines.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/build/system.hpp"
#include "engine/environment/wave_kinematics.hpp"
#include "engine/hydro/hydro_database.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::build::detail {

/// The first system coordinate of each body, by name.
using BodyOffsets = std::map<std::string, int>;
/// The turntable yaw's coordinate of each body with a turret, by the body's name.
using TurretOffsets = std::map<std::string, int>;

/// One HydroSetComponent per data set that bodies use; the WAMIT hydrostatics go to the
/// bodies (`bodies`: the case's bodies, in order).
void add_hydro(const model::Case& c, const hydro::HydroLibrary& library,
               const BodyOffsets& offset_of, const std::vector<bodies::BodyComponent*>& bodies,
               System& sys);

/// One LineComponent for `line`, its unknowns appended to the system's; `water`: the one
/// wave field of all lines (calm without waves).
void add_line(const model::Case& c, const model::Line& line, const BodyOffsets& offset_of,
              const TurretOffsets& turret_of,
              const std::shared_ptr<const environment::WaveField>& water, System& sys);

}  // namespace floatsweep::engine::build::detail
