// The campaign file: its keys and values here; the checks against the base case in
// scheduler/campaign/check_campaign (they need the key paths and the expansion).

#include "scheduler/campaign/campaign_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "io/case_reader.hpp"
#include "io/text_file.hpp"
#include "io/yaml_access.hpp"
#include "scheduler/campaign/case_id.hpp"
#include "scheduler/campaign/check_campaign.hpp"

namespace floatsweep::scheduler {
// The YAML access layer and the case reader are io's; this file only composes them.
using namespace floatsweep::io;  // NOLINT(google-build-using-namespace): a .cpp, not a header

namespace {

const std::vector<std::string> kTopKeys = {"floatsweep_campaign", "name", "base",   "design",
                                           "parameters",          "seed", "samples"};
const std::string kMapping = "a campaign file: a mapping starting with 'floatsweep_campaign: 1'";

std::string resolve(const std::string& dir, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(dir) / p).lexically_normal().string();
}

// The contract writes parameters in flow style, {path: connections[hawser].stiffness, ...},
// where YAML itself would read '[' as the start of a list. So before parsing, every
// unquoted `path:` value has its brackets replaced, length for length, by '(' and ')'; the
// reader then takes the path's text from the original file at the scalar's position.
struct ProtectedText {
  std::string text;                 // what the YAML parser reads
  std::set<std::size_t> positions;  // byte offsets of the path values changed
};

bool starts_path_key(const std::string& t, std::size_t i) {
  if (t.compare(i, 5, "path:") != 0) return false;
  if (i > 0 && std::string("{, \t\n").find(t[i - 1]) == std::string::npos) return false;
  const std::size_t line = t.rfind('\n', i == 0 ? 0 : i - 1);
  const std::size_t from = (line == std::string::npos || i == 0) ? 0 : line + 1;
  const std::string before = t.substr(from, i - from);
  return before.find('#') == std::string::npos;  // not in a comment (nor after a '#' text)
}

ProtectedText protect_key_paths(const std::string& original) {
  ProtectedText out{original, {}};
  std::string& t = out.text;
  for (std::size_t i = 0; i + 5 <= t.size(); ++i) {
    if (!starts_path_key(t, i)) continue;
    std::size_t j = i + 5;
    while (j < t.size() && (t[j] == ' ' || t[j] == '\t')) ++j;
    if (j >= t.size() || std::string("\"'[{\n\r#|>&*!").find(t[j]) != std::string::npos) continue;
    const std::size_t start = j;
    bool changed = false;
    // A path ends at ',' or '}' even inside brackets, so that an unclosed '[' cannot
    // swallow the rest of the line (a name with ',' or '}' needs a quoted path).
    for (int depth = 0; j < t.size() && std::string(",}\n\r").find(t[j]) == std::string::npos;
         ++j) {
      if (depth == 0 && t[j] == ' ' && j + 1 < t.size() && t[j + 1] == '#') break;
      if (t[j] == '[') {
        ++depth;
        t[j] = '(';
        changed = true;
      } else if (t[j] == ']' && depth > 0) {
        --depth;
        t[j] = ')';
      }
    }
    if (changed) out.positions.insert(start);
    i = j;
  }
  return out;
}

// The text of a `path:` value as the file has it (see protect_key_paths).
std::string path_text(const YamlNode& path, const std::string& original,
                      const std::set<std::size_t>& positions) {
  const std::string parsed =
      path.as_string("a key path into the case, e.g. connections[hawser].stiffness");
  const YAML::Mark m = path.raw().Mark();
  if (m.is_null() || m.pos < 0 || !positions.count(static_cast<std::size_t>(m.pos))) return parsed;
  return original.substr(static_cast<std::size_t>(m.pos), parsed.size());
}

// Parameter names become table columns, HDF5 attributes and "name=value" pairs of ids.
bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

long long whole_number(const YamlNode& n) {
  long long x = 0;
  const std::string text = n.is_scalar() ? n.raw().Scalar() : "";
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, x, 10);
  if (!n.is_scalar() || n.raw().Tag() == "!" || ec != std::errc() || ptr != last || first == last)
    n.fail("a whole number");
  return x;
}

void read_values(const YamlNode& list, CampaignParameter& p) {
  list.expect_list("a list of values, e.g. [934, 1868, 3736]");
  if (list.size() == 0) list.fail("at least one value", "an empty list");
  std::map<std::string, std::size_t> seen;  // canonical text -> 1-based position
  for (const YamlNode& v : list.items()) {
    if (v.is_null()) v.fail("a value", "nothing");
    const std::string text = canonical_value(v.raw());
    if (auto [it, inserted] = seen.emplace(text, p.values.size() + 1); !inserted)
      v.fail("each value once (a repeated value repeats cases)",
             "'" + text + "' again (value " + std::to_string(it->second) + ")");
    p.values.push_back(v.raw());
    p.value_where.push_back(v.where());
  }
}

