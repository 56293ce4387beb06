#include "scheduler/campaign/expand.hpp"

#include <cmath>
#include <limits>
#include <unordered_map>

#include "scheduler/campaign/case_id.hpp"
#include "scheduler/campaign/design.hpp"
#include "scheduler/campaign/emit_yaml.hpp"

namespace floatsweep::scheduler {

namespace {

std::string pairs_text(const std::map<std::string, std::string>& parameters) {
  std::string out;
  for (const auto& [name, value] : parameters)
    out += (out.empty() ? "" : ", ") + name + "=" + value;
  return out;
}

std::string one_line(std::string text) {
  for (auto& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

}  // namespace

std::vector<CaseSpec> expand(const CampaignSpec& spec) {
  const std::vector<KeyPath> paths = parameter_paths(spec);
  const auto points = design_points(spec);
  std::vector<CaseSpec> cases;
  cases.reserve(points.size());
  std::unordered_map<std::string, std::size_t> by_id;
  // value text -> probability, per parameter that gives them (values are unique as text)
  std::vector<std::unordered_map<std::string, double>> probability(spec.parameters.size());
  bool any_probability = false;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const auto& p = spec.parameters[i];
    for (std::size_t v = 0; v < p.probability.size(); ++v)
      probability[i][canonical_value(p.values[v])] = p.probability[v];
    any_probability = any_probability || !p.probability.empty();
  }
  for (const auto& point : points) {
    CaseSpec c;
    c.probability = any_probability ? 1.0 : std::numeric_limits<double>::quiet_NaN();
    YAML::Node doc = YAML::Clone(spec.base);
    for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
      const auto& p = spec.parameters[i];
      set_value(doc, paths[i], point[i]);
      c.parameters[p.name] = canonical_value(point[i]);
      if (!p.probability.empty()) c.probability *= probability[i].at(c.parameters[p.name]);
      if (const auto x = numeric_value(point[i])) c.numeric.emplace_back(p.name, *x);
    }
    c.id = case_id(c.parameters);
    if (const auto [it, inserted] = by_id.emplace(c.id, cases.size()); !inserted) {
      const CaseSpec& other = cases[it->second];
      const std::string which =
          "cases " + std::to_string(it->second + 1) + " and " + std::to_string(cases.size() + 1);
      if (other.parameters == c.parameters)
        throw core::InputError(spec.parameters_where, "parameter values that differ in every case",
                               which + " both have " + pairs_text(c.parameters));
      throw core::InputError(spec.parameters_where, "case ids that differ (48-bit hashes)",
                             which + " share id " + c.id + " (" + pairs_text(other.parameters) +
                                 " and " + pairs_text(c.parameters) +
                                 "); change one value slightly");
    }
    c.seed = case_seed(spec.name, c.id);
    c.yaml = "# campaign " + one_line(spec.name) + ", case " + c.id + ": " +
             one_line(pairs_text(c.parameters)) + "\n" + emit_yaml(doc);
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace floatsweep::scheduler
