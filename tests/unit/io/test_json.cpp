// libhair's internal JSON: parse/print round trips, escapes, numbers, errors with line:column.
#include "../../../libhair/src/io/Json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace
{
using hair::json::Value;

/// The ParseError message of @p text, or "" when it parses.
std::string parseErrorOf(const std::string& text)
{
  try
  {
    (void)hair::json::parse(text);
  }
  catch (const hair::json::ParseError& e)
  {
    return e.what();
  }
  return {};
}

TEST(JsonTest, ParsesEveryType)
{
  const Value v = hair::json::parse(
    R"({"n": null, "t": true, "f": false, "x": -12.5e1, "s": "hi", "a": [1, [2]], "o": {"k": 0}})");
  ASSERT_TRUE(v.isObject());
  EXPECT_TRUE(v.find("n")->isNull());
  EXPECT_TRUE(v.find("t")->asBool());
  EXPECT_FALSE(v.find("f")->asBool());
  EXPECT_EQ(v.find("x")->asNumber(), -125.0);
  EXPECT_EQ(v.find("s")->asString(), "hi");
  ASSERT_EQ(v.find("a")->asArray().size(), 2u);
  EXPECT_EQ(v.find("a")->asArray()[1].asArray()[0].asNumber(), 2.0);
  EXPECT_EQ(v.find("o")->find("k")->asNumber(), 0.0);
  EXPECT_EQ(v.find("missing"), nullptr);
}

TEST(JsonTest, ObjectsKeepInsertionOrder)
{
  const Value v = hair::json::parse(R"({"zeta": 1, "alpha": 2, "mid": 3})");
  const auto& o = v.asObject();
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].first, "zeta");
  EXPECT_EQ(o[1].first, "alpha");
  EXPECT_EQ(o[2].first, "mid");
  EXPECT_EQ(hair::json::write(v), "{\n  \"zeta\": 1,\n  \"alpha\": 2,\n  \"mid\": 3\n}\n");
}

TEST(JsonTest, PrettyPrintFormat)
{
  Value doc;
  doc.set("name", Value("x"));
  doc.set("v", Value(hair::json::Array{ Value(0), Value(1.5), Value(-2) }));
  Value inner;
  inner.set("e", Value(hair::json::Array{}));
  inner.set("o", Value(hair::json::Object{}));
  doc.set("list", Value(hair::json::Array{ inner, Value(true) }));
  EXPECT_EQ(hair::json::write(doc),
    "{\n"
    "  \"name\": \"x\",\n"
    "  \"v\": [0, 1.5, -2],\n"
    "  \"list\": [\n"
    "    {\n"
    "      \"e\": [],\n"
    "      \"o\": {}\n"
    "    },\n"
    "    true\n"
    "  ]\n"
    "}\n");
}

TEST(JsonTest, ParsePrintRoundTrip)
{
  const std::string text = R"({"a": [1, 2.25, {"b": [], "c": {}}, "s\n\"q\"", null, false],
    "deep": {"x": {"y": {"z": [true]}}}, "u": "\u00e9\ud83d\ude00", "e": 1e-7})";
  const Value first = hair::json::parse(text);
  const std::string printed = hair::json::write(first);
  const Value second = hair::json::parse(printed);
  EXPECT_EQ(first, second);
  EXPECT_EQ(hair::json::write(second), printed); // printing is a fixed point
}

TEST(JsonTest, SetReplacesInPlace)
{
  Value v;
  v.set("a", Value(1));
  v.set("b", Value(2));
  v.set("a", Value(3));
  ASSERT_EQ(v.asObject().size(), 2u);
  EXPECT_EQ(v.asObject()[0].first, "a");
  EXPECT_EQ(v.asObject()[0].second.asNumber(), 3.0);
}

TEST(JsonTest, StringEscapesDecode)
{
  const Value v =
    hair::json::parse(R"(["\"\\\/\b\f\n\r\t", "\u0041\u00e9\u20ac", "\ud83d\ude00", "é"])");
  const auto& a = v.asArray();
  EXPECT_EQ(a[0].asString(), "\"\\/\b\f\n\r\t");
  EXPECT_EQ(a[1].asString(), "A\xC3\xA9\xE2\x82\xAC"); // A, é, €
  EXPECT_EQ(a[2].asString(), "\xF0\x9F\x98\x80");      // U+1F600 from a surrogate pair
  EXPECT_EQ(a[3].asString(), "\xC3\xA9");              // raw UTF-8 passes through
}

TEST(JsonTest, WriterEscapesAndRoundTripsControlCharacters)
{
  std::string all;
  for (int c = 1; c < 0x80; ++c)
  {
    all += static_cast<char>(c);
  }
  all += "\xC3\xA9";
  const std::string printed = hair::json::write(Value(all));
  EXPECT_EQ(printed.find('\n'), printed.size() - 1); // only the final newline is raw
  EXPECT_NE(printed.find("\\u0001"), std::string::npos);
  EXPECT_NE(printed.find("\\\""), std::string::npos);
  EXPECT_EQ(hair::json::parse(printed).asString(), all);
}

