#include "hair/io/StrandIO.h"

#include "hair/core/ColourSpace.h"
#include "hair/core/Error.h"
#include "hair/growth/SmoothStrands.h"
#include "hair/io/AtomicFile.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>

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
constexpr std::size_t kInfoSize = 88;
constexpr float kMaxStrandCoordinate = 1e15f;

/// Calls @p visit(nodes, colour, rootUv) for every strand in the groom's order; rootUv is NaN
/// where the tile has none.
template<class Visit>
void forEachStrand(const Groom& groom, Visit&& visit)
{
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  const glm::vec2 unknown(std::numeric_limits<float>::quiet_NaN());
  for (const StrandTile& tile : groom.tiles())
  {
    const bool uvs = tile.rootUvs.size() == tile.strandCount();
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      visit(tile.nodes.data() + s * n, tile.colours[s], uvs ? tile.rootUvs[s] : unknown);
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
  if (std::isnan(v))
  {
    return "nan";
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return { buffer, result.ptr };
}

std::string frameText(const StrandWriteOptions& options)
{
  return std::string("units ") + lengthUnitName(options.units) + ", up " +
    (options.up == UpAxis::Z ? "z" : "y");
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

bool finite(const glm::vec3& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// Point @p t ∈ [0, 1] of the way along a polyline by arc length; @p cumulative: arc length at
/// each point (shape: #points).
template<class T>
T alongPolyline(const T* values, const std::vector<double>& cumulative, double t)
{
  const std::size_t n = cumulative.size();
  const double target = t * cumulative.back();
  const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
  std::size_t i = static_cast<std::size_t>(it - cumulative.begin());
  if (i == 0)
  {
    return values[0];
  }
  if (i >= n)
  {
    return values[n - 1];
  }
  const double span = cumulative[i] - cumulative[i - 1];
  const float f = span > 0.0 ? static_cast<float>((target - cumulative[i - 1]) / span) : 0.0f;
  return values[i - 1] + (values[i] - values[i - 1]) * f;
}
} // namespace

float taperedNodeWidth(float root, float tip, std::size_t node, std::size_t nodes)
{
  const float t = nodes > 1 ? static_cast<float>(node) / static_cast<float>(nodes - 1) : 0.0f;
  return root + (tip - root) * t;
}

std::vector<float> strandNodeWidths(const Groom& groom, const StrandWriteOptions& options)
{
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  std::vector<float> widths;
  widths.reserve(groom.strandCount() * n);
  for (const StrandTile& tile : groom.tiles())
  {
    const bool own = tile.widths.size() == tile.strandCount();
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      const float root = own ? tile.widths[s].x : options.rootWidth;
      const float tip = own ? tile.widths[s].x * tile.widths[s].y : options.tipWidth;
      for (std::size_t i = 0; i < n; ++i)
      {
        widths.push_back(taperedNodeWidth(root, tip, i, n));
      }
    }
  }
  return widths;
}

const Groom& polylinesToWrite(const Groom& groom,
  const StrandWriteOptions& options,
  std::optional<Groom>& smoothed)
{
  if (options.curveSamples <= 1)
  {
    return groom;
  }
  smoothed = smoothGroom(groom, options.curveSamples);
  return *smoothed;
}

StrandWriteOptions strandWriteOptions(const ExportParameters& parameters, float modelDiagonal)
{
  StrandWriteOptions options;
  options.rootWidth = parameters.width > 0.0f
    ? parameters.width
    : kDefaultWidthFraction * std::max(modelDiagonal, 0.0f);
  if (!(options.rootWidth > 0.0f))
  {
    options.rootWidth = kDefaultWidthFraction; // an empty model: any positive width will do
  }
  options.tipWidth = options.rootWidth * parameters.tipShare;
  options.units = parameters.units;
  options.up = parameters.up;
  return options;
}

float pointsDiagonal(std::span<const glm::vec3> points)
{
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : points)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return lo.x <= hi.x ? glm::length(hi - lo) : 0.0f;
}

float groomDiagonal(const Groom& groom)
{
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  for (const StrandTile& tile : groom.tiles())
  {
    for (const glm::vec3& p : tile.nodes)
    {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  return lo.x <= hi.x ? glm::length(hi - lo) : 0.0f;
}

const char* lengthUnitName(LengthUnit units)
{
  switch (units)
  {
    case LengthUnit::Metre:
      return "m";
    case LengthUnit::Centimetre:
      return "cm";
    case LengthUnit::Millimetre:
      return "mm";
    case LengthUnit::Unit:
      break;
  }
  return "unit";
}

std::optional<LengthUnit> parseLengthUnit(const std::string& name)
{
  for (const LengthUnit u :
    { LengthUnit::Unit, LengthUnit::Metre, LengthUnit::Centimetre, LengthUnit::Millimetre })
  {
    if (name == lengthUnitName(u))
    {
      return u;
    }
  }
  return std::nullopt;
}

std::optional<double> metresPerUnit(LengthUnit units)
{
  switch (units)
  {
    case LengthUnit::Metre:
      return 1.0;
    case LengthUnit::Centimetre:
      return 0.01;
    case LengthUnit::Millimetre:
      return 0.001;
    case LengthUnit::Unit:
      break;
  }
  return std::nullopt;
}

glm::vec3 toExportFrame(const glm::vec3& p, UpAxis up)
{
  return up == UpAxis::Z ? glm::vec3(p.x, -p.z, p.y) : p;
}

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
  tile.texels.assign(colours.size(), Groom::kSingleStrandTexel); // no texel known
  tile.nodes = std::move(nodes);
  tile.colours = std::move(colours);
  return groom;
}

StrandData importPolylines(const std::string& file,
  const std::vector<std::size_t>& counts,
  const std::vector<glm::vec3>& points,
  std::vector<glm::vec3> colours,
  const std::vector<float>& widths)
{
  StrandData data;
  data.hasColours = !colours.empty();
  if (colours.empty())
  {
    colours.assign(counts.size(), glm::vec3(0.5f));
  }
  std::size_t n = 0;
  std::size_t total = 0;
  for (const std::size_t c : counts)
  {
    n = std::max(n, c);
    total += c;
  }
  if (total != points.size() || colours.size() != counts.size() ||
    (!widths.empty() && widths.size() != total))
  {
    throw Error(file + ": the strand arrays disagree in size");
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!finite(points[i]))
    {
      throw Error(file + ": point " + std::to_string(i) + " is not finite");
    }
    // Beyond this, lengths and curvatures overflow a float (found by fuzz_strands).
    if (glm::any(glm::greaterThan(glm::abs(points[i]), glm::vec3(kMaxStrandCoordinate))))
    {
      throw Error(file + ": point " + std::to_string(i) + " lies beyond ±1e15, where strand " +
        "lengths overflow: not a model's coordinates");
    }
  }
  if (n < 2)
  {
    throw Error(file + ": no strand has two points");
  }
  std::vector<glm::vec3> nodes;
  std::vector<glm::vec3> kept;
  nodes.reserve(counts.size() * n);
  kept.reserve(counts.size());
  if (!widths.empty())
  {
    data.widths.reserve(counts.size() * n);
  }
  std::vector<double> cumulative;
  std::size_t start = 0;
  for (std::size_t s = 0; s < counts.size(); start += counts[s], ++s)
  {
    const std::size_t c = counts[s];
    if (c < 2)
    {
      ++data.droppedStrands;
      continue;
    }
    kept.push_back(colours[s]);
    if (c == n)
    {
      nodes.insert(nodes.end(),
        points.begin() + static_cast<std::ptrdiff_t>(start),
        points.begin() + static_cast<std::ptrdiff_t>(start + c));
      if (!widths.empty())
      {
        data.widths.insert(data.widths.end(),
          widths.begin() + static_cast<std::ptrdiff_t>(start),
          widths.begin() + static_cast<std::ptrdiff_t>(start + c));
      }
      continue;
    }
    ++data.resampledStrands;
    cumulative.assign(c, 0.0);
    for (std::size_t i = 1; i < c; ++i)
    {
      cumulative[i] = cumulative[i - 1] + glm::length(points[start + i] - points[start + i - 1]);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const double t = static_cast<double>(i) / static_cast<double>(n - 1);
      nodes.push_back(alongPolyline(points.data() + start, cumulative, t));
      if (!widths.empty())
      {
        data.widths.push_back(alongPolyline(widths.data() + start, cumulative, t));
      }
    }
  }
  data.groom = makeImportedGroom(static_cast<int>(n), std::move(nodes), std::move(kept));
  return data;
}

void writeCyHair(const Groom& grown,
  const std::filesystem::path& file,
  const StrandWriteOptions& options)
{
  std::optional<Groom> smoothed;
  const Groom& groom = polylinesToWrite(grown, options, smoothed);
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
  glm::dvec3 colourSum(0.0);
  forEachStrand(groom, [&](const glm::vec3*, const glm::vec3& c, glm::vec2) { colourSum += c; });
  const glm::vec3 meanColour =
    strands > 0 ? glm::vec3(colourSum / static_cast<double>(strands)) : glm::vec3(0.5f);

  std::string out;
  out.reserve(kHeaderSize + strands * (2 + n * 28));
  out.append("HAIR", 4);
  append(out, static_cast<std::uint32_t>(strands));
  append(out, static_cast<std::uint32_t>(strands * n));
  append(out, kHasSegments | kHasPoints | kHasThickness | kHasColour);
  append(out, static_cast<std::uint32_t>(n > 0 ? n - 1 : 0));
  append(out, options.rootWidth); // default thickness
  append(out, 0.0f);              // default transparency: the reference's 0, opaque
  for (int c = 0; c < 3; ++c)
  {
    append(out, meanColour[c]);
  }
  std::array<char, kInfoSize> info{};
  const std::string text = "Follicle strands; " + frameText(options);
  std::memcpy(info.data(), text.data(), std::min(text.size(), info.size() - 1));
  out.append(info.data(), info.size());
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3&, glm::vec2)
    { append(out, static_cast<std::uint16_t>(n > 0 ? n - 1 : 0)); });
  forEachStrand(groom,
    [&](const glm::vec3* nodes, const glm::vec3&, glm::vec2)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        const glm::vec3 p = toExportFrame(nodes[i], options.up);
        append(out, p.x);
        append(out, p.y);
        append(out, p.z);
      }
    });
  for (const float width : strandNodeWidths(groom, options))
  {
    append(out, width);
  }
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3& colour, glm::vec2)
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

