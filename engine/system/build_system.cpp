#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

#include "engine/bodies/added_mass_coupling.hpp"
#include "engine/bodies/kinematics.hpp"
#include "engine/hydro/hull_loads.hpp"
#include "engine/hydro/hydro_component.hpp"
#include "engine/system/system.hpp"

namespace floatsweep::engine::system {
namespace {

// The Model may hold what a later part of the engine computes; refuse it clearly rather than
// run a case without a load the user asked for.
[[noreturn]] void unsupported(const model::Case& c, core::SourceLocation where,
                              const std::string& key_path, const std::string& what) {
  if (where.file.empty()) where.file = c.source_file;
  if (where.key_path.empty()) where.key_path = key_path;
  throw core::InputError(where, "a feature this version of FloatSweep runs", what);
}

void check_supported(const model::Case& c) {
  const auto& env = c.environment;
  const bool any_hydro = std::any_of(c.bodies.begin(), c.bodies.end(),
                                     [](const auto& b) { return !b.hydro.set.empty(); });
  if (env.waves.spectrum != model::WaveSpectrum::none && !any_hydro && c.lines.empty()) {
    unsupported(c, {}, "environment.waves",
                "waves without a hydro data set or a line (nothing for them to act on)");
  }
  if (c.analysis.wave_drift != model::WaveDrift::none &&
      env.waves.spectrum == model::WaveSpectrum::none) {
    unsupported(c, c.analysis.where, "analysis.wave_drift", "wave drift without waves");
  }
}

}  // namespace

void System::assemble(const State& s, Assembly& out) const {
  for (const auto& c : components_) c->assemble(s, out);
}

void System::start(double t_s, const core::VecX& q, const core::VecX& v) {
  for (auto& c : components_) c->start(t_s, q, v);
}

void System::begin_step(double t_n_s, double h_s, double alpha_f) {
  for (auto& c : components_) c->begin_step(t_n_s, h_s, alpha_f);
}

void System::predict(double t_n_s, double h_s, double alpha_f, double ramp, const core::VecX& q_n,
                     core::VecX& q) {
  for (auto& c : components_) c->predict(t_n_s, h_s, alpha_f, ramp, q_n, q);
}

void System::end_step(double t_s, const core::VecX& q, const core::VecX& v) {
  for (auto& c : components_) c->end_step(t_s, q, v);
}

namespace {

// One HydroSetComponent per data set that bodies use; the WAMIT hydrostatics go to the bodies.
void add_hydro(const model::Case& c, const HydroLibrary& library,
               const std::map<std::string, int>& offset_of,
               std::vector<bodies::BodyComponent*>& body_components,
               std::vector<std::unique_ptr<Component>>& components) {
  for (const auto& set : c.hydro) {
    std::vector<hydro::HydroLink> links;
    const auto found = library.find(set.name);
    for (std::size_t i = 0; i < c.bodies.size(); ++i) {
      const auto& b = c.bodies[i];
      if (b.hydro.set != set.name) continue;
      if (found == library.end()) {
        throw std::invalid_argument("build_system: hydro set '" + set.name + "' not loaded");
      }
      const auto& db = *found->second;
      if (b.hydro.body > db.body_count) {
        core::SourceLocation at = b.where;
        at.key_path = "bodies[" + b.name + "].hydro.body";
        throw core::InputError(
            at,
            "a body of data set '" + set.name + "' (1 to " + std::to_string(db.body_count) + ")",
            std::to_string(b.hydro.body));
      }
      hydro::HydroLink link;
      link.set_body = b.hydro.body - 1;
      link.offset = offset_of.at(b.name);
      link.name = b.name;
      // A single-body data set has its WAMIT origin at the body: take the wave phase at the
      // body's initial position. A multi-body set's frame is the case's own.
      if (db.body_count == 1) link.phase_origin_m = b.position.head<2>();
      link.initial_yaw_rad = b.position(5);
      links.push_back(link);
      if (b.hydrostatics == model::HydrostaticsSource::wamit) {
        if (!db.hydrostatics) {
          core::SourceLocation at = b.where;
          at.key_path = "bodies[" + b.name + "].hydrostatics";
          throw core::InputError(at, "a data set with ROOT.hst for 'hydrostatics: wamit'",
                                 "no .hst in " + db.root);
        }
        body_components[i]->add_restoring(
            db.hydrostatics->block<6, 6>(6 * link.set_body, 6 * link.set_body));
      }
    }
    if (links.empty()) continue;
    hydro::HydroSetOptions opt;
    opt.interaction = c.analysis.interaction;
    opt.drift = c.analysis.wave_drift;
    opt.memory_s = set.memory_s;
    opt.time_step_s =
        c.analysis.type == model::AnalysisType::statics ? 0.0 : c.analysis.time_step_s;
    opt.waves = c.environment.waves.spectrum != model::WaveSpectrum::none;
    core::SourceLocation at = set.where;
    if (at.key_path.empty()) at.key_path = "hydro[" + set.name + "]";
    components.push_back(std::make_unique<hydro::HydroSetComponent>(
        "hydro " + set.name, found->second, links, c.environment, opt, at));
  }
}

// One LineComponent per line, its unknowns from `offset` on; returns the next free offset.
int add_line(const model::Case& c, const model::Line& line,
             const std::map<std::string, int>& offset_of, int offset,
             std::vector<std::string>& names, std::vector<bool>& fixed, core::VecX& q0,
             std::vector<std::unique_ptr<Component>>& components,
             std::vector<const lines::LineComponent*>& line_components,
             const std::shared_ptr<const environment::WaveField>& water) {
  const auto& env = c.environment;
  std::vector<lines::LineSegmentSpec> segments;
  double line_weight = 0.0;  // N, in water
  for (const auto& seg : line.segments) {
    const auto type = std::find_if(c.line_types.begin(), c.line_types.end(),
                                   [&](const auto& t) { return t.name == seg.type; });
    if (type == c.line_types.end()) {
      core::SourceLocation at = seg.where;
      if (at.file.empty()) at.file = c.source_file;
      throw core::InputError(at, "a line type of line_types", seg.type);
    }
    lines::LineSegmentSpec spec;
    spec.rod = lines::rod_properties(*type, env.water_density_kg_m3, env.gravity_m_s2);
    spec.length_m = seg.length_m;
    spec.elements = seg.elements;
    segments.push_back(spec);
    line_weight += spec.rod.wet_weight_n_m * spec.length_m;
  }
  if (!(line_weight > 0)) {
    // buoyant segments are fine (a lazy wave), a line that floats as a whole is not: its
    // catenary start (and a mooring) needs a net weight in water
    core::SourceLocation at = line.where;
    if (at.file.empty()) at.file = c.source_file;
    std::ostringstream found;
    found << "segments weighing " << line_weight << " N in water in all";
    throw core::InputError(at, "a line that weighs more than its buoyancy", found.str());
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
      t.body_q0 = q0.segment<6>(*t.body_offset);
      start = bodies::point_position(bodies::make_pose(t.body_q0), e.point_m);
    }
    return t;
  };
  core::Vec3 start_a, start_b;
  lines::LineEndTarget a = end(line.end_a, start_a), b = end(line.end_b, start_b);
  auto comp = std::make_unique<lines::LineComponent>(
      line.name, std::move(segments), floor, std::move(a), std::move(b), offset, start_a, start_b);
  if (water) comp->set_water(environment::CurrentProfile(env.current), water, c.analysis.ramp_s);
  lines::LineOutputs outputs;
  outputs.nodes = line.output_nodes;
  outputs.shape = line.output_shape;
  auto mbl = [&](const model::Segment& seg) {
    const auto t = std::find_if(c.line_types.begin(), c.line_types.end(),
                                [&](const auto& lt) { return lt.name == seg.type; });
    return t->mbl_n;
  };
  outputs.mbl_a_n = mbl(line.segments.front());
  outputs.mbl_b_n = mbl(line.segments.back());
  comp->set_outputs(std::move(outputs));
  std::vector<lines::NodeLoad> node_loads;
  for (const auto& a : line.attachments) {
    // Archimedes: w = (m - rho V) g, so the displaced water's mass is m - w / g
    const double displaced = a.mass_kg - a.weight_in_water_n / env.gravity_m_s2;
    if (displaced < -1e-9 * std::max(a.mass_kg, 1.0)) {
      std::ostringstream expected, found;
      expected << "weight_in_water at most mass x g (" << a.mass_kg * env.gravity_m_s2 << " N)";
      found << "weight_in_water " << a.weight_in_water_n << " N: more than it weighs in air";
      throw core::InputError(a.where, expected.str(), found.str());
    }
    node_loads.push_back({a.node, a.mass_kg, a.weight_in_water_n, a.added_mass_kg,
                          std::max(displaced, 0.0),
                          0.5 * env.water_density_kg_m3 * a.cd * a.area_m2});
  }
  comp->set_node_loads(std::move(node_loads));
  const int n = comp->unknowns();
  q0.conservativeResize(offset + n);
  q0.segment(offset, n) = comp->initial_unknowns();
  for (int k = 0; k < n; ++k) {
    names.push_back("line " + line.name + " " + comp->unknown_name(k));
    fixed.push_back(false);
  }
  line_components.push_back(comp.get());
  components.push_back(std::move(comp));
  return offset + n;
}

}  // namespace

