#include "hair/analysis/Statistics.h"

#include "hair/core/Parallel.h"
#include "hair/mapping/Mapping.h"
#include "hair/style/StyleMaps.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>

namespace hair
{
namespace
{
/// min, mean, max and a histogram of @p values over [min, max].
LengthSummary summarise(const std::vector<float>& values, int bins)
{
  LengthSummary s;
  s.histogram.assign(static_cast<std::size_t>(std::max(1, bins)), 0);
  if (values.empty())
  {
    return s;
  }
  float lo = std::numeric_limits<float>::max();
  float hi = -lo;
  double sum = 0.0;
  for (const float v : values)
  {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
  }
  s.min = lo;
  s.max = hi;
  s.mean = static_cast<float>(sum / static_cast<double>(values.size()));
  const float width = hi > lo ? (hi - lo) / static_cast<float>(s.histogram.size()) : 1.0f;
  const float inverse = 1.0f / width;
  const std::size_t last = s.histogram.size() - 1;
  for (const float v : values)
  {
    ++s.histogram[std::min(last, static_cast<std::size_t>(std::max(0.0f, (v - lo) * inverse)))];
  }
  return s;
}

/// Mean Menger curvature of a strand's consecutive node triples: 2 |a × b| / (|a| |b| |a + b|).
float strandCurvature(const glm::vec3* nodes, std::size_t n)
{
  if (n < 3)
  {
    return 0.0f;
  }
  float sum = 0.0f;
  std::size_t count = 0;
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const glm::vec3 a = nodes[i] - nodes[i - 1];
    const glm::vec3 b = nodes[i + 1] - nodes[i];
    const float denominator = std::sqrt(glm::dot(a, a) * glm::dot(b, b) * glm::dot(a + b, a + b));
    if (denominator > 0.0f)
    {
      sum += 2.0f * glm::length(glm::cross(a, b)) / denominator;
      ++count;
    }
  }
  return count ? sum / static_cast<float>(count) : 0.0f;
}

/**
 * Nearest face centroid to a point, through a uniform grid of cells about two faces wide:
 * gives the surface normal at a strand's root (roots lie on faces, so the 27 cells around the
 * root hold its face's centroid).
 */
class FaceLocator
{
public:
  explicit FaceLocator(const TriangleMesh& mesh)
  {
    const std::size_t n = mesh.faces.size();
    centroids_.assign(n, glm::vec3(0.0f));
    normals_.assign(n, glm::vec3(0.0f));
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    double edge = 0.0;
    for (std::size_t f = 0; f < n; ++f)
    {
      const auto& face = mesh.faces[f];
      const glm::vec3 a = mesh.positions[face[0]];
      const glm::vec3 b = mesh.positions[face[1]];
      const glm::vec3 c = mesh.positions[face[2]];
      centroids_[f] = (a + b + c) / 3.0f;
      const glm::vec3 normal = glm::cross(b - a, c - a);
      const float length = glm::length(normal);
      normals_[f] = length > 0.0f ? normal / length : glm::vec3(0.0f);
      lo = glm::min(lo, centroids_[f]);
      hi = glm::max(hi, centroids_[f]);
      edge += glm::length(b - a);
    }
    if (n == 0)
    {
      return;
    }
    cell_ = std::max(2.0f * static_cast<float>(edge / static_cast<double>(n)), 1e-6f);
    origin_ = lo - glm::vec3(cell_);
    const glm::vec3 extent = hi - origin_ + glm::vec3(cell_);
    for (int k = 0; k < 3; ++k)
    {
      dims_[k] = std::clamp(static_cast<int>(extent[k] / cell_) + 1, 1, 512);
    }
    // Cells are at least cell_ wide; a clamped axis gets wider cells.
    for (int k = 0; k < 3; ++k)
    {
      size_[k] = std::max(cell_, extent[k] / static_cast<float>(dims_[k]));
    }
    const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
    start_.assign(cells + 1, 0);
    std::vector<std::uint32_t> cellOf(n);
    for (std::size_t f = 0; f < n; ++f)
    {
      cellOf[f] = static_cast<std::uint32_t>(cellIndex(coordinates(centroids_[f])));
      ++start_[cellOf[f] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c)
    {
      start_[c + 1] += start_[c];
    }
    faces_.assign(n, 0u);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t f = 0; f < n; ++f)
    {
      faces_[fill[cellOf[f]]++] = static_cast<std::uint32_t>(f);
    }
    // Centroids in cell order, so a cell's scan reads memory in sequence.
    sorted_.assign(n, glm::vec3(0.0f));
    for (std::size_t i = 0; i < n; ++i)
    {
      sorted_[i] = centroids_[faces_[i]];
    }
  }