StrandData readCyHair(const std::filesystem::path& file)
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
  const auto defaultThickness = readAt<float>(data, 20);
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
  std::vector<std::size_t> counts(strands);
  std::uint64_t total = 0;
  for (std::uint32_t s = 0; s < strands; ++s)
  {
    const std::uint32_t segments = (flags & kHasSegments)
      ? readAt<std::uint16_t>(data, kHeaderSize + 2ull * s)
      : defaultSegments;
    counts[s] = static_cast<std::size_t>(segments) + 1;
    total += counts[s];
  }
  if (total != points)
  {
    throw Error(name + ": the strands' segment counts make " + std::to_string(total) +
      " points, the header says " + std::to_string(points));
  }
  std::vector<glm::vec3> nodes(points);
  std::size_t offset = kHeaderSize + segmentBytes;
  for (std::uint32_t i = 0; i < points; ++i, offset += 12)
  {
    nodes[i] = glm::vec3(readAt<float>(data, offset),
      readAt<float>(data, offset + 4),
      readAt<float>(data, offset + 8));
  }
  std::vector<float> widths(points, defaultThickness);
  if (flags & kHasThickness)
  {
    for (std::uint32_t i = 0; i < points; ++i, offset += 4)
    {
      widths[i] = readAt<float>(data, offset);
    }
  }
  offset += (flags & kHasTransparency) ? 4ull * points : 0;
  std::vector<glm::vec3> colours(strands, defaultColour);
  if (flags & kHasColour)
  {
    std::size_t at = offset;
    for (std::uint32_t s = 0; s < strands; at += 12ull * counts[s], ++s)
    {
      // The root's colour stands for the strand's.
      colours[s] = glm::vec3(
        readAt<float>(data, at), readAt<float>(data, at + 4), readAt<float>(data, at + 8));
    }
  }
  StrandData result = importPolylines(name, counts, nodes, std::move(colours), widths);
  result.hasColours = (flags & kHasColour) != 0;
  const std::string info(data.data() + 40, strnlen(data.data() + 40, kInfoSize));
  for (const LengthUnit u : { LengthUnit::Metre, LengthUnit::Centimetre, LengthUnit::Millimetre })
  {
    if (info.find(std::string("units ") + lengthUnitName(u) + ",") != std::string::npos)
    {
      result.units = u;
    }
  }
  if (info.find("up z") != std::string::npos)
  {
    result.up = UpAxis::Z;
  }
  else if (info.find("up y") != std::string::npos)
  {
    result.up = UpAxis::Y;
  }
  return result;
}

