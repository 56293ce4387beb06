// bodies: mass and inertia, position, hydrodynamic data, damping, hull wind and current
// loads, fixed DOFs, applied loads; and added_mass_coupling between bodies.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "io/case_reader_internal.hpp"
#include "io/csv_reader.hpp"

namespace floatsweep::io::detail {

namespace {

const std::vector<std::string> kBodyKeys = {"name",
                                            "hydro",
                                            "mass",
                                            "cog",
                                            "radii_of_gyration",
                                            "inertia",
                                            "position",
                                            "hydrostatics",
                                            "displaced_volume",
                                            "damping",
                                            "wind",
                                            "current",
                                            "fixed_dofs",
                                            "added_mass",
                                            "stiffness",
                                            "loads",
                                            "turret"};

std::vector<std::string> hydro_names(const model::Case& c) {
  std::vector<std::string> out;
  for (const auto& h : c.hydro) out.push_back(h.name);
  return out;
}

// Inertia about the cog: 3x3, or the rotational block of a 6x6; symmetric, positive definite.
Mat3 read_inertia(const YamlNode& node) {
  const Eigen::MatrixXd full = node.as_matrix3_or_6();
  const Eigen::Index off = full.rows() == 6 ? 3 : 0;
  const Mat3 m = full.block<3, 3>(off, off);
  const double scale = m.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      if (std::abs(m(i, j) - m(j, i)) <= 1e-9 * scale) continue;
      const YamlNode x =
          node.item(static_cast<std::size_t>(j + off)).item(static_cast<std::size_t>(i + off));
      x.fail("a symmetric inertia matrix (row " + std::to_string(j + off + 1) + ", column " +
                 std::to_string(i + off + 1) + " equal to " + format_number(m(i, j)) +
                 ", its mirror)",
             format_number(m(j, i)));
    }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(m);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev.minCoeff() > 1e-12 * std::max(scale, 1e-300)))
    node.fail("a positive definite inertia matrix (kg m^2 about the cog)",
              "principal moments " + format_number(ev[0]) + ", " + format_number(ev[1]) + ", " +
                  format_number(ev[2]));
  return m;
}

// Wind and current hull coefficient tables: angle_deg, cx, cy, cmz. The angle runs from
// 0 to 180 (a hull symmetric about its centreline; the other side is mirrored) or from 0
// to 360 (a full circle, the 360 row equal to the 0 row).
CsvTable read_coefficient_table(const YamlNode& node, const std::string& base_dir) {
  const std::string path = resolve_path(base_dir, node.as_string("a path to a CSV table"));
  CsvTable t = read_csv(path, 4, node.where());
  check_min_rows(t, 2);
  check_strictly_increasing(t, 0, "angle_deg");
  if (std::abs(t.rows.front()[0]) > 1e-9)
    throw core::InputError(t.where(0), "a table starting at angle 0 deg",
                           format_number(t.rows.front()[0]) + " deg");
  const double last = t.rows.back()[0];
  const std::size_t n = t.rows.size() - 1;
  if (std::abs(last - 180.0) > 1e-9 && std::abs(last - 360.0) > 1e-9)
    throw core::InputError(t.where(n),
                           "a table ending at 180 deg (symmetric hull) or 360 deg (full circle)",
                           format_number(last) + " deg");
  if (std::abs(last - 360.0) <= 1e-9) {
    double scale = 0.0;
    for (const auto& r : t.rows)
      for (int k = 1; k < 4; ++k) scale = std::max(scale, std::abs(r[k]));
    for (int k = 1; k < 4; ++k)
      if (std::abs(t.rows[n][k] - t.rows[0][k]) > 1e-6 * scale)
        throw core::InputError(
            t.where(n), "the 360 deg row equal to the 0 deg row (a closed circle)",
            "value " + std::to_string(k + 1) + " = " + format_number(t.rows[n][k]) + " against " +
                format_number(t.rows[0][k]));
  }
  return t;
}

