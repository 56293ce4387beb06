#pragma once
// A campaign's cases: its design expanded into one case file each, with stable ids and
// per-case seeds (docs/campaigns.md). Nothing runs here.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scheduler/campaign/campaign_reader.hpp"

namespace floatsweep::scheduler {

/// One case of a campaign.
struct CaseSpec {
  std::string id;  ///< case_id(parameters): "c-" + 12 hex digits
  /// name -> value as text (canonical_value), sorted by name.
  std::map<std::string, std::string> parameters;
  /// The parameters whose value is a plain number, in file order.
  std::vector<std::pair<std::string, double>> numeric;
  /// The expanded case file: the base case with the parameters set, emitted as YAML after
  /// a comment naming the campaign, case and values. Relative paths in it resolve against
  /// CampaignSpec::base_dir.
  std::string yaml;
  /// case_seed(campaign name, id). Not applied: nothing writes it into the case, whose seeds
  /// change only when a parameter sets them (docs/campaigns.md, "Per-case seeds").
  std::uint64_t seed = 0;
  /// The product of the probabilities of its values over the parameters that give them
  /// (CampaignParameter::probability); NaN when none does. Not normalised.
  double probability = 0.0;
};

/// Every case, in design order (design_points). Throws core::InputError at the
/// `parameters` mapping when two cases would have the same id (the same values, e.g. two
/// equal rows of a zip, or, far less likely, a hash collision), and at a parameter's path
/// when it does not fit the base case. Does not read the cases back: read_campaign does.
std::vector<CaseSpec> expand(const CampaignSpec& spec);

/// The table `floatsweep campaign CAMPAIGN --list` prints: a header line, then one line
/// per case; columns id and then one per parameter, sorted by name (the order the id
/// hashes them in), aligned with spaces.
std::string format_case_list(const std::vector<CaseSpec>& cases);

}  // namespace floatsweep::scheduler
