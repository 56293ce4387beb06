// scheduler/campaign/key_path: parsing key paths, following them by name and by index
// into lists and nested lists, setting values on a copy, and the errors for missing parts.

#include <gtest/gtest.h>

#include <string>

#include "scheduler/campaign/key_path.hpp"

namespace floatsweep::scheduler {
namespace {

using Kind = KeyPathPart::Kind;

const char* kDoc = R"(environment:
  water_depth: 100
  waves: {spectrum: jonswap, hs: 4, tp: 10, heading: 180}
bodies:
  - name: fpso
    position: [0, 0, 0, 0, 0, 0]
  - name: shuttle
    position: [-390, 0, 0, 0, 0, 0]
lines:
  - name: ml1
    segments:
      - {type: chain, length: 200}
      - {type: chain, length: 150}
  - name: ml2
    segments:
      - {type: chain, length: 300}
connections:
  - {name: hawser, kind: spring, stiffness: 1868.0}
)";

std::string error_of(const std::string& path, const YAML::Node& doc = YAML::Load(kDoc)) {
  try {
    resolve_key_path(doc, parse_key_path(path));
  } catch (const KeyPathError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

TEST(KeyPath, ParsesKeysNamesAndIndices) {
  const KeyPath p = parse_key_path("bodies[shuttle].position[0]");
  ASSERT_EQ(p.parts.size(), 4u);
  EXPECT_EQ(p.parts[0].kind, Kind::key);
  EXPECT_EQ(p.parts[0].key, "bodies");
  EXPECT_EQ(p.parts[1].kind, Kind::name);
  EXPECT_EQ(p.parts[1].key, "shuttle");
  EXPECT_EQ(p.parts[2].kind, Kind::key);
  EXPECT_EQ(p.parts[2].key, "position");
  EXPECT_EQ(p.parts[3].kind, Kind::index);
  EXPECT_EQ(p.parts[3].index, 0u);

  const KeyPath q = parse_key_path("lines[2].segments[0].length");
  ASSERT_EQ(q.parts.size(), 5u);
  EXPECT_EQ(q.parts[1].kind, Kind::index);
  EXPECT_EQ(q.parts[1].index, 2u);
  EXPECT_EQ(q.parts[4].key, "length");

  EXPECT_EQ(parse_key_path("environment.waves.heading").parts.size(), 3u);
  // Consecutive brackets: a list of lists.
  const KeyPath m = parse_key_path("bodies[fpso].inertia[1][2]");
  ASSERT_EQ(m.parts.size(), 5u);
  EXPECT_EQ(m.parts[4].index, 2u);
}

TEST(KeyPath, RejectsMalformedPaths) {
  for (const char* bad : {"", ".a", "a.", "a..b", "a[", "a[]", "a]b", "a[0]b", "[0].a", "a[b[c]]",
                          "a[99999999999999999999999]"}) {
    EXPECT_THROW(parse_key_path(bad), KeyPathError) << bad;
  }
}

TEST(KeyPath, ResolvesNamesToIndices) {
  const YAML::Node doc = YAML::Load(kDoc);
  auto r = resolve_key_path(doc, parse_key_path("connections[hawser].stiffness"));
  EXPECT_EQ(r.index_path, "connections[0].stiffness");
  EXPECT_TRUE(r.exists);
  r = resolve_key_path(doc, parse_key_path("lines[ml2].segments[0].length"));
  EXPECT_EQ(r.index_path, "lines[1].segments[0].length");
  r = resolve_key_path(doc, parse_key_path("environment.waves.seed"));
  EXPECT_EQ(r.index_path, "environment.waves.seed");
  EXPECT_FALSE(r.exists);
}

TEST(KeyPath, SetsByNameAndIndexIntoNestedLists) {
  const YAML::Node base = YAML::Load(kDoc);
  YAML::Node doc = YAML::Clone(base);
  set_value(doc, parse_key_path("bodies[shuttle].position[0]"), YAML::Node("-400"));
  set_value(doc, parse_key_path("lines[1].segments[0].length"), YAML::Node("310"));
  set_value(doc, parse_key_path("lines[ml1].segments[1].length"), YAML::Node("155"));
  set_value(doc, parse_key_path("connections[hawser].stiffness"), YAML::Node("934"));
  set_value(doc, parse_key_path("environment.waves.heading"), YAML::Node("150"));
  EXPECT_EQ(doc["bodies"][1]["position"][0].as<std::string>(), "-400");
  EXPECT_EQ(doc["bodies"][1]["position"][1].as<std::string>(), "0");
  EXPECT_EQ(doc["lines"][1]["segments"][0]["length"].as<std::string>(), "310");
  EXPECT_EQ(doc["lines"][0]["segments"][1]["length"].as<std::string>(), "155");
  EXPECT_EQ(doc["lines"][0]["segments"][0]["length"].as<std::string>(), "200");
  EXPECT_EQ(doc["connections"][0]["stiffness"].as<std::string>(), "934");
  EXPECT_EQ(doc["environment"]["waves"]["heading"].as<std::string>(), "150");
  // The base is untouched: the copy is deep.
  EXPECT_EQ(base["bodies"][1]["position"][0].as<std::string>(), "-390");
  EXPECT_EQ(base["connections"][0]["stiffness"].as<std::string>(), "1868.0");
}

TEST(KeyPath, SetsAListValueAndAddsAMissingLastKey) {
  YAML::Node doc = YAML::Load(kDoc);
  set_value(doc, parse_key_path("bodies[fpso].position"), YAML::Load("[1, 2, 3, 0, 0, 0]"));
  EXPECT_EQ(doc["bodies"][0]["position"][2].as<int>(), 3);
  set_value(doc, parse_key_path("environment.waves.seed"), YAML::Node("7"));
  EXPECT_EQ(doc["environment"]["waves"]["seed"].as<int>(), 7);
  EXPECT_EQ(doc["environment"]["waves"].size(), 5u);
}

TEST(KeyPath, ValueIsCopiedNotShared) {
  YAML::Node doc = YAML::Load(kDoc);
  YAML::Node value = YAML::Load("[1, 2]");
  set_value(doc, parse_key_path("bodies[fpso].position"), value);
  value[0] = 99;
  EXPECT_EQ(doc["bodies"][0]["position"][0].as<int>(), 1);
}

TEST(KeyPath, MissingPartsAreNamed) {
  EXPECT_EQ(error_of("bodies[shuttel].mass"),
            "bodies[shuttel]: no item named 'shuttel' (items: fpso, shuttle); did you mean "
            "'shuttle'?");
  EXPECT_EQ(error_of("environment.wave.heading"),
            "environment.wave: no key 'wave' (keys: water_depth, waves); did you mean 'waves'?");
  EXPECT_EQ(error_of("lines[5].segments[0].length"),
            "lines[5]: no item 5 (the list has 2 items, from 0)");
  EXPECT_EQ(error_of("lines[ml1].segments[2].length"),
            "lines[ml1].segments[2]: no item 2 (the list has 2 items, from 0)");
  EXPECT_EQ(error_of("bodies.mass"),
            "bodies.mass: 'bodies' is a list, not a mapping (select an item: [NAME] or [INDEX])");
  EXPECT_EQ(error_of("environment.water_depth[0]"),
            "environment.water_depth[0]: 'environment.water_depth' is '100', not a list");
  // Only the last key may be missing: its parent must exist.
  EXPECT_EQ(error_of("environment.wind.speed"),
            "environment.wind: no key 'wind' (keys: water_depth, waves)");
}

TEST(KeyPath, SetValueThrowsForAMissingPart) {
  YAML::Node doc = YAML::Load(kDoc);
  EXPECT_THROW(set_value(doc, parse_key_path("bodies[tug].mass"), YAML::Node("1")), KeyPathError);
  EXPECT_THROW(set_value(doc, parse_key_path("bodies[0].position[6]"), YAML::Node("1")),
               KeyPathError);
}

TEST(KeyPath, FindValue) {
  const YAML::Node doc = YAML::Load(kDoc);
  EXPECT_EQ(find_value(doc, parse_key_path("lines[ml2].segments[0].length")).as<int>(), 300);
  EXPECT_TRUE(find_value(doc, parse_key_path("environment.waves.seed")).IsNull());
}

}  // namespace
}  // namespace floatsweep::scheduler