void writeObjPolylines(const Groom& grown,
  const std::filesystem::path& file,
  const StrandWriteOptions& options)
{
  std::optional<Groom> smoothed;
  const Groom& groom = polylinesToWrite(grown, options, smoothed);
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  std::string out;
  out.reserve(groom.strandCount() * n * 48);
  out += "# Follicle strands: " + std::to_string(groom.strandCount()) + " polylines of " +
    std::to_string(n) + " nodes; " + frameText(options) + "\n";
  forEachStrand(groom,
    [&](const glm::vec3* nodes, const glm::vec3&, glm::vec2)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        const glm::vec3 p = toExportFrame(nodes[i], options.up);
        out += "v " + number(p.x) + ' ' + number(p.y) + ' ' + number(p.z) + '\n';
      }
    });
  std::size_t base = 1;
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3&, glm::vec2)
    {
      if (options.objSegments)
      {
        for (std::size_t i = 0; i + 1 < n; ++i)
        {
          out += "l " + std::to_string(base + i) + ' ' + std::to_string(base + i + 1) + '\n';
        }
      }
      else
      {
        out += 'l';
        for (std::size_t i = 0; i < n; ++i)
        {
          out += ' ' + std::to_string(base + i);
        }
        out += '\n';
      }
      base += n;
    });
  writeFileAtomically(file, out);
}

