// io/yaml_access: located typed getters over yaml-cpp.

#include "io/yaml_access.hpp"

#include <gtest/gtest.h>

#include "tests/input_files.hpp"

namespace floatsweep::io {
namespace {

YamlNode doc(const std::string& text) {
  return YamlNode(parse_yaml(text, "f.yaml"), "f.yaml", "");
}

using floatsweep::testing::expect_input_error;

TEST(YamlAccess, NumbersAndTheirChecks) {
  const YamlNode d = doc("a: 1.5\nb: -2\nc: 3.0e6\nd: '7'\ne: .inf\nf: 0\n");
  EXPECT_DOUBLE_EQ(d.required_number("a"), 1.5);
  EXPECT_DOUBLE_EQ(d.required_number("b"), -2.0);
  EXPECT_DOUBLE_EQ(d.required_positive("c"), 3.0e6);
  EXPECT_DOUBLE_EQ(d.non_negative_or("f", 9.0), 0.0);
  EXPECT_DOUBLE_EQ(d.number_or("zz", 4.0), 4.0);
  EXPECT_FALSE(d.optional_positive("zz").has_value());
  auto e = expect_input_error([&] { d.required_positive("b", "kg"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 4);
  EXPECT_EQ(e.where().key_path, "b");
  EXPECT_EQ(e.expected(), "a positive number (kg)");
  EXPECT_EQ(e.found(), "'-2'");
  e = expect_input_error([&] { d.required_number("d"); });  // quoted: text, not a number
  EXPECT_EQ(e.found(), "\"7\" (quoted, so text)");
  EXPECT_THROW(d.required_number("e"), core::InputError);  // not finite
  EXPECT_THROW(d.required_non_negative("b"), core::InputError);
  EXPECT_THROW(d.required_positive("f"), core::InputError);
}

TEST(YamlAccess, MissingKeyIsLocatedAtTheMapping) {
  const YamlNode d = doc("top:\n  x: 1\n");
  const auto e = expect_input_error([&] { d.at("top").required_positive("mass", "kg"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_EQ(e.where().key_path, "top");
  EXPECT_EQ(e.expected(), "key 'mass' (kg)");
  EXPECT_EQ(e.found(), "nothing");
}

TEST(YamlAccess, EmptyValueIsLocatedAtItsKey) {
  const YamlNode d = doc("a:\nb: 2\n");
  const auto e = expect_input_error([&] { d.required_number("a"); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.found(), "nothing");
}

TEST(YamlAccess, IntegersBoolsStringsEnums) {
  const YamlNode d = doc("n: 25\nm: 2.5\nt: true\nf: false\ns: hello\nk: dynamc\n");
  EXPECT_EQ(d.required_integer("n", 1), 25);
  EXPECT_EQ(d.integer_or("zz", 3, 0), 3);
  EXPECT_EQ(expect_input_error([&] { d.required_integer("m", 0); }).expected(),
            "a whole number >= 0");
  EXPECT_EQ(doc("n: 3000000000").integer_or("n", 1, 0, 4000000000LL), 3000000000LL);
  EXPECT_EQ(expect_input_error([&] { doc("n: 3000000000").integer_or("n", 1, 0); }).expected(),
            "a whole number >= 0 and <= 2147483647");
  EXPECT_TRUE(d.bool_or("t", false));
  EXPECT_FALSE(d.bool_or("f", true));
  EXPECT_EQ(expect_input_error([&] { d.bool_or("s", true); }).expected(), "true or false");
  EXPECT_EQ(d.required_string("s"), "hello");
  const std::vector<std::string> kinds = {"static", "decay", "dynamic"};
  const auto e = expect_input_error([&] { d.required_enum("k", kinds); });
  EXPECT_EQ(e.expected(), "one of: static, decay, dynamic (did you mean 'dynamic'?)");
  EXPECT_EQ(e.found(), "'dynamc'");
  EXPECT_EQ(d.enum_or("zz", kinds, 1), 1u);
}

TEST(YamlAccess, VectorsAndMatrices) {
  const YamlNode d =
      doc("v3: [1, 2, 3]\nv6: [1, 2, 3, 4, 5, 6]\nshort: [1, 2]\n"
          "full:\n" +
          std::string("  - [1, 0, 0, 0, 0, 0]\n  - [0, 2, 0, 0, 0, 0]\n  - [0, 0, 3, 0, 0, 7]\n") +
          "  - [0, 0, 0, 4, 0, 0]\n  - [0, 0, 0, 0, 5, 0]\n  - [0, 0, 0, 0, 0, 6]\n"
          "m3: [[1, 0, 0], [0, 2, 0], [0, 0, 3]]\nneg: [1, 1, -1, 1, 1, 1]\n");
  EXPECT_EQ(d.required_vec3("v3"), core::Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(d.vec6_or("v6", Vec6::Zero())[5], 6.0);
  const auto e = expect_input_error([&] { d.required_vec3("short", "m"); });
  EXPECT_EQ(e.expected(), "a list of 3 numbers (m)");
  EXPECT_EQ(e.found(), "a list of 2");
  const Mat6 diag = d.at("v6").as_matrix6();
  EXPECT_DOUBLE_EQ(diag(3, 3), 4.0);
  EXPECT_DOUBLE_EQ(diag(0, 1), 0.0);
  const Mat6 full = d.at("full").as_matrix6();
  EXPECT_DOUBLE_EQ(full(2, 5), 7.0);
  EXPECT_EQ(d.at("m3").as_matrix3_or_6().rows(), 3);
  EXPECT_EQ(d.at("full").as_matrix3_or_6().rows(), 6);
  const auto n = expect_input_error([&] { d.matrix6_or("neg", Mat6::Zero(), true); });
  EXPECT_EQ(n.where().key_path, "neg[2]");
  EXPECT_EQ(n.where().column, 13);
  EXPECT_THROW(d.at("v3").as_matrix6(), core::InputError);
}

TEST(YamlAccess, CheckKeys) {
  const YamlNode d = doc("colour: red\nsize: 2\n");
  const auto e = expect_input_error([&] { d.check_keys({"color", "size"}); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 1);
  EXPECT_EQ(e.where().key_path, "colour");
  EXPECT_EQ(e.expected(), "one of: color, size (did you mean 'color'?)");
  EXPECT_EQ(e.found(), "'colour'");
  EXPECT_NO_THROW(d.check_keys({"colour", "size"}));
  const auto far = expect_input_error([&] { d.check_keys({"weight", "size"}); });
  EXPECT_EQ(far.expected(), "one of: weight, size");
}

TEST(YamlAccess, DuplicateKeys) {
  const YamlNode d = doc("a: 1\nb: 2\na: 3\n");
  const auto e = expect_input_error([&] { d.check_keys({"a", "b"}); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.found(), "'a' again (first at line 1)");
}

TEST(YamlAccess, ListItemsCarryTheirIndex) {
  const YamlNode d = doc("xs:\n  - {m: 1}\n  - {m: -1}\n");
  const auto items = d.at("xs").items();
  ASSERT_EQ(items.size(), 2u);
  const auto e = expect_input_error([&] { items[1].required_positive("m"); });
  EXPECT_EQ(e.where().key_path, "xs[1].m");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 9);
}

TEST(YamlAccess, ExactlyOneOf) {
  const YamlNode d = doc("{anchor: [0, 0, 0], body: x}");
  const auto e = expect_input_error([&] { d.exactly_one_of({"anchor", "body"}, "the end"); });
  EXPECT_EQ(e.where().key_path, "body");
  EXPECT_EQ(e.found(), "both 'anchor' and 'body'");
  EXPECT_EQ(doc("{body: x}").exactly_one_of({"anchor", "body"}, "the end"), "body");
  EXPECT_EQ(expect_input_error([&] {
              doc("{q: 1}").exactly_one_of({"anchor", "body"}, "e");
            }).found(),
            "nothing");
}

TEST(YamlAccess, SyntaxErrorIsLocated) {
  const auto e = expect_input_error([] { parse_yaml("a: 1\n b: 2\n", "f.yaml"); });
  EXPECT_EQ(e.where().file, "f.yaml");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_EQ(e.expected(), "valid YAML");
  EXPECT_EQ(e.found(), "illegal map value");
}

TEST(YamlAccess, ClosestName) {
  EXPECT_EQ(closest_name("shutle", {"fpso", "shuttle"}), "shuttle");
  EXPECT_EQ(closest_name("Mass", {"mass"}), "mass");
  EXPECT_EQ(closest_name("zzz", {"fpso", "shuttle"}), "");
  EXPECT_EQ(closest_name("x", {"y"}), "");  // nothing of the word is left
}

}  // namespace
}  // namespace floatsweep::io
