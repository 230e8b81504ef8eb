#pragma once
/**
 * @file Json.h
 * @brief A small JSON value, its reader (nlohmann-json's SAX parser) and a pretty writer for
 * libhair's own files (internal).
 *
 * Style files are small, so a document is a plain tree. Numbers keep the text they were read
 * from or written as (nlohmann's SAX interface hands over each number's text), so a float
 * written with its shortest representation reads back bit-exact as a float (parsing "0.1" to
 * double and rounding to float could, in rare cases, round twice) and 64-bit integers (seeds)
 * survive without passing through a double. nlohmann-json stays inside Json.cpp.
 */
#include "hair/core/Error.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hair::json
{
enum class Type
{
  Null,
  Bool,
  Number,
  String,
  Array,
  Object
};

class Value;
using Array = std::vector<Value>;
/// Members in insertion order: files are written in the order a human reads them.
using Object = std::vector<std::pair<std::string, Value>>;

/// "null", "a boolean", "a number", "a string", "an array", "an object": for error messages.
const char* typeName(Type type);

/**
 * @class Value
 * @brief One JSON value: null, boolean, number (double), UTF-8 string, array or object.
 */
class Value
{
public:
  Value() = default;
  Value(std::nullptr_t) {}
  Value(bool b);
  Value(int n);
  Value(std::int64_t n);
  Value(std::uint64_t n);
  /// Written with the shortest text that reads back as the same double.
  Value(double d);
  /// Written with the shortest text that reads back as the same float ("0.1", not 0.1000000015).
  Value(float f);
  Value(const char* s);
  Value(std::string s);
  Value(Array a);
  Value(Object o);

  /// A number read as @p value from its JSON text @p text (which the reader has checked).
  static Value number(double value, std::string text);

  Type type() const { return type_; }
  bool isNull() const { return type_ == Type::Null; }
  bool isBool() const { return type_ == Type::Bool; }
  bool isNumber() const { return type_ == Type::Number; }
  bool isString() const { return type_ == Type::String; }
  bool isArray() const { return type_ == Type::Array; }
  bool isObject() const { return type_ == Type::Object; }

  // Accessors throw hair::Error "expected X, got Y" on the wrong type.
  bool asBool() const;
  double asNumber() const;
  /// The number's text as read or as it will be written.
  const std::string& numberText() const;
  const std::string& asString() const;
  const Array& asArray() const;
  Array& asArray();
  const Object& asObject() const;
  Object& asObject();

  /// The member @p key of an object; nullptr if absent or if this is not an object.
  const Value* find(std::string_view key) const;
  /// Sets member @p key (replacing it in place if present, else appending); makes null an object.
  Value& set(std::string key, Value value);
  /// Appends to an array; makes null an array.
  Value& push(Value value);

  bool operator==(const Value& other) const;

private:
  void expect(Type type) const;

  Type type_ = Type::Null;
  bool bool_ = false;
  double number_ = 0.0;
  std::string text_; ///< string contents, or a number's text
  Array array_;
  Object object_;
};

/**
 * @class ParseError
 * @brief Invalid JSON: what() is "line:column: problem" (both 1-based, column in characters).
 */
class ParseError : public Error
{
public:
  ParseError(int line, int column, const std::string& problem);
  int line() const { return line_; }
  int column() const { return column_; }

private:
  int line_;
  int column_;
};

/// Nesting deeper than this is refused, so hostile input cannot overflow the stack.
inline constexpr int kMaxDepth = 256;

/// Parses one JSON document (RFC 8259, strings valid UTF-8; a leading UTF-8 byte order mark is
/// skipped). Throws ParseError at the character where reading stopped (for a number too large
/// for a double, at its first character). Duplicate object keys are refused (which one wins
/// would be a guess), at the repeated key.
Value parse(std::string_view text);

/// Pretty-prints with 2-space indentation and a final newline; arrays holding no array or
/// object stay on one line ("[0, 1, 0]"). Non-ASCII text is written as UTF-8; a string that is
/// not valid UTF-8 cannot be JSON and throws hair::Error.
std::string write(const Value& value);
} // namespace hair::json
