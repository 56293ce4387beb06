#include "scheduler/cli/post_report.hpp"

#include <cstdio>
#include <sstream>

#include "io/json_writer.hpp"

namespace floatsweep::scheduler::cli {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string pass_text(const std::optional<bool>& pass) {
  return pass ? (*pass ? "pass" : "FAIL") : "-";
}

void optional_pass(io::JsonWriter& w, const std::optional<bool>& pass) {
  w.key("pass");
  if (pass)
    w.boolean(*pass);
  else
    w.null();
}

}  // namespace

std::string fatigue_table(const std::vector<CaseFatigue>& cases, const CampaignFatigue* campaign) {
  std::ostringstream out;
  for (const auto& c : cases) {
    out << "case " << c.id << " (" << num(c.duration_s) << " s)\n";
    char line[512];
    std::snprintf(line, sizeof line, "  %-40s %-28s %10s %12s %12s\n", "channel", "curve", "cycles",
                  "damage", "life (years)");
    out << line;
    for (const auto& ch : c.channels) {
      std::snprintf(line, sizeof line, "  %-40s %-28s %10s %12s %12s\n", ch.channel.c_str(),
                    ch.curve.empty() ? "(none named)" : ch.curve.c_str(), num(ch.cycles).c_str(),
                    num(ch.damage).c_str(), num(ch.life_years).c_str());
      out << line;
    }
  }
  if (campaign) {
    out << "campaign (" << campaign->weighting << " weights over " << campaign->ids.size()
        << " cases)\n";
    char line[512];
    std::snprintf(line, sizeof line, "  %-40s %14s %12s\n", "channel", "damage/year",
                  "life (years)");
    out << line;
    for (const auto& ch : campaign->channels) {
      std::snprintf(line, sizeof line, "  %-40s %14s %12s\n", ch.channel.c_str(),
                    num(ch.damage).c_str(), num(ch.life_years).c_str());
      out << line;
    }
  }
  return out.str();
}

std::string fatigue_json(const std::vector<CaseFatigue>& cases, const CampaignFatigue* campaign) {
  io::JsonWriter w;
  w.begin_object().key("command").string("fatigue").key("cases").begin_array();
  for (const auto& c : cases) {
    w.begin_object().key("id").string(c.id).key("duration_s").number(c.duration_s);
    w.key("channels").begin_array();
    for (const auto& ch : c.channels) {
      w.begin_object().key("channel").string(ch.channel).key("component").string(ch.component);
      w.key("curve").string(ch.curve).key("standard").string(ch.standard);
      w.key("edition").string(ch.edition).key("cycles").number(ch.cycles);
      w.key("damage").number(ch.damage).key("life_years").number(ch.life_years).end_object();
    }
    w.end_array().end_object();
  }
  w.end_array().key("campaign");
  if (!campaign) {
    w.null();
  } else {
    w.begin_object().key("weighting").string(campaign->weighting).key("weights").begin_object();
    for (std::size_t i = 0; i < campaign->ids.size(); ++i)
      w.key(campaign->ids[i]).number(campaign->weights[i]);
    w.end_object().key("channels").begin_array();
    for (const auto& ch : campaign->channels) {
      w.begin_object().key("channel").string(ch.channel).key("damage").number(ch.damage);
      w.key("life_years").number(ch.life_years).end_object();
    }
    w.end_array().end_object();
  }
  w.end_object();
  return w.str();
}

