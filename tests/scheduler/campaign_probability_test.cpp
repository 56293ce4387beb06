// scheduler/campaign: the `probability` key of a parameter. A case's probability is the
// product of its values' probabilities over the parameters that give them (seeds give
// none); a campaign without the key gives NaN; wrong lists are located errors.

#include <gtest/gtest.h>

#include <cmath>

#include "scheduler/campaign/campaign_reader.hpp"
#include "scheduler/campaign/expand.hpp"
#include "tests/scheduler/campaign_test_data.hpp"

namespace floatsweep::scheduler {
namespace {

std::string campaign(const std::string& parameters) {
  return "floatsweep_campaign: 1\nname: p\nbase: tandem-base.yaml\ndesign: grid\n"
         "parameters:\n" +
         parameters;
}

TEST(CampaignProbability, ProductOverTheParametersThatGiveOne) {
  const auto spec = parse_campaign(
      campaign("  heading: {path: environment.waves.heading, values: [150, 180], "
               "probability: [0.25, 0.75]}\n"
               "  stiffness: {path: connections[hawser].stiffness, values: [934, 1868, 3736], "
               "probability: [0.5, 0.3, 0.2]}\n"
               "  seed: {path: environment.waves.seed, range: [1, 2]}\n"),
      "c.yaml", testing::kCampaignData);
  const auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 12u);
  const double heading[] = {0.25, 0.75}, stiffness[] = {0.5, 0.3, 0.2};
  for (std::size_t i = 0; i < cases.size(); ++i)  // grid: seed fastest, heading slowest
    EXPECT_DOUBLE_EQ(cases[i].probability, heading[i / 6] * stiffness[(i / 2) % 3]) << i;
}

TEST(CampaignProbability, NoneGivenIsNaN) {
  const auto spec =
      parse_campaign(campaign("  heading: {path: environment.waves.heading, values: [150, 180]}\n"),
                     "c.yaml", testing::kCampaignData);
  for (const auto& c : expand(spec)) EXPECT_TRUE(std::isnan(c.probability));
}

TEST(CampaignProbability, WrongListsAreLocated) {
  auto error_line = [](const std::string& text) {
    try {
      parse_campaign(text, "c.yaml", testing::kCampaignData);
    } catch (const core::InputError& e) {
      return e.where().line;
    }
    return -1;
  };
  EXPECT_EQ(error_line(campaign("  heading: {path: environment.waves.heading, values: [150, 180], "
                                "probability: [1]}\n")),
            6);
  EXPECT_EQ(error_line(campaign("  heading: {path: environment.waves.heading, values: [150, 180], "
                                "probability: [0.5, -0.5]}\n")),
            6);
  EXPECT_EQ(error_line(campaign("  heading: {path: environment.waves.heading, values: [150, 180], "
                                "probability: [0, 0]}\n")),
            6);
}

}  // namespace
}  // namespace floatsweep::scheduler
