#pragma once
// Shared by the campaign tests: where their YAML files are.

#include <string>

namespace floatsweep::testing {

inline const std::string kCampaignData =
    std::string(FLOATSWEEP_SOURCE_DIR) + "/tests/scheduler/data";

inline std::string campaign_file(const std::string& name) {
  return kCampaignData + "/" + name;
}

}  // namespace floatsweep::testing