StrandData readObjPolylines(const std::filesystem::path& file)
{
  const std::string text = readWholeFile(file);
  const std::string name = file.string();
  std::vector<glm::vec3> vertices;
  std::vector<std::vector<std::size_t>> strands;
  std::size_t lineNumber = 0;
  std::size_t at = 0;
  const auto fail = [&](const std::string& problem)
  { throw Error(name + ":" + std::to_string(lineNumber) + ": " + problem); };
  while (at < text.size())
  {
    ++lineNumber;
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos)
    {
      end = text.size();
    }
    std::string_view line(text.data() + at, end - at);
    at = end + 1;
    if (line.size() < 2 || (line[0] != 'v' && line[0] != 'l') || line[1] != ' ')
    {
      continue; // comments, vt, vn, groups, faces: not strands
    }
    const char kind = line[0];
    std::string copy(line.substr(2));
    const char* p = copy.c_str();
    if (kind == 'v')
    {
      glm::vec3 v;
      for (int c = 0; c < 3; ++c)
      {
        char* next = nullptr;
        v[c] = std::strtof(p, &next);
        if (next == p)
        {
          fail("a vertex needs three numbers");
        }
        p = next;
      }
      vertices.push_back(v);
      continue;
    }
    std::vector<std::size_t> indices;
    while (true)
    {
      while (*p == ' ' || *p == '\t' || *p == '\r')
      {
        ++p;
      }
      if (*p == '\0')
      {
        break;
      }
      char* next = nullptr;
      const long index = std::strtol(p, &next, 10);
      if (next == p)
      {
        fail("bad index in a line element");
      }
      p = next;
      while (*p != '\0' && *p != ' ' && *p != '\t' && *p != '\r')
      {
        ++p; // a "/vt" part
      }
      const long resolved = index < 0 ? static_cast<long>(vertices.size()) + index + 1 : index;
      if (resolved < 1 || resolved > static_cast<long>(vertices.size()))
      {
        fail("index " + std::to_string(index) + " names no vertex defined before it");
      }
      indices.push_back(static_cast<std::size_t>(resolved - 1));
    }
    if (indices.size() < 2)
    {
      continue;
    }
    if (!strands.empty() && strands.back().back() == indices.front())
    {
      strands.back().insert(strands.back().end(), indices.begin() + 1, indices.end());
    }
    else
    {
      strands.push_back(std::move(indices));
    }
  }
  if (strands.empty())
  {
    throw Error(name + ": no line elements ('l'): not a strand file");
  }
  std::vector<std::size_t> counts;
  std::vector<glm::vec3> points;
  for (const auto& strand : strands)
  {
    counts.push_back(strand.size());
    for (const std::size_t i : strand)
    {
      points.push_back(vertices[i]);
    }
  }
  return importPolylines(name, counts, points, {}, {});
}

