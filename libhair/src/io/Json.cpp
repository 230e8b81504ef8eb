#include "io/Json.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace hair::json
{
const char* typeName(Type type)
{
  switch (type)
  {
    case Type::Null:
      return "null";
    case Type::Bool:
      return "a boolean";
    case Type::Number:
      return "a number";
    case Type::String:
      return "a string";
    case Type::Array:
      return "an array";
    case Type::Object:
      return "an object";
  }
  return "an unknown value";
}

namespace
{
template<typename T>
std::string shortestText(T value)
{
  if (!std::isfinite(value))
  {
    throw Error("JSON cannot represent the number " + std::to_string(value));
  }
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc())
  {
    throw Error("cannot format a number");
  }
  return std::string(buffer.data(), end);
}
/// Whether valid JSON number text whose conversion is out of range is tiny (not huge):
/// its decimal magnitude (digits before the point, or minus leading fraction zeros, plus the
/// exponent) is not positive.
bool isUnderflow(std::string_view text)
{
  std::size_t i = text.front() == '-' ? 1 : 0;
  const std::size_t intStart = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9')
  {
    ++i;
  }
  long long magnitude = 0;
  if (text.substr(intStart, i - intStart) != "0")
  {
    magnitude = static_cast<long long>(i - intStart);
  }
  if (i < text.size() && text[i] == '.')
  {
    ++i;
    if (magnitude == 0)
    {
      while (i < text.size() && text[i] == '0')
      {
        --magnitude;
        ++i;
      }
    }
    while (i < text.size() && text[i] >= '0' && text[i] <= '9')
    {
      ++i;
    }
  }
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E'))
  {
    ++i;
    const bool negative = text[i] == '-';
    i += (text[i] == '-' || text[i] == '+') ? 1 : 0;
    long long exponent = 0;
    for (; i < text.size(); ++i)
    {
      exponent = std::min(exponent * 10 + (text[i] - '0'), 1000000000LL); // saturate
    }
    magnitude += negative ? -exponent : exponent;
  }
  return magnitude <= 0;
}
} // namespace

Value::Value(bool b)
  : type_(Type::Bool)
  , bool_(b)
{
}

Value::Value(int n)
  : Value(static_cast<std::int64_t>(n))
{
}

Value::Value(std::int64_t n)
  : type_(Type::Number)
  , number_(static_cast<double>(n))
  , text_(std::to_string(n))
{
}

Value::Value(std::uint64_t n)
  : type_(Type::Number)
  , number_(static_cast<double>(n))
  , text_(std::to_string(n))
{
}

Value::Value(double d)
  : type_(Type::Number)
  , number_(d)
  , text_(shortestText(d))
{
}

Value::Value(float f)
  : type_(Type::Number)
  , number_(static_cast<double>(f))
  , text_(shortestText(f))
{
}

Value::Value(const char* s)
  : type_(Type::String)
  , text_(s)
{
}

Value::Value(std::string s)
  : type_(Type::String)
  , text_(std::move(s))
{
}

Value::Value(Array a)
  : type_(Type::Array)
  , array_(std::move(a))
{
}

Value::Value(Object o)
  : type_(Type::Object)
  , object_(std::move(o))
{
}

Value Value::numberFromText(std::string text)
{
  Value v;
  v.type_ = Type::Number;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v.number_);
  if (ec == std::errc::result_out_of_range)
  {
    // Too small for a double is valid JSON and means (signed) zero; too large is refused,
    // because infinity is not a JSON value and would poison any arithmetic downstream.
    if (!isUnderflow(text))
    {
      throw Error("number " + text + " is too large");
    }
    v.number_ = text.front() == '-' ? -0.0 : 0.0;
    v.text_ = std::move(text);
    return v;
  }
  if (ec != std::errc() || end != text.data() + text.size())
  {
    throw Error("invalid number " + text);
  }
  v.text_ = std::move(text);
  return v;
}

void Value::expect(Type type) const
{
  if (type_ != type)
  {
    throw Error(std::string("expected ") + typeName(type) + ", got " + typeName(type_));
  }
}

bool Value::asBool() const
{
  expect(Type::Bool);
  return bool_;
}

double Value::asNumber() const
{
  expect(Type::Number);
  return number_;
}

const std::string& Value::numberText() const
{
  expect(Type::Number);
  return text_;
}

const std::string& Value::asString() const
{
  expect(Type::String);
  return text_;
}

const Array& Value::asArray() const
{
  expect(Type::Array);
  return array_;
}

Array& Value::asArray()
{
  expect(Type::Array);
  return array_;
}

