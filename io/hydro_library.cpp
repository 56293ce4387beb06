#include "io/hydro_library.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/core/errors.hpp"
#include "io/wamit_reader.hpp"

namespace floatsweep::io {
namespace {

// How far a body may be from where its multi-body data were computed (m, deg): the
// positions are given to the case's precision, the interaction terms change on the scale of
// a wavelength.
constexpr double kPositionTolerance_m = 1e-3;
constexpr double kYawTolerance_deg = 1e-3;

const model::HydroSet& set_named(const model::Case& c, const std::string& name) {
  for (const auto& s : c.hydro)
    if (s.name == name) return s;
  throw std::logic_error("hydro set '" + name + "' not in the case");
}

// The single-body data of `interaction: none`: a set of one body (the reader has checked
// the name), and needed where the body's own set holds several.
void check_alone(const model::Case& c, const model::Body& b,
                 const engine::hydro::HydroLibrary& library,
                 const engine::hydro::HydroDatabase& db) {
  core::SourceLocation at = b.where;
  at.key_path = "bodies[" + b.name + "].hydro.alone";
  if (b.hydro.alone_set.empty()) {
    if (c.analysis.interaction == model::Interaction::none && db.body_count > 1) {
      throw core::InputError(
          at,
          "the body's single-body data set (hydro: {set, body, alone: NAME}): interaction "
          "'none' uses each body's coefficients computed with it alone in the water",
          "none, and data set '" + b.hydro.set + "' holds " + std::to_string(db.body_count) +
              " bodies");
    }
    return;
  }
  const auto found = library.find(b.hydro.alone_set);
  if (found == library.end()) return;
  const auto& alone = *found->second;
  if (alone.body_count != 1 || b.hydro.alone_body != 1) {
    throw core::InputError(at, "a data set of this body alone (one body)",
                           "body " + std::to_string(b.hydro.alone_body) + " of '" +
                               b.hydro.alone_set + "', which holds " +
                               std::to_string(alone.body_count));
  }
  if (b.hydrostatics == model::HydrostaticsSource::wamit && !alone.hydrostatics &&
      c.analysis.interaction == model::Interaction::none) {
    throw core::InputError(at, "a data set with ROOT.hst for 'hydrostatics: wamit'",
                           "no .hst in " + alone.root);
  }
}

// A body of a multi-body set where the set says its coefficients were computed: the
// interaction terms belong to that layout and no other (a campaign's separation would
// otherwise keep them silently).
void check_position(const model::Case& c, const model::Body& b,
                    const engine::hydro::HydroDatabase& db) {
  const model::HydroSet& set = set_named(c, b.hydro.set);
  if (set.body_positions.empty()) return;
  if (static_cast<int>(set.body_positions.size()) != db.body_count) {
    core::SourceLocation at = set.where;
    at.key_path = "hydro[" + set.name + "].body_positions";
    throw core::InputError(at,
                           std::to_string(db.body_count) + " positions, one per body of " + db.root,
                           std::to_string(set.body_positions.size()));
  }
  const core::Vec3& p = set.body_positions[static_cast<std::size_t>(b.hydro.body - 1)];
  const double dx = std::hypot(b.position(0) - p(0), b.position(1) - p(1));
  const double dyaw = std::abs(b.position(5) - p(2));
  if (dx > kPositionTolerance_m || dyaw > kYawTolerance_deg) {
    core::SourceLocation at = b.where;
    at.key_path = "bodies[" + b.name + "].position";
    std::ostringstream want, got;
    want << "the layout data set '" << set.name << "' was computed for (hydro[" << set.name
         << "].body_positions: x " << p(0) << " m, y " << p(1) << " m, yaw " << p(2)
         << " deg), or data computed for this layout";
    got << "x " << b.position(0) << " m, y " << b.position(1) << " m, yaw " << b.position(5)
        << " deg";
    throw core::InputError(at, want.str(), got.str());
  }
}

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
    check_alone(c, b, library, db);
    if (c.analysis.interaction != model::Interaction::none) check_position(c, b, db);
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