void read_range(const YamlNode& r, CampaignParameter& p) {
  const std::string what = "range: [first, last], two whole numbers (inclusive)";
  if (!r.is_list() || r.size() != 2)
    r.fail(what, r.is_list() ? "a list of " + std::to_string(r.size()) : r.describe());
  const long long first = whole_number(r.item(0));
  const long long last = whole_number(r.item(1));
  if (last < first)
    r.item(1).fail("a last value >= the first (" + std::to_string(first) + ")",
                   std::to_string(last));
  // Unsigned: last - first may not fit a long long.
  const auto count = static_cast<unsigned long long>(last) - static_cast<unsigned long long>(first);
  if (count >= kMaxCampaignCases)
    r.fail("at most " + std::to_string(kMaxCampaignCases) + " values",
           count == std::numeric_limits<unsigned long long>::max()
               ? "2^64 values"
               : std::to_string(count + 1) + " values");
  for (long long v = first;; ++v) {
    p.values.push_back(YAML::Node(std::to_string(v)));
    if (v == last) break;
  }
}

void read_interval(const YamlNode& p_node, CampaignParameter& p) {
  const bool has_min = p_node.has("min");
  const bool has_max = p_node.has("max");
  if (!has_min || !has_max)
    p_node.fail("keys 'min' and 'max' (design: lhs samples each parameter between them)",
                !has_min && !has_max ? "neither" : (has_min ? "no 'max'" : "no 'min'"));
  const YamlNode min = p_node.at("min");
  const YamlNode max = p_node.at("max");
  p.min = min.as_number();
  p.max = max.as_number();
  if (!(p.max > p.min)) max.fail("a number greater than min (" + format_number(p.min) + ")");
  p.values_where = min.where();
  p.max_where = max.where();
}

// One probability per value, each >= 0, not all 0 (post normalises the case weights).
void read_probability(const YamlNode& list, CampaignParameter& p) {
  const std::string what = std::to_string(p.values.size()) + " probabilities, one per value";
  list.expect_list("a list of " + what);
  if (list.size() != p.values.size()) list.fail(what, std::to_string(list.size()));
  double sum = 0.0;
  for (const YamlNode& v : list.items()) {
    p.probability.push_back(v.as_non_negative("-"));
    sum += p.probability.back();
  }
  if (!(sum > 0.0)) list.fail("probabilities that are not all 0", "all 0");
}

CampaignParameter read_parameter(const YamlNode& node, const std::string& name,
                                 const core::SourceLocation& where, CampaignDesign design,
                                 const ProtectedText& source, const std::string& original) {
  const bool lhs = design == CampaignDesign::lhs;
  node.expect_map(lhs ? "a parameter {path, min, max}"
                      : "a parameter {path, values: [...]} or {path, range: [first, last]}");
  node.check_keys({"path", "values", "range", "min", "max", "probability"});
  CampaignParameter p;
  p.name = name;
  p.where = where;
  const YamlNode path =
      node.at("path", "a key path into the case, e.g. connections[hawser].stiffness");
  p.path = path_text(path, original, source.positions);
  p.path_where = path.where();
  if (lhs) {
    for (const char* key : {"values", "range"})
      node.forbid(key, "with design: lhs (give min and max)");
    node.forbid("probability",
                "with design: lhs (probabilities weight the values of a grid or zip)");
    p.kind = CampaignParameter::Kind::interval;
    read_interval(node, p);
    return p;
  }
  for (const char* key : {"min", "max"})
    node.forbid(key, "with design: grid or zip (give values: [...] or range: [first, last])");
  const std::string kind = node.exactly_one_of({"values", "range"}, "the parameter's values");
  const YamlNode values = node.at(kind);
  p.values_where = values.where();
  if (kind == "values") {
    p.kind = CampaignParameter::Kind::values;
    read_values(values, p);
  } else {
    p.kind = CampaignParameter::Kind::range;
    read_range(values, p);
  }
  if (auto prob = node.find("probability")) read_probability(*prob, p);
  return p;
}

