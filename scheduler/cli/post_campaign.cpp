#include "scheduler/cli/post_campaign.hpp"

#include <cmath>
#include <map>

#include "engine/core/errors.hpp"
#include "engine/post/damage.hpp"
#include "io/json_writer.hpp"

namespace floatsweep::scheduler::cli {

namespace post = engine::post;

CampaignFatigue campaign_fatigue(const std::vector<CaseFatigue>& cases,
                                 const std::vector<double>& probability) {
  CampaignFatigue out;
  out.weighting = probability.empty() ? "equal" : "probability";
  double total = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    out.ids.push_back(cases[i].id);
    out.weights.push_back(probability.empty() ? 1.0 : probability[i]);
    total += out.weights.back();
  }
  for (double& w : out.weights) w = total > 0.0 ? w / total : 0.0;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    for (const auto& c : cases[i].channels) {
      auto [it, inserted] = index.emplace(c.channel, out.channels.size());
      if (inserted) out.channels.push_back({c.channel, 0.0, kNaN, 0});
      auto& agg = out.channels[it->second];
      if (!std::isfinite(c.damage) || !(cases[i].duration_s > 0.0)) continue;
      agg.damage += out.weights[i] * c.damage / cases[i].duration_s * post::kSecondsPerYear;
      ++agg.cases;
    }
  }
  for (auto& c : out.channels) {
    if (c.cases == 0)
      c.damage = kNaN;
    else
      c.life_years = c.damage > 0.0 ? 1.0 / c.damage : INFINITY;
  }
  return out;
}

std::vector<SeedGroup> seed_groups(const io::IndexTable& index, const std::string& seed_parameter) {
  std::vector<bool> is_seed;
  bool found = seed_parameter.empty();
  for (const auto& p : index.parameters) {
    const bool named = !seed_parameter.empty() && p.name == seed_parameter;
    const std::string last =
        p.path.substr(p.path.rfind('.') == std::string::npos ? 0 : p.path.rfind('.') + 1);
    is_seed.push_back(seed_parameter.empty() ? last == "seed" : named);
    found = found || named;
  }
  if (!found) {
    std::string names;
    for (const auto& p : index.parameters) names += (names.empty() ? "" : ", ") + p.name;
    throw core::InputError(core::SourceLocation{"--seed-parameter", 0, 0, ""},
                           "a parameter of the campaign: " + names, "'" + seed_parameter + "'");
  }
  std::vector<SeedGroup> groups;
  std::map<std::string, std::size_t> by_label;
  for (std::size_t row = 0; row < index.ids.size(); ++row) {
    if (index.statuses[row] != "done") continue;
    std::string label;
    for (std::size_t k = 0; k < index.parameters.size(); ++k) {
      if (is_seed[k]) continue;
      const auto& p = index.parameters[k];
      const std::string v = p.numeric ? io::json_number(p.numbers[row]) : p.texts[row];
      label += (label.empty() ? "" : ", ") + p.name + "=" + v;
    }
    auto [it, inserted] = by_label.emplace(label, groups.size());
    if (inserted) groups.push_back({label, {}});
    groups[it->second].rows.push_back(row);
  }
  return groups;
}

std::vector<GroupExtremes> campaign_extremes(const std::vector<SeedGroup>& groups,
                                             const std::vector<CaseExtremes>& cases,
                                             const PostOptions& options) {
  std::vector<GroupExtremes> out;
  for (const auto& g : groups) {
    if (g.rows.size() < 2) continue;
    GroupExtremes ge;
    ge.label = g.label;
    for (std::size_t row : g.rows) ge.ids.push_back(cases[row].id);
    // channels of the group's first case, matched by name in the others
    for (const auto& first : cases[g.rows.front()].channels) {
      GroupChannel c;
      c.channel = first.channel;
      c.units = first.units;
      c.mbl_n = first.mbl_n;
      std::vector<double> maxima;
      for (std::size_t row : g.rows) {
        for (const auto& other : cases[row].channels)
          if (other.channel == first.channel) maxima.push_back(other.extremes.max);
      }
      c.seeds = maxima.size();
      c.fit = post::fit_gumbel(maxima);
      c.expected_maximum = post::gumbel_expected(c.fit);
      c.non_exceedance_maximum = post::gumbel_quantile(c.fit, options.non_exceedance);
      if (std::isfinite(c.mbl_n)) {
        c.utilisation = c.non_exceedance_maximum / c.mbl_n;
        if (std::isfinite(options.safety_factor) && std::isfinite(c.utilisation))
          c.pass = c.utilisation * options.safety_factor <= 1.0;
      }
      ge.channels.push_back(std::move(c));
    }
    out.push_back(std::move(ge));
  }
  return out;
}

io::PostGroup campaign_fatigue_group(const CampaignFatigue& f) {
  io::PostGroup g;
  g.parent = "/campaign";
  g.section = "fatigue";
  g.texts.push_back({"weighting", f.weighting});
  g.numbers.push_back({"weight", f.weights, false, "1"});
  std::string ids;
  for (const auto& id : f.ids) ids += (ids.empty() ? "" : ", ") + id;
  g.texts.push_back({"cases", ids});
  for (const auto& c : f.channels) {
    const std::string p = c.channel + "/";
    g.numbers.push_back({p + "damage", {c.damage}, true, "1/year"});
    g.numbers.push_back({p + "life_years", {c.life_years}, true, "year"});
  }
  return g;
}

io::PostGroup campaign_extremes_group(const std::vector<GroupExtremes>& groups,
                                      const PostOptions& options) {
  io::PostGroup g;
  g.parent = "/campaign";
  g.section = "extremes";
  g.numbers.push_back({"non_exceedance", {options.non_exceedance}, true, "1"});
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const std::string base = "groups/" + std::to_string(k) + "/";
    g.texts.push_back({base + "parameters", groups[k].label});
    std::string ids;
    for (const auto& id : groups[k].ids) ids += (ids.empty() ? "" : ", ") + id;
    g.texts.push_back({base + "cases", ids});
    for (const auto& c : groups[k].channels) {
      const std::string p = base + c.channel + "/";
      g.numbers.push_back({p + "gumbel_location", {c.fit.location}, true, c.units});
      g.numbers.push_back({p + "gumbel_scale", {c.fit.scale}, true, c.units});
      g.numbers.push_back({p + "expected_maximum", {c.expected_maximum}, true, c.units});
      g.numbers.push_back(
          {p + "non_exceedance_maximum", {c.non_exceedance_maximum}, true, c.units});
      if (std::isfinite(c.mbl_n)) {
        g.numbers.push_back({p + "utilisation", {c.utilisation}, true, "1"});
      }
      if (c.pass) g.numbers.push_back({p + "pass", {*c.pass ? 1.0 : 0.0}, true, "1"});
    }
  }
  return g;
}

}  // namespace floatsweep::scheduler::cli
