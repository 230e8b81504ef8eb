#include "MeshFileChecks.h"

#include "hair/core/Error.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace follicle
{
namespace
{
bool isNumber(const std::string& token)
{
  if (token.empty())
  {
    return false;
  }
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

/// Size in bytes of a PLY scalar type, 0 if unknown.
int plyTypeSize(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
  {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
  {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
    type == "float32")
  {
    return 4;
  }
  if (type == "double" || type == "float64")
  {
    return 8;
  }
  return 0;
}
} // namespace

/**
 * Walks a whole PLY file (header and body) without keeping anything. vtkPLYReader 9.1 crashes
 * (segfault or double free) on a header without end_header, a file without a vertex element or a
 * truncated body, so every such file must be turned away before it gets there.
 */
void checkPly(const std::string& path)
{
  const auto fail = [&path](const std::string& why) { throw hair::Error(path + ": " + why); };
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    fail("cannot open");
  }
  struct Property
  {
    std::string name;
    int size = 0;      ///< bytes of a scalar, or of each list item
    int countSize = 0; ///< bytes of a list's count; 0 for a scalar
    bool countSigned = false;
  };
  struct Element
  {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
  std::string format;
  std::string line;
  int lineNumber = 0;
  bool ended = false;
  while (!ended && std::getline(in, line))
  {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    const std::string where = "line " + std::to_string(lineNumber) + ": ";
    if (lineNumber == 1)
    {
      if (keyword != "ply")
      {
        fail("not a PLY file (no 'ply' magic)");
      }
    }
    else if (keyword == "format")
    {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
      {
        fail(where + "unknown PLY format '" + format + "'");
      }
    }
    else if (keyword == "element")
    {
      Element element;
      std::string count;
      words >> element.name >> count;
      if (element.name.empty() || count.empty() ||
        count.find_first_not_of("0123456789") != std::string::npos)
      {
        fail(where + "bad element line");
      }
      element.count = std::strtoull(count.c_str(), nullptr, 10);
      elements.push_back(element);
    }
    else if (keyword == "property")
    {
      if (elements.empty())
      {
        fail(where + "property before any element");
      }
      Property property;
      std::string type;
      words >> type;
      if (type == "list")
      {
        std::string countType;
        std::string itemType;
        words >> countType >> itemType >> property.name;
        property.countSize = plyTypeSize(countType);
        property.countSigned = countType == "char" || countType == "int8" || countType == "short" ||
          countType == "int16" || countType == "int" || countType == "int32";
        property.size = plyTypeSize(itemType);
        if (property.countSize == 0 || property.size == 0 || countType.find("float") == 0 ||
          countType == "double")
        {
          fail(where + "bad list property");
        }
      }
      else
      {
        words >> property.name;
        property.size = plyTypeSize(type);
        if (property.size == 0)
        {
          fail(where + "unknown property type '" + type + "'");
        }
      }
      if (property.name.empty())
      {
        fail(where + "property without a name");
      }
      elements.back().properties.push_back(property);
    }
    else if (keyword == "end_header")
    {
      ended = true;
    }
    else if (!keyword.empty() && keyword != "comment" && keyword != "obj_info")
    {
      fail(where + "unknown header keyword '" + keyword + "'");
    }
  }
  if (!ended)
  {
    fail("PLY header has no end_header");
  }
  if (format.empty())
  {
    fail("PLY header has no format line");
  }
  const auto vertex = std::find_if(
    elements.begin(), elements.end(), [](const Element& e) { return e.name == "vertex"; });
  if (vertex == elements.end())
  {
    fail("PLY file has no vertex element");
  }
  for (const char* axis : { "x", "y", "z" })
  {
    if (std::none_of(vertex->properties.begin(),
          vertex->properties.end(),
          [axis](const Property& p) { return p.name == axis && p.countSize == 0; }))
    {
      fail(std::string("PLY vertices have no '") + axis + "' property");
    }
  }

  const auto truncated = [&fail](const Element& element)
  { fail("PLY file ends inside its " + element.name + " elements"); };
  if (format == "ascii")
  {
    std::string token;
    for (const Element& element : elements)
    {
      for (std::uint64_t i = 0; i < element.count; ++i)
      {
        for (const Property& property : element.properties)
        {
          std::uint64_t items = 1;
          if (property.countSize != 0)
          {
            if (!(in >> token))
            {
              truncated(element);
            }
            if (token.find_first_not_of("0123456789") != std::string::npos)
            {
              fail("bad list length '" + token + "' in the " + element.name + " elements");
            }
            items = std::strtoull(token.c_str(), nullptr, 10);
          }
          for (std::uint64_t k = 0; k < items; ++k)
          {
            if (!(in >> token))
            {
              truncated(element);
            }
            if (!isNumber(token))
            {
              fail("bad number '" + token + "' in the " + element.name + " elements");
            }
          }
        }
      }
    }
    return;
  }

  const bool bigEndian = format == "binary_big_endian";
  const auto readCount = [&](const Property& property, const Element& element) -> std::uint64_t
  {
    unsigned char bytes[8] = {};
    if (!in.read(reinterpret_cast<char*>(bytes), property.countSize))
    {
      truncated(element);
    }
    std::uint64_t value = 0;
    for (int b = 0; b < property.countSize; ++b)
    {
      const int shift = 8 * (bigEndian ? property.countSize - 1 - b : b);
      value |= static_cast<std::uint64_t>(bytes[b]) << shift;
    }
    const std::uint64_t signBit = std::uint64_t(1) << (8 * property.countSize - 1);
    if (property.countSigned && (value & signBit) != 0)
    {
      fail("negative list length in the " + element.name + " elements");
    }
    return value;
  };
  const auto fileSize = static_cast<std::uint64_t>(std::filesystem::file_size(path));
  for (const Element& element : elements)
  {
    const bool fixedSize = std::all_of(element.properties.begin(),
      element.properties.end(),
      [](const Property& p) { return p.countSize == 0; });
    if (fixedSize)
    {
      // Rows of scalars: skip them all at once, after checking they fit in the file.
      std::uint64_t rowSize = 0;
      for (const Property& property : element.properties)
      {
        rowSize += static_cast<std::uint64_t>(property.size);
      }
      const auto position = static_cast<std::uint64_t>(in.tellg());
      if (rowSize != 0 && element.count > (fileSize - position) / rowSize)
      {
        truncated(element);
      }
      in.seekg(static_cast<std::streamoff>(element.count * rowSize), std::ios::cur);
      continue;
    }
    for (std::uint64_t i = 0; i < element.count; ++i)
    {
      for (const Property& property : element.properties)
      {
        const std::uint64_t items = property.countSize != 0 ? readCount(property, element) : 1;
        const std::uint64_t bytes = items * static_cast<std::uint64_t>(property.size);
        const auto position = static_cast<std::uint64_t>(in.tellg());
        if (bytes > fileSize - position)
        {
          truncated(element);
        }
        in.seekg(static_cast<std::streamoff>(bytes), std::ios::cur);
      }
    }
  }
}

/**
 * Checks the numbers of an OBJ file's v, vt, vn and f lines. vtkOBJReader reads a malformed
 * number as 0 without a word, which would silently move a vertex.
 */
void checkObj(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw hair::Error(path + ": cannot open");
  }
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    const bool isVertex = keyword == "v" || keyword == "vn" || keyword == "vt";
    if (!isVertex && keyword != "f")
    {
      continue;
    }
    std::vector<std::string> tokens;
    for (std::string token; words >> token;)
    {
      tokens.push_back(token);
    }
    const std::size_t needed = keyword == "vt" ? 1 : 3;
    bool ok = tokens.size() >= needed;
    for (const std::string& token : tokens)
    {
      if (isVertex)
      {
        ok = ok && isNumber(token);
        continue;
      }
      // A face corner is v, v/vt, v//vn or v/vt/vn, each a non-zero integer (negative counts
      // back from the latest vertex).
      std::istringstream parts(token);
      std::string part;
      int index = 0;
      while (ok && std::getline(parts, part, '/'))
      {
        const bool optional = index > 0 && part.empty();
        char* end = nullptr;
        const long value = std::strtol(part.c_str(), &end, 10);
        ok = optional || (!part.empty() && end == part.c_str() + part.size() && value != 0);
        ++index;
      }
      ok = ok && index >= 1 && index <= 3;
    }
    if (!ok)
    {
      throw hair::Error(
        path + ": line " + std::to_string(lineNumber) + ": malformed '" + keyword + "' line");
    }
  }
}
} // namespace follicle
