// The JSON writer: escaping, numbers, structure.

#include "io/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace io = floatsweep::io;

namespace {

TEST(JsonQuote, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(io::json_quote(""), R"("")");
  EXPECT_EQ(io::json_quote(R"(say "hi")"), R"("say \"hi\"")");
  EXPECT_EQ(io::json_quote(R"(C:\dir\file)"), R"("C:\\dir\\file")");
  EXPECT_EQ(io::json_quote("a\nb\tc\rd\be\ff"), R"("a\nb\tc\rd\be\ff")");
  EXPECT_EQ(io::json_quote(std::string("\x01\x1f\0x", 4)), R"("\u0001\u001f\u0000x")");
  EXPECT_EQ(io::json_quote("/ and \x7f stay"), "\"/ and \x7f stay\"");
}

TEST(JsonQuote, PassesUnicodeThroughAndRepairsInvalidUtf8) {
  EXPECT_EQ(io::json_quote("Ø 30° 日本 \xF0\x9F\x8C\x8A"), "\"Ø 30° 日本 \xF0\x9F\x8C\x8A\"");
  // A stray continuation byte, a truncated sequence, an overlong form, a surrogate.
  EXPECT_EQ(io::json_quote("a\x80z"), "\"a\xEF\xBF\xBDz\"");
  EXPECT_EQ(io::json_quote("\xE6\x97"), "\"\xEF\xBF\xBD\xEF\xBF\xBD\"");
  EXPECT_EQ(io::json_quote("\xC0\xAF"), "\"\xEF\xBF\xBD\xEF\xBF\xBD\"");
  EXPECT_EQ(io::json_quote("\xED\xA0\x80"), "\"\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD\"");
}

TEST(JsonNumber, ShortestRoundTripAndNullForNonFinite) {
  EXPECT_EQ(io::json_number(0.1), "0.1");
  EXPECT_EQ(io::json_number(3.0), "3");
  EXPECT_EQ(io::json_number(-0.0), "-0");
  EXPECT_EQ(io::json_number(1e300), "1e+300");
  EXPECT_EQ(io::json_number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(io::json_number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(io::json_number(-std::numeric_limits<double>::infinity()), "null");
  for (double x : {1.0 / 3.0, 2.0 / 3.0 * 1e-17, 5e-324, 1.7976931348623157e308, -123456.789}) {
    EXPECT_EQ(std::strtod(io::json_number(x).c_str(), nullptr), x) << io::json_number(x);
  }
}

TEST(JsonWriter, NestedObjectsAndArrays) {
  io::JsonWriter json;
  json.begin_object();
  json.key("a").integer(-7);
  json.key("b").begin_array().number(1.5).boolean(true).null().string("x").end_array();
  json.key("c").begin_object().end_object();
  json.key("d").begin_array().end_array();
  json.key("e\"").begin_object().key("f").number(std::nan("")).end_object();
  json.end_object();
  EXPECT_EQ(json.str(),
            R"({"a": -7, "b": [1.5, true, null, "x"], "c": {}, "d": [], "e\"": {"f": null}})");
}

TEST(JsonWriter, BareScalarIsADocument) {
  io::JsonWriter json;
  json.string("only");
  EXPECT_EQ(json.str(), R"("only")");
}

TEST(JsonWriter, MisuseThrowsLogicError) {
  {
    io::JsonWriter json;
    json.begin_object();
    EXPECT_THROW(json.number(1), std::logic_error);  // value without a key
  }
  {
    io::JsonWriter json;
    json.begin_array();
    EXPECT_THROW(json.key("k"), std::logic_error);  // key in an array
    EXPECT_THROW(json.end_object(), std::logic_error);
    EXPECT_THROW(json.str(), std::logic_error);  // incomplete
  }
  {
    io::JsonWriter json;
    json.begin_object().key("k");
    EXPECT_THROW(json.end_object(), std::logic_error);  // key without a value
  }
  {
    io::JsonWriter json;
    json.null();
    EXPECT_THROW(json.null(), std::logic_error);  // two documents
  }
}

}  // namespace