// Morison strips along the body's z axis (a spar's current load): at least one
// {z_top, z_bottom, diameter, cd}, z_top above z_bottom; `centre` is the axis's [x, y].
void read_morison_strips(const YamlNode& node, model::HullLoad& h) {
  node.check_keys({"model", "strips", "centre"}, "(keys of the morison model)");
  const YamlNode list = node.at("strips", "a list of {z_top, z_bottom, diameter, cd}");
  const std::string what = "a list of strips {z_top, z_bottom, diameter, cd}";
  const auto items = list.items(what);
  if (items.empty()) list.fail(what + ", at least one", "an empty list");
  for (const auto& item : items) {
    item.expect_map("a strip {z_top, z_bottom, diameter, cd}");
    item.check_keys({"z_top", "z_bottom", "diameter", "cd"}, "(keys of a Morison strip)");
    model::MorisonStrip s;
    s.z_top_m = item.required_number("z_top", "m, body axes");
    s.z_bottom_m = item.required_number("z_bottom", "m, body axes");
    if (!(s.z_bottom_m < s.z_top_m))
      item.at("z_bottom")
          .fail("a number below z_top = " + format_number(s.z_top_m) + " (m, body axes)");
    s.diameter_m = item.required_positive("diameter", "m");
    s.cd = item.required_non_negative("cd", "normal drag coefficient");
    h.strips.push_back(s);
  }
  if (auto c = node.find("centre")) {
    const auto xy = c->as_numbers(2, "m, body axes [x, y] of the strips' axis");
    h.centre_m = core::Vec3(xy[0], xy[1], 0.0);
  }
}

model::HullLoad read_hull_load(const YamlNode& node, bool wind, const std::string& base_dir) {
  node.expect_map(wind ? "a mapping {model: table | coefficient, ...}"
                       : "a mapping {model: table | coefficient | morison, ...}");
  model::HullLoad h;
  static const std::vector<std::string> wind_models = {"table", "coefficient"};
  static const std::vector<std::string> current_models = {"table", "coefficient", "morison"};
  if (auto mn = node.find("model");
      wind && mn && mn->is_scalar() && mn->raw().Scalar() == "morison")
    mn->fail(
        "table or coefficient (Morison strips carry current loads only; wind on strips is "
        "not offered)");
  const std::size_t m = node.required_enum("model", wind ? wind_models : current_models);
  if (m == 2) {
    h.model = model::HullLoadModel::morison;
    read_morison_strips(node, h);
    return h;
  }
  if (m == 1) {
    h.model = model::HullLoadModel::coefficient;
    // `cw` is the contract's spelling for wind; `coefficient` works for both.
    if (wind)
      node.check_keys({"model", "coefficient", "cw", "centre"}, "(keys of the coefficient model)");
    else
      node.check_keys({"model", "coefficient", "centre"}, "(keys of the coefficient model)");
    const std::string key =
        wind ? node.exactly_one_of({"coefficient", "cw"}, "N s^2/m^2") : std::string("coefficient");
    h.coefficient = node.required_non_negative(key, "N s^2/m^2, F = c V^2");
  } else {
    h.model = model::HullLoadModel::table;
    if (wind)
      node.check_keys({"model", "frontal_area", "lateral_area", "length", "table", "centre"},
                      "(keys of a wind table)");
    else
      node.check_keys({"model", "length", "draft", "table", "centre"},
                      "(keys of a current table, scaled by length x draft)");
    const YamlNode table = node.at("table", "CSV: angle_deg, cx, cy, cmz");
    const CsvTable t = read_coefficient_table(table, base_dir);
    h.table_path = t.path;
    for (const auto& r : t.rows) h.table.push_back({r[0], r[1], r[2], r[3]});
    if (wind) {
      h.frontal_area_m2 = node.required_positive("frontal_area", "m^2");
      h.lateral_area_m2 = node.required_positive("lateral_area", "m^2");
      // The yaw moment scales with a length; without one only a zero cmz column makes sense.
      bool moment = false;
      for (const auto& r : t.rows) moment = moment || r[3] != 0.0;
      if (moment)
        h.length_m = node.required_positive("length", "m, for the yaw moment: cmz is not zero");
      else
        h.length_m = node.positive_or("length", 0.0, "m");
    } else {
      h.length_m = node.required_positive("length", "m, Lpp");
      h.draft_m = node.required_positive("draft", "m, T");
    }
  }
  h.centre_m = node.vec3_or("centre", core::Vec3::Zero(), "m, body axes");
  return h;
}

