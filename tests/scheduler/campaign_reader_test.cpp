// scheduler/campaign/campaign_reader: valid campaigns read; each malformed one fails with a located
// error (file, line, column, key path) saying what was expected and what was found.

#include "scheduler/campaign/campaign_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "tests/scheduler/campaign_test_data.hpp"

namespace floatsweep::scheduler {
namespace {

using testing::kCampaignData;

const std::string kCampaign = R"(floatsweep_campaign: 1
name: tandem-sweep
base: tandem-base.yaml
design: grid
parameters:
  heading:    {path: environment.waves.heading, values: [150, 165, 180]}
  separation: {path: connections[hawser].unstretched_length, values: [20, 30, 50]}
  stiffness:  {path: connections[hawser].stiffness, values: [934, 1868, 3736]}
  seed:       {path: environment.waves.seed, range: [1, 10]}
)";

std::string edit(const std::string& from, const std::string& to, std::string text = kCampaign) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "test set-up: '" << from << "' not in the campaign";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// 1-based line of the first line containing `needle`, and the column of `sub` within it.
int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}
int column_of(const std::string& text, const std::string& needle, const std::string& sub) {
  const auto pos = text.find(needle);
  const auto line_start = text.rfind('\n', pos);
  const auto start = line_start == std::string::npos ? 0 : line_start + 1;
  return static_cast<int>(pos - start + needle.find(sub)) + 1;
}

