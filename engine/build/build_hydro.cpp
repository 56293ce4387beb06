#include <memory>
#include <stdexcept>

#include "engine/build/build_parts.hpp"
#include "engine/hydro/hydro_component.hpp"

namespace floatsweep::engine::build::detail {

namespace {

// The data a body's hydrodynamics come from: with `interaction: none` its single-body set
// (hydro.alone) where it names one (io/hydro_library.cpp refuses a multi-body set without),
// else the set it names.
model::HydroRef used_data(const model::Case& c, const model::Body& b) {
  if (c.analysis.interaction == model::Interaction::none && !b.hydro.alone_set.empty())
    return {b.hydro.alone_set, b.hydro.alone_body, {}, 1};
  return b.hydro;
}

}  // namespace

// One HydroSetComponent per data set that bodies use; the WAMIT hydrostatics go to the bodies.
void add_hydro(const model::Case& c, const hydro::HydroLibrary& library,
               const BodyOffsets& offset_of, const std::vector<bodies::BodyComponent*>& bodies,
               System& sys) {
  for (const auto& set : c.hydro) {
    std::vector<hydro::HydroLink> links;
    const auto found = library.find(set.name);
    for (std::size_t i = 0; i < c.bodies.size(); ++i) {
      const auto& b = c.bodies[i];
      const model::HydroRef ref = used_data(c, b);
      if (ref.set.empty() || ref.set != set.name) continue;
      if (found == library.end()) {
        throw std::invalid_argument("build_system: hydro set '" + set.name + "' not loaded");
      }
      const auto& db = *found->second;
      // io/hydro_library.cpp has checked the body index and the .hst against the data
      if (ref.body < 1 || ref.body > db.body_count) {
        throw std::invalid_argument("build_system: body " + b.name + " of hydro set '" + set.name +
                                    "' out of range");
      }
      hydro::HydroLink link;
      link.set_body = ref.body - 1;
      link.offset = offset_of.at(b.name);
      link.name = b.name;
      // A single-body data set has its WAMIT origin at the body: take the wave phase at the
      // body's initial position. A multi-body set's frame is the case's own.
      if (db.body_count == 1) link.phase_origin_m = b.position.head<2>();
      link.initial_yaw_rad = b.position(5);
      links.push_back(link);
      if (b.hydrostatics == model::HydrostaticsSource::wamit) {
        if (!db.hydrostatics) {
          throw std::invalid_argument("build_system: hydro set '" + set.name + "' has no .hst");
        }
        bodies[i]->add_restoring(
            db.hydrostatics->block<6, 6>(6 * link.set_body, 6 * link.set_body));
      }
    }
    if (links.empty()) continue;
    hydro::HydroSetOptions opt;
    opt.interaction = c.analysis.interaction;
    opt.drift = c.analysis.wave_drift;
    opt.memory_s = set.memory_s;
    opt.time_step_s = model::has_time(c.analysis) ? c.analysis.time_step_s : 0.0;
    opt.waves = c.environment.waves.spectrum != model::WaveSpectrum::none;
    core::SourceLocation at = set.where;
    if (at.key_path.empty()) at.key_path = "hydro[" + set.name + "]";
    sys.add(std::make_unique<hydro::HydroSetComponent>("hydro " + set.name, found->second, links,
                                                       c.environment, opt, at));
  }
}

}  // namespace floatsweep::engine::build::detail
