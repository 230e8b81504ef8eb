/**
 * @file MeshIO.cpp
 * @brief A small, strict OFF reader and OBJ/OFF writers of our own.
 *
 * Our own reader rather than CGAL's: it reports the line of the first problem, refuses absurd
 * counts before allocating, and keeps this file free of CGAL's compile time.
 */
#include "hair/io/MeshIO.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace hair
{
namespace
{
/// Counts above this are refused: no mesh we grow hair on comes near, a corrupt header does.
constexpr std::uint64_t maxOffCount = 100'000'000;

/// Hands out the non-blank, comment-stripped lines of a text, split into tokens.
class LineReader
{
public:
  LineReader(std::string name, std::string text)
    : name_(std::move(name))
    , text_(std::move(text))
  {
  }

  /// Next line with at least one token; false at the end of the text.
  bool next(std::vector<std::string_view>& tokens)
  {
    while (pos_ < text_.size())
    {
      ++line_;
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos)
      {
        end = text_.size();
      }
      std::string_view line(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      {
        line = line.substr(0, hash);
      }
      split(line, tokens);
      if (!tokens.empty())
      {
        return true;
      }
    }
    // Past the last line: a truncated file is reported at the line after its end.
    line_ = lines() + 1;
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    throw Error(name_ + ": line " + std::to_string(line_) + ": " + what);
  }

  std::size_t bytes() const { return text_.size(); }

private:
  static void split(std::string_view line, std::vector<std::string_view>& tokens)
  {
    tokens.clear();
    std::size_t i = 0;
    while (i < line.size())
    {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
      {
        ++i;
      }
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j])))
      {
        ++j;
      }
      if (j > i)
      {
        tokens.push_back(line.substr(i, j - i));
      }
      i = j;
    }
  }

  std::size_t lines() const
  {
    std::size_t n = 0;
    for (const char c : text_)
    {
      n += c == '\n' ? 1 : 0;
    }
    return (!text_.empty() && text_.back() != '\n') ? n + 1 : n;
  }

  std::string name_;
  std::string text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

double parseReal(const LineReader& reader, std::string_view token)
{
  // from_chars rejects a leading '+', which some exporters write.
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+')
  {
    digits.remove_prefix(1);
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size())
  {
    reader.fail("'" + std::string(token) + "' is not a number");
  }
  if (!std::isfinite(value))
  {
    reader.fail("non-finite value '" + std::string(token) + "'");
  }
  return value;
}

std::int64_t parseInteger(const LineReader& reader, std::string_view token, const char* what)
{
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size())
  {
    reader.fail(std::string(what) + " '" + std::string(token) + "' is not an integer");
  }
  return value;
}

std::uint64_t parseCount(const LineReader& reader, std::string_view token, const char* what)
{
  const std::int64_t value = parseInteger(reader, token, what);
  if (value < 0)
  {
    reader.fail(std::string(what) + " " + std::to_string(value) + " is negative");
  }
  if (static_cast<std::uint64_t>(value) > maxOffCount)
  {
    reader.fail(std::string(what) + " " + std::to_string(value) + " exceeds the limit of " +
      std::to_string(maxOffCount));
  }
  return static_cast<std::uint64_t>(value);
}

std::string readWholeFile(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    throw Error(file.string() + ": cannot open for reading");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
  {
    throw Error(file.string() + ": read error");
  }
  return std::move(buffer).str();
}

/// Shortest text that reads back to the same float.
void appendFloat(std::string& out, float value)
{
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, ec == std::errc() ? end : buffer);
}
} // namespace

