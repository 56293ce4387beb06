#include "scheduler/campaign/check_campaign.hpp"

#include "io/case_reader.hpp"
#include "scheduler/campaign/case_id.hpp"
#include "scheduler/campaign/design.hpp"
#include "scheduler/campaign/emit_yaml.hpp"
#include "scheduler/campaign/expand.hpp"

namespace floatsweep::scheduler {

namespace {

// `inner` lies at or under `outer` (a key path in index form).
bool under(const std::string& inner, const std::string& outer) {
  if (inner.compare(0, outer.size(), outer) != 0) return false;
  return inner.size() == outer.size() || inner[outer.size()] == '.' || inner[outer.size()] == '[';
}

std::string complaint(const core::InputError& e) {
  return (e.where().key_path.empty() ? std::string("the case") : e.where().key_path) +
         ": expected " + e.expected() + (e.found().empty() ? "" : ", found " + e.found());
}

// The two parameters that set the same place, or one inside the other.
void check_overlaps(const CampaignSpec& spec, const std::vector<ResolvedKeyPath>& resolved) {
  for (std::size_t j = 0; j < resolved.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      const auto& a = resolved[i].index_path;
      const auto& b = resolved[j].index_path;
      if (!under(a, b) && !under(b, a)) continue;
      const auto& p = spec.parameters[j];
      throw core::InputError(p.path_where,
                             "a path that no other parameter sets, in whole or in part",
                             "'" + p.path + "', overlapping '" + spec.parameters[i].path +
                                 "' of parameter '" + spec.parameters[i].name + "'");
    }
}

// Whether the case reader's complaint is about the key (not the value) at `path` in the
// expanded case `text`: a key the base case lacks and the reader does not know.
bool at_key(const core::InputError& e, const std::string& text, const KeyPath& path) {
  KeyPath parent = path;
  parent.parts.pop_back();
  const YAML::Node doc = YAML::Load(text);
  const YAML::Node map = parent.parts.empty() ? doc : find_value(doc, parent);
  if (!map.IsMap()) return false;
  const std::string& key = path.parts.back().key;
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key)
      return it->first.Mark().line + 1 == e.where().line &&
             it->first.Mark().column + 1 == e.where().column;
  return false;
}

struct Trial {
  YAML::Node value;
  core::SourceLocation where;
};

std::vector<Trial> trials_of(const CampaignParameter& p) {
  using Kind = CampaignParameter::Kind;
  std::vector<Trial> out;
  if (p.kind == Kind::interval) {
    out.push_back({YAML::Node(canonical_number(p.min)), p.values_where});
    out.push_back({YAML::Node(canonical_number(p.max)), p.max_where});
  } else if (p.kind == Kind::range && !p.values.empty()) {
    out.push_back({p.values.front(), p.values_where});
    out.push_back({p.values.back(), p.values_where});
  } else {
    for (std::size_t k = 0; k < p.values.size(); ++k)
      out.push_back({p.values[k], k < p.value_where.size() ? p.value_where[k] : p.values_where});
  }
  return out;
}

// Each value alone on the base case: the precise place to blame.
void check_values_alone(const CampaignSpec& spec, const std::vector<KeyPath>& paths,
                        const std::vector<ResolvedKeyPath>& resolved) {
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const auto& p = spec.parameters[i];
    for (const Trial& t : trials_of(p)) {
      YAML::Node doc = YAML::Clone(spec.base);
      set_value(doc, paths[i], t.value);
      const std::string text = emit_yaml(doc);
      const std::string with = p.name + " = " + canonical_value(t.value);
      try {
        io::parse_case(text, spec.base_file + " with " + with, spec.base_dir);
      } catch (const core::InputError& e) {
        if (!resolved[i].exists && e.where().key_path == resolved[i].index_path &&
            at_key(e, text, paths[i]))
          throw core::InputError(
              p.path_where, e.expected(),
              e.found() + " (a key the base case does not have: '" + p.path + "')");
        if (under(e.where().key_path, resolved[i].index_path))
          throw core::InputError(t.where, e.expected(), e.found());
        throw core::InputError(t.where, "a value with which the base case stays valid",
                               "with " + with + ", " + complaint(e));
      } catch (const core::FileError& e) {
        throw core::InputError(t.where, "a value with which the base case stays valid",
                               "with " + with + ", " + e.what());
      }
    }
  }
}

std::string case_text(const CaseSpec& c) {
  std::string out = "case " + c.id + " (";
  bool first = true;
  for (const auto& [name, value] : c.parameters) {
    out += (first ? "" : ", ") + name + "=" + value;
    first = false;
  }
  return out + ")";
}

// Every expanded case: combinations that are invalid although each value alone is not.
void check_cases(const CampaignSpec& spec, const std::vector<ResolvedKeyPath>& resolved) {
  for (const CaseSpec& c : expand(spec)) {
    try {
      io::parse_case(c.yaml, spec.base_file + " as " + c.id, spec.base_dir);
    } catch (const core::InputError& e) {
      core::SourceLocation where = spec.parameters_where;
      for (std::size_t i = 0; i < resolved.size(); ++i)
        if (under(e.where().key_path, resolved[i].index_path)) {
          where = spec.parameters[i].values_where;
          break;
        }
      throw core::InputError(where, "parameter values for which every case is valid",
                             case_text(c) + ": " + complaint(e));
    } catch (const core::FileError& e) {
      throw core::InputError(spec.parameters_where,
                             "parameter values for which every case is valid",
                             case_text(c) + ": " + e.what());
    }
  }
}

}  // namespace

void check_campaign(const CampaignSpec& spec) {
  const std::vector<KeyPath> paths = parameter_paths(spec);
  std::vector<ResolvedKeyPath> resolved;
  for (const auto& path : paths) resolved.push_back(resolve_key_path(spec.base, path));
  check_overlaps(spec, resolved);
  check_values_alone(spec, paths, resolved);
  check_cases(spec, resolved);
}

}  // namespace floatsweep::scheduler