model::AppliedLoad read_load(const YamlNode& item, const std::string& base_dir) {
  item.expect_map("a load {constant: ...}, {harmonic: ...} or {time_series: ...}");
  item.check_keys({"constant", "harmonic", "time_series"}, "(one per list item)");
  model::AppliedLoad load;
  load.where = item.where();
  const std::string kind =
      item.exactly_one_of({"constant", "harmonic", "time_series"}, "one load per list item");
  if (kind == "constant") {
    load.kind = model::AppliedLoadKind::constant;
    load.value = item.at("constant").as_vec6("N, N m");
  } else if (kind == "harmonic") {
    load.kind = model::AppliedLoadKind::harmonic;
    const YamlNode h = item.at("harmonic");
    h.expect_map("a mapping {amplitude, period, phase}");
    h.check_keys({"amplitude", "period", "phase"});
    load.value = h.required_vec6("amplitude", "N, N m");
    load.period_s = h.required_positive("period", "s");
    load.phase_rad = deg_to_rad(h.number_or("phase", 0.0, "deg"));
  } else {
    load.kind = model::AppliedLoadKind::time_series;
    const YamlNode ts = item.at("time_series");
    const std::string path = resolve_path(base_dir, ts.as_string("a path to a CSV file"));
    const CsvTable t = read_csv(path, 7, ts.where());
    check_min_rows(t, 2);
    check_strictly_increasing(t, 0, "time (s)");
    load.source_path = t.path;
    load.where = ts.where();
    for (const auto& r : t.rows) {
      load.time_s.push_back(r[0]);
      Vec6 v;
      for (int k = 0; k < 6; ++k) v[k] = r[k + 1];
      load.series.push_back(v);
    }
  }
  return load;
}

// turret: {point, inertia_zz, bearing: {damping, friction_moment}} (docs/input-reference.md)
model::Turret read_turret(const YamlNode& t) {
  t.expect_map("a turret {point: [x, y, z], inertia_zz, bearing: {damping, friction_moment}}");
  t.check_keys({"point", "inertia_zz", "bearing"});
  model::Turret turret;
  turret.where = t.where();
  turret.point_m = t.required_vec3("point", "m, body axes: the turret's centre");
  turret.inertia_zz_kg_m2 = t.non_negative_or("inertia_zz", 0.0, "kg m^2");
  if (auto b = t.find("bearing")) {
    b->expect_map("a bearing {damping, friction_moment, slip_rate}");
    b->check_keys({"damping", "friction_moment", "slip_rate"});
    turret.damping_n_m_s_rad = b->non_negative_or("damping", 0.0, "N m s/rad");
    turret.friction_moment_n_m = b->non_negative_or("friction_moment", 0.0, "N m");
    turret.slip_rate_rad_s = b->optional_positive("slip_rate", "rad/s");
  }
  return turret;
}

model::Body read_body(const YamlNode& item, const model::Case& c, const std::string& base_dir,
                      std::vector<std::string>& names) {
  item.expect_map("a body {name, mass, ...}");
  item.check_keys(kBodyKeys);
  model::Body b;
  b.where = item.where();
  b.name = read_unique_name(item, names, "body");
  if (auto h = item.find("hydro")) {
    h->expect_map("a mapping {set: NAME, body: N, alone: NAME}");
    h->check_keys({"set", "body", "alone"});
    b.hydro.set =
        require_name(h->at("set", "the name of a hydro set"), hydro_names(c), "hydro set");
    b.hydro.body = static_cast<int>(h->integer_or("body", 1, 1));
    if (auto a = h->find("alone")) {
      // the single-body data of `interaction: none`: a set's name, or {set, body}
      if (a->is_map()) {
        a->check_keys({"set", "body"});
        b.hydro.alone_set =
            require_name(a->at("set", "the name of a hydro set"), hydro_names(c), "hydro set");
        b.hydro.alone_body = static_cast<int>(a->integer_or("body", 1, 1));
      } else {
        b.hydro.alone_set = require_name(*a, hydro_names(c), "hydro set");
      }
    }
  }
  b.mass_kg = item.required_positive("mass", "kg");
  b.cog_m = item.vec3_or("cog", core::Vec3::Zero(), "m, body axes");
  const std::string rot =
      item.exactly_one_of({"radii_of_gyration", "inertia"}, "the rotational inertia");
  if (rot == "radii_of_gyration") {
    const YamlNode r = item.at(rot);
    const auto v = r.as_numbers(3, "m");
    for (std::size_t i = 0; i < 3; ++i) r.item(i).as_non_negative("m");
    b.inertia_cog_kg_m2 =
        b.mass_kg * core::Vec3(v[0] * v[0], v[1] * v[1], v[2] * v[2]).asDiagonal();
  } else {
    b.inertia_cog_kg_m2 = read_inertia(item.at(rot));
  }
  b.position = item.vec6_or("position", Vec6::Zero(), "m, m, m, deg, deg, deg");
  for (int i = 3; i < 6; ++i) b.position[i] = deg_to_rad(b.position[i]);
  if (auto hs = item.find("hydrostatics")) {
    if (hs->is_list()) {
      b.hydrostatics = model::HydrostaticsSource::matrix;
      b.hydrostatic_matrix = hs->as_matrix6();
    } else {
      if (!hs->is_scalar() || hs->raw().Scalar() != "wamit")
        hs->fail("'wamit' or a matrix (6 numbers, the diagonal, or 6 lists of 6)");
      if (b.hydro.set.empty())
        hs->fail("a hydro set on this body (hydro: {set, body}) for 'hydrostatics: wamit'",
                 "a body without hydro");
      b.hydrostatics = model::HydrostaticsSource::wamit;
    }
  }
  b.displaced_volume_m3 = item.optional_positive("displaced_volume", "m^3");
  if (auto d = item.find("damping")) {
    d->expect_map("a mapping {linear, quadratic}");
    d->check_keys({"linear", "quadratic"});
    b.linear_damping = d->matrix6_or("linear", Mat6::Zero(), true);
    b.quadratic_damping = d->matrix6_or("quadratic", Mat6::Zero(), true);
  }
  if (auto w = item.find("wind")) b.wind = read_hull_load(*w, true, base_dir);
  if (auto w = item.find("current")) b.current = read_hull_load(*w, false, base_dir);
  if (auto f = item.find("fixed_dofs")) {
    for (const auto& d : f->items("a list of DOF names (surge, sway, heave, roll, pitch, yaw)")) {
      const std::size_t k = d.as_enum(dof_names());
      if (b.fixed_dofs[k]) d.fail("each DOF once", "'" + dof_names()[k] + "' again");
      b.fixed_dofs[k] = true;
    }
  }
  b.added_mass = item.matrix6_or("added_mass", Mat6::Zero());
  b.stiffness = item.matrix6_or("stiffness", Mat6::Zero());
  if (auto l = item.find("loads"))
    for (const auto& load : l->items("a list of loads ({constant: ...}, ...)"))
      b.loads.push_back(read_load(load, base_dir));
  if (auto t = item.find("turret")) b.turret = read_turret(*t);
  return b;
}

}  // namespace