core::InputError error_of(const std::string& text) {
  try {
    parse_campaign(text, "campaign.yaml", kCampaignData);
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return core::InputError({}, "", "");
}

// The error is in campaign.yaml at the line holding `needle`, at the column of `sub`.
void expect_at(const core::InputError& e, const std::string& text, const std::string& needle,
               const std::string& sub, const std::string& key_path) {
  EXPECT_EQ(e.where().file, "campaign.yaml") << e.what();
  EXPECT_EQ(e.where().line, line_of(text, needle)) << e.what();
  EXPECT_EQ(e.where().column, column_of(text, needle, sub)) << e.what();
  EXPECT_EQ(e.where().key_path, key_path) << e.what();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CampaignReader, ReadsTheContractExample) {
  const CampaignSpec spec = parse_campaign(kCampaign, "campaign.yaml", kCampaignData);
  EXPECT_EQ(spec.name, "tandem-sweep");
  EXPECT_EQ(spec.design, CampaignDesign::grid);
  ASSERT_EQ(spec.parameters.size(), 4u);
  EXPECT_EQ(spec.parameters[1].name, "separation");
  EXPECT_EQ(spec.parameters[1].path, "connections[hawser].unstretched_length");
  EXPECT_EQ(spec.parameters[1].path_where.line, 7);
  EXPECT_EQ(spec.parameters[3].kind, CampaignParameter::Kind::range);
  EXPECT_EQ(spec.parameters[3].values.size(), 10u);
  EXPECT_EQ(spec.base_file, kCampaignData + "/tandem-base.yaml");
}

TEST(CampaignReader, ReadsBlockStyleAndQuotedPaths) {
  const std::string text = edit(
      "  stiffness:  {path: connections[hawser].stiffness, values: [934, 1868, 3736]}\n",
      "  stiffness:\n    path: connections[hawser].stiffness  # the hawser\n"
      "    values: [934, 1868]\n  x: {path: \"bodies[shuttle].position[0]\", values: [-390]}\n");
  const CampaignSpec spec = parse_campaign(text, "campaign.yaml", kCampaignData);
  EXPECT_EQ(spec.parameters[2].path, "connections[hawser].stiffness");
  EXPECT_EQ(spec.parameters[3].path, "bodies[shuttle].position[0]");
}

TEST(CampaignReader, ReadsAFile) {
  const CampaignSpec spec = read_campaign(kCampaignData + "/lhs.yaml");
  EXPECT_EQ(spec.design, CampaignDesign::lhs);
  EXPECT_EQ(spec.samples, 16u);
  EXPECT_EQ(spec.seed, 7u);
  EXPECT_EQ(spec.parameters[1].min, -6.0e5);
  EXPECT_THROW(read_campaign(kCampaignData + "/no-such-campaign.yaml"), core::FileError);
}

TEST(CampaignErrors, UnknownKey) {
  const std::string text = edit("design: grid", "desgn: grid");
  const auto e = error_of(text);
  expect_at(e, text, "desgn", "desgn", "desgn");
  EXPECT_TRUE(contains(e.expected(), "did you mean 'design'?")) << e.what();
  EXPECT_EQ(e.found(), "'desgn'");
}

TEST(CampaignErrors, UnknownKeyInAParameter) {
  const std::string text = edit("values: [150, 165, 180]", "vals: [150, 165, 180]");
  const auto e = error_of(text);
  expect_at(e, text, "vals:", "vals", "parameters.heading.vals");
}

TEST(CampaignErrors, UnknownPath) {
  const std::string text =
      edit("connections[hawser].stiffness", "bodies[shuttel].radii_of_gyration[0]");
  const auto e = error_of(text);
  expect_at(e, text, "bodies[shuttel]", "bodies", "parameters.stiffness.path");
  EXPECT_TRUE(contains(e.expected(), "a key path into the base case")) << e.what();
  EXPECT_TRUE(
      contains(e.found(), "bodies[shuttel]: no item named 'shuttel' (items: fpso, shuttle)"))
      << e.what();
}

TEST(CampaignErrors, MalformedPath) {
  const std::string text = edit("connections[hawser].stiffness", "connections[hawser..stiffness");
  const auto e = error_of(text);
  expect_at(e, text, "connections[hawser..", "connections", "parameters.stiffness.path");
}

TEST(CampaignErrors, NewKeyTheCaseReaderDoesNotKnow) {
  // The hawser has no 'stifness': adding it is allowed by the key path, refused by the case.
  const std::string text = edit("connections[hawser].stiffness", "connections[hawser].stifness");
  const auto e = error_of(text);
  expect_at(e, text, "connections[hawser].stifness", "connections", "parameters.stiffness.path");
  EXPECT_TRUE(contains(e.expected(), "did you mean 'stiffness'?")) << e.what();
}

TEST(CampaignErrors, EmptyValuesList) {
  const std::string text = edit("values: [20, 30, 50]", "values: []");
  const auto e = error_of(text);
  expect_at(e, text, "values: []", "[]", "parameters.separation.values");
  EXPECT_EQ(e.expected(), "at least one value");
  EXPECT_EQ(e.found(), "an empty list");
}

TEST(CampaignErrors, LhsWithoutRanges) {
  const std::string text = edit("design: grid", "design: lhs\nsamples: 8\nseed: 1");
  const auto e = error_of(text);
  // The first parameter has values, not min and max.
  expect_at(e, text, "values: [150, 165, 180]", "values", "parameters.heading.values");
  EXPECT_TRUE(contains(e.expected(), "give min and max")) << e.what();

  const std::string lhs =
      "floatsweep_campaign: 1\nname: l\nbase: tandem-base.yaml\n"
      "design: lhs\nsamples: 8\nseed: 1\nparameters:\n"
      "  k: {path: connections[hawser].stiffness, min: 500}\n";
  const auto m = error_of(lhs);
  expect_at(m, lhs, "{path: connections", "{", "parameters.k");
  EXPECT_TRUE(contains(m.expected(), "keys 'min' and 'max'")) << m.what();
  EXPECT_EQ(m.found(), "no 'max'");
}

TEST(CampaignErrors, LhsNeedsSamplesAndMinBelowMax) {
  const std::string lhs =
      "floatsweep_campaign: 1\nname: l\nbase: tandem-base.yaml\n"
      "design: lhs\nseed: 1\nparameters:\n"
      "  k: {path: connections[hawser].stiffness, min: 500, max: 100}\n";
  const auto e = error_of(lhs);
  EXPECT_EQ(e.where().line, 1) << e.what();
  EXPECT_TRUE(contains(e.expected(), "key 'samples'")) << e.what();
  const std::string with = edit("seed: 1", "samples: 4\nseed: 1", lhs);
  const auto m = error_of(with);
  expect_at(m, with, "max: 100", "100", "parameters.k.max");
}

TEST(CampaignErrors, MissingBaseFile) {
  const std::string text = edit("base: tandem-base.yaml", "base: cases/nowhere.yaml");
  const auto e = error_of(text);
  expect_at(e, text, "base: cases/nowhere.yaml", "cases", "base");
  EXPECT_TRUE(contains(e.found(), "nowhere.yaml")) << e.what();
  EXPECT_TRUE(contains(e.expected(), "a readable case file")) << e.what();
}

TEST(CampaignErrors, InvalidBaseCaseIsReportedInTheBaseFile) {
  const std::string text = edit("base: tandem-base.yaml", "base: ./bad-base.yaml");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().file, kCampaignData + "/bad-base.yaml") << e.what();
  EXPECT_EQ(e.where().line, 9) << e.what();
  EXPECT_EQ(e.where().key_path, "bodies[0].mas") << e.what();
}

TEST(CampaignErrors, ZipLengthMismatch) {
  const std::string text =
      edit("design: grid", "design: zip",
           edit("seed:       {path: environment.waves.seed, range: [1, 10]}\n", ""));
  const std::string bad = edit("values: [20, 30, 50]", "values: [20, 30]", text);
  const auto e = error_of(bad);
  expect_at(e, bad, "values: [20, 30]", "[20", "parameters.separation.values");
  EXPECT_EQ(e.expected(),
            "3 values, as many as 'heading' (design: zip pairs them element by element)");
  EXPECT_EQ(e.found(), "2 values");
}

TEST(CampaignErrors, WrongFormatVersion) {
  const std::string text = edit("floatsweep_campaign: 1", "floatsweep_campaign: 2");
  const auto e = error_of(text);
  expect_at(e, text, "floatsweep_campaign: 2", "2", "floatsweep_campaign");
  EXPECT_EQ(e.expected(), "campaign format version 1");
  EXPECT_EQ(e.found(), "'2'");
}