namespace
{
std::string usdaTriple(const glm::vec3& v)
{
  return '(' + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ')';
}

/// The layer's metadata: default prim, units, up axis and @p extra lines.
std::string usdaHeader(const StrandWriteOptions& options, const std::string& extra)
{
  std::string out = "#usda 1.0\n(\n    defaultPrim = \"Hair\"\n";
  if (const std::optional<double> metres = metresPerUnit(options.units))
  {
    out += "    metersPerUnit = " + number(static_cast<float>(*metres)) + '\n';
  }
  out += extra;
  out += std::string("    upAxis = \"") + (options.up == UpAxis::Z ? "Z" : "Y") + "\"\n)\n\n";
  return out;
}

/// Half the widest of @p widths (strandNodeWidths): how far the curves reach past their nodes.
float usdaPad(const std::vector<float>& widths)
{
  return 0.5f * (widths.empty() ? 0.0f : *std::max_element(widths.begin(), widths.end()));
}

/// The box around @p groom's curves, their nodes grown by @p pad (UsdGeomCurves::ComputeExtent),
/// as a float3[2] value; empty for an empty groom.
std::string usdaExtent(const Groom& groom, const StrandWriteOptions& options, float pad)
{
  if (groom.strandCount() == 0)
  {
    return {};
  }
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  forEachStrand(groom,
    [&](const glm::vec3* nodes, const glm::vec3&, glm::vec2)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        const glm::vec3 p = toExportFrame(nodes[i], options.up);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    });
  return '[' + usdaTriple(lo - glm::vec3(pad)) + ", " + usdaTriple(hi + glm::vec3(pad)) + ']';
}

/// @p groom's nodes as a point3f[] value.
void appendUsdaPoints(const Groom& groom, const StrandWriteOptions& options, std::string& out)
{
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  out += '[';
  bool first = true;
  forEachStrand(groom,
    [&](const glm::vec3* nodes, const glm::vec3&, glm::vec2)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        out += (first ? "" : ", ") + usdaTriple(toExportFrame(nodes[i], options.up));
        first = false;
      }
    });
  out += ']';
}

/// The curve type: linear, or cubic Catmull-Rom curves through the nodes, pinned so that they
/// start and end at the strand's own ends (a renderer samples them; the points are the nodes).
std::string usdaCurveType(const StrandWriteOptions& options)
{
  return options.curveSamples > 1
    ? "    uniform token basis = \"catmullRom\"\n    uniform token type = \"cubic\"\n"
      "    uniform token wrap = \"pinned\"\n"
    : "    uniform token type = \"linear\"\n";
}

/// The curveVertexCounts attribute: every strand's node count.
std::string usdaCounts(const Groom& groom)
{
  const std::string n = std::to_string(groom.nodesPerStrand());
  std::string out = "    int[] curveVertexCounts = [";
  bool first = true;
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3&, glm::vec2)
    {
      out += (first ? "" : ", ") + n;
      first = false;
    });
  return out + "]\n";
}