  /// The normal of the face whose centroid is nearest to @p p among the 27 cells around it;
  /// zero when none is there.
  glm::vec3 normalNear(const glm::vec3& p) const
  {
    if (faces_.empty())
    {
      return glm::vec3(0.0f);
    }
    const glm::ivec3 c = coordinates(p);
    float best = std::numeric_limits<float>::max();
    std::uint32_t bestFace = std::numeric_limits<std::uint32_t>::max();
    // The root's own cell first: when its nearest centroid is closer than every wall of the
    // cell, no neighbour can hold a nearer one (the common case; cells are two faces wide).
    const std::size_t own = cellIndex(c);
    for (std::uint32_t i = start_[own]; i < start_[own + 1]; ++i)
    {
      const glm::vec3 d = sorted_[i] - p;
      const float distance = glm::dot(d, d);
      if (distance < best)
      {
        best = distance;
        bestFace = i;
      }
    }
    float wall = std::numeric_limits<float>::max();
    for (int k = 0; k < 3; ++k)
    {
      const float lo = origin_[k] + static_cast<float>(c[k]) * size_[k];
      wall = std::min(wall, std::min(p[k] - lo, lo + size_[k] - p[k]));
    }
    if (bestFace != std::numeric_limits<std::uint32_t>::max() && wall > 0.0f && best < wall * wall)
    {
      return normals_[faces_[bestFace]];
    }
    for (int z = std::max(0, c.z - 1); z <= std::min(dims_[2] - 1, c.z + 1); ++z)
    {
      for (int y = std::max(0, c.y - 1); y <= std::min(dims_[1] - 1, c.y + 1); ++y)
      {
        for (int x = std::max(0, c.x - 1); x <= std::min(dims_[0] - 1, c.x + 1); ++x)
        {
          const std::size_t cell = cellIndex({ x, y, z });
          if (cell == own)
          {
            continue;
          }
          for (std::uint32_t i = start_[cell]; i < start_[cell + 1]; ++i)
          {
            const glm::vec3 d = sorted_[i] - p;
            const float distance = glm::dot(d, d);
            if (distance < best)
            {
              best = distance;
              bestFace = i;
            }
          }
        }
      }
    }
    return bestFace == std::numeric_limits<std::uint32_t>::max() ? glm::vec3(0.0f)
                                                                 : normals_[faces_[bestFace]];
  }

private:
  glm::ivec3 coordinates(const glm::vec3& p) const
  {
    glm::ivec3 c;
    for (int k = 0; k < 3; ++k)
    {
      c[k] =
        std::clamp(static_cast<int>(std::floor((p[k] - origin_[k]) / size_[k])), 0, dims_[k] - 1);
    }
    return c;
  }
  std::size_t cellIndex(const glm::ivec3& c) const
  {
    return (static_cast<std::size_t>(c.z) * dims_[1] + static_cast<std::size_t>(c.y)) * dims_[0] +
      static_cast<std::size_t>(c.x);
  }

  std::vector<glm::vec3> centroids_;
  std::vector<glm::vec3> sorted_; ///< centroids_ in cell order (faces_)
  std::vector<glm::vec3> normals_;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> faces_;
  glm::vec3 origin_{ 0.0f };
  glm::vec3 size_{ 1.0f };
  float cell_ = 1.0f;
  glm::ivec3 dims_{ 1 };
};

/// Lengths, curvatures and (with @p locator) root angles of every strand, in tile order.
void perStrandValues(const Groom& groom,
  const FaceLocator* locator,
  int threads,
  std::vector<float>& lengths,
  std::vector<float>& curvatures,
  std::vector<float>& angles)
{
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  std::vector<std::size_t> offset(groom.tileCount() + 1, 0);
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    offset[t + 1] = offset[t] + groom.tile(t).strandCount();
  }
  lengths.assign(offset.back(), 0.0f);
  curvatures.assign(offset.back(), 0.0f);
  angles.assign(locator ? offset.back() : 0, std::numeric_limits<float>::quiet_NaN());
  parallelFor(groom.tileCount(),
    threads,
    [&](std::size_t t)
    {
      const StrandTile& tile = groom.tile(t);
      for (std::size_t s = 0; s < tile.strandCount(); ++s)
      {
        const std::size_t i = offset[t] + s;
        const glm::vec3* nodes = tile.nodes.data() + s * n;
        lengths[i] = tile.lengths[s];
        curvatures[i] = strandCurvature(nodes, n);
        if (locator && n >= 2)
        {
          const glm::vec3 normal = locator->normalNear(nodes[0]);
          const glm::vec3 d = nodes[1] - nodes[0];
          const float length = glm::length(d);
          if (length > 0.0f && glm::dot(normal, normal) > 0.0f)
          {
            const float c = std::clamp(glm::dot(normal, d) / length, -1.0f, 1.0f);
            angles[i] = std::acos(c) * (180.0f / glm::pi<float>());
          }
        }
      }
    });
  if (locator)
  {
    angles.erase(
      std::remove_if(angles.begin(), angles.end(), [](float a) { return std::isnan(a); }),
      angles.end());
  }
}

