// The case file's top level and the helpers shared by its sections
// (case_reader_environment.cpp, _bodies.cpp, _lines.cpp, _analysis.cpp).

#include "io/case_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <numbers>

#include "io/case_reader_internal.hpp"
#include "io/text_file.hpp"
#include "io/yaml_access.hpp"

namespace floatsweep::io {

namespace detail {

std::string resolve_path(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

double deg_to_rad(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

const std::vector<std::string>& dof_names() {
  static const std::vector<std::string> names(model::kDofNames.begin(), model::kDofNames.end());
  return names;
}

std::string read_unique_name(const YamlNode& item, std::vector<std::string>& seen,
                             const std::string& what) {
  const YamlNode node = item.at("name", "the " + what + "'s name");
  const std::string name = node.as_string("a name for the " + what);
  if (name.find_first_of("/[]") != std::string::npos)
    node.fail("a name without '/', '[' or ']'", "'" + name + "'");
  if (name.front() == ' ' || name.back() == ' ')
    node.fail("a name without leading or trailing spaces", "'" + name + "'");
  if (std::find(seen.begin(), seen.end(), name) != seen.end())
    node.fail("a " + what + " name used only once", "'" + name + "' again");
  seen.push_back(name);
  return name;
}

std::string require_name(const YamlNode& node, const std::vector<std::string>& names,
                         const std::string& what) {
  const std::string text = node.as_string("the name of a " + what);
  if (std::find(names.begin(), names.end(), text) != names.end()) return text;
  std::string expected = "the name of a " + what + " (" +
                         (names.empty() ? std::string("there are none") : join_names(names)) + ")";
  const std::string guess = closest_name(text, names);
  if (!guess.empty()) expected += "; did you mean '" + guess + "'?";
  node.fail(expected, "'" + text + "'");
}

}  // namespace detail

namespace {

const std::vector<std::string> kTopKeys = {
    "floatsweep", "name",  "environment", "hydro",    "bodies",
    "line_types", "lines", "connections", "analysis", "added_mass_coupling"};

// Time series must span the whole run: the engine interpolates, it does not extrapolate.
void check_covers(const std::vector<double>& time_s, const core::SourceLocation& where,
                  const std::string& source, double duration_s) {
  if (time_s.empty()) return;
  const double tol = 1e-9 * std::max(1.0, duration_s);
  if (time_s.front() <= tol && time_s.back() >= duration_s - tol) return;
  throw core::InputError(
      where,
      "a time series covering 0 to " + format_number(duration_s) + " s (the analysis duration)",
      "times " + format_number(time_s.front()) + " to " + format_number(time_s.back()) + " s in '" +
          source + "'");
}

// What each part of the case needs of the others, once all are read.
void check_consistency(const model::Case& c) {
  const auto& env = c.environment;
  // a turntable without a line on it has nothing to hold its yaw
  for (const auto& b : c.bodies) {
    if (!b.turret) continue;
    const bool carried = std::any_of(c.lines.begin(), c.lines.end(), [&](const auto& l) {
      return (l.end_a.turret && l.end_a.body == b.name) ||
             (l.end_b.turret && l.end_b.body == b.name);
    });
    if (carried) continue;
    core::SourceLocation at = b.turret->where;
    if (at.file.empty()) at.file = c.source_file;
    throw core::InputError(
        at, "a line ending on this turret ({body: " + b.name + ", turret: true, point: [x, y, z]})",
        "a turret on body " + b.name + " that carries no line");
  }
  const bool any_hydro = std::any_of(c.bodies.begin(), c.bodies.end(),
                                     [](const auto& b) { return !b.hydro.set.empty(); });
  if (env.waves.spectrum != model::WaveSpectrum::none && !any_hydro && c.lines.empty()) {
    core::SourceLocation at;
    at.file = c.source_file;
    at.key_path = "environment.waves";
    throw core::InputError(at, "a body with a hydro data set, or a line, for the waves to act on",
                           "waves without a hydro data set or a line (nothing for them to act on)");
  }
  if (c.analysis.wave_drift != model::WaveDrift::none &&
      env.waves.spectrum == model::WaveSpectrum::none) {
    core::SourceLocation at = c.analysis.where;
    if (at.file.empty()) at.file = c.source_file;
    at.key_path = "analysis.wave_drift";
    throw core::InputError(at, "waves for the wave drift to come from", "wave drift without waves");
  }
}

void check_time_series_cover(const model::Case& c) {
  if (!model::has_time(c.analysis)) return;
  const double d = c.analysis.duration_s;
  for (const auto& b : c.bodies)
    for (const auto& load : b.loads)
      if (load.kind == model::AppliedLoadKind::time_series)
        check_covers(load.time_s, load.where, load.source_path, d);
  for (const auto& line : c.lines)
    for (const auto* end : {&line.end_a, &line.end_b})
      if (end->kind == model::LineEndKind::prescribed && !end->prescribed_harmonic)
        check_covers(end->time_s, end->where, "the prescribed motion of " + line.name, d);
}

}  // namespace

model::Case parse_case(const std::string& text, const std::string& file_label,
                       const std::string& base_dir) {
  const YamlNode root(parse_yaml(text, file_label), file_label, "");
  if (root.is_null())
    root.fail("a case file: a mapping starting with 'floatsweep: 1'", "an empty document");
  root.expect_map("a case file: a mapping starting with 'floatsweep: 1'");
  if (!root.has("floatsweep") && root.has("floatsweep_campaign"))
    root.key_node("floatsweep_campaign")
        .fail("a case file (key 'floatsweep')", "a campaign file (key 'floatsweep_campaign')");

  model::Case c;
  c.source_file = file_label;
  c.source_text = text;

  // The version first: another version may have other keys.
  const YamlNode version = root.at("floatsweep", "the format version, 1");
  if (version.as_integer(0, "the format version") != 1) version.fail("format version 1");
  c.format_version = 1;
  root.check_keys(kTopKeys);
  c.name = root.at("name", "the case's name").as_string("a non-empty case name");

  c.environment = detail::read_environment(root.at("environment", "water_depth and the sea"));
  if (auto h = root.find("hydro")) c.hydro = detail::read_hydro(*h, base_dir);
  if (auto t = root.find("line_types")) c.line_types = detail::read_line_types(*t);

  const auto lines = root.find("lines");
  const bool has_lines = lines && lines->is_list() && lines->size() > 0;
  if (auto b = root.find("bodies")) {
    c.bodies = detail::read_bodies(*b, c, base_dir);
    if (c.bodies.empty() && !has_lines)
      b->fail("at least one body (a case without bodies needs lines)", "an empty list");
  } else if (!has_lines) {
    root.fail("key 'bodies' (at least one body, unless the case has lines)", "nothing");
  }
  if (auto a = root.find("added_mass_coupling"))
    c.added_mass_coupling = detail::read_added_mass_coupling(*a, c);
  if (lines) c.lines = detail::read_lines(*lines, c, base_dir);
  if (auto k = root.find("connections")) c.connections = detail::read_connections(*k, c);
  c.analysis = detail::read_analysis(root.at("analysis", "the analysis to run"), c);
  check_time_series_cover(c);
  check_consistency(c);
  return c;
}

model::Case read_case(const std::string& path) {
  const std::string text = read_text_file(path);
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return parse_case(text, path, base_dir.empty() ? "." : base_dir);
}

}  // namespace floatsweep::io