TEST(CampaignErrors, ACaseFileIsNotACampaign) {
  const std::string text = "floatsweep: 1\nname: x\n";
  const auto e = error_of(text);
  expect_at(e, text, "floatsweep: 1", "floatsweep", "floatsweep");
}

TEST(CampaignErrors, ValueOfTheWrongType) {
  const std::string text = edit("values: [934, 1868, 3736]", "values: [934, \"1868\", 3736]");
  const auto e = error_of(text);
  expect_at(e, text, "\"1868\"", "\"", "parameters.stiffness.values[1]");
  EXPECT_EQ(e.expected(), "a non-negative number (N/m)");
  EXPECT_TRUE(contains(e.found(), "quoted, so text")) << e.what();

  const std::string word = edit("values: [150, 165, 180]", "values: [150, east, 180]");
  const auto w = error_of(word);
  expect_at(w, word, "east", "east", "parameters.heading.values[1]");
  EXPECT_EQ(w.found(), "'east'");
}

TEST(CampaignErrors, ValueThatBreaksAnotherCheck) {
  // A seed must be a whole number >= 0: the last of the range breaks it.
  const std::string text = edit("range: [1, 10]", "range: [-1, 10]");
  const auto e = error_of(text);
  expect_at(e, text, "range: [-1", "[", "parameters.seed.range");
}

TEST(CampaignErrors, CombinationThatBreaksACase) {
  // Each value alone is valid; a time step longer than the duration is not.
  const std::string text = edit("  seed:       {path: environment.waves.seed, range: [1, 10]}\n",
                                "  duration:   {path: analysis.duration, values: [100, 0.5]}\n"
                                "  dt:         {path: analysis.time_step, values: [0.1, 1.0]}\n");
  const auto e = error_of(text);
  expect_at(e, text, "[0.1, 1.0]", "[", "parameters.dt.values");
  EXPECT_TRUE(contains(e.found(), "dt=1, duration=0.5")) << e.what();
  EXPECT_TRUE(contains(e.found(), "analysis.time_step: expected a time step no longer than"))
      << e.what();
}

TEST(CampaignErrors, DuplicateParameterName) {
  const std::string text = edit("  seed:       {path: environment.waves.seed, range: [1, 10]}",
                                "  heading:    {path: environment.waves.seed, range: [1, 10]}");
  const auto e = error_of(text);
  expect_at(e, text, "  heading:    {path: environment.waves.seed", "heading",
            "parameters.heading");
  EXPECT_EQ(e.found(), "'heading' again (first at line 6)");
}

TEST(CampaignErrors, TwoParametersOnOnePlace) {
  const std::string text =
      edit("connections[hawser].stiffness", "connections[1].unstretched_length");
  const auto e = error_of(text);
  expect_at(e, text, "connections[1]", "connections", "parameters.stiffness.path");
  EXPECT_TRUE(contains(e.found(), "overlapping 'connections[hawser].unstretched_length'"))
      << e.what();
}

TEST(CampaignErrors, RepeatedValue) {
  const std::string text = edit("values: [934, 1868, 3736]", "values: [934, 1868, 1.868e3]");
  const auto e = error_of(text);
  expect_at(e, text, "1.868e3", "1.868e3", "parameters.stiffness.values[2]");
  EXPECT_EQ(e.found(), "'1868' again (value 2)");
}

TEST(CampaignErrors, RangeBackwards) {
  const std::string text = edit("range: [1, 10]", "range: [10, 1]");
  const auto e = error_of(text);
  expect_at(e, text, "range: [10, 1]", "1]", "parameters.seed.range[1]");
}

TEST(CampaignErrors, SamplesOnlyWithLhs) {
  const std::string text = edit("design: grid", "design: grid\nsamples: 10");
  const auto e = error_of(text);
  expect_at(e, text, "samples: 10", "samples", "samples");
}

TEST(CampaignErrors, UnknownDesign) {
  const std::string text = edit("design: grid", "design: sobol");
  const auto e = error_of(text);
  expect_at(e, text, "design: sobol", "sobol", "design");
  EXPECT_EQ(e.expected(), "one of: grid, zip, lhs");
}

TEST(CampaignErrors, BadParameterName) {
  const std::string text = edit("  heading:    {", "  wave heading: {");
  const auto e = error_of(text);
  expect_at(e, text, "wave heading", "wave", "parameters.wave heading");
}

TEST(CampaignErrors, RepeatedValueInAZip) {
  const std::string text =
      "floatsweep_campaign: 1\nname: z\nbase: tandem-base.yaml\n"
      "design: zip\nparameters:\n"
      "  a: {path: connections[hawser].stiffness, values: [1, 1, 2]}\n"
      "  b: {path: connections[hawser].unstretched_length, values: [5, 5, 6]}\n";
  // A zip could repeat a row only by repeating a value in each list: refused at the value.
  const auto e = error_of(text);
  expect_at(e, text, "1, 2]", "1", "parameters.a.values[1]");
}

}  // namespace
}  // namespace floatsweep::scheduler