DensityStatistics densityStatistics(const Groom& groom,
  const HairGrower& grower,
  const StatisticsOptions& options)
{
  DensityStatistics d;
  const Style& style = grower.style();
  const GrowthParameters& g = style.growth;
  d.perAreaMode = g.densityMode == DensityMode::PerArea;
  const TriangleMesh& mesh = grower.displayMesh();
  const int width = style.placement.width();
  const int height = style.placement.height();
  if (mesh.faces.empty() || width <= 0 || height <= 0)
  {
    return d;
  }
  const std::vector<FaceTexCoords> tex = computeFaceTexCoords(mesh, grower.mapping());
  // Per face: area, the texel at its texture-space centroid, and the density requested there.
  const std::size_t nf = mesh.faces.size();
  std::vector<double> area(nf);
  std::vector<double> requested(nf);
  std::vector<glm::ivec2> texel(nf);
  double requestedTotal = 0.0;
  for (std::size_t f = 0; f < nf; ++f)
  {
    const auto& face = mesh.faces[f];
    const glm::vec3 p0 = mesh.positions[face[0]];
    area[f] =
      0.5 * glm::length(glm::cross(mesh.positions[face[1]] - p0, mesh.positions[face[2]] - p0));
    // Clamped so the texel index stays an int (u wraps; anything beyond ±2 is wrapped anyway).
    const glm::vec2 c = glm::clamp(
      (tex[f].uv[0] + tex[f].uv[1] + tex[f].uv[2]) / 3.0f, glm::vec2(-2.0f), glm::vec2(3.0f));
    int x = floorToInt(c.x * static_cast<float>(width));
    x = ((x % width) + width) % width;
    const int y = std::clamp(floorToInt(c.y * static_cast<float>(height)), 0, height - 1);
    texel[f] = { x, y };
    const float length = style.placement.length(x, y) * g.maxLength +
      style.placement.growthRate(x, y) * g.maxGrowthRate * g.time;
    requested[f] =
      length > 0.0f ? static_cast<double>(style.placement.density(x, y)) * area[f] : 0.0;
    requestedTotal += requested[f];
  }
  const double expected = grower.expectedStrandCount();
  if (requestedTotal <= 0.0 || expected <= 0.0)
  {
    return d;
  }
  const double scale = expected / requestedTotal; // requested strands per unit of density × area

  int block = options.densityBlock;
  if (block <= 0)
  {
    // The smallest power of two whose blocks hold ~400 expected strands each.
    block = 1;
    while (block < std::max(width, height))
    {
      std::vector<char> used(static_cast<std::size_t>((width + block - 1) / block) *
          static_cast<std::size_t>((height + block - 1) / block),
        0);
      const int columns = (width + block - 1) / block;
      for (std::size_t f = 0; f < nf; ++f)
      {
        if (requested[f] > 0.0)
        {
          used[static_cast<std::size_t>(texel[f].y / block) * columns +
            static_cast<std::size_t>(texel[f].x / block)] = 1;
        }
      }
      const auto count = std::count(used.begin(), used.end(), 1);
      if (count > 0 && expected / static_cast<double>(count) >= 400.0)
      {
        break;
      }
      block *= 2;
    }
  }
  const int columns = (width + block - 1) / block;
  const int rows = (height + block - 1) / block;
  const auto blockOf = [&](int x, int y)
  { return static_cast<std::size_t>(y / block) * columns + static_cast<std::size_t>(x / block); };
  const std::size_t blocks = static_cast<std::size_t>(columns) * rows;
  std::vector<double> blockArea(blocks, 0.0);
  std::vector<double> blockRequested(blocks, 0.0);
  std::vector<double> blockAchieved(blocks, 0.0);
  for (std::size_t f = 0; f < nf; ++f)
  {
    const std::size_t b = blockOf(texel[f].x, texel[f].y);
    blockArea[b] += area[f];
    blockRequested[b] += requested[f] * scale;
  }
  for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
  {
    for (const std::uint32_t index : groom.tile(t).texels)
    {
      const int x = static_cast<int>(index % static_cast<std::uint32_t>(width));
      const int y = static_cast<int>(index / static_cast<std::uint32_t>(width));
      if (y < height)
      {
        blockAchieved[blockOf(x, y)] += 1.0;
      }
    }
  }
  double areaSum = 0.0;
  double requestedSum = 0.0;
  double achievedSum = 0.0;
  double squared = 0.0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    if (blockRequested[b] <= 0.0 || blockArea[b] <= 0.0)
    {
      continue;
    }
    ++d.blocks;
    const double req = blockRequested[b] / blockArea[b];
    const double ach = blockAchieved[b] / blockArea[b];
    areaSum += blockArea[b];
    requestedSum += blockRequested[b];
    achievedSum += blockAchieved[b];
    squared += blockArea[b] * (ach - req) * (ach - req);
  }
  d.blockTexels = block;
  if (areaSum > 0.0)
  {
    d.requestedPerArea = requestedSum / areaSum;
    d.achievedPerArea = achievedSum / areaSum;
    d.rmseRelative = std::sqrt(squared / areaSum) / d.requestedPerArea;
  }
  if (options.faceDensity)
  {
    d.faceRatio.assign(nf, 0.0f);
    for (std::size_t f = 0; f < nf; ++f)
    {
      const std::size_t b = blockOf(texel[f].x, texel[f].y);
      d.faceRatio[f] = blockRequested[b] > 0.0
        ? static_cast<float>(blockAchieved[b] / blockRequested[b])
        : std::numeric_limits<float>::quiet_NaN();
    }
  }
  return d;
}

