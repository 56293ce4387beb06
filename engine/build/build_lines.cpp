#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "engine/bodies/kinematics.hpp"
#include "engine/build/build_parts.hpp"
#include "engine/core/errors.hpp"
#include "engine/lines/line_component.hpp"

namespace floatsweep::engine::build::detail {
namespace {

const model::LineType& line_type(const model::Case& c, const std::string& name) {
  const auto t = std::find_if(c.line_types.begin(), c.line_types.end(),
                              [&](const auto& lt) { return lt.name == name; });
  // io/case_reader_lines.cpp refuses a segment of an unknown type
  if (t == c.line_types.end()) throw std::invalid_argument("build_system: no line type " + name);
  return *t;
}

std::string metres(double m) {
  std::ostringstream out;
  out << std::setprecision(6) << m << " m";
  return out.str();
}

// Ends on a body: at the bodies' initial positions the line must reach them without
// breaking (io/case_reader_lines.cpp checks two fixed ends already), or no static Newton can.
void check_reach(const model::Case& c, const model::Line& line, const core::Vec3& a,
                 const core::Vec3& b) {
  if (line.end_a.kind != model::LineEndKind::body && line.end_b.kind != model::LineEndKind::body)
    return;
  const double d = (a - b).norm();
  bool all_mbl = true;
  const double reach = model::line_reach_m(line, c.line_types, &all_mbl);
  if (reach >= d * (1.0 - 1e-9)) return;
  double length = 0.0;
  for (const auto& s : line.segments) length += s.length_m;
  throw core::InputError(
      line.segments_where,
      "line " + line.name + " to reach its ends, " + metres(d) +
          " apart at the bodies' initial positions, without breaking (it reaches " + metres(reach) +
          " at " + (all_mbl ? "its MBL" : "MBL, or 10 % strain where no mbl is given") + ")",
      metres(length) + ", " + metres(d - reach) + " too short");
}

}  // namespace

void add_line(const model::Case& c, const model::Line& line, const BodyOffsets& offset_of,
              const TurretOffsets& turret_of,
              const std::shared_ptr<const environment::WaveField>& water, System& sys) {
  const auto& env = c.environment;
  std::vector<lines::LineSegmentSpec> segments;
  for (const auto& seg : line.segments) {
    lines::LineSegmentSpec spec;
    spec.rod =
        lines::rod_properties(line_type(c, seg.type), env.water_density_kg_m3, env.gravity_m_s2);
    spec.length_m = seg.length_m;
    spec.elements = seg.elements;
    segments.push_back(spec);
  }
  lines::SeabedContact floor;
  floor.depth_m = env.water_depth_m;
  floor.stiffness_pa_per_m = env.seabed.stiffness_pa_per_m;
  floor.damping_pa_s_per_m = env.seabed.damping_pa_s_per_m;
  floor.friction = env.seabed.friction;
  // the end's target and where it is at the bodies' initial positions
  auto end = [&](const model::LineEnd& e, core::Vec3& start) {
    lines::LineEndTarget t;
    t.kind = e.kind;
    t.point_m = e.point_m;
    t.motion = e;
    t.rotational_stiffness_n_m_rad = e.rotational_stiffness_n_m_rad;
    if (t.rotational_stiffness_n_m_rad > 0) t.direction = e.direction;
    start = e.point_m;
    if (e.kind == model::LineEndKind::body) {
      t.body_offset = offset_of.at(e.body);
      t.body_q0 = sys.initial_q().segment<6>(*t.body_offset);
      core::Vec3 p = e.point_m;
      if (e.turret) {
        // io/case_reader_lines.cpp refuses a turret end on a body without a turret
        const auto body = std::find_if(c.bodies.begin(), c.bodies.end(),
                                       [&](const auto& b) { return b.name == e.body; });
        if (body == c.bodies.end() || !body->turret || !turret_of.count(e.body))
          throw std::invalid_argument("build_system: body " + e.body + " has no turret");
        t.turret_offset = turret_of.at(e.body);
        t.turret_point_m = body->turret->point_m;
        p += t.turret_point_m;  // the bearing angle is zero at the start
      }
      start = bodies::point_position(bodies::make_pose(t.body_q0), p);
    }
    return t;
  };
  core::Vec3 start_a, start_b;
  lines::LineEndTarget a = end(line.end_a, start_a), b = end(line.end_b, start_b);
  check_reach(c, line, start_a, start_b);
  auto comp =
      std::make_unique<lines::LineComponent>(line.name, std::move(segments), floor, std::move(a),
                                             std::move(b), sys.size(), start_a, start_b);
  if (water) comp->set_water(environment::CurrentProfile(env.current), water);
  lines::LineOutputs outputs;
  outputs.nodes = line.output_nodes;
  outputs.shape = line.output_shape;
  outputs.mbl_a_n = line_type(c, line.segments.front().type).mbl_n;
  outputs.mbl_b_n = line_type(c, line.segments.back().type).mbl_n;
  comp->set_outputs(std::move(outputs));
  std::vector<lines::NodeLoad> node_loads;
  for (const auto& p : line.attachments) {
    // Archimedes: w = (m - rho V) g, so the displaced water's mass is m - w / g (never below
    // zero: io/case_reader_lines.cpp refuses a weight in water above m g)
    const double displaced = p.mass_kg - p.weight_in_water_n / env.gravity_m_s2;
    node_loads.push_back({p.node, p.mass_kg, p.weight_in_water_n, p.added_mass_kg,
                          std::max(displaced, 0.0),
                          0.5 * env.water_density_kg_m3 * p.cd * p.area_m2});
  }
  comp->set_node_loads(std::move(node_loads));
  const core::VecX& x0 = comp->initial_unknowns();
  for (int k = 0; k < comp->unknowns(); ++k) {
    sys.add_unknown("line " + line.name + " " + comp->unknown_name(k), x0(k), false);
  }
  sys.add(std::move(comp));
}

}  // namespace floatsweep::engine::build::detail