const Object& Value::asObject() const
{
  expect(Type::Object);
  return object_;
}

Object& Value::asObject()
{
  expect(Type::Object);
  return object_;
}

const Value* Value::find(std::string_view key) const
{
  if (type_ != Type::Object)
  {
    return nullptr;
  }
  for (const auto& [name, value] : object_)
  {
    if (name == key)
    {
      return &value;
    }
  }
  return nullptr;
}

Value& Value::set(std::string key, Value value)
{
  if (type_ == Type::Null)
  {
    type_ = Type::Object;
  }
  expect(Type::Object);
  for (auto& [name, existing] : object_)
  {
    if (name == key)
    {
      existing = std::move(value);
      return existing;
    }
  }
  object_.emplace_back(std::move(key), std::move(value));
  return object_.back().second;
}

Value& Value::push(Value value)
{
  if (type_ == Type::Null)
  {
    type_ = Type::Array;
  }
  expect(Type::Array);
  array_.push_back(std::move(value));
  return array_.back();
}

bool Value::operator==(const Value& other) const
{
  if (type_ != other.type_)
  {
    return false;
  }
  switch (type_)
  {
    case Type::Null:
      return true;
    case Type::Bool:
      return bool_ == other.bool_;
    case Type::Number:
      // 1.0 and 1 are the same JSON number; their texts differ.
      return number_ == other.number_;
    case Type::String:
      return text_ == other.text_;
    case Type::Array:
      return array_ == other.array_;
    case Type::Object:
      return object_ == other.object_;
  }
  return false;
}

ParseError::ParseError(int line, int column, const std::string& problem)
  : Error(std::to_string(line) + ":" + std::to_string(column) + ": " + problem)
  , line_(line)
  , column_(column)
{
}

namespace
{
class Parser
{
public:
  explicit Parser(std::string_view text)
    : text_(text)
  {
    // A BOM is not JSON, but editors on some systems add one; it carries no information.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF")
    {
      pos_ = 3;
    }
  }

  Value document()
  {
    skipWhitespace();
    Value v = value(0);
    skipWhitespace();
    if (pos_ != text_.size())
    {
      fail("unexpected " + describeHere() + " after the JSON value");
    }
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& problem) const { failAt(pos_, problem); }

  [[noreturn]] void failAt(std::size_t at, const std::string& problem) const
  {
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < at && i < text_.size(); ++i)
    {
      const auto c = static_cast<unsigned char>(text_[i]);
      if (c == '\n')
      {
        ++line;
        column = 1;
      }
      else if ((c & 0xC0) != 0x80) // count characters, not UTF-8 continuation bytes
      {
        ++column;
      }
    }
    throw ParseError(line, column, problem);
  }