PolygonSoup readOff(const std::filesystem::path& file)
{
  LineReader reader(file.string(), readWholeFile(file));
  std::vector<std::string_view> tokens;

  if (!reader.next(tokens))
  {
    reader.fail("empty file, expected an OFF header");
  }
  // Header [ST][C][N][4][n]OFF; we read 3-D ASCII only.
  std::string_view header = tokens[0];
  bool hasUVs = false;
  bool hasColours = false;
  bool hasNormals = false;
  if (header.size() < 3 || header.substr(header.size() - 3) != "OFF")
  {
    reader.fail("not an OFF header: '" + std::string(header) + "'");
  }
  std::string_view prefix = header.substr(0, header.size() - 3);
  if (prefix.starts_with("ST"))
  {
    hasUVs = true;
    prefix.remove_prefix(2);
  }
  if (prefix.starts_with("C"))
  {
    hasColours = true;
    prefix.remove_prefix(1);
  }
  if (prefix.starts_with("N"))
  {
    hasNormals = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty())
  {
    reader.fail(
      "unsupported OFF header '" + std::string(header) + "' (only 3-D [ST][C][N]OFF is read)");
  }
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (!counts.empty() && counts[0] == "BINARY")
  {
    reader.fail("binary OFF is not supported");
  }
  if (counts.empty())
  {
    if (!reader.next(tokens))
    {
      reader.fail("end of file, expected the vertex and face counts");
    }
    counts = tokens;
  }
  if (counts.size() < 2 || counts.size() > 3)
  {
    reader.fail(
      "expected 'vertices faces [edges]', found " + std::to_string(counts.size()) + " values");
  }
  const std::uint64_t nv = parseCount(reader, counts[0], "vertex count");
  const std::uint64_t nf = parseCount(reader, counts[1], "face count");
  // Every vertex line takes at least 6 bytes ("0 0 0\n"), every face 8 ("3 0 1 2\n"): a header
  // announcing more than the file can hold is corrupt, and is refused before any allocation.
  if (nv * 6 + nf * 8 > reader.bytes())
  {
    reader.fail("the header announces " + std::to_string(nv) + " vertices and " +
      std::to_string(nf) + " faces, more than " + std::to_string(reader.bytes()) +
      " bytes can hold");
  }

  PolygonSoup soup;
  soup.source = file.string();
  soup.positions.reserve(nv);
  if (hasNormals)
  {
    soup.normals.reserve(nv);
  }
  if (hasUVs)
  {
    soup.uvs.reserve(nv);
  }
  const std::size_t required = 3 + (hasNormals ? 3 : 0) + (hasUVs ? 2 : 0);
  // Colours are 1 (a colour map index), 3 or 4 values between the normal and the uv.
  const std::size_t maxTokens = required + (hasColours ? 4 : 0);
  for (std::uint64_t i = 0; i < nv; ++i)
  {
    if (!reader.next(tokens))
    {
      reader.fail("end of file at vertex " + std::to_string(i) + " of " + std::to_string(nv));
    }
    if (tokens.size() < required || tokens.size() > maxTokens)
    {
      reader.fail("vertex " + std::to_string(i) + " has " + std::to_string(tokens.size()) +
        " values, expected " + std::to_string(required) + (hasColours ? " plus a colour" : ""));
    }
    soup.positions.emplace_back(static_cast<float>(parseReal(reader, tokens[0])),
      static_cast<float>(parseReal(reader, tokens[1])),
      static_cast<float>(parseReal(reader, tokens[2])));
    if (hasNormals)
    {
      soup.normals.emplace_back(static_cast<float>(parseReal(reader, tokens[3])),
        static_cast<float>(parseReal(reader, tokens[4])),
        static_cast<float>(parseReal(reader, tokens[5])));
    }
    if (hasUVs)
    {
      const std::size_t s = tokens.size() - 2;
      soup.uvs.emplace_back(static_cast<float>(parseReal(reader, tokens[s])),
        static_cast<float>(parseReal(reader, tokens[s + 1])));
    }
  }

  soup.polygons.reserve(nf);
  for (std::uint64_t i = 0; i < nf; ++i)
  {
    if (!reader.next(tokens))
    {
      reader.fail("end of file at face " + std::to_string(i) + " of " + std::to_string(nf));
    }
    const std::int64_t n = parseInteger(reader, tokens[0], "face size");
    if (n < 3)
    {
      reader.fail(
        "face " + std::to_string(i) + " has " + std::to_string(n) + " vertices, at least 3 needed");
    }
    // After the indices a face may carry a colour of up to 4 values.
    const std::size_t listed = tokens.size() - 1;
    if (static_cast<std::uint64_t>(n) > listed || listed > static_cast<std::uint64_t>(n) + 4)
    {
      reader.fail("face " + std::to_string(i) + " announces " + std::to_string(n) +
        " vertices but the line holds " + std::to_string(listed) + " values");
    }
    std::vector<std::uint32_t> polygon(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < polygon.size(); ++k)
    {
      const std::int64_t index = parseInteger(reader, tokens[k + 1], "vertex index");
      if (index < 0 || index > std::numeric_limits<std::uint32_t>::max())
      {
        reader.fail("face " + std::to_string(i) + " has vertex index " + std::to_string(index));
      }
      polygon[k] = static_cast<std::uint32_t>(index);
    }
    soup.polygons.push_back(std::move(polygon));
  }
  if (reader.next(tokens))
  {
    reader.fail("data after the last of the " + std::to_string(nf) + " faces the header announces");
  }
  return soup;
}

