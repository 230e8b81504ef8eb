// libhair's internal JSON (nlohmann-json's SAX reader under a small value tree): parse/print
// round trips, escapes, numbers kept as their text, errors with line:column, duplicate keys and
// the nesting limit.
#include "../../../libhair/src/io/Json.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>
#include <utility>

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
  EXPECT_TRUE(std::signbit(hair::json::parse("-1e-400").asNumber()));
  EXPECT_EQ(parseErrorOf("1e400"), "1:1: number 1e400 is too large");
  EXPECT_EQ(parseErrorOf("[0,\n -1e400]"), "2:2: number -1e400 is too large");
  EXPECT_THROW((void)Value(std::numeric_limits<double>::quiet_NaN()), hair::Error);
}

TEST(JsonTest, NumberTextGivesFloatsWithoutDoubleRounding)
{
  // 1 + 2^-24 + 1.6e-20: the nearest double is 1 + 2^-24, halfway between the floats 1 and
  // 1 + 2^-23, so text -> double -> float rounds to 1; the text read as a float is 1 + 2^-23.
  const std::string text = "1.0000000596046447755";
  const Value v = hair::json::parse("[" + text + "]").asArray()[0];
  ASSERT_EQ(v.numberText(), text);
  float direct = 0.0f;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), direct);
  ASSERT_EQ(result.ec, std::errc());
  EXPECT_EQ(direct, std::nextafter(1.0f, 2.0f));
  EXPECT_EQ(static_cast<float>(v.asNumber()), 1.0f); // what a double alone would give
}

TEST(JsonTest, SignedZeroKeepsItsSign)
{
  // nlohmann reads "-0" as the integer 0; the sign must survive (a float -0.0f is written "-0").
  for (const char* text : { "-0", "-0.0", "-0e5" })
  {
    const Value v = hair::json::parse(text);
    EXPECT_TRUE(std::signbit(v.asNumber())) << text;
    EXPECT_EQ(v.numberText(), text);
  }
  EXPECT_FALSE(std::signbit(hair::json::parse("0").asNumber()));
  EXPECT_EQ(hair::json::write(hair::json::parse(hair::json::write(Value(-0.0f)))), "-0\n");
}

TEST(JsonTest, IntegersKeepAll64Bits)
{
  EXPECT_EQ(hair::json::parse("18446744073709551615").numberText(), "18446744073709551615");
  EXPECT_EQ(hair::json::parse("-9223372036854775808").numberText(), "-9223372036854775808");
  // Beyond 64 bits: a (rounded) double, the text as read.
  const Value big = hair::json::parse("18446744073709551616");
  EXPECT_EQ(big.numberText(), "18446744073709551616");
  EXPECT_EQ(big.asNumber(), 18446744073709551616.0);
}

TEST(JsonTest, ErrorsGiveLineAndColumn)
{
  // Where reading stopped (columns count characters), and what was wrong there.
  const auto expectError =
    [](const std::string& text, const std::string& position, const std::string& problem)
  {
    const std::string message = parseErrorOf(text);
    EXPECT_EQ(message.substr(0, position.size() + 2), position + ": ") << text;
    EXPECT_NE(message.find(problem), std::string::npos) << text << " gave " << message;
  };
  expectError("{\n  \"a\": 1,\n  \"b\": x\n}", "3:8", "invalid literal, got 'x'");
  expectError("[1, 2", "1:6", "unexpected end of input; expected ']'");
  expectError("{\"a\" 1}", "1:6", "expected ':'");
  expectError("[1,]", "1:4", "unexpected ']'");
  expectError("{\"a\": 1,}", "1:9", "unexpected '}'; expected string literal");
  expectError("  \"abc", "1:7", "missing closing quote");
  expectError("[01]", "1:3", "unexpected number literal; expected ']'");
  expectError("[\"\\x\"]", "1:4", "forbidden character after backslash");
  expectError("[\"\\ud800\"]", "1:9", "surrogate U+D800..U+DBFF must be followed by U+DC00");
  expectError("[\"\\udc00\"]", "1:8", "surrogate U+DC00..U+DFFF must follow U+D800");
  expectError("1 2", "1:3", "expected end of input");
  expectError("", "1:1", "unexpected end of input");
  expectError("[tru]", "1:5", "invalid literal, got ']'");
  expectError("[NaN]", "1:2", "invalid literal, got 'N'");
  expectError("[\"a\nb\"]", "1:4", "control character U+000A (LF) must be escaped");
  // Columns count characters: "é" is two bytes but one column.
  expectError("[\"é\", ?]", "1:7", "invalid literal, got '?'");
  expectError("[\"\xFF\"]", "1:3", "ill-formed UTF-8");
  expectError("[\"\xC0\xAF\"]", "1:3", "ill-formed UTF-8");     // overlong '/'
  expectError("[\"\xED\xA0\x80\"]", "1:4", "ill-formed UTF-8"); // a UTF-16 surrogate in UTF-8
  expectError("[\n\n  \xFF]", "3:3", "invalid literal, got byte 0xFF");
}

TEST(JsonTest, RefusesDuplicateKeysAtTheRepeatedKey)
{
  EXPECT_EQ(parseErrorOf("{\"a\": 1, \"a\": 2}"), "1:10: duplicate key \"a\"");
  // In a nested object, on a later line, the key holding an escaped quote and backslash.
  EXPECT_EQ(parseErrorOf("{\"o\": {\"q\\\"\\\\\": 1,\n   \"q\\\"\\\\\": 2}}"),
    "2:4: duplicate key \"q\"\\\"");
  // The same key in different objects is fine.
  EXPECT_EQ(parseErrorOf(R"([{"a": 1}, {"a": 2}, {"b": {"a": 3}, "a": 4}])"), "");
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

TEST(JsonTest, RefusesNestingBeyondTheLimit)
{
  // The document is depth 0: kMaxDepth + 1 nested containers are fine, one more is refused at
  // its opening bracket; arrays and objects count alike.
  const auto nested = [](int levels)
  {
    std::string open;
    std::string close;
    for (int i = 0; i < levels; ++i)
    {
      open += i % 2 == 0 ? "[" : "{\"k\": ";
      close += i % 2 == 0 ? ']' : '}';
    }
    return std::pair{ open, open + std::string(close.rbegin(), close.rend()) };
  };
  EXPECT_EQ(parseErrorOf(nested(hair::json::kMaxDepth + 1).second), "");
  const auto [open, deeper] = nested(hair::json::kMaxDepth + 2);
  EXPECT_EQ(parseErrorOf(deeper),
    "1:" + std::to_string(open.find_last_of("[{") + 1) + ": nesting deeper than " +
      std::to_string(hair::json::kMaxDepth) + " levels");
  EXPECT_NE(parseErrorOf(std::string(100000, '[')).find("nesting deeper than"), std::string::npos);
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
