#include "engine/build/build_system.hpp"

#include "engine/bodies/added_mass_coupling.hpp"
#include "engine/build/build_parts.hpp"
#include "engine/build/memory_estimate.hpp"
#include "engine/hydro/hull_loads.hpp"

namespace floatsweep::engine::build {

System build_system(const model::Case& c, const hydro::HydroLibrary& hydro) {
  check_memory(c);  // before the first allocation that grows with the case
  System sys;
  const double duration = model::has_time(c.analysis) ? c.analysis.duration_s : 0.0;
  detail::BodyOffsets offset_of;
  std::vector<bodies::BodyComponent*> bodies;
  for (std::size_t i = 0; i < c.bodies.size(); ++i) {
    const auto& b = c.bodies[i];
    const int offset = 6 * static_cast<int>(i);
    offset_of[b.name] = offset;
    for (int k = 0; k < 6; ++k) {
      const auto dof = static_cast<std::size_t>(k);
      sys.add_unknown("body " + b.name + " " + model::kDofNames[dof], b.position(k),
                      b.fixed_dofs[dof]);
    }
    auto body = std::make_unique<bodies::BodyComponent>(b, c.environment, offset, duration);
    bodies.push_back(body.get());
    sys.add(std::move(body));
  }
  // the turntables' yaws: body-block coordinates after every body's six, each starting at its
  // hull's yaw (the bearing angle zero)
  detail::TurretOffsets turret_of;
  for (const auto& b : c.bodies) {
    if (!b.turret) continue;
    const int offset = sys.size();
    turret_of[b.name] = offset;
    sys.add_unknown("body " + b.name + " turret yaw", b.position(5), false);
    bodies::BearingProperties p;
    p.inertia_zz_kg_m2 = b.turret->inertia_zz_kg_m2;
    p.damping_n_m_s_rad = b.turret->damping_n_m_s_rad;
    p.friction_moment_n_m = b.turret->friction_moment_n_m;
    if (b.turret->slip_rate_rad_s) p.slip_rate_rad_s = *b.turret->slip_rate_rad_s;
    sys.add(std::make_unique<bodies::TurretComponent>(b.name, offset_of.at(b.name), offset, p));
  }
  detail::add_hydro(c, hydro, offset_of, bodies, sys);
  for (const auto& b : c.bodies) {
    const bool wind = b.wind.model != model::HullLoadModel::none &&
                      c.environment.wind.spectrum != model::WindSpectrum::none;
    // Morison strips also drag on the body's motion in still water.
    const bool current =
        b.current.model == model::HullLoadModel::morison ||
        (b.current.model != model::HullLoadModel::none && !c.environment.current.profile.empty());
    if (wind || current) {
      sys.add(std::make_unique<hydro::HullLoadComponent>("hull loads " + b.name,
                                                         offset_of.at(b.name), b, c.environment));
    }
  }
  for (const auto& m : c.added_mass_coupling) {
    sys.add(std::make_unique<bodies::AddedMassCoupling>("added mass " + m.body_a + "-" + m.body_b,
                                                        offset_of.at(m.body_a),
                                                        offset_of.at(m.body_b), m.matrix));
  }
  for (const auto& conn : c.connections) {
    auto end = [&](const model::ConnectionEnd& e) {
      connections::SpringEnd s;
      s.point_m = e.point_m;
      if (!e.is_anchor) s.offset = offset_of.at(e.body);
      return s;
    };
    sys.add(std::make_unique<connections::Spring>(conn, end(conn.a), end(conn.b)));
  }
  // one wave field for all lines (a calm one without waves: the current alone)
  std::shared_ptr<const environment::WaveField> water;
  if (!c.lines.empty()) {
    water = std::make_shared<const environment::WaveField>(
        c.environment.waves.spectrum != model::WaveSpectrum::none
            ? environment::make_wave_field(c.environment)
            : environment::WaveField());
  }
  for (const auto& line : c.lines) detail::add_line(c, line, offset_of, turret_of, water, sys);
  sys.finish();
  return sys;
}

}  // namespace floatsweep::engine::build
