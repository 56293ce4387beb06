#pragma once
// `floatsweep post` over a campaign: the damage per year weighted by the cases'
// probabilities, and the Gumbel fit of the maxima of the seeds of each sea state.

#include <optional>
#include <string>
#include <vector>

#include "engine/post/gumbel.hpp"
#include "io/campaign_index.hpp"
#include "scheduler/cli/post_case.hpp"

namespace floatsweep::scheduler::cli {

/// The damage of channel `channel` in one year of the campaign's long-term conditions:
/// sum_i w_i D_i / T_i (damage rate of case i over its record T_i, s) times a year.
struct CampaignFatigueChannel {
  std::string channel;
  double damage = kNaN;  ///< per year (1/year)
  double life_years = kNaN;
  std::size_t cases = 0;  ///< cases that give this channel a damage
};

struct CampaignFatigue {
  std::string weighting;         ///< "probability" or "equal"
  std::vector<std::string> ids;  ///< the cases, as weighted
  std::vector<double> weights;   ///< normalised to sum 1
  std::vector<CampaignFatigueChannel> channels;
};

/// `probability`: each case's (IndexTable::probability, aligned with `cases`), or empty for
/// equal weights.
CampaignFatigue campaign_fatigue(const std::vector<CaseFatigue>& cases,
                                 const std::vector<double>& probability);

/// Cases that differ only in their seed parameters.
struct SeedGroup {
  std::string label;              ///< "heading=150, hs=4" (every other parameter)
  std::vector<std::size_t> rows;  ///< rows of the index
};

/// Groups of the index's finished rows by the values of every parameter but the seeds: the
/// parameter named `seed_parameter`, or, when that is "", every parameter whose key path ends
/// in `seed`. Throws core::InputError when a named seed parameter does not exist.
std::vector<SeedGroup> seed_groups(const io::IndexTable& index, const std::string& seed_parameter);

struct GroupChannel {
  std::string channel, units;
  std::size_t seeds = 0;
  engine::post::GumbelFit fit;
  double expected_maximum = kNaN;
  double non_exceedance_maximum = kNaN;  ///< at PostOptions::non_exceedance
  double mbl_n = kNaN;
  double utilisation = kNaN;  ///< non_exceedance_maximum / mbl
  std::optional<bool> pass;
};

struct GroupExtremes {
  std::string label;
  std::vector<std::string> ids;
  std::vector<GroupChannel> channels;
};

/// For each group of two seeds or more, the Gumbel fit of each channel's per-seed maxima.
/// `cases` holds the extremes of the index's rows (same order).
std::vector<GroupExtremes> campaign_extremes(const std::vector<SeedGroup>& groups,
                                             const std::vector<CaseExtremes>& cases,
                                             const PostOptions& options);

io::PostGroup campaign_fatigue_group(const CampaignFatigue& f);
io::PostGroup campaign_extremes_group(const std::vector<GroupExtremes>& groups,
                                      const PostOptions& options);

}  // namespace floatsweep::scheduler::cli