std::vector<solve::ArrowBlockShape> System::block_shapes() const {
  std::vector<solve::ArrowBlockShape> out;
  for (const auto* l : lines_) {
    out.push_back({l->unknowns(), lines::kLineHalfBandwidth, lines::kLineHalfBandwidth});
  }
  return out;
}

System build_system(const model::Case& c, const HydroLibrary& hydro) {
  check_supported(c);
  System sys;
  const double duration =
      c.analysis.type == model::AnalysisType::statics ? 0.0 : c.analysis.duration_s;
  std::map<std::string, int> offset_of;
  std::vector<bodies::BodyComponent*> body_components;
  const int n = 6 * static_cast<int>(c.bodies.size());
  sys.q0_ = core::VecX::Zero(n);
  for (std::size_t i = 0; i < c.bodies.size(); ++i) {
    const auto& b = c.bodies[i];
    const int offset = 6 * static_cast<int>(i);
    offset_of[b.name] = offset;
    for (int k = 0; k < 6; ++k) {
      sys.dof_names_.push_back("body " + b.name + " " +
                               model::kDofNames[static_cast<std::size_t>(k)]);
      sys.fixed_.push_back(b.fixed_dofs[static_cast<std::size_t>(k)]);
    }
    sys.q0_.segment<6>(offset) = b.position;
    auto body = std::make_unique<bodies::BodyComponent>(b, c.environment, offset, duration);
    sys.bodies_.push_back(body.get());
    body_components.push_back(body.get());
    sys.components_.push_back(std::move(body));
  }
  add_hydro(c, hydro, offset_of, body_components, sys.components_);
  for (const auto& b : c.bodies) {
    const bool wind = b.wind.model != model::HullLoadModel::none &&
                      c.environment.wind.spectrum != model::WindSpectrum::none;
    // Morison strips also drag on the body's motion in still water.
    const bool current =
        b.current.model == model::HullLoadModel::morison ||
        (b.current.model != model::HullLoadModel::none && !c.environment.current.profile.empty());
    if (wind || current) {
      sys.components_.push_back(std::make_unique<hydro::HullLoadComponent>(
          "hull loads " + b.name, offset_of.at(b.name), b, c.environment));
    }
  }
  for (const auto& m : c.added_mass_coupling) {
    sys.components_.push_back(std::make_unique<bodies::AddedMassCoupling>(
        "added mass " + m.body_a + "-" + m.body_b, offset_of.at(m.body_a), offset_of.at(m.body_b),
        m.matrix));
  }
  for (const auto& conn : c.connections) {
    auto end = [&](const model::ConnectionEnd& e) {
      connections::SpringEnd s;
      s.point_m = e.point_m;
      if (!e.is_anchor) s.offset = offset_of.at(e.body);
      return s;
    };
    auto spring = std::make_unique<connections::Spring>(conn, end(conn.a), end(conn.b));
    sys.springs_.push_back(spring.get());
    sys.components_.push_back(std::move(spring));
  }
  int offset = n;
  // one wave field for all lines (a calm one without waves: the current alone)
  std::shared_ptr<const environment::WaveField> water;
  if (!c.lines.empty()) {
    water = std::make_shared<const environment::WaveField>(
        c.environment.waves.spectrum != model::WaveSpectrum::none
            ? environment::make_wave_field(c.environment)
            : environment::WaveField());
  }
  for (const auto& line : c.lines) {
    offset = add_line(c, line, offset_of, offset, sys.dof_names_, sys.fixed_, sys.q0_,
                      sys.components_, sys.lines_, water);
  }
  sys.magnitude_ = sys.q0_.cwiseAbs().cwiseMax(1.0);
  for (const auto* l : sys.lines_) {
    for (int k = 0; k < l->unknowns(); ++k) sys.magnitude_(l->offset() + k) = l->magnitude(k);
  }
  return sys;
}

}  // namespace floatsweep::engine::system