std::string number(double v)
{
  if (!std::isfinite(v))
  {
    return "null";
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return { buffer, result.ptr };
}

std::string summaryJson(const LengthSummary& s)
{
  std::string out = "{ \"min\": " + number(s.min) + ", \"mean\": " + number(s.mean) +
    ", \"max\": " + number(s.max) + ", \"histogram\": [";
  for (std::size_t i = 0; i < s.histogram.size(); ++i)
  {
    out += (i ? ", " : "") + std::to_string(s.histogram[i]);
  }
  return out + "] }";
}
} // namespace

GroomStatistics computeStatistics(const Groom& groom, const HairGrower& grower, int bins)
{
  StatisticsOptions options;
  options.bins = bins;
  return computeStatistics(groom, grower, options);
}

GroomStatistics computeStatistics(const Groom& groom,
  const HairGrower& grower,
  const StatisticsOptions& options)
{
  GroomStatistics s;
  s.strands = groom.strandCount();
  s.nodes = groom.nodeCount();
  s.singleStrands = groom.tileCount() ? groom.tile(groom.singleStrandTileIndex()).strandCount() : 0;
  s.penetratingNodes = grower.countPenetratingNodes(groom);
  s.expectedStrands = grower.expectedStrandCount();
  s.surfaceArea = surfaceArea(grower.displayMesh());
  s.memoryBytes = groom.memoryBytes();

  std::optional<FaceLocator> locator;
  if (options.roots)
  {
    locator.emplace(grower.displayMesh());
  }
  std::vector<float> lengths;
  std::vector<float> curvatures;
  std::vector<float> angles;
  perStrandValues(
    groom, locator ? &*locator : nullptr, options.threads, lengths, curvatures, angles);
  s.length = summarise(lengths, options.bins);
  s.curvature = summarise(curvatures, options.bins);
  s.rootAngle = summarise(angles, options.bins);
  if (options.density)
  {
    s.density = densityStatistics(groom, grower, options);
  }
  return s;
}

