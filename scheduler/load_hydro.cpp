#include "scheduler/load_hydro.hpp"

#include "io/wamit_reader.hpp"

namespace floatsweep::scheduler {

engine::system::HydroLibrary load_hydro(const model::Case& c) {
  engine::system::HydroLibrary out;
  for (const auto& set : c.hydro) {
    out[set.name] = std::make_shared<const engine::hydro::HydroDatabase>(
        io::read_wamit(set.wamit_path, set.length_scale_m, c.environment.water_density_kg_m3,
                       c.environment.gravity_m_s2));
  }
  return out;
}

engine::system::System build_case_system(const model::Case& c) {
  return engine::system::build_system(c, load_hydro(c));
}

}  // namespace floatsweep::scheduler
