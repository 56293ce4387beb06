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
  if (!c.lines.empty() && c.analysis.type != model::AnalysisType::statics) {
    // The line dynamics assemble (and their tangents are tested) but do not yet converge
    // robustly nor run fast enough to offer: the product refuses them for now.
    core::SourceLocation at = c.lines.front().where;
    if (at.key_path.empty()) at.key_path = "lines";
    throw core::InputError(at, "a feature this version of FloatSweep runs",
                           "mooring lines in a decay or dynamic analysis (statics only so far)");
  }
  return engine::system::build_system(c, load_hydro(c));
}

}  // namespace floatsweep::scheduler
