// io: the post-processing inputs. The case reader's `fatigue` and connection `mbl` keys
// (accepted, and refused with located errors when wrong), CaseComponents mapping tension
// channels to the line type at that end or node, and curve files in YAML and CSV.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/case_components.hpp"
#include "io/case_reader.hpp"
#include "io/fatigue_curve_file.hpp"
#include "tests/io/case_text_edit.hpp"

namespace floatsweep::io {
namespace {

const std::string kDataDir = std::string(FLOATSWEEP_SOURCE_DIR) + "/tests/io/data";

const std::string kCase = R"(floatsweep: 1
name: small
environment:
  water_depth: 100
bodies:
  - name: fpso
    mass: 1.0e6
    radii_of_gyration: [10, 20, 20]
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8, mbl: 8.0e6,
     fatigue: {curve: api-2sk-studless-chain}}
  - {name: wire, diameter: 0.1, mass_per_length: 50, ea: 1.0e8,
     fatigue: {curve: dnv-os-e301-studless-chain, nominal_diameter: 0.1}}
lines:
  - name: ml1
    end_a: {anchor: [300, 0, -100]}
    end_b: {body: fpso, point: [10, 0, -5]}
    segments:
      - {type: chain, length: 100, elements: 4}
      - {type: wire, length: 250, elements: 6}
connections:
  - name: hawser
    kind: spring
    a: {body: fpso, point: [-50, 0, 2]}
    b: {anchor: [-100, 0, 0]}
    stiffness: 1868
    unstretched_length: 30
    mbl: 2.0e6
    fatigue: {curve: my-rope}
analysis:
  type: dynamic
  duration: 100
  time_step: 0.1
)";

TEST(PostInputs, CaseReaderAcceptsTheFatigueKeys) {
  EXPECT_NO_THROW(parse_case(kCase, "case.yaml", kDataDir));
}

TEST(PostInputs, BadFatigueKeysAreLocated) {
  const auto both =
      testing::replaced(kCase, "nominal_diameter: 0.1}", "nominal_diameter: 0.1, area: 0.01}");
  try {
    parse_case(both, "case.yaml", kDataDir);
    FAIL() << "accepted nominal_diameter and area together";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().line, 13);
    EXPECT_EQ(e.where().key_path, "line_types[1].fatigue.area");
  }
  const auto unknown = testing::replaced(kCase, "{curve: my-rope}", "{curv: my-rope}");
  try {
    parse_case(unknown, "case.yaml", kDataDir);
    FAIL() << "accepted an unknown key";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().line, 29);
    EXPECT_NE(e.where().key_path.find("connections[0].fatigue"), std::string::npos);
  }
  const auto negative = testing::replaced(kCase, "mbl: 2.0e6", "mbl: -2.0e6");
  EXPECT_THROW(parse_case(negative, "case.yaml", kDataDir), core::InputError);
}

// Node n belongs to the segment after it: nodes 0..3 to chain (elements 0..3), 4..10 to wire.
TEST(PostInputs, ChannelsMapToTheComponentAtThatPlace) {
  const auto c = CaseComponents::from_yaml(kCase, "case.yaml");
  ASSERT_NE(c.of_channel("lines/ml1/tension_a"), nullptr);
  EXPECT_EQ(c.of_channel("lines/ml1/tension_a")->component, "line type chain");
  EXPECT_DOUBLE_EQ(*c.of_channel("lines/ml1/tension_a")->mbl_n, 8.0e6);
  EXPECT_EQ(c.of_channel("lines/ml1/tension_node_3")->component, "line type chain");
  EXPECT_EQ(c.of_channel("lines/ml1/tension_node_4")->component, "line type wire");
  EXPECT_EQ(c.of_channel("lines/ml1/tension_b")->component, "line type wire");
  EXPECT_DOUBLE_EQ(*c.of_channel("lines/ml1/tension_b")->fatigue->nominal_diameter_m, 0.1);
  EXPECT_EQ(c.of_channel("connections/hawser/tension")->fatigue->curve, "my-rope");
  EXPECT_EQ(c.of_channel("lines/nothing/tension_a"), nullptr);
}

TEST(PostInputs, CurveFilesInYamlAndCsv) {
  const auto yaml = parse_curve_file(
      "curves:\n  - {name: a, type: tn, m: 3, k: 1000, source: lab}\n"
      "  - {name: b, type: sn, m: 4, log10_k: 12, log10_k_per_mean_ratio: -1}\n",
      "c.yaml");
  ASSERT_EQ(yaml.size(), 2u);
  EXPECT_DOUBLE_EQ(yaml[0].log10_k, 3.0);
  EXPECT_EQ(yaml[0].standard, "user");
  EXPECT_EQ(yaml[0].edition, "c.yaml: lab");
  EXPECT_EQ(yaml[1].measure, engine::post::CurveMeasure::stress_mpa);
  EXPECT_DOUBLE_EQ(yaml[1].log10_k_per_mean_ratio, -1.0);
  const auto csv = parse_curve_file("name,type,m,k,source\nx,tn,5.2,25000,test\n", "c.csv");
  ASSERT_EQ(csv.size(), 1u);
  EXPECT_NEAR(csv[0].log10_k, std::log10(25000.0), 1e-15);
}

TEST(PostInputs, BadCurveFilesAreLocated) {
  auto error = [](const std::string& text, const std::string& label) {
    try {
      parse_curve_file(text, label);
    } catch (const core::InputError& e) {
      return e;
    }
    ADD_FAILURE() << "accepted: " << text;
    return core::InputError({}, "", "");
  };
  const auto csv = error("name,type,m,k\nok,tn,3,100\nbad,xn,3,100\n", "c.csv");
  EXPECT_EQ(csv.where().line, 3);
  EXPECT_EQ(csv.where().key_path, "type");
  EXPECT_EQ(csv.found(), "'xn'");
  const auto header = error("name,kind,m,k\n", "c.csv");
  EXPECT_EQ(header.where().line, 1);
  const auto yaml = error("curves:\n  - {name: a, type: tn, m: -3, k: 10}\n", "c.yaml");
  EXPECT_EQ(yaml.where().line, 2);
  EXPECT_EQ(yaml.where().key_path, "curves[0].m");
  const auto builtin =
      error("curves:\n  - {name: api-2sk-polyester, type: tn, m: 3, k: 1}\n", "c.yaml");
  EXPECT_EQ(builtin.where().key_path, "curves[0].name");
  EXPECT_EQ(error("x", "c.txt").where().line, 0);
}

}  // namespace
}  // namespace floatsweep::io
