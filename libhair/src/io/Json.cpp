#include "io/Json.h"

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <system_error>
#include <utility>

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

Value Value::number(double value, std::string text)
{
  Value v;
  v.type_ = Type::Number;
  v.number_ = value;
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
using Nlohmann = nlohmann::json;

/// 1-based line and column of byte @p at of @p text; columns count characters, not bytes.
std::pair<int, int> lineAndColumn(std::string_view text, std::size_t at)
{
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i)
  {
    const auto c = static_cast<unsigned char>(text[i]);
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
  return { line, column };
}

/// "'x'" for a printable ASCII character, "byte 0xNN" otherwise, "end of input" past the end.
std::string describeByte(std::string_view text, std::size_t at)
{
  if (at >= text.size())
  {
    return "end of input";
  }
  const auto c = static_cast<unsigned char>(text[at]);
  if (c < 0x20 || c >= 0x7F)
  {
    static const char* hex = "0123456789ABCDEF";
    return std::string("byte 0x") + hex[c >> 4] + hex[c & 0xF];
  }
  return std::string("'") + static_cast<char>(c) + "'";
}

/**
 * The text for nlohmann's lexer, one byte at a time, remembering how far it has read: the SAX
 * callbacks learn where they are from it (the lexer's own position reaches only parse errors).
 */
class TrackingIterator
{
public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator(const char* at, const char** readUpTo)
    : at_(at)
    , readUpTo_(readUpTo)
  {
  }
  reference operator*() const { return *at_; }
  TrackingIterator& operator++()
  {
    ++at_;
    *readUpTo_ = at_;
    return *this;
  }
  TrackingIterator operator++(int)
  {
    TrackingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const TrackingIterator& other) const { return at_ == other.at_; }

private:
  const char* at_;
  const char** readUpTo_;
};

/**
 * nlohmann-json's SAX events → a Value tree, with what the SAX parser leaves to its user:
 * refusing duplicate keys and nesting deeper than kMaxDepth (the tree's destructor, comparison
 * and writer recurse), keeping each number's text, and placing every error at a line and column.
 */
class Builder
{
public:
  using number_integer_t = Nlohmann::number_integer_t;
  using number_unsigned_t = Nlohmann::number_unsigned_t;
  using number_float_t = Nlohmann::number_float_t;
  using string_t = Nlohmann::string_t;
  using binary_t = Nlohmann::binary_t;

  Builder(std::string_view text, const char* const& readUpTo)
    : text_(text)
    , readUpTo_(readUpTo)
  {
  }

  bool null() { return add(Value()); }
  bool boolean(bool b) { return add(Value(b)); }
  bool number_integer(number_integer_t n)
  {
    // Non-negative integers arrive as unsigned: a signed zero can only have been "-0".
    return add(n == 0 ? Value::number(-0.0, "-0") : Value(std::int64_t{ n }));
  }
  bool number_unsigned(number_unsigned_t n) { return add(Value(std::uint64_t{ n })); }
  bool number_float(number_float_t d, const string_t& text)
  {
    // The lexer writes the decimal point of the C locale in force (',' in some); the text is
    // JSON number grammar otherwise, so anything but digits, signs and exponents is that point.
    std::string json = text;
    for (char& c : json)
    {
      if ((c < '0' || c > '9') && c != '-' && c != '+' && c != 'e' && c != 'E')
      {
        c = '.';
      }
    }
    return add(Value::number(d, std::move(json)));
  }
  bool string(string_t& s) { return add(Value(std::move(s))); }
  bool binary(binary_t& /*unused*/) { return false; } // JSON text has no binary values
  bool start_object(std::size_t /*unknown*/) { return open(Value(Object{})); }
  bool key(string_t& k)
  {
    if (open_.back().find(k) != nullptr)
    {
      return fail(keyStart(), "duplicate key \"" + k + "\"");
    }
    keys_.back() = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t /*unknown*/) { return open(Value(Array{})); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string& token, const Nlohmann::exception& e)
  {
    // position counts the bytes read, the one that stopped the lexer included (end of input
    // counts one).
    const std::size_t stop = position > 0 ? position - 1 : 0;
    if (e.id == 406) // a number beyond a double: placed at its first character, as a number
    {
      return fail(position >= token.size() ? position - token.size() : 0,
        "number " + token + " is too large");
    }
    std::string problem = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error while
    // parsing value - invalid literal; last read: '...'": keep the problem. The lexer's
    // "last read" buffer can hold earlier tokens; the position says where instead.
    const std::size_t dash = problem.find(" - ");
    if (dash != std::string::npos)
    {
      problem.erase(0, dash + 3);
    }
    const std::size_t lastRead = problem.find("; last read:");
    if (lastRead != std::string::npos)
    {
      problem.erase(lastRead);
    }
    if (problem == "invalid literal")
    {
      problem += ", got " + describeByte(text_, stop);
    }
    return fail(stop, problem);
  }

  /// The document, or throws the error that stopped it (@p complete: the parser's verdict).
  Value take(bool complete)
  {
    if (error_)
    {
      throw *error_;
    }
    if (!complete)
    {
      throw ParseError(1, 1, "the JSON reader stopped without saying why");
    }
    return std::move(root_);
  }

private:
  std::size_t read() const { return static_cast<std::size_t>(readUpTo_ - text_.data()); }

  /// The opening quote of the key just read: the lexer stopped at its closing quote, and inside
  /// a valid string a quote is escaped exactly when an odd number of backslashes precede it.
  std::size_t keyStart() const
  {
    std::size_t i = read() - 1;
    while (i > 0)
    {
      --i;
      if (text_[i] != '"')
      {
        continue;
      }
      std::size_t backslashes = 0;
      while (backslashes < i && text_[i - 1 - backslashes] == '\\')
      {
        ++backslashes;
      }
      if (backslashes % 2 == 0)
      {
        return i;
      }
    }
    return i;
  }

  bool fail(std::size_t at, const std::string& problem)
  {
    const auto [line, column] = lineAndColumn(text_, at);
    error_.emplace(line, column, problem);
    return false;
  }

  bool add(Value value)
  {
    if (open_.empty())
    {
      root_ = std::move(value);
    }
    else if (open_.back().isArray())
    {
      open_.back().asArray().push_back(std::move(value));
    }
    else
    {
      open_.back().asObject().emplace_back(std::move(keys_.back()), std::move(value));
    }
    return true;
  }

  bool open(Value container)
  {
    // Depth 0 is the document itself; the bracket just read is the last byte read.
    if (open_.size() > static_cast<std::size_t>(kMaxDepth))
    {
      return fail(read() - 1, "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    open_.push_back(std::move(container));
    keys_.emplace_back();
    return true;
  }

  bool close()
  {
    Value done = std::move(open_.back());
    open_.pop_back();
    keys_.pop_back();
    return add(std::move(done));
  }

  std::string_view text_;
  const char* const& readUpTo_;
  std::vector<Value> open_;       ///< the arrays and objects being filled, outermost first
  std::vector<std::string> keys_; ///< per open container: the key of the member being read
  Value root_;
  std::optional<ParseError> error_;
};

void writeString(std::string& out, const std::string& s)
{
  try
  {
    // nlohmann's serializer escapes '"', '\\' and control characters, and refuses invalid
    // UTF-8 (which no JSON reader would accept back).
    out += Nlohmann(s).dump();
  }
  catch (const Nlohmann::type_error&)
  {
    throw Error("cannot write the text \"" + s + "\" as JSON: it is not valid UTF-8");
  }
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
  const char* readUpTo = text.data();
  Builder builder(text, readUpTo);
  const bool complete = Nlohmann::sax_parse(TrackingIterator(text.data(), &readUpTo),
    TrackingIterator(text.data() + text.size(), &readUpTo),
    &builder);
  return builder.take(complete);
}

std::string write(const Value& value)
{
  std::string out;
  writeValue(out, value, 0);
  out += '\n';
  return out;
}
} // namespace hair::json