/// What else does not move: @p widths (strandNodeWidths), colours and root coordinates.
std::string usdaPrimvars(const Groom& groom,
  const StrandWriteOptions& options,
  const std::vector<float>& widths)
{
  bool hasUvs = groom.strandCount() > 0;
  for (const StrandTile& tile : groom.tiles())
  {
    hasUvs = hasUvs && tile.rootUvs.size() == tile.strandCount();
  }
  std::string out = "    float[] widths = [";
  bool first = true;
  for (const float width : widths)
  {
    out += (first ? "" : ", ") + number(width);
    first = false;
  }
  out += std::string("] (\n        interpolation = \"") +
    (options.curveSamples > 1 ? "vertex" : "varying") +
    "\"\n    )\n    color3f[] primvars:displayColor = [";
  first = true;
  forEachStrand(groom,
    [&](const glm::vec3*, const glm::vec3& c, glm::vec2)
    {
      out += (first ? "" : ", ") + usdaTriple(linearFromSrgb(c));
      first = false;
    });
  out += "] (\n        interpolation = \"uniform\"\n    )\n";
  if (hasUvs)
  {
    out += "    texCoord2f[] primvars:st = [";
    first = true;
    forEachStrand(groom,
      [&](const glm::vec3*, const glm::vec3&, glm::vec2 uv)
      {
        out += (first ? "(" : ", (") + number(uv.x) + ", " + number(uv.y) + ')';
        first = false;
      });
    out += "] (\n        interpolation = \"uniform\"\n    )\n";
  }
  return out;
}
} // namespace

void writeUsda(const Groom& groom,
  const std::filesystem::path& file,
  const StrandWriteOptions& options)
{
  std::string out;
  out.reserve(groom.strandCount() * static_cast<std::size_t>(groom.nodesPerStrand()) * 56 + 1024);
  out += usdaHeader(options, "");
  out += "def BasisCurves \"Hair\"\n{\n";
  const std::vector<float> widths = strandNodeWidths(groom, options);
  out += usdaCurveType(options);
  if (const std::string extent = usdaExtent(groom, options, usdaPad(widths)); !extent.empty())
  {
    out += "    float3[] extent = " + extent + '\n';
  }
  out += usdaCounts(groom);
  out += "    point3f[] points = ";
  appendUsdaPoints(groom, options, out);
  out += '\n';
  out += usdaPrimvars(groom, options, widths);
  out += "}\n";
  writeFileAtomically(file, out);
}

UsdaAnimationWriter::UsdaAnimationWriter(std::filesystem::path file,
  int frames,
  double framesPerSecond,
  StrandWriteOptions options)
  : file_(std::move(file))
  , temporary_(temporarySiblingPath(file_))
  , frames_(frames)
  , options_(options)
{
  if (frames < 1 || !(framesPerSecond > 0.0))
  {
    throw Error(file_.string() + ": an animation needs at least one frame and a positive rate");
  }
  stream_.open(temporary_, std::ios::binary);
  if (!stream_)
  {
    throw Error(file_.string() + ": cannot write its temporary file " + temporary_.string());
  }
  stream_ << usdaHeader(options_,
    "    startTimeCode = 0\n    endTimeCode = " + std::to_string(frames - 1) +
      "\n    timeCodesPerSecond = " + number(static_cast<float>(framesPerSecond)) + '\n');
}

UsdaAnimationWriter::~UsdaAnimationWriter()
{
  if (stream_.is_open())
  {
    stream_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored); // unfinished: the target keeps what it held
  }
}

void UsdaAnimationWriter::addFrame(const Groom& groom)
{
  if (written_ >= frames_)
  {
    throw Error(
      file_.string() + ": more frames than the " + std::to_string(frames_) + " announced");
  }
  if (written_ == 0)
  {
    strands_ = groom.strandCount();
    nodes_ = groom.nodesPerStrand();
    // The widths are the strands', the same in every frame: computed once.
    const std::vector<float> widths = strandNodeWidths(groom, options_);
    pad_ = usdaPad(widths);
    stream_ << "def BasisCurves \"Hair\"\n{\n"
            << usdaCurveType(options_) << usdaCounts(groom) << usdaPrimvars(groom, options_, widths)
            << "    point3f[] points.timeSamples = {\n";
  }
  else if (groom.strandCount() != strands_ || groom.nodesPerStrand() != nodes_)
  {
    throw Error(file_.string() + ": frame " + std::to_string(written_) + " has " +
      std::to_string(groom.strandCount()) + " strands of " +
      std::to_string(groom.nodesPerStrand()) + " nodes, frame 0 " + std::to_string(strands_) +
      " of " + std::to_string(nodes_) + ": the frames of one file share their curves");
  }
  std::string line = "        " + std::to_string(written_) + ": ";
  appendUsdaPoints(groom, options_, line);
  line += ",\n";
  stream_ << line;
  extents_.push_back(usdaExtent(groom, options_, pad_));
  ++written_;
  if (!stream_)
  {
    throw Error(file_.string() + ": writing frame " + std::to_string(written_ - 1) + " failed");
  }
}

