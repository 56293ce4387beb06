#include "scheduler/cli/post_command.hpp"

#include <cmath>
#include <iostream>
#include <optional>

#include "engine/core/errors.hpp"
#include "io/campaign_index.hpp"
#include "io/fatigue_curve_file.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"
#include "scheduler/cli/post_report.hpp"
#include "scheduler/execute/output_folder.hpp"

namespace floatsweep::scheduler::cli {

namespace {

struct Analyses {
  std::vector<CaseFatigue> fatigue;
  std::vector<CaseExtremes> extremes;
};

void check_options(const PostOptions& o) {
  auto bad = [](const char* option, const std::string& expected, double found) {
    throw core::InputError(core::SourceLocation{option, 0, 0, ""}, expected, std::to_string(found));
  };
  if (!(o.skip_s >= 0.0)) bad("--skip", "a time >= 0 (s)", o.skip_s);
  if (!(o.non_exceedance > 0.0 && o.non_exceedance < 1.0))
    bad("--non-exceedance", "a probability in (0, 1)", o.non_exceedance);
  if (!std::isnan(o.safety_factor) && !(o.safety_factor > 0.0))
    bad("--safety-factor", "a positive factor", o.safety_factor);
}

std::vector<io::PostGroup> with_attributes(std::vector<io::PostGroup> groups, const PostArgs& a) {
  for (auto& g : groups) {
    g.attributes.emplace_back("program_version", version());
    g.attributes.emplace_back("curves", a.options.curves_path);
    g.attributes.emplace_back("skip_s", std::to_string(a.options.skip_s));
  }
  return groups;
}

/// Computes one case (read from `file`) into `out` and returns its post group; nothing for
/// a failed case.
std::optional<io::PostGroup> one_case(const PostArgs& a, const std::string& file,
                                      const std::string& id,
                                      const std::vector<engine::post::FatigueCurve>& curves,
                                      Analyses& out) {
  const bool fatigue = a.analysis == "fatigue";
  const io::CaseRecords records = io::read_case_records(
      file, id, fatigue ? io::ChannelSelection::tensions : io::ChannelSelection::all);
  if (records.status != "done") return std::nullopt;
  const auto components =
      io::CaseComponents::from_yaml(records.input, file + ":/cases/" + id + "/input");
  if (fatigue) {
    out.fatigue.push_back(case_fatigue(records, components, curves, a.options));
    return fatigue_group(out.fatigue.back());
  }
  out.extremes.push_back(case_extremes(records, components, a.options));
  return extremes_group(out.extremes.back());
}

int run_campaign(const PostArgs& a, const std::vector<engine::post::FatigueCurve>& curves) {
  const OutputPaths paths = OutputPaths::for_index(a.results_path);
  // Holds OUT.h5.d as a campaign would: no campaign writes while post rewrites its files.
  const OutputLock lock = prepare_output(paths, true);
  const io::IndexTable index = io::read_index_file(a.results_path);
  Analyses results;
  std::vector<double> probability;
  std::vector<std::size_t> done_rows;
  std::vector<CaseExtremes> extremes_by_row(index.ids.size());
  for (std::size_t row = 0; row < index.ids.size(); ++row) {
    if (index.statuses[row] != "done") continue;
    const std::string& id = index.ids[row];
    const std::string file = paths.case_file(id);
    const auto group = one_case(a, file, id, curves, results);
    if (!group) continue;
    io::write_post_groups(file, with_attributes({*group}, a));
    if (!index.probability.empty()) probability.push_back(index.probability[row]);
    if (!results.extremes.empty()) extremes_by_row[row] = results.extremes.back();
    done_rows.push_back(row);
  }
  if (a.analysis == "fatigue") {
    const CampaignFatigue campaign = campaign_fatigue(results.fatigue, probability);
    io::write_post_groups(a.results_path, with_attributes({campaign_fatigue_group(campaign)}, a));
    std::cout << (a.json ? fatigue_json(results.fatigue, &campaign) + "\n"
                         : fatigue_table(results.fatigue, &campaign));
  } else {
    const auto groups =
        campaign_extremes(seed_groups(index, a.options.seed_parameter), extremes_by_row, a.options);
    io::write_post_groups(a.results_path,
                          with_attributes({campaign_extremes_group(groups, a.options)}, a));
    std::cout << (a.json ? extremes_json(results.extremes, groups, a.options) + "\n"
                         : extremes_table(results.extremes, groups, a.options));
  }
  return kOk;
}

int run_single(const PostArgs& a, const std::vector<engine::post::FatigueCurve>& curves) {
  Analyses results;
  std::vector<io::PostGroup> groups;
  for (const std::string& id : io::case_ids(a.results_path)) {
    if (auto group = one_case(a, a.results_path, id, curves, results))
      groups.push_back(std::move(*group));
  }
  io::write_post_groups(a.results_path, with_attributes(std::move(groups), a));
  if (a.analysis == "fatigue")
    std::cout << (a.json ? fatigue_json(results.fatigue, nullptr) + "\n"
                         : fatigue_table(results.fatigue, nullptr));
  else
    std::cout << (a.json ? extremes_json(results.extremes, {}, a.options) + "\n"
                         : extremes_table(results.extremes, {}, a.options));
  return kOk;
}

}  // namespace

int post_command(const PostArgs& args) {
  check_options(args.options);
  const auto curves = args.options.curves_path.empty()
                          ? std::vector<engine::post::FatigueCurve>{}
                          : io::read_curve_file(args.options.curves_path);
  return io::is_campaign_index(args.results_path) ? run_campaign(args, curves)
                                                  : run_single(args, curves);
}

}  // namespace floatsweep::scheduler::cli
