// scheduler/campaign/expand: counts, order and contents of grid and zip designs; stable ids
// across expansions and parameter orders; per-case seeds; the --list table.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "io/case_reader.hpp"
#include "scheduler/campaign/campaign_reader.hpp"
#include "scheduler/campaign/case_id.hpp"
#include "scheduler/campaign/expand.hpp"
#include "tests/scheduler/campaign_test_data.hpp"

namespace floatsweep::scheduler {
namespace {

using testing::campaign_file;

std::vector<CaseSpec> cases_of(const std::string& file) {
  return expand(scheduler::read_campaign(campaign_file(file)));
}

model::Case model_of(const scheduler::CampaignSpec& spec, const CaseSpec& c) {
  return io::parse_case(c.yaml, c.id, spec.base_dir);
}

TEST(GridDesign, ContractExampleGives270CasesLastParameterFastest) {
  const auto spec = scheduler::read_campaign(campaign_file("grid.yaml"));
  ASSERT_EQ(spec.parameters.size(), 4u);
  EXPECT_EQ(spec.parameters[3].values.size(), 10u);  // range [1, 10]
  const auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 270u);
  // heading, separation, stiffness, seed: seed varies fastest, heading slowest.
  EXPECT_EQ(cases[0].parameters.at("heading"), "150");
  EXPECT_EQ(cases[0].parameters.at("seed"), "1");
  EXPECT_EQ(cases[1].parameters.at("seed"), "2");
  EXPECT_EQ(cases[1].parameters.at("stiffness"), "934");
  EXPECT_EQ(cases[10].parameters.at("seed"), "1");
  EXPECT_EQ(cases[10].parameters.at("stiffness"), "1868");
  EXPECT_EQ(cases[30].parameters.at("separation"), "30");
  EXPECT_EQ(cases[90].parameters.at("heading"), "165");
  EXPECT_EQ(cases[269].parameters.at("heading"), "180");
  EXPECT_EQ(cases[269].parameters.at("seed"), "10");

  std::set<std::string> ids;
  std::set<std::map<std::string, std::string>> combos;
  for (const auto& c : cases) {
    ids.insert(c.id);
    combos.insert(c.parameters);
  }
  EXPECT_EQ(ids.size(), 270u);
  EXPECT_EQ(combos.size(), 270u);
}

TEST(GridDesign, CasesCarryTheirValues) {
  const auto spec = scheduler::read_campaign(campaign_file("grid.yaml"));
  const auto cases = expand(spec);
  const CaseSpec& c = cases[123];
  const model::Case m = model_of(spec, c);
  EXPECT_EQ(m.environment.waves.heading_deg, std::stod(c.parameters.at("heading")));
  EXPECT_EQ(m.environment.waves.seed, std::stoull(c.parameters.at("seed")));
  ASSERT_EQ(m.connections.size(), 2u);
  EXPECT_EQ(m.connections[1].name, "hawser");
  EXPECT_EQ(m.connections[1].stiffness_n_m, std::stod(c.parameters.at("stiffness")));
  EXPECT_EQ(m.connections[1].unstretched_length_m, std::stod(c.parameters.at("separation")));
  // Everything else is the base case's.
  EXPECT_EQ(m.connections[0].stiffness_n_m, 2.389e5);
  EXPECT_EQ(m.bodies[1].mass_kg, 1.2e8);
  ASSERT_EQ(c.numeric.size(), 4u);
  EXPECT_EQ(c.numeric[0].first, "heading");  // file order
  EXPECT_EQ(c.numeric[3].first, "seed");
  EXPECT_NE(c.yaml.find("# campaign tandem-sweep, case " + c.id), std::string::npos);
}

TEST(CaseIds, StableAcrossExpansionsAndParameterOrder) {
  const auto a = cases_of("grid.yaml");
  const auto b = cases_of("grid.yaml");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].yaml, b[i].yaml);
  }
  // The same cases in another order (and with 1.868e3 for 1868): the same ids, seeds and
  // values; the case files differ only in key order where a key was added.
  const auto r = cases_of("grid-reordered.yaml");
  ASSERT_EQ(r.size(), a.size());
  std::map<std::string, const CaseSpec*> by_id;
  for (const auto& c : r) by_id[c.id] = &c;
  for (const auto& c : a) {
    ASSERT_TRUE(by_id.count(c.id)) << c.id;
    EXPECT_EQ(by_id[c.id]->parameters, c.parameters);
    EXPECT_EQ(by_id[c.id]->seed, c.seed);
  }
  // A pinned id: a change to the id rule would orphan every finished case of a campaign.
  EXPECT_EQ(
      case_id({{"heading", "150"}, {"seed", "1"}, {"separation", "20"}, {"stiffness", "934"}}),
      a[0].id);
  EXPECT_EQ(a[0].id, "c-9248bd44f23c");
}

TEST(CaseSeeds, PerCaseAndNotWrittenIntoTheCase) {
  const auto spec = scheduler::read_campaign(campaign_file("zip.yaml"));
  const auto cases = expand(spec);
  std::set<std::uint64_t> seeds;
  for (const auto& c : cases) {
    EXPECT_EQ(c.seed, case_seed("tandem-zip", c.id));
    seeds.insert(c.seed);
    // The base leaves the wave seed to its default, and no parameter sets it.
    EXPECT_EQ(c.yaml.find("seed"), std::string::npos);
    EXPECT_EQ(model_of(spec, c).environment.waves.seed, 1u);
  }
  EXPECT_EQ(seeds.size(), cases.size());
}

TEST(ZipDesign, ElementWise) {
  const auto spec = scheduler::read_campaign(campaign_file("zip.yaml"));
  const auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 3u);
  const double stiffness[] = {934, 1868, 3736};
  const double separation[] = {20.5, 30, 50};
  const double fairlead_x[] = {8, 10, 12};
  for (std::size_t i = 0; i < 3; ++i) {
    const model::Case m = model_of(spec, cases[i]);
    EXPECT_EQ(m.connections[1].stiffness_n_m, stiffness[i]);
    EXPECT_EQ(m.connections[1].unstretched_length_m, separation[i]);
    EXPECT_EQ(m.lines[0].end_b.point_m.x(), fairlead_x[i]);  // a list item inside a list item
  }
  EXPECT_EQ(cases[0].parameters.at("separation"), "20.5");
}

TEST(CaseList, IdThenOneColumnPerParameter) {
  const auto cases = cases_of("zip.yaml");
  const std::string table = format_case_list(cases);
  const std::string expected_header = "id              fairlead_x  separation  stiffness\n";
  ASSERT_EQ(table.substr(0, expected_header.size()), expected_header);
  EXPECT_NE(table.find(cases[0].id + "  8           20.5        934\n"), std::string::npos)
      << table;
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4);
  EXPECT_EQ(format_case_list({}), "id\n");
}

}  // namespace
}  // namespace floatsweep::scheduler