TEST(JsonTest, NumbersRoundTripExactly)
{
  for (const double d :
    { 0.1, 1.0 / 3.0, -2.5e-300, 5e-324, 1.7976931348623157e308, 123456789.0, -0.0 })
  {
    const Value parsed = hair::json::parse(hair::json::write(Value(d)));
    EXPECT_EQ(std::signbit(parsed.asNumber()), std::signbit(d));
    EXPECT_EQ(parsed.asNumber(), d) << hair::json::write(Value(d));
  }
  // Floats print with their own shortest form, not the double's.
  EXPECT_EQ(Value(0.1f).numberText(), "0.1");
  EXPECT_EQ(Value(1.0f).numberText(), "1");
  EXPECT_EQ(Value(std::uint64_t{ 18446744073709551615ULL }).numberText(), "18446744073709551615");
  // Text is kept as read.
  EXPECT_EQ(hair::json::parse("[1.50]").asArray()[0].numberText(), "1.50");
  // Tiny numbers are zero; huge ones cannot be a double and are refused.
  EXPECT_EQ(hair::json::parse("1e-400").asNumber(), 0.0);
  EXPECT_EQ(parseErrorOf("1e400"), "1:1: number 1e400 is too large");
  EXPECT_THROW((void)Value(std::numeric_limits<double>::quiet_NaN()), hair::Error);
}

TEST(JsonTest, ErrorsGiveLineAndColumn)
{
  EXPECT_EQ(parseErrorOf("{\n  \"a\": 1,\n  \"b\": x\n}"), "3:8: unexpected 'x', expected a value");
  EXPECT_EQ(parseErrorOf("[1, 2"), "1:6: expected ',' or ']' in array, got end of input");
  EXPECT_EQ(parseErrorOf("{\"a\" 1}"), "1:6: expected ':' after object key, got '1'");
  EXPECT_EQ(parseErrorOf("[1,]"), "1:4: trailing comma before ']'");
  EXPECT_EQ(parseErrorOf("{\"a\": 1, \"a\": 2}"), "1:10: duplicate key \"a\"");
  EXPECT_EQ(parseErrorOf("  \"abc"), "1:3: unterminated string");
  EXPECT_EQ(parseErrorOf("[01]"), "1:3: leading zeros are not allowed in numbers");
  EXPECT_EQ(parseErrorOf("[\"\\x\"]"), "1:3: invalid escape \\x");
  EXPECT_EQ(parseErrorOf("[\"\\ud800\"]"), "1:3: unpaired high surrogate in \\u escape");
  EXPECT_EQ(parseErrorOf("[\"\\udc00\"]"), "1:3: unpaired low surrogate in \\u escape");
  EXPECT_EQ(parseErrorOf("1 2"), "1:3: unexpected '2' after the JSON value");
  EXPECT_EQ(parseErrorOf(""), "1:1: unexpected end of input, expected a value");
  EXPECT_EQ(parseErrorOf("[tru]"), "1:2: invalid literal, expected 'true'");
  EXPECT_EQ(parseErrorOf("[NaN]"), "1:2: unexpected 'N', expected a value");
  EXPECT_EQ(parseErrorOf("[\"a\nb\"]"),
    "1:4: control character in string (write it as an escape such as \\n)");
  // Columns count characters: "é" is two bytes but one column.
  EXPECT_EQ(parseErrorOf("[\"é\", ?]"), "1:7: unexpected '?', expected a value");
  EXPECT_EQ(parseErrorOf("[\"\xFF\"]"), "1:3: invalid UTF-8 in string");
  EXPECT_EQ(parseErrorOf("[\"\xC0\xAF\"]"), "1:3: invalid UTF-8 in string"); // overlong '/'
}

TEST(JsonTest, ParseErrorCarriesPosition)
{
  try
  {
    (void)hair::json::parse("\n\n   }");
    FAIL() << "expected a ParseError";
  }
  catch (const hair::json::ParseError& e)
  {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 4);
  }
}

TEST(JsonTest, RefusesDeepNesting)
{
  const std::string deep(100000, '[');
  EXPECT_NE(parseErrorOf(deep).find("nesting deeper than"), std::string::npos);
  const int ok = hair::json::kMaxDepth;
  const std::string fine =
    std::string(static_cast<std::size_t>(ok), '[') + std::string(static_cast<std::size_t>(ok), ']');
  EXPECT_EQ(parseErrorOf(fine), "");
}

TEST(JsonTest, SkipsByteOrderMark)
{
  EXPECT_EQ(hair::json::parse("\xEF\xBB\xBF{\"a\": 1}").find("a")->asNumber(), 1.0);
}

TEST(JsonTest, WrongTypeAccessThrows)
{
  const Value v = hair::json::parse("\"text\"");
  try
  {
    (void)v.asNumber();
    FAIL() << "expected hair::Error";
  }
  catch (const hair::Error& e)
  {
    EXPECT_STREQ(e.what(), "expected a number, got a string");
  }
}
} // namespace
