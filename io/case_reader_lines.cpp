// line_types, lines (ends and segments) and connections.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/lines/rod_element.hpp"
#include "io/case_reader_internal.hpp"
#include "io/csv_reader.hpp"

namespace floatsweep::io::detail {

namespace {

std::vector<std::string> body_names(const model::Case& c) {
  std::vector<std::string> out;
  for (const auto& b : c.bodies) out.push_back(b.name);
  return out;
}

// Anchors and prescribed points may sit on the sea floor or the surface, give or take
// rounding in the numbers a user copies from a drawing.
double vertical_tolerance_m(double water_depth_m) {
  return 1e-3 + 1e-6 * water_depth_m;
}

void read_prescribed(const YamlNode& p, model::LineEnd& end, const model::Case& c,
                     const std::string& base_dir) {
  p.expect_map("a mapping {point, harmonic | time_series}");
  p.check_keys({"point", "harmonic", "time_series"});
  end.kind = model::LineEndKind::prescribed;
  const YamlNode point = p.at("point", "3 numbers, m, the position at rest, global axes");
  end.point_m = point.as_vec3("m, global axes");
  const double depth = c.environment.water_depth_m;
  if (end.point_m.z() < -depth - vertical_tolerance_m(depth))
    point.item(2).fail("a point not below the sea floor (z >= " + format_number(-depth) + " m)",
                       format_number(end.point_m.z()) + " m");
  const std::string kind = p.exactly_one_of({"harmonic", "time_series"}, "the prescribed motion");
  if (kind == "harmonic") {
    const YamlNode h = p.at("harmonic");
    h.expect_map("a mapping {amplitude, period, phase}");
    h.check_keys({"amplitude", "period", "phase"});
    end.prescribed_harmonic = true;
    end.amplitude_m = h.required_vec3("amplitude", "m, global axes");
    end.period_s = h.required_positive("period", "s");
    end.phase_rad = deg_to_rad(h.number_or("phase", 0.0, "deg"));
  } else {
    const YamlNode ts = p.at("time_series");
    const std::string path = resolve_path(base_dir, ts.as_string("a path to a CSV file"));
    const CsvTable t = read_csv(path, 4, ts.where());
    check_min_rows(t, 2);
    check_strictly_increasing(t, 0, "time (s)");
    for (const auto& r : t.rows) {
      end.time_s.push_back(r[0]);
      end.offsets_m.emplace_back(r[1], r[2], r[3]);
    }
  }
}

model::LineEnd read_line_end(const YamlNode& e, const model::Case& c, const std::string& base_dir) {
  e.expect_map(
      "a line end: {anchor: [x, y, z]}, {body: NAME, point: [x, y, z]} or {prescribed: ...}");
  e.check_keys(
      {"anchor", "body", "point", "turret", "prescribed", "rotational_stiffness", "direction"});
  model::LineEnd end;
  end.where = e.where();
  if (auto k = e.find("rotational_stiffness")) {
    end.rotational_stiffness_n_m_rad = k->as_positive("N m/rad");
    end.rotational_where = k->where();
    const YamlNode d = e.at("direction",
                            "the end's clamped tangent direction [x, y, z] (with "
                            "rotational_stiffness)");
    const auto dir = d.as_vec3("-, global axes (body axes at a body end)");
    if (!(dir.norm() > 0)) d.fail("a non-zero direction", "[0, 0, 0]");
    end.direction = dir.normalized();
  } else {
    e.forbid("direction", "without rotational_stiffness (a pinned end has no direction)");
  }
  const std::string kind = e.exactly_one_of({"anchor", "body", "prescribed"}, "the kind of end");
  if (auto t = e.find("turret"); t && kind != "body")
    t->fail("a turret end on a body ({body: NAME, turret: true, point: [x, y, z]})");
  if (kind == "anchor") {
    e.forbid("point", "with an anchor (the anchor is the point)");
    end.kind = model::LineEndKind::anchor;
    const YamlNode a = e.at("anchor");
    end.point_m = a.as_vec3("m, global axes");
    const double depth = c.environment.water_depth_m;
    const double tol = vertical_tolerance_m(depth);
    if (end.point_m.z() > tol)
      a.item(2).fail("an anchor at or below the sea surface (z <= 0 m)",
                     format_number(end.point_m.z()) + " m");
    if (end.point_m.z() < -depth - tol)
      a.item(2).fail(
          "an anchor not below the sea floor (z >= -water_depth = " + format_number(-depth) + " m)",
          format_number(end.point_m.z()) + " m");
  } else if (kind == "body") {
    end.kind = model::LineEndKind::body;
    end.body = require_name(e.at("body"), body_names(c), "body");
    end.turret = e.bool_or("turret", false);
    if (end.turret) {
      const auto& body = *std::find_if(c.bodies.begin(), c.bodies.end(),
                                       [&](const auto& b) { return b.name == end.body; });
      if (!body.turret)
        e.at("turret").fail("a body with a turret (its key turret: {point, ...})",
                            "body " + end.body + ", which has no turret");
      end.point_m = e.required_vec3("point", "m, turntable axes from the turret's centre");
    } else {
      end.point_m = e.required_vec3("point", "m, body axes from the reference point");
    }
  } else {
    e.forbid("point", "beside 'prescribed' (its point goes inside it)");
    read_prescribed(e.at("prescribed"), end, c, base_dir);
  }
  return end;
}

model::Line read_line(const YamlNode& item, const model::Case& c, const std::string& base_dir,
                      std::vector<std::string>& names) {
  item.expect_map("a line {name, end_a, end_b, segments}");
  item.check_keys({"name", "end_a", "end_b", "segments", "outputs", "attachments"});
  model::Line line;
  line.where = item.where();
  line.name = read_unique_name(item, names, "line");
  line.end_a = read_line_end(item.at("end_a", "a line end"), c, base_dir);
  line.end_b = read_line_end(item.at("end_b", "a line end"), c, base_dir);
  std::vector<std::string> types;
  for (const auto& t : c.line_types) types.push_back(t.name);
  const YamlNode segs = item.at("segments", "a list of {type, length, elements}, from end_a");
  line.segments_where = segs.where();
  const auto list = segs.items("a list of segments {type, length, elements}, from end_a");
  if (list.empty()) segs.fail("at least one segment", "an empty list");
  double total_m = 0.0;
  for (const auto& s : list) {
    s.expect_map("a segment {type, length, elements}");
    s.check_keys({"type", "length", "elements"});
    model::Segment seg;
    seg.where = s.where();
    seg.type = require_name(s.at("type", "the name of a line type"), types, "line type");
    seg.length_m = s.required_positive("length", "m, unstretched");
    seg.elements = static_cast<int>(s.required_integer("elements", 1, "elements"));
    seg.elements_where = s.at("elements", "elements").where();
    total_m += seg.length_m;
    line.segments.push_back(std::move(seg));
  }
  long long total_elements = 0;
  for (const auto& seg : line.segments) total_elements += seg.elements;
  auto type_of = [&](const model::Segment& seg) -> const model::LineType& {
    return *std::find_if(c.line_types.begin(), c.line_types.end(),
                         [&](const auto& lt) { return lt.name == seg.type; });
  };
  // Buoyant segments are fine (a lazy wave), a line that floats as a whole is not: its
  // catenary start (and a mooring) needs a net weight in water.
  double line_weight_n = 0.0;
  for (const auto& seg : line.segments) {
    const auto rod = engine::lines::rod_properties(type_of(seg), c.environment.water_density_kg_m3,
                                                   c.environment.gravity_m_s2);
    line_weight_n += rod.wet_weight_n_m * seg.length_m;
  }
  if (!(line_weight_n > 0)) {
    core::SourceLocation at = line.where;
    if (at.file.empty()) at.file = c.source_file;
    std::ostringstream found;
    found << "segments weighing " << line_weight_n << " N in water in all";
    throw core::InputError(at, "a line that weighs more than its buoyancy", found.str());
  }
  // a moment on the end's tangent needs bending stiffness to carry it into the line
  for (const auto* e : {&line.end_a, &line.end_b}) {
    if (!(e->rotational_stiffness_n_m_rad > 0)) continue;
    const model::Segment& seg = e == &line.end_a ? line.segments.front() : line.segments.back();
    if (!(type_of(seg).ei_n_m2 > 0))
      throw core::InputError(e->rotational_where,
                             "a line type with bending stiffness (ei > 0) at this end",
                             "line type " + seg.type + " with ei = 0");
  }
  if (auto list = item.find("attachments")) {
    for (const auto& a : list->items("a list of {node, mass, weight_in_water, ...}")) {
      a.expect_map("an attachment {node, mass, weight_in_water, added_mass, cd, area}");
      a.check_keys({"node", "mass", "weight_in_water", "added_mass", "cd", "area"});
      model::NodeAttachment at;
      at.where = a.where();
      at.node = static_cast<int>(
          a.at("node", "a node index (0 = end_a)").as_integer(0, "node", total_elements));
      at.mass_kg = a.non_negative_or("mass", 0.0, "kg");
      at.weight_in_water_n = a.number_or("weight_in_water", 0.0, "N, down positive");
      // Archimedes: w = (m - rho V) g, so a weight in water above m g displaces less than
      // no water at all
      const double g = c.environment.gravity_m_s2;
      const double displaced_kg = at.mass_kg - at.weight_in_water_n / g;
      if (displaced_kg < -1e-9 * std::max(at.mass_kg, 1.0)) {
        std::ostringstream expected, found;
        expected << "weight_in_water at most mass x g (" << at.mass_kg * g << " N)";
        found << "weight_in_water " << at.weight_in_water_n << " N: more than it weighs in air";
        throw core::InputError(at.where, expected.str(), found.str());
      }
      at.added_mass_kg = a.non_negative_or("added_mass", 0.0, "kg");
      // the drag needs both its coefficient and its area: one alone is a mistake
      if (a.find("cd") && !a.find("area")) a.at("area", "the projected area (m^2) that cd acts on");
      if (a.find("area") && !a.find("cd")) a.at("cd", "the drag coefficient on the area");
      at.cd = a.non_negative_or("cd", 0.0, "-");
      at.area_m2 = a.non_negative_or("area", 0.0, "m^2");
      line.attachments.push_back(at);
    }
  }
  if (auto out = item.find("outputs")) {
    out->expect_map("a mapping {nodes, shape}");
    out->check_keys({"nodes", "shape"});
    int elements = 0;
    for (const auto& seg : line.segments) elements += seg.elements;
    if (auto nodes = out->find("nodes")) {
      for (const auto& n : nodes->items("a list of node indices (0 = end_a)")) {
        line.output_nodes.push_back(static_cast<int>(n.as_integer(0, "node", elements)));
      }
    }
    line.output_shape = out->bool_or("shape", false);
  }
  // Two fixed ends: a taut line may be shorter than their distance (pretension), but not so
  // short that it would have to stretch past its breaking strain MBL / EA (past
  // model::kMaxStrainWithoutMbl where the type gives no MBL).
  const auto fixed = [](const model::LineEnd& e) { return e.kind != model::LineEndKind::body; };
  if (fixed(line.end_a) && fixed(line.end_b)) {
    const double d = (line.end_a.point_m - line.end_b.point_m).norm();
    bool all_mbl = true;
    const double reach_m = model::line_reach_m(line, c.line_types, &all_mbl);
    if (reach_m < d * (1.0 - 1e-9))
      segs.fail("a line that reaches its fixed ends " + format_number(d) +
                    " m apart without breaking (a line too short to reach its ends: " +
                    format_number(total_m) + " m reaches " + format_number(reach_m) + " m at " +
                    (all_mbl ? "its MBL" : "MBL, or 10 % strain where no mbl is given") + ")",
                format_number(total_m) + " m");
  }
  return line;
}

model::ConnectionEnd read_connection_end(const YamlNode& e, const model::Case& c) {
  e.expect_map("a connection end: {body: NAME, point: [x, y, z]} or {anchor: [x, y, z]}");
  e.check_keys({"body", "point", "anchor"});
  model::ConnectionEnd end;
  const std::string kind = e.exactly_one_of({"body", "anchor"}, "the kind of end");
  if (kind == "anchor") {
    e.forbid("point", "with an anchor (the anchor is the point)");
    end.is_anchor = true;
    end.point_m = e.at("anchor").as_vec3("m, global axes");
  } else {
    end.body = require_name(e.at("body"), body_names(c), "body");
    end.point_m = e.required_vec3("point", "m, body axes from the reference point");
  }
  return end;
}

}  // namespace

FatigueSpec read_fatigue(const YamlNode& f) {
  f.expect_map("a mapping {curve, reference_breaking_strength, nominal_diameter | area}");
  f.check_keys({"curve", "reference_breaking_strength", "nominal_diameter", "area"});
  FatigueSpec spec;
  spec.where = f.where();
  spec.curve = f.required_string("curve", "a fatigue curve's name, e.g. api-2sk-studless-chain");
  spec.reference_breaking_strength_n = f.optional_positive("reference_breaking_strength", "N");
  if (f.has("nominal_diameter") && f.has("area"))
    f.at("area").fail("nominal_diameter or area, not both", "both");
  spec.nominal_diameter_m = f.optional_positive("nominal_diameter", "m, chain bar diameter");
  spec.area_m2 = f.optional_positive("area", "m^2, nominal area");
  return spec;
}

std::vector<model::LineType> read_line_types(const YamlNode& list) {
  std::vector<model::LineType> out;
  std::vector<std::string> names;
  for (const auto& item : list.items("a list of line types")) {
    item.expect_map("a line type {name, diameter, mass_per_length, ea, ...}");
    item.check_keys({"name", "diameter", "mass_per_length", "weight_in_water", "ea", "ei",
                     "cd_normal", "cd_tangential", "ca_normal", "ca_tangential", "mbl", "fatigue"});
    model::LineType t;
    t.where = item.where();
    t.name = read_unique_name(item, names, "line type");
    t.diameter_m = item.required_positive("diameter", "m, hydrodynamic diameter");
    t.mass_per_length_kg_m = item.required_positive("mass_per_length", "kg/m in air");
    if (auto w = item.find("weight_in_water")) t.weight_in_water_n_m = w->as_number("N/m");
    t.ea_n = item.required_positive("ea", "N, axial stiffness");
    t.ei_n_m2 = item.non_negative_or("ei", 0.0, "N m^2");
    t.cd_normal = item.non_negative_or("cd_normal", 0.0);
    t.cd_tangential = item.non_negative_or("cd_tangential", 0.0);
    t.ca_normal = item.non_negative_or("ca_normal", 0.0);
    t.ca_tangential = item.non_negative_or("ca_tangential", 0.0);
    t.mbl_n = item.optional_positive("mbl", "N");
    // read for its checks; floatsweep post reads it again from the stored case
    if (auto f = item.find("fatigue")) read_fatigue(*f);
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<model::Line> read_lines(const YamlNode& list, const model::Case& c,
                                    const std::string& base_dir) {
  std::vector<model::Line> out;
  std::vector<std::string> names;
  for (const auto& item : list.items("a list of lines"))
    out.push_back(read_line(item, c, base_dir, names));
  return out;
}

std::vector<model::Connection> read_connections(const YamlNode& list, const model::Case& c) {
  std::vector<model::Connection> out;
  std::vector<std::string> names;
  for (const auto& item : list.items("a list of connections")) {
    item.expect_map("a connection {name, kind, a, b, stiffness, unstretched_length}");
    item.check_keys({"name", "kind", "a", "b", "stiffness", "unstretched_length", "tension_only",
                     "damping", "mbl", "fatigue"});
    model::Connection k;
    k.where = item.where();
    k.name = read_unique_name(item, names, "connection");
    item.enum_or("kind", {"spring"}, 0);
    k.a = read_connection_end(item.at("a", "a connection end"), c);
    const YamlNode b = item.at("b", "a connection end");
    k.b = read_connection_end(b, c);
    if (k.a.is_anchor && k.b.is_anchor)
      b.fail("a body end (a and b cannot both be anchors)", "two anchors");
    if (!k.a.is_anchor && !k.b.is_anchor && k.a.body == k.b.body)
      b.at("body").fail("a body other than a's ('" + k.a.body + "')", "'" + k.b.body + "'");
    k.stiffness_n_m = item.required_non_negative("stiffness", "N/m");
    k.unstretched_length_m = item.required_non_negative("unstretched_length", "m");
    k.tension_only = item.bool_or("tension_only", true);
    k.damping_n_s_m = item.non_negative_or("damping", 0.0, "N s/m");
    item.optional_positive("mbl", "N");  // post's utilisation and T-N fatigue
    if (auto f = item.find("fatigue")) read_fatigue(*f);
    out.push_back(std::move(k));
  }
  return out;
}

}  // namespace floatsweep::io::detail