void UsdaAnimationWriter::finish()
{
  if (written_ != frames_)
  {
    throw Error(file_.string() + ": " + std::to_string(written_) + " of the " +
      std::to_string(frames_) + " frames announced were written");
  }
  stream_ << "    }\n";
  if (strands_ > 0)
  {
    stream_ << "    float3[] extent.timeSamples = {\n";
    for (std::size_t i = 0; i < extents_.size(); ++i)
    {
      stream_ << "        " << i << ": " << extents_[i] << ",\n";
    }
    stream_ << "    }\n";
  }
  stream_ << "}\n";
  stream_.close();
  if (!stream_)
  {
    throw Error(file_.string() + ": writing its temporary file " + temporary_.string() + " failed");
  }
  replaceWithTemporary(temporary_, file_);
}

namespace
{
/// The numbers of the array that follows @p key in @p text ("key = [ … ]"), parentheses and
/// commas skipped; nullopt when the key is absent.
std::optional<std::vector<float>> usdaArray(const std::string& text,
  const std::string& key,
  const std::string& file)
{
  const std::size_t at = text.find(key);
  if (at == std::string::npos)
  {
    return std::nullopt;
  }
  const std::size_t open = text.find('[', at + key.size());
  const std::size_t close = open == std::string::npos ? open : text.find(']', open);
  if (open == std::string::npos || close == std::string::npos)
  {
    throw Error(file + ": " + key + " has no [ … ] array");
  }
  std::vector<float> values;
  std::size_t i = open + 1;
  while (i < close)
  {
    const char c = text[i];
    if (c == ' ' || c == ',' || c == '(' || c == ')' || c == '\n' || c == '\t' || c == '\r')
    {
      ++i;
      continue;
    }
    char* end = nullptr;
    const float v = std::strtof(text.c_str() + i, &end);
    if (end == text.c_str() + i)
    {
      throw Error(file + ": bad number in " + key);
    }
    values.push_back(v);
    i = static_cast<std::size_t>(end - text.c_str());
  }
  return values;
}
} // namespace