void read_parameters(const YamlNode& root, const ProtectedText& source, const std::string& original,
                     CampaignSpec& spec) {
  const YamlNode params = root.at("parameters", "a mapping of parameter name -> {path, ...}");
  spec.parameters_where = root.key_node("parameters").where();
  params.expect_map("a mapping of parameter name -> {path, values: [...]}");
  if (params.raw().size() == 0) params.fail("at least one parameter", "an empty mapping");
  std::map<std::string, int> seen;  // name -> line
  for (auto it = params.raw().begin(); it != params.raw().end(); ++it) {
    const YamlNode key(it->first, spec.file, "parameters");
    const std::string name = it->first.IsScalar() ? it->first.Scalar() : "";
    const YamlNode located(it->first, spec.file, "parameters." + name);
    if (!valid_name(name))
      located.fail("a parameter name of letters, digits, '_', '-' or '.'", key.describe());
    if (auto [pos, inserted] = seen.emplace(name, located.where().line); !inserted)
      located.fail("each parameter name once",
                   "'" + name + "' again (first at line " + std::to_string(pos->second) + ")");
    const YamlNode value(it->second, spec.file, "parameters." + name, it->first.Mark());
    spec.parameters.push_back(
        read_parameter(value, name, located.where(), spec.design, source, original));
  }
}

// Equal lengths for zip; a bounded number of cases for grid.
void check_counts(CampaignSpec& spec) {
  if (spec.design == CampaignDesign::zip) {
    const auto& first = spec.parameters.front();
    for (const auto& p : spec.parameters)
      if (p.values.size() != first.values.size())
        throw core::InputError(p.values_where,
                               std::to_string(first.values.size()) + " values, as many as '" +
                                   first.name + "' (design: zip pairs them element by element)",
                               std::to_string(p.values.size()) + " values");
  }
  if (spec.design == CampaignDesign::grid) {
    std::size_t count = 1;
    for (const auto& p : spec.parameters) {
      count *= p.values.size();
      if (count > kMaxCampaignCases)
        throw core::InputError(spec.parameters_where,
                               "at most " + std::to_string(kMaxCampaignCases) + " cases",
                               "more, from the values of '" + p.name + "' on");
    }
  }
}

void read_base(const YamlNode& root, const std::string& base_dir, CampaignSpec& spec) {
  const YamlNode base = root.at("base", "the base case file, relative to this file");
  const std::string path = base.as_string("a path to the base case file");
  spec.base_file = resolve(base_dir, path);
  try {
    spec.base_text = read_text_file(spec.base_file);
  } catch (const core::FileError& e) {
    base.fail("a readable case file (the path is relative to the campaign file)", e.what());
  }
  const std::string dir = std::filesystem::path(spec.base_file).parent_path().string();
  spec.base_dir = dir.empty() ? "." : dir;
  // The base case's own errors point into the base case file.
  parse_case(spec.base_text, spec.base_file, spec.base_dir);
  spec.base = parse_yaml(spec.base_text, spec.base_file);
}

}  // namespace

CampaignSpec parse_campaign(const std::string& text, const std::string& file_label,
                            const std::string& base_dir) {
  const ProtectedText source = protect_key_paths(text);
  const YamlNode root(parse_yaml(source.text, file_label), file_label, "");
  if (root.is_null()) root.fail(kMapping, "an empty document");
  root.expect_map(kMapping);
  if (!root.has("floatsweep_campaign") && root.has("floatsweep"))
    root.key_node("floatsweep")
        .fail("a campaign file (key 'floatsweep_campaign')",
              "a case file (key 'floatsweep'); run it with 'floatsweep run'");

  CampaignSpec spec;
  spec.file = file_label;
  // The version first: another version may have other keys.
  const YamlNode version = root.at("floatsweep_campaign", "the campaign format version, 1");
  if (version.as_integer(0, "the campaign format version") != 1)
    version.fail("campaign format version 1");
  root.check_keys(kTopKeys);
  spec.name = root.at("name", "the campaign's name").as_string("a non-empty campaign name");
  spec.design = static_cast<CampaignDesign>(
      root.at("design", "grid, zip or lhs").as_enum({"grid", "zip", "lhs"}));
  if (spec.design == CampaignDesign::lhs) {
    spec.samples = static_cast<std::size_t>(
        root.at("samples", "the number of lhs samples").as_integer(1, "", kMaxCampaignCases));
    spec.seed =
        static_cast<std::uint64_t>(root.at("seed", "the lhs sampling seed")
                                       .as_integer(0, "", std::numeric_limits<long long>::max()));
  } else {
    root.forbid("samples", "(only with design: lhs)");
    root.forbid("seed", "(only with design: lhs; a case's own seeds are parameters)");
  }
  read_parameters(root, source, text, spec);
  check_counts(spec);
  read_base(root, base_dir, spec);
  check_campaign(spec);
  return spec;
}

CampaignSpec read_campaign(const std::string& path) {
  const std::string text = read_text_file(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_campaign(text, path, dir.empty() ? "." : dir);
}

bool is_campaign_file(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("floatsweep_campaign", 0) == 0) {
      const auto rest = line.find_first_not_of(" \t", 19);
      if (rest != std::string::npos && line[rest] == ':') return true;
    }
  return false;
}

}  // namespace floatsweep::scheduler
