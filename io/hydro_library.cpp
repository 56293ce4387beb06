#include "io/hydro_library.hpp"

#include <filesystem>
#include <memory>
#include <string>

#include "engine/core/errors.hpp"
#include "io/wamit_reader.hpp"

namespace floatsweep::io {
namespace {

void check_bodies(const model::Case& c, const engine::hydro::HydroLibrary& library) {
  for (const auto& b : c.bodies) {
    if (b.hydro.set.empty()) continue;
    const auto found = library.find(b.hydro.set);
    if (found == library.end()) continue;  // the reader has checked the set's name
    const auto& db = *found->second;
    if (b.hydro.body > db.body_count) {
      core::SourceLocation at = b.where;
      at.key_path = "bodies[" + b.name + "].hydro.body";
      throw core::InputError(
          at,
          "a body of data set '" + b.hydro.set + "' (1 to " + std::to_string(db.body_count) + ")",
          std::to_string(b.hydro.body));
    }
    if (b.hydrostatics == model::HydrostaticsSource::wamit && !db.hydrostatics) {
      core::SourceLocation at = b.where;
      at.key_path = "bodies[" + b.name + "].hydrostatics";
      throw core::InputError(at, "a data set with ROOT.hst for 'hydrostatics: wamit'",
                             "no .hst in " + db.root);
    }
  }
}

}  // namespace

engine::hydro::HydroLibrary load_hydro(const model::Case& c) {
  engine::hydro::HydroLibrary out;
  for (const auto& set : c.hydro) {
    std::error_code ec;
    if (!std::filesystem::exists(set.wamit_path + ".1", ec))
      throw core::InputError(set.wamit_where,
                             "the root of a WAMIT data set (at least ROOT.1 must exist)",
                             "no file " + set.wamit_path + ".1");
    try {
      out[set.name] = std::make_shared<const engine::hydro::HydroDatabase>(
          read_wamit(set.wamit_path, set.length_scale_m, c.environment.water_density_kg_m3,
                     c.environment.gravity_m_s2));
    } catch (const core::InputError& e) {
      // located in the WAMIT file; the key is the case's that named it (as for a CSV)
      core::SourceLocation at = e.where();
      at.key_path = set.wamit_where.key_path +
                    (at.key_path.empty() ? std::string() : ", field " + at.key_path);
      throw core::InputError(at, e.expected(), e.found());
    }
  }
  check_bodies(c, out);
  return out;
}

}  // namespace floatsweep::io
