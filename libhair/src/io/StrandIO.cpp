#include "hair/io/StrandIO.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace hair
{
namespace
{
static_assert(std::endian::native == std::endian::little,
  "cyHair I/O assumes a little-endian host");

constexpr std::uint32_t kHasSegments = 1u << 0;
constexpr std::uint32_t kHasPoints = 1u << 1;
constexpr std::uint32_t kHasThickness = 1u << 2;
constexpr std::uint32_t kHasTransparency = 1u << 3;
constexpr std::uint32_t kHasColour = 1u << 4;
constexpr std::size_t kHeaderSize = 128;

/// Calls @p visit(nodes, colour) for every strand in the groom's order.
template<class Visit>
void forEachStrand(const Groom& groom, Visit&& visit)
{
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (const StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      visit(tile.nodes.data() + s * n, tile.colours[s]);
    }
  }
}

template<class T>
void append(std::string& out, const T& value)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template<class T>
T readAt(const std::string& data, std::size_t offset)
{
  T value;
  std::memcpy(&value, data.data() + offset, sizeof(T));
  return value;
}

std::string number(float v)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return { buffer, result.ptr };
}

float widthAt(const StrandWriteOptions& options, std::size_t i, std::size_t n)
{
  const float t = n > 1 ? static_cast<float>(i) / static_cast<float>(n - 1) : 0.0f;
  return options.rootWidth + (options.tipWidth - options.rootWidth) * t;
}

std::string readWholeFile(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    throw Error(file.string() + ": cannot open the file");
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec)
  {
    throw Error(file.string() + ": cannot read the file size");
  }
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size))
  {
    throw Error(file.string() + ": cannot read the file");
  }
  return data;
}
} // namespace

Groom makeImportedGroom(int nodesPerStrand,
  std::vector<glm::vec3> nodes,
  std::vector<glm::vec3> colours)
{
  Groom groom(nodesPerStrand, 1, 1, 16);
  StrandTile& tile = groom.tile(0);
  const auto n = static_cast<std::size_t>(nodesPerStrand);
  tile.lengths.assign(colours.size(), 0.0f);
  for (std::size_t s = 0; s < colours.size(); ++s)
  {
    float length = 0.0f;
    for (std::size_t i = 1; i < n; ++i)
    {
      length += glm::length(nodes[s * n + i] - nodes[s * n + i - 1]);
    }
    tile.lengths[s] = length;
  }
  tile.texels.assign(colours.size(), 0u);
  tile.nodes = std::move(nodes);
  tile.colours = std::move(colours);
  return groom;
}

void writeCyHair(const Groom& groom,
  const std::filesystem::path& file,
  const StrandWriteOptions& options)
{
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  const std::size_t strands = groom.strandCount();
  if (n > 65536)
  {
    throw Error(file.string() +
      ": cyHair holds at most 65,535 segments per strand, the groom has " + std::to_string(n - 1));
  }
  if (strands * n > 0xffffffffull)
  {
    throw Error(file.string() + ": too many points for cyHair's 32-bit counts");
  }
  std::string out;
  out.reserve(kHeaderSize + strands * (2 + n * 28));
  out.append("HAIR", 4);
  append(out, static_cast<std::uint32_t>(strands));
  append(out, static_cast<std::uint32_t>(strands * n));
  append(out, kHasSegments | kHasPoints | kHasThickness | kHasColour);
  append(out, static_cast<std::uint32_t>(n > 0 ? n - 1 : 0));
  append(out, options.rootWidth);
  append(out, 1.0f); // default transparency: none is stored
  for (int c = 0; c < 3; ++c)
  {
    append(out, 0.5f);
  }
  std::array<char, 88> info{};
  const char text[] = "Follicle strands (Baker & King hair from texture maps)";
  std::memcpy(info.data(), text, std::min(sizeof(text), info.size() - 1));
  out.append(info.data(), info.size());
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3&)
    { append(out, static_cast<std::uint16_t>(n > 0 ? n - 1 : 0)); });
  forEachStrand(groom,
    [&](const glm::vec3* nodes, const glm::vec3&)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        append(out, nodes[i].x);
        append(out, nodes[i].y);
        append(out, nodes[i].z);
      }
    });
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3&)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        append(out, widthAt(options, i, n));
      }
    });
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3& colour)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        append(out, colour.x);
        append(out, colour.y);
        append(out, colour.z);
      }
    });
  writeFileAtomically(file, out);
}