GroomStatistics computeStrandStatistics(const Groom& groom, int bins)
{
  GroomStatistics s;
  s.strands = groom.strandCount();
  s.nodes = groom.nodeCount();
  s.memoryBytes = groom.memoryBytes();
  std::vector<float> lengths;
  std::vector<float> curvatures;
  std::vector<float> angles;
  perStrandValues(groom, nullptr, 0, lengths, curvatures, angles);
  s.length = summarise(lengths, bins);
  s.curvature = summarise(curvatures, bins);
  s.rootAngle = summarise({}, bins);
  return s;
}

std::string statisticsToJson(const GroomStatistics& s)
{
  const std::size_t mapStrands = s.strands - s.singleStrands;
  const DensityStatistics& d = s.density;
  std::ostringstream out;
  out << "{\n"
      << "  \"strands\": " << s.strands << ",\n"
      << "  \"nodes\": " << s.nodes << ",\n"
      << "  \"single_strands\": " << s.singleStrands << ",\n"
      << "  \"penetrating_nodes\": " << s.penetratingNodes << ",\n"
      << "  \"length\": " << summaryJson(s.length) << ",\n"
      << "  \"root_angle_deg\": " << summaryJson(s.rootAngle) << ",\n"
      << "  \"curvature\": " << summaryJson(s.curvature) << ",\n"
      << "  \"expected_strands\": " << number(s.expectedStrands) << ",\n"
      << "  \"achieved_over_expected\": "
      << number(s.expectedStrands > 0 ? static_cast<double>(mapStrands) / s.expectedStrands : 0.0)
      << ",\n"
      << "  \"surface_area\": " << number(s.surfaceArea) << ",\n"
      << "  \"strands_per_area\": "
      << number(s.surfaceArea > 0 ? static_cast<double>(s.strands) / s.surfaceArea : 0.0) << ",\n"
      << R"(  "density": { "mode": ")" << (d.perAreaMode ? "per_area" : "per_texel")
      << R"(", "block_texels": )" << d.blockTexels << ", \"blocks\": " << d.blocks
      << ", \"requested_per_area\": " << number(d.requestedPerArea)
      << ", \"achieved_per_area\": " << number(d.achievedPerArea)
      << ", \"rmse_relative\": " << number(d.rmseRelative) << " },\n"
      << "  \"memory_bytes\": " << s.memoryBytes << ",\n"
      << "  \"bytes_per_strand\": "
      << number(
           s.strands ? static_cast<double>(s.memoryBytes) / static_cast<double>(s.strands) : 0.0)
      << ",\n"
      << "  \"grow_ms\": " << number(s.growMilliseconds) << "\n"
      << "}\n";
  return out.str();
}

std::string statisticsToCsv(const GroomStatistics& s)
{
  std::ostringstream out;
  out << "quantity,statistic,value\n";
  const auto row = [&out](const char* quantity, const char* statistic, const std::string& value)
  { out << quantity << ',' << statistic << ',' << value << '\n'; };
  row("strands", "count", std::to_string(s.strands));
  row("nodes", "count", std::to_string(s.nodes));
  row("single_strands", "count", std::to_string(s.singleStrands));
  row("penetrating_nodes", "count", std::to_string(s.penetratingNodes));
  const auto summary = [&](const char* quantity, const LengthSummary& v)
  {
    row(quantity, "min", number(v.min));
    row(quantity, "mean", number(v.mean));
    row(quantity, "max", number(v.max));
    for (std::size_t i = 0; i < v.histogram.size(); ++i)
    {
      const std::string bin = "bin_" + std::to_string(i);
      row(quantity, bin.c_str(), std::to_string(v.histogram[i]));
    }
  };
  summary("length", s.length);
  summary("root_angle_deg", s.rootAngle);
  summary("curvature", s.curvature);
  row("expected_strands", "count", number(s.expectedStrands));
  row("surface_area", "value", number(s.surfaceArea));
  row("density", "mode", s.density.perAreaMode ? "per_area" : "per_texel");
  row("density", "block_texels", std::to_string(s.density.blockTexels));
  row("density", "requested_per_area", number(s.density.requestedPerArea));
  row("density", "achieved_per_area", number(s.density.achievedPerArea));
  row("density", "rmse_relative", number(s.density.rmseRelative));
  row("memory_bytes", "count", std::to_string(s.memoryBytes));
  row("grow_ms", "value", number(s.growMilliseconds));
  return out.str();
}
} // namespace hair