void writeObj(const TriangleMesh& mesh, const std::filesystem::path& file)
{
  validateMesh(mesh, file.string());
  const bool uvs = mesh.hasUVs();
  const bool normals = mesh.hasNormals();
  std::string out;
  out.reserve(mesh.positions.size() * 80 + mesh.faces.size() * 40);
  out += "# Follicle\n";
  // One "tag x y [z]" line per vertex attribute.
  const auto line = [&out](const char* tag, std::initializer_list<float> values)
  {
    out += tag;
    for (const float v : values)
    {
      out += ' ';
      appendFloat(out, v);
    }
    out += '\n';
  };
  for (const glm::vec3& p : mesh.positions)
  {
    line("v", { p.x, p.y, p.z });
  }
  for (std::size_t i = 0; uvs && i < mesh.uvs.size(); ++i)
  {
    line("vt", { mesh.uvs[i].x, mesh.uvs[i].y });
  }
  for (std::size_t i = 0; normals && i < mesh.normals.size(); ++i)
  {
    line("vn", { mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z });
  }
  for (const auto& f : mesh.faces)
  {
    out += 'f';
    for (const std::uint32_t v : f)
    {
      // OBJ indices are 1-based; uvs and normals share the vertex's index.
      const std::string i = std::to_string(v + 1);
      out += ' ';
      out += i;
      if (uvs || normals)
      {
        out += '/';
        out += uvs ? i : std::string();
        if (normals)
        {
          out += '/';
          out += i;
        }
      }
    }
    out += '\n';
  }
  writeFileAtomically(file, out);
}

std::string offText(const TriangleMesh& mesh)
{
  const bool uvs = mesh.hasUVs();
  std::string out = std::string(uvs ? "STOFF\n" : "OFF\n") + std::to_string(mesh.positions.size()) +
    ' ' + std::to_string(mesh.faces.size()) + " 0\n";
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
  {
    const glm::vec3& p = mesh.positions[i];
    appendFloat(out, p.x);
    out += ' ';
    appendFloat(out, p.y);
    out += ' ';
    appendFloat(out, p.z);
    if (uvs)
    {
      out += ' ';
      appendFloat(out, mesh.uvs[i].x);
      out += ' ';
      appendFloat(out, mesh.uvs[i].y);
    }
    out += '\n';
  }
  for (const auto& f : mesh.faces)
  {
    out +=
      "3 " + std::to_string(f[0]) + ' ' + std::to_string(f[1]) + ' ' + std::to_string(f[2]) + '\n';
  }
  return out;
}

void writeOff(const TriangleMesh& mesh, const std::filesystem::path& file)
{
  validateMesh(mesh, file.string());
  writeFileAtomically(file, offText(mesh));
}
} // namespace hair
