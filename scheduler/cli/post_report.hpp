#pragma once
// What `floatsweep post` prints: tables, or one JSON document (--json) naming every figure
// plainly (docs/usage.md, "Post-processing").

#include <string>
#include <vector>

#include "scheduler/cli/post_campaign.hpp"
#include "scheduler/cli/post_case.hpp"

namespace floatsweep::scheduler::cli {

/// `campaign` null for a single-case file.
std::string fatigue_table(const std::vector<CaseFatigue>& cases, const CampaignFatigue* campaign);
std::string fatigue_json(const std::vector<CaseFatigue>& cases, const CampaignFatigue* campaign);

std::string extremes_table(const std::vector<CaseExtremes>& cases,
                           const std::vector<GroupExtremes>& groups, const PostOptions& options);
std::string extremes_json(const std::vector<CaseExtremes>& cases,
                          const std::vector<GroupExtremes>& groups, const PostOptions& options);

}  // namespace floatsweep::scheduler::cli