std::vector<model::Body> read_bodies(const YamlNode& list, const model::Case& c,
                                     const std::string& base_dir) {
  std::vector<model::Body> bodies;
  std::vector<std::string> names;
  for (const auto& item : list.items("a list of bodies")) {
    bodies.push_back(read_body(item, c, base_dir, names));
    // Two bodies cannot be the same body of one WAMIT data set.
    const auto& b = bodies.back();
    for (std::size_t j = 0; j + 1 < bodies.size(); ++j)
      if (!b.hydro.set.empty() && bodies[j].hydro.set == b.hydro.set &&
          bodies[j].hydro.body == b.hydro.body)
        item.at("hydro").fail("a hydro body not used by another body",
                              "body " + std::to_string(b.hydro.body) + " of '" + b.hydro.set +
                                  "', already used by '" + bodies[j].name + "'");
  }
  return bodies;
}

std::vector<model::AddedMassCoupling> read_added_mass_coupling(const YamlNode& list,
                                                               const model::Case& c) {
  std::vector<std::string> bodies;
  for (const auto& b : c.bodies) bodies.push_back(b.name);
  std::vector<model::AddedMassCoupling> out;
  for (const auto& item : list.items("a list of {a: BODY, b: BODY, matrix: 6x6}")) {
    item.expect_map("a mapping {a: BODY, b: BODY, matrix: 6x6}");
    item.check_keys({"a", "b", "matrix"});
    model::AddedMassCoupling k;
    k.where = item.where();
    k.body_a = require_name(item.at("a", "the name of a body"), bodies, "body");
    const YamlNode bn = item.at("b", "the name of a body");
    k.body_b = require_name(bn, bodies, "body");
    if (k.body_a == k.body_b)
      bn.fail("a body other than a ('" + k.body_a + "')", "'" + k.body_b + "'");
    for (const auto& prev : out)
      if ((prev.body_a == k.body_a && prev.body_b == k.body_b) ||
          (prev.body_a == k.body_b && prev.body_b == k.body_a))
        item.fail("one coupling per pair of bodies",
                  "a second coupling of '" + k.body_a + "' and '" + k.body_b + "'");
    k.matrix = item.at("matrix", "6x6, kg, kg m, kg m^2").as_matrix6();
    out.push_back(std::move(k));
  }
  return out;
}

}  // namespace floatsweep::io::detail
