// campaigns/tandem-sweep: the example campaign reads, expands to 27 cases, and every case
// is a valid case file carrying its three values.

#include <gtest/gtest.h>

#include <set>

#include "io/case_reader.hpp"
#include "scheduler/campaign/campaign_reader.hpp"
#include "scheduler/campaign/expand.hpp"

namespace floatsweep::scheduler {
namespace {

const std::string kExample =
    std::string(FLOATSWEEP_SOURCE_DIR) + "/campaigns/tandem-sweep/campaign.yaml";

TEST(ExampleCampaign, TandemSweep) {
  const auto spec = scheduler::read_campaign(kExample);  // also reads back every case
  const auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 27u);
  std::set<std::string> ids;
  for (const auto& c : cases) {
    ids.insert(c.id);
    const model::Case m = io::parse_case(c.yaml, c.id, spec.base_dir);
    ASSERT_EQ(m.connections.size(), 3u);
    EXPECT_EQ(m.connections[2].name, "hawser");
    std::map<std::string, double> value(c.numeric.begin(), c.numeric.end());
    EXPECT_EQ(m.connections[2].stiffness_n_m, value.at("stiffness"));
    EXPECT_EQ(m.connections[2].unstretched_length_m, value.at("separation"));
    ASSERT_EQ(m.bodies[1].loads.size(), 1u);
    EXPECT_EQ(m.bodies[1].loads[0].value[0], value.at("mean_load"));
    EXPECT_EQ(m.bodies[1].loads[0].value[1], 0.0);
  }
  EXPECT_EQ(ids.size(), 27u);
}

}  // namespace
}  // namespace floatsweep::scheduler