Groom readCyHair(const std::filesystem::path& file)
{
  const std::string data = readWholeFile(file);
  const std::string name = file.string();
  if (data.size() < kHeaderSize || data.compare(0, 4, "HAIR") != 0)
  {
    throw Error(name + ": not a cyHair file (no 'HAIR' signature in a 128-byte header)");
  }
  const auto strands = readAt<std::uint32_t>(data, 4);
  const auto points = readAt<std::uint32_t>(data, 8);
  const auto flags = readAt<std::uint32_t>(data, 12);
  const auto defaultSegments = readAt<std::uint32_t>(data, 16);
  const glm::vec3 defaultColour(
    readAt<float>(data, 28), readAt<float>(data, 32), readAt<float>(data, 36));
  if (!(flags & kHasPoints))
  {
    throw Error(name + ": the file has no points array");
  }
  // Sizes of every array, checked against the file before anything is allocated.
  const std::uint64_t segmentBytes = (flags & kHasSegments) ? 2ull * strands : 0;
  std::uint64_t expected = kHeaderSize + segmentBytes + 12ull * points;
  expected += (flags & kHasThickness) ? 4ull * points : 0;
  expected += (flags & kHasTransparency) ? 4ull * points : 0;
  expected += (flags & kHasColour) ? 12ull * points : 0;
  if (expected != data.size())
  {
    throw Error(name + ": " + std::to_string(strands) + " strands and " + std::to_string(points) +
      " points need " + std::to_string(expected) + " bytes, the file has " +
      std::to_string(data.size()));
  }
  std::uint32_t segments = defaultSegments;
  if (strands > 0 && (flags & kHasSegments))
  {
    segments = readAt<std::uint16_t>(data, kHeaderSize);
    for (std::uint32_t s = 1; s < strands; ++s)
    {
      if (readAt<std::uint16_t>(data, kHeaderSize + 2ull * s) != segments)
      {
        throw Error(name + ": strand " + std::to_string(s) + " has " +
          std::to_string(readAt<std::uint16_t>(data, kHeaderSize + 2ull * s)) +
          " segments, strand 0 has " + std::to_string(segments) +
          "; only strands of one segment count can be read");
      }
    }
  }
  const std::uint64_t n = static_cast<std::uint64_t>(segments) + 1;
  if (strands > 0 && n * strands != points)
  {
    throw Error(name + ": " + std::to_string(strands) + " strands of " + std::to_string(segments) +
      " segments make " + std::to_string(n * strands) + " points, the header says " +
      std::to_string(points));
  }
  std::vector<glm::vec3> nodes(points);
  std::size_t offset = kHeaderSize + segmentBytes;
  for (std::uint32_t i = 0; i < points; ++i, offset += 12)
  {
    nodes[i] = glm::vec3(readAt<float>(data, offset),
      readAt<float>(data, offset + 4),
      readAt<float>(data, offset + 8));
    if (!std::isfinite(nodes[i].x) || !std::isfinite(nodes[i].y) || !std::isfinite(nodes[i].z))
    {
      throw Error(name + ": point " + std::to_string(i) + " is not finite");
    }
  }
  offset += (flags & kHasThickness) ? 4ull * points : 0;
  offset += (flags & kHasTransparency) ? 4ull * points : 0;
  std::vector<glm::vec3> colours(strands, defaultColour);
  if (flags & kHasColour)
  {
    for (std::uint32_t s = 0; s < strands; ++s)
    {
      const std::size_t at = offset + 12ull * s * n; // the root's colour
      colours[s] = glm::vec3(
        readAt<float>(data, at), readAt<float>(data, at + 4), readAt<float>(data, at + 8));
    }
  }
  return makeImportedGroom(static_cast<int>(n), std::move(nodes), std::move(colours));
}

void writeObjPolylines(const Groom& groom, const std::filesystem::path& file)
{
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  std::string out;
  out.reserve(groom.strandCount() * n * 40);
  out += "# Follicle strands: " + std::to_string(groom.strandCount()) + " polylines of " +
    std::to_string(n) + " nodes\n";
  forEachStrand(groom,
    [&](const glm::vec3* nodes, const glm::vec3&)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        out +=
          "v " + number(nodes[i].x) + ' ' + number(nodes[i].y) + ' ' + number(nodes[i].z) + '\n';
      }
    });
  std::size_t base = 1;
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3&)
    {
      out += 'l';
      for (std::size_t i = 0; i < n; ++i)
      {
        out += ' ' + std::to_string(base + i);
      }
      out += '\n';
      base += n;
    });
  writeFileAtomically(file, out);
}

void writeUsda(const Groom& groom,
  const std::filesystem::path& file,
  const StrandWriteOptions& options)
{
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  std::string out;
  out.reserve(groom.strandCount() * n * 48 + 1024);
  out +=
    "#usda 1.0\n(\n    defaultPrim = \"Hair\"\n    upAxis = \"Y\"\n    metersPerUnit = 1\n)\n\n";
  out += "def BasisCurves \"Hair\"\n{\n    uniform token type = \"linear\"\n";
  out += "    int[] curveVertexCounts = [";
  bool first = true;
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3&)
    {
      out += (first ? "" : ", ") + std::to_string(n);
      first = false;
    });
  out += "]\n    point3f[] points = [";
  first = true;
  forEachStrand(groom,
    [&](const glm::vec3* nodes, const glm::vec3&)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        out += (first ? "(" : ", (") + number(nodes[i].x) + ", " + number(nodes[i].y) + ", " +
          number(nodes[i].z) + ')';
        first = false;
      }
    });
  out += "]\n    float[] widths = [";
  first = true;
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3&)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        out += (first ? "" : ", ") + number(widthAt(options, i, n));
        first = false;
      }
    });
  out += "] (\n        interpolation = \"varying\"\n    )\n    color3f[] primvars:displayColor = [";
  first = true;
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3& c)
    {
      out += (first ? "(" : ", (") + number(c.x) + ", " + number(c.y) + ", " + number(c.z) + ')';
      first = false;
    });
  out += "] (\n        interpolation = \"uniform\"\n    )\n}\n";
  writeFileAtomically(file, out);
}
} // namespace hair