std::string extremes_table(const std::vector<CaseExtremes>& cases,
                           const std::vector<GroupExtremes>& groups, const PostOptions& options) {
  std::ostringstream out;
  char line[512];
  for (const auto& c : cases) {
    out << "case " << c.id << " (" << num(c.duration_s) << " s)\n";
    std::snprintf(line, sizeof line, "  %-40s %8s %12s %12s %12s %12s %8s\n", "channel", "units",
                  "max", "rayleigh_mpm", "mpm", "utilisation", "check");
    out << line;
    for (const auto& ch : c.channels) {
      std::snprintf(line, sizeof line, "  %-40s %8s %12s %12s %12s %12s %8s\n", ch.channel.c_str(),
                    ch.units.c_str(), num(ch.extremes.max).c_str(),
                    num(ch.extremes.rayleigh_mpm).c_str(), num(ch.mpm).c_str(),
                    num(ch.utilisation).c_str(), pass_text(ch.pass).c_str());
      out << line;
    }
  }
  for (const auto& g : groups) {
    out << "seeds of " << (g.label.empty() ? "the campaign" : g.label) << " (" << g.ids.size()
        << " cases; maximum at non-exceedance " << num(options.non_exceedance) << ")\n";
    std::snprintf(line, sizeof line, "  %-40s %12s %12s %12s %12s %12s %8s\n", "channel",
                  "location", "scale", "expected", "maximum", "utilisation", "check");
    out << line;
    for (const auto& ch : g.channels) {
      std::snprintf(line, sizeof line, "  %-40s %12s %12s %12s %12s %12s %8s\n", ch.channel.c_str(),
                    num(ch.fit.location).c_str(), num(ch.fit.scale).c_str(),
                    num(ch.expected_maximum).c_str(), num(ch.non_exceedance_maximum).c_str(),
                    num(ch.utilisation).c_str(), pass_text(ch.pass).c_str());
      out << line;
    }
  }
  return out.str();
}

std::string extremes_json(const std::vector<CaseExtremes>& cases,
                          const std::vector<GroupExtremes>& groups, const PostOptions& options) {
  io::JsonWriter w;
  w.begin_object().key("command").string("extremes");
  w.key("safety_factor").number(options.safety_factor);
  w.key("cases").begin_array();
  for (const auto& c : cases) {
    w.begin_object().key("id").string(c.id).key("duration_s").number(c.duration_s);
    w.key("channels").begin_array();
    for (const auto& ch : c.channels) {
      w.begin_object().key("channel").string(ch.channel).key("units").string(ch.units);
      w.key("max").number(ch.extremes.max).key("mean").number(ch.extremes.mean);
      w.key("std").number(ch.extremes.std);
      w.key("upcrossings").integer(static_cast<std::int64_t>(ch.extremes.upcrossings));
      w.key("rayleigh_mpm").number(ch.extremes.rayleigh_mpm);
      w.key("weibull_shape").number(ch.extremes.weibull.shape);
      w.key("weibull_scale").number(ch.extremes.weibull.scale);
      w.key("mpm").number(ch.mpm).key("mbl").number(ch.mbl_n);
      w.key("utilisation").number(ch.utilisation);
      optional_pass(w, ch.pass);
      w.end_object();
    }
    w.end_array().end_object();
  }
  w.end_array().key("campaign");
  w.begin_object().key("non_exceedance").number(options.non_exceedance);
  w.key("groups").begin_array();
  for (const auto& g : groups) {
    w.begin_object().key("parameters").string(g.label).key("cases").begin_array();
    for (const auto& id : g.ids) w.string(id);
    w.end_array().key("channels").begin_array();
    for (const auto& ch : g.channels) {
      w.begin_object().key("channel").string(ch.channel);
      w.key("seeds").integer(static_cast<std::int64_t>(ch.seeds));
      w.key("gumbel_location").number(ch.fit.location);
      w.key("gumbel_scale").number(ch.fit.scale);
      w.key("expected_maximum").number(ch.expected_maximum);
      w.key("non_exceedance_maximum").number(ch.non_exceedance_maximum);
      w.key("mbl").number(ch.mbl_n).key("utilisation").number(ch.utilisation);
      optional_pass(w, ch.pass);
      w.end_object();
    }
    w.end_array().end_object();
  }
  w.end_array().end_object().end_object();
  return w.str();
}

}  // namespace floatsweep::scheduler::cli
