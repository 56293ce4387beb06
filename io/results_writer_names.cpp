#include "io/results_writer_names.hpp"

#include <map>
#include <set>

namespace floatsweep::io {

namespace {

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = path.find('/', start);
    parts.push_back(path.substr(start, slash == std::string::npos ? slash : slash - start));
    if (slash == std::string::npos) return parts;
    start = slash + 1;
  }
}

/// "tension_a" -> " at end a", "tension_b" -> " at end b", else "".
std::string end_of(const std::string& leaf) {
  if (leaf.size() > 2 && leaf[leaf.size() - 2] == '_') {
    const char end = leaf.back();
    if (end == 'a' || end == 'b') return std::string(" at end ") + end;
  }
  return "";
}

std::string spaced(std::string name) {
  for (char& c : name) {
    if (c == '_') c = ' ';
  }
  return name;
}

/// The node number of "tension_node_12" (12) after `prefix` ("tension"), or -1.
std::int64_t node_number(const std::string& column, std::string& prefix) {
  const std::string marker = "_node_";
  const std::size_t at = column.rfind(marker);
  if (at == std::string::npos) return -1;
  const std::string digits = column.substr(at + marker.size());
  if (digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  prefix = column.substr(0, at);
  return std::stoll(digits);
}

}  // namespace

ColumnDimension column_dimension(const core::Dataset& data) {
  const std::string leaf = split(data.path).back();
  if (leaf == "motion") {
    return {"dof", "degree of freedom of the body's reference point", "", data.column_names, {}};
  }
  std::vector<std::int64_t> nodes;
  std::set<std::int64_t> seen;
  std::set<std::string> prefixes;
  for (const std::string& column : data.column_names) {
    std::string prefix;
    const std::int64_t n = node_number(column, prefix);
    if (n < 0 || !seen.insert(n).second) break;
    prefixes.insert(prefix);
    nodes.push_back(n);
  }
  if (nodes.size() == data.column_names.size() && prefixes.size() == 1) {
    return {"node", "node of the line, counted from end a (0)", "1", {}, nodes};
  }
  return {leaf + "_column", "column of " + leaf, "", data.column_names, {}};
}

std::string series_long_name(const std::string& path) {
  const std::vector<std::string> p = split(path);
  if (p.size() == 3 && p[0] == "bodies") {
    if (p[2] == "motion") return "motion of body " + p[1] + "'s reference point";
    if (p[2] == "turret") return "turntable of body " + p[1];
  }
  if (p.size() == 3 && p[0] == "lines") {
    const std::string& leaf = p[2];
    const std::string& line = p[1];
    if (leaf == "node_tension") return "true tension at output nodes of line " + line;
    if (leaf == "shape") return "node positions of line " + line + ", global frame";
    if (leaf.rfind("tension_", 0) == 0) return "true tension" + end_of(leaf) + " of line " + line;
    if (leaf.rfind("utilisation_", 0) == 0)
      return "tension over breaking load" + end_of(leaf) + " of line " + line;
    if (leaf.rfind("moment_", 0) == 0) return "bending moment" + end_of(leaf) + " of line " + line;
  }
  if (p.size() == 3 && p[0] == "connections" && p[2] == "tension")
    return "tension of connection " + p[1];
  if (path == "environment/wave_elevation") return "wave elevation at the global origin";
  return path;
}

std::string statistic_long_name(const std::string& field, const std::string& channel) {
  static const std::map<std::string, std::string> names = {
      {"std", "standard deviation"},
      {"min", "minimum"},
      {"max", "maximum"},
      {"zero_upcrossing_period", "mean zero-up-crossing period"},
      {"samples", "number of samples"}};
  const auto it = names.find(field);
  return (it != names.end() ? it->second : spaced(field)) + " of " + channel;
}

std::string table_long_name(const std::string& name) {
  static const std::map<std::string, std::string> names = {
      {"cycle", "cycle of the decay"},
      {"time", "time of the cycle's peak"},
      {"period", "period of the cycle"},
      {"amplitude", "amplitude of the cycle"},
      {"cycle_damping_ratio", "damping ratio from the cycle's decrement"},
      {"mean_period", "mean period of the decay"},
      {"p1", "linear coefficient of the decrement fit"},
      {"p2", "quadratic coefficient of the decrement fit"},
      {"damping_ratio", "damping ratio of the decrement fit"},
      {"offset", "offset of the body from its static equilibrium"},
      {"restoring_force", "restoring force along the offset"}};
  const auto it = names.find(name);
  if (it != names.end()) return it->second;
  const std::vector<std::string> p = split(name);
  if (p.size() == 3) return series_long_name(name);
  return spaced(name);
}

}  // namespace floatsweep::io