  std::string describeHere() const
  {
    if (pos_ >= text_.size())
    {
      return "end of input";
    }
    const auto c = static_cast<unsigned char>(text_[pos_]);
    if (c < 0x20 || c >= 0x7F)
    {
      static const char* hex = "0123456789ABCDEF";
      return std::string("byte 0x") + hex[c >> 4] + hex[c & 0xF];
    }
    return std::string("'") + static_cast<char>(c) + "'";
  }

  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[pos_]; }

  void skipWhitespace()
  {
    while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r'))
    {
      ++pos_;
    }
  }

  void expectChar(char c, const char* what)
  {
    if (peek() != c || atEnd())
    {
      fail(std::string("expected ") + what + ", got " + describeHere());
    }
    ++pos_;
  }

  Value value(int depth)
  {
    if (depth > kMaxDepth)
    {
      fail("nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    if (atEnd())
    {
      fail("unexpected end of input, expected a value");
    }
    switch (peek())
    {
      case '{':
        return object(depth);
      case '[':
        return array(depth);
      case '"':
        return { string() };
      case 't':
        literal("true");
        return { true };
      case 'f':
        literal("false");
        return { false };
      case 'n':
        literal("null");
        return {};
      default:
        if (peek() == '-' || (peek() >= '0' && peek() <= '9'))
        {
          return number();
        }
        fail("unexpected " + describeHere() + ", expected a value");
    }
  }

  void literal(std::string_view word)
  {
    if (text_.substr(pos_, word.size()) != word)
    {
      fail("invalid literal, expected '" + std::string(word) + "'");
    }
    pos_ += word.size();
  }

  Value number()
  {
    const std::size_t start = pos_;
    auto digits = [this]
    {
      const std::size_t from = pos_;
      while (!atEnd() && peek() >= '0' && peek() <= '9')
      {
        ++pos_;
      }
      return pos_ - from;
    };
    if (peek() == '-')
    {
      ++pos_;
    }
    if (peek() == '0')
    {
      ++pos_;
      if (peek() >= '0' && peek() <= '9')
      {
        fail("leading zeros are not allowed in numbers");
      }
    }
    else if (digits() == 0)
    {
      fail("expected a digit, got " + describeHere());
    }
    if (peek() == '.')
    {
      ++pos_;
      if (digits() == 0)
      {
        fail("expected a digit after the decimal point, got " + describeHere());
      }
    }
    if (peek() == 'e' || peek() == 'E')
    {
      ++pos_;
      if (peek() == '+' || peek() == '-')
      {
        ++pos_;
      }
      if (digits() == 0)
      {
        fail("expected a digit in the exponent, got " + describeHere());
      }
    }
    try
    {
      return Value::numberFromText(std::string(text_.substr(start, pos_ - start)));
    }
    catch (const Error& e)
    {
      failAt(start, e.what());
    }
  }

  unsigned hex4()
  {
    unsigned code = 0;
    for (int i = 0; i < 4; ++i)
    {
      const char c = peek();
      unsigned digit = 0;
      if (c >= '0' && c <= '9')
      {
        digit = static_cast<unsigned>(c - '0');
      }
      else if (c >= 'a' && c <= 'f')
      {
        digit = static_cast<unsigned>(c - 'a' + 10);
      }
      else if (c >= 'A' && c <= 'F')
      {
        digit = static_cast<unsigned>(c - 'A' + 10);
      }
      else
      {
        fail("expected 4 hex digits after \\u, got " + describeHere());
      }
      code = code * 16 + digit;
      ++pos_;
    }
    return code;
  }

  static void appendUtf8(std::string& out, unsigned code)
  {
    if (code < 0x80)
    {
      out += static_cast<char>(code);
    }
    else if (code < 0x800)
    {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
    else if (code < 0x10000)
    {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
    else
    {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  /// Copies one raw UTF-8 character, refusing malformed, overlong and surrogate encodings so
  /// that everything a Value holds is valid UTF-8.
  void copyUtf8(std::string& out)
  {
    const auto lead = static_cast<unsigned char>(text_[pos_]);
    int extra = 0;
    unsigned code = 0;
    if (lead >= 0xC2 && lead <= 0xDF)
    {
      extra = 1;
      code = lead & 0x1Fu;
    }
    else if (lead >= 0xE0 && lead <= 0xEF)
    {
      extra = 2;
      code = lead & 0x0Fu;
    }
    else if (lead >= 0xF0 && lead <= 0xF4)
    {
      extra = 3;
      code = lead & 0x07u;
    }
    else
    {
      fail("invalid UTF-8 in string");
    }
    if (pos_ + static_cast<std::size_t>(extra) >= text_.size())
    {
      fail("truncated UTF-8 in string");
    }
    for (int i = 1; i <= extra; ++i)
    {
      const auto c = static_cast<unsigned char>(text_[pos_ + static_cast<std::size_t>(i)]);
      if ((c & 0xC0) != 0x80)
      {
        fail("invalid UTF-8 in string");
      }
      code = (code << 6) | (c & 0x3Fu);
    }
    static constexpr std::array<unsigned, 4> minimum{ 0, 0x80, 0x800, 0x10000 };
    if (code < minimum[static_cast<std::size_t>(extra)] || code > 0x10FFFF ||
      (code >= 0xD800 && code <= 0xDFFF))
    {
      fail("invalid UTF-8 in string");
    }
    out.append(text_.substr(pos_, static_cast<std::size_t>(extra) + 1));
    pos_ += static_cast<std::size_t>(extra) + 1;
  }

  std::string string()
  {
    const std::size_t start = pos_;
    ++pos_; // opening quote
    std::string out;
    for (;;)
    {
      if (atEnd())
      {
        failAt(start, "unterminated string");
      }
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c == '"')
      {
        ++pos_;
        return out;
      }
      if (c < 0x20)
      {
        fail("control character in string (write it as an escape such as \\n)");
      }
      if (c >= 0x80)
      {
        copyUtf8(out);
        continue;
      }
      if (c != '\\')
      {
        out += static_cast<char>(c);
        ++pos_;
        continue;
      }
      const std::size_t escapeStart = pos_;
      ++pos_;
      if (atEnd())
      {
        failAt(start, "unterminated string");
      }
      const char e = text_[pos_++];
      switch (e)
      {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u':
        {
          unsigned code = hex4();
          if (code >= 0xDC00 && code <= 0xDFFF)
          {
            failAt(escapeStart, "unpaired low surrogate in \\u escape");
          }
          if (code >= 0xD800 && code <= 0xDBFF)
          {
            // UTF-16 surrogate pair: the low half must follow immediately.
            if (text_.substr(pos_, 2) != "\\u")
            {
              failAt(escapeStart, "unpaired high surrogate in \\u escape");
            }
            pos_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low > 0xDFFF)
            {
              failAt(escapeStart, "unpaired high surrogate in \\u escape");
            }
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, code);
          break;
        }
        default:
          failAt(escapeStart, std::string("invalid escape \\") + e);
      }
    }
  }

  Value array(int depth)
  {
    ++pos_; // '['
    Value result{ Array{} };
    skipWhitespace();
    if (peek() == ']' && !atEnd())
    {
      ++pos_;
      return result;
    }
    for (;;)
    {
      skipWhitespace();
      result.push(value(depth + 1));
      skipWhitespace();
      if (peek() == ',' && !atEnd())
      {
        ++pos_;
        skipWhitespace();
        if (peek() == ']' && !atEnd())
        {
          fail("trailing comma before ']'");
        }
        continue;
      }
      expectChar(']', "',' or ']' in array");
      return result;
    }
  }

  Value object(int depth)
  {
    ++pos_; // '{'
    Value result{ Object{} };
    skipWhitespace();
    if (peek() == '}' && !atEnd())
    {
      ++pos_;
      return result;
    }
    for (;;)
    {
      skipWhitespace();
      if (peek() != '"' || atEnd())
      {
        fail("expected a string key in object, got " + describeHere());
      }
      const std::size_t keyStart = pos_;
      std::string key = string();
      if (result.find(key) != nullptr)
      {
        failAt(keyStart, "duplicate key \"" + key + "\"");
      }
      skipWhitespace();
      expectChar(':', "':' after object key");
      skipWhitespace();
      Value member = value(depth + 1);
      result.asObject().emplace_back(std::move(key), std::move(member));
      skipWhitespace();
      if (peek() == ',' && !atEnd())
      {
        ++pos_;
        skipWhitespace();
        if (peek() == '}' && !atEnd())
        {
          fail("trailing comma before '}'");
        }
        continue;
      }
      expectChar('}', "',' or '}' in object");
      return result;
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

void writeString(std::string& out, const std::string& s)
{
  out += '"';
  for (const char ch : s)
  {
    const auto c = static_cast<unsigned char>(ch);
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      default:
        if (c < 0x20 || c == 0x7F)
        {
          static const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 0xF];
        }
        else
        {
          out += ch;
        }
    }
  }
  out += '"';
}

bool isContainer(const Value& v)
{
  return v.isArray() || v.isObject();
}

void writeValue(std::string& out, const Value& v, int indent)
{
  const auto newline = [&out](int level)
  {
    out += '\n';
    out.append(static_cast<std::size_t>(level) * 2, ' ');
  };
  switch (v.type())
  {
    case Type::Null:
      out += "null";
      return;
    case Type::Bool:
      out += v.asBool() ? "true" : "false";
      return;
    case Type::Number:
      out += v.numberText();
      return;
    case Type::String:
      writeString(out, v.asString());
      return;
    case Type::Array:
    {
      const Array& a = v.asArray();
      if (a.empty())
      {
        out += "[]";
        return;
      }
      bool flat = true;
      for (const Value& e : a)
      {
        flat = flat && !isContainer(e);
      }
      out += '[';
      for (std::size_t i = 0; i < a.size(); ++i)
      {
        if (flat)
        {
          out += i == 0 ? "" : ", ";
        }
        else
        {
          out += i == 0 ? "" : ",";
          newline(indent + 1);
        }
        writeValue(out, a[i], indent + 1);
      }
      if (!flat)
      {
        newline(indent);
      }
      out += ']';
      return;
    }
    case Type::Object:
    {
      const Object& o = v.asObject();
      if (o.empty())
      {
        out += "{}";
        return;
      }
      out += '{';
      for (std::size_t i = 0; i < o.size(); ++i)
      {
        out += i == 0 ? "" : ",";
        newline(indent + 1);
        writeString(out, o[i].first);
        out += ": ";
        writeValue(out, o[i].second, indent + 1);
      }
      newline(indent);
      out += '}';
      return;
    }
  }
}
} // namespace

Value parse(std::string_view text)
{
  return Parser(text).document();
}

std::string write(const Value& value)
{
  std::string out;
  writeValue(out, value, 0);
  out += '\n';
  return out;
}
} // namespace hair::json