StrandData readUsda(const std::filesystem::path& file)
{
  const std::string name = file.string();
  std::string text = readWholeFile(file);
  if (text.rfind("#usda", 0) != 0)
  {
    throw Error(name + ": not a USD ASCII layer (no '#usda' header)");
  }
  const std::size_t prim = text.find("def BasisCurves");
  if (prim == std::string::npos)
  {
    throw Error(name + ": no BasisCurves prim");
  }
  const std::string header = text.substr(0, prim);
  text = text.substr(prim);
  const auto counts = usdaArray(text, "curveVertexCounts", name);
  const auto points = usdaArray(text, "point3f[] points", name);
  if (!counts || !points)
  {
    throw Error(name + ": the BasisCurves prim has no curveVertexCounts or points");
  }
  std::vector<std::size_t> sizes;
  std::size_t total = 0;
  for (const float c : *counts)
  {
    if (!(c >= 0.0f) || c != std::floor(c))
    {
      throw Error(name + ": curveVertexCounts holds a value that is not a count");
    }
    sizes.push_back(static_cast<std::size_t>(c));
    total += sizes.back();
  }
  if (3 * total != points->size())
  {
    throw Error(name + ": curveVertexCounts add up to " + std::to_string(total) +
      " points, the points array has " + std::to_string(points->size() / 3));
  }
  std::vector<glm::vec3> nodes(total);
  for (std::size_t i = 0; i < total; ++i)
  {
    nodes[i] = { (*points)[3 * i], (*points)[3 * i + 1], (*points)[3 * i + 2] };
  }
  std::vector<float> widths;
  if (auto w = usdaArray(text, "float[] widths", name))
  {
    if (w->size() == total)
    {
      widths = std::move(*w);
    }
    else if (w->size() == 1)
    {
      widths.assign(total, w->front()); // constant
    }
    else
    {
      throw Error(name + ": widths has " + std::to_string(w->size()) + " values for " +
        std::to_string(total) + " points");
    }
  }
  std::vector<glm::vec3> colours;
  if (auto c = usdaArray(text, "primvars:displayColor", name))
  {
    if (c->size() != 3 * sizes.size())
    {
      throw Error(name + ": displayColor needs one colour per curve (uniform)");
    }
    for (std::size_t s = 0; s < sizes.size(); ++s)
    {
      colours.push_back(srgbFromLinear({ (*c)[3 * s], (*c)[3 * s + 1], (*c)[3 * s + 2] }));
    }
  }
  std::vector<glm::vec2> uvs;
  if (auto st = usdaArray(text, "primvars:st", name))
  {
    if (st->size() != 2 * sizes.size())
    {
      throw Error(name + ": primvars:st needs one coordinate pair per curve (uniform)");
    }
    for (std::size_t s = 0; s < sizes.size(); ++s)
    {
      uvs.emplace_back((*st)[2 * s], (*st)[2 * s + 1]);
    }
  }
  StrandData result = importPolylines(name, sizes, nodes, std::move(colours), widths);
  if (!uvs.empty() && result.droppedStrands == 0)
  {
    result.groom.tile(0).rootUvs = std::move(uvs);
    result.hasRootUvs = true;
  }
  if (header.find("upAxis = \"Z\"") != std::string::npos)
  {
    result.up = UpAxis::Z;
  }
  else if (header.find("upAxis = \"Y\"") != std::string::npos)
  {
    result.up = UpAxis::Y;
  }
  if (const std::size_t m = header.find("metersPerUnit = "); m != std::string::npos)
  {
    const double metres = std::strtod(header.c_str() + m + 16, nullptr);
    for (const LengthUnit u : { LengthUnit::Metre, LengthUnit::Centimetre, LengthUnit::Millimetre })
    {
      if (std::abs(metres - *metresPerUnit(u)) <= 1e-9 * metres)
      {
        result.units = u;
      }
    }
  }
  return result;
}

StrandData readHairSalonData(const std::filesystem::path& file)
{
  const std::string data = readWholeFile(file);
  const std::string name = file.string();
  if (data.size() < 4)
  {
    throw Error(name + ": too short for a USC-HairSalon strand file (no strand count)");
  }
  const auto strands = readAt<std::int32_t>(data, 0);
  if (strands < 0)
  {
    throw Error(name + ": negative strand count " + std::to_string(strands));
  }
  // Walk the counts first: every size is checked against the file before allocating.
  std::vector<std::size_t> counts;
  std::size_t offset = 4;
  std::size_t total = 0;
  for (std::int32_t s = 0; s < strands; ++s)
  {
    if (offset + 4 > data.size())
    {
      throw Error(
        name + ": the file ends at strand " + std::to_string(s) + " of " + std::to_string(strands));
    }
    const auto count = readAt<std::int32_t>(data, offset);
    if (count < 0 || static_cast<std::uint64_t>(count) * 12 > data.size() - offset - 4)
    {
      throw Error(name + ": strand " + std::to_string(s) + " claims " + std::to_string(count) +
        " points, more than the file holds");
    }
    counts.push_back(static_cast<std::size_t>(count));
    total += counts.back();
    offset += 4 + 12 * counts.back();
  }
  if (offset != data.size())
  {
    throw Error(name + ": " + std::to_string(data.size() - offset) +
      " bytes after the last strand: not a USC-HairSalon file");
  }
  std::vector<glm::vec3> points;
  points.reserve(total);
  offset = 4;
  for (const std::size_t c : counts)
  {
    offset += 4;
    for (std::size_t i = 0; i < c; ++i, offset += 12)
    {
      points.emplace_back(readAt<float>(data, offset),
        readAt<float>(data, offset + 4),
        readAt<float>(data, offset + 8));
    }
  }
  return importPolylines(name, counts, points, {}, {});
}
} // namespace hair
