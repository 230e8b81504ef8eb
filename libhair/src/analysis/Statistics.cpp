#include "hair/analysis/Statistics.h"

#include "hair/analysis/HelixMeasure.h"
#include "hair/analysis/InsideTest.h"
#include "hair/growth/Cantilever.h"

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
#include <cstdlib>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <sstream>
#include <unordered_map>

#include <nlohmann/json.hpp>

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

/// Lengths, curvatures and (with @p grower) root angles of every strand, in tile order.
void perStrandValues(const Groom& groom,
  const HairGrower* grower,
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
  angles.assign(grower ? offset.back() : 0, std::numeric_limits<float>::quiet_NaN());
  parallelFor(groom.tileCount(),
    threads,
    [&](std::size_t t)
    {
      const StrandTile& tile = groom.tile(t);
      // The root's own face: growth places the tile's pores again and says which.
      const std::vector<glm::vec3> normals =
        grower && tile.strandCount() > 0 ? grower->rootNormals(t) : std::vector<glm::vec3>{};
      for (std::size_t s = 0; s < tile.strandCount(); ++s)
      {
        const std::size_t i = offset[t] + s;
        const glm::vec3* nodes = tile.nodes.data() + s * n;
        lengths[i] = tile.lengths[s];
        curvatures[i] = strandCurvature(nodes, n);
        if (grower && n >= 2 && s < normals.size())
        {
          const glm::vec3 normal = normals[s];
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
}

/// @p values without its NaNs (the strands whose value is unknown).
std::vector<float> known(std::vector<float> values)
{
  values.erase(std::remove_if(values.begin(), values.end(), [](float a) { return std::isnan(a); }),
    values.end());
  return values;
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

/// Nodes inside the surface, by the exact InsideTest, and inside the bounding volume where it
/// applies; a node inside both counts once in penetratingNodes.
void countPenetration(const Groom& groom, const HairGrower& grower, int threads, GroomStatistics& s)
{
  const InsideTest test = grower.parametricSurface() ? InsideTest(*grower.parametricSurface())
                                                     : InsideTest(grower.displayMesh());
  const std::optional<BoundingVolume>& volume = grower.volume();
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  struct Counts
  {
    std::size_t surface = 0;
    std::size_t volume = 0;
    std::size_t either = 0;
  };
  std::vector<Counts> perTile(groom.tileCount());
  parallelFor(groom.tileCount(),
    threads,
    [&](std::size_t t)
    {
      const StrandTile& tile = groom.tile(t);
      Counts& c = perTile[t];
      for (std::size_t strand = 0; strand < tile.strandCount(); ++strand)
      {
        const glm::vec3* nodes = tile.nodes.data() + strand * n;
        // Where the volume applies along the strand (nodesInsideVolume's rule, node by node).
        bool applies = volume && volume->level(nodes[0]) >= kRootOnVolume;
        for (std::size_t i = 1; i < n; ++i)
        {
          const bool inSurface = test.inside(nodes[i]);
          bool inVolume = false;
          if (volume)
          {
            const float level = volume->level(nodes[i]);
            inVolume = applies && level < 1.0f - 1e-4f;
            applies = applies || level >= 1.0f;
          }
          c.surface += inSurface ? 1 : 0;
          c.volume += inVolume ? 1 : 0;
          c.either += inSurface || inVolume ? 1 : 0;
        }
      }
    });
  for (const Counts& c : perTile)
  {
    s.insideSurfaceNodes += c.surface;
    s.insideVolumeNodes += c.volume;
    s.penetratingNodes += c.either;
  }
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

} // namespace

namespace
{
/// The root and tip widths of the strands that carry their own (StrandTile::widths).
void summariseWidths(const Groom& groom, int bins, GroomStatistics& s)
{
  std::vector<float> roots;
  std::vector<float> tips;
  for (const StrandTile& tile : groom.tiles())
  {
    if (tile.widths.size() != tile.strandCount())
    {
      continue;
    }
    for (const glm::vec2& w : tile.widths)
    {
      roots.push_back(w.x);
      tips.push_back(w.x * w.y);
    }
  }
  s.hasWidths = !roots.empty();
  s.rootWidth = summarise(roots, bins);
  s.tipWidth = summarise(tips, bins);
}
} // namespace

namespace
{
/// Radius and pitch of the strands whose nodes form a helix.
void summariseCurl(const Groom& groom, int bins, GroomStatistics& s)
{
  std::vector<float> radii;
  std::vector<float> pitches;
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (const StrandTile& tile : groom.tiles())
  {
    for (std::size_t i = 0; i < tile.strandCount(); ++i)
    {
      if (const auto helix = measureHelix(std::span(tile.nodes).subspan(i * n, n)))
      {
        radii.push_back(helix->radius);
        pitches.push_back(helix->pitch);
      }
    }
  }
  s.curledStrands = radii.size();
  s.curlRadius = summarise(radii, bins);
  s.curlPitch = summarise(pitches, bins);
}

/// Clump counts and widths from the strands' clump keys.
void summariseClumps(const Groom& groom, int bins, GroomStatistics& s)
{
  struct Clump
  {
    std::size_t members = 0;
    glm::dvec3 root{ 0.0 };
    glm::dvec3 tip{ 0.0 };
    double rootSquares = 0.0;
    double tipSquares = 0.0;
  };
  std::unordered_map<std::uint64_t, Clump> clumps;
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (const StrandTile& tile : groom.tiles())
  {
    if (tile.strandCount() == 0 || tile.clumps.size() != tile.strandCount())
    {
      continue;
    }
    s.hasClumps = true;
    for (std::size_t i = 0; i < tile.strandCount(); ++i)
    {
      if (tile.clumps[i] == 0)
      {
        continue;
      }
      Clump& c = clumps[tile.clumps[i]];
      const glm::dvec3 root(tile.nodes[i * n]);
      const glm::dvec3 tip(tile.nodes[i * n + n - 1]);
      ++c.members;
      c.root += root;
      c.tip += tip;
      c.rootSquares += glm::dot(root, root);
      c.tipSquares += glm::dot(tip, tip);
    }
  }
  std::vector<float> members;
  std::vector<float> rootRadii;
  std::vector<float> tipRadii;
  // Sorted keys: the same sums in the same order on every run.
  std::vector<std::uint64_t> keys;
  keys.reserve(clumps.size());
  for (const auto& entry : clumps)
  {
    keys.push_back(entry.first);
  }
  std::sort(keys.begin(), keys.end());
  for (const std::uint64_t key : keys)
  {
    const Clump& c = clumps[key];
    members.push_back(static_cast<float>(c.members));
    if (c.members < 2)
    {
      continue;
    }
    const auto m = static_cast<double>(c.members);
    const auto spread = [m](const glm::dvec3& sum, double squares)
    {
      const glm::dvec3 mean = sum / m;
      return static_cast<float>(std::sqrt(std::max(0.0, squares / m - glm::dot(mean, mean))));
    };
    rootRadii.push_back(spread(c.root, c.rootSquares));
    tipRadii.push_back(spread(c.tip, c.tipSquares));
  }
  s.clumps = keys.size();
  s.clumpMembers = summarise(members, bins);
  s.clumpRootRadius = summarise(rootRadii, bins);
  s.clumpTipRadius = summarise(tipRadii, bins);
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
  if (options.penetration)
  {
    countPenetration(groom, grower, options.threads, s);
  }
  s.expectedStrands = grower.expectedStrandCount();
  s.surfaceArea = surfaceArea(grower.displayMesh());
  s.memoryBytes = groom.memoryBytes();

  std::vector<float> lengths;
  std::vector<float> curvatures;
  std::vector<float> angles;
  perStrandValues(
    groom, options.roots ? &grower : nullptr, options.threads, lengths, curvatures, angles);
  s.length = summarise(lengths, options.bins);
  s.curvature = summarise(curvatures, options.bins);
  summariseWidths(groom, options.bins, s);
  summariseCurl(groom, options.bins, s);
  summariseClumps(groom, options.bins, s);
  s.rootAngle = summarise(known(std::move(angles)), options.bins);
  s.hasRootAngles = options.roots;
  s.hasPenetration = options.penetration;
  if (options.density)
  {
    s.density = densityStatistics(groom, grower, options);
  }
  s.hasDensity = options.density;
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
  summariseWidths(groom, bins, s);
  summariseCurl(groom, bins, s);
  s.hasSurface = false;
  s.hasRootAngles = false;
  s.hasPenetration = false;
  s.hasDensity = false;
  return s;
}

StrandTable computeStrandTable(const Groom& groom, const HairGrower* grower, int threads)
{
  StrandTable table;
  perStrandValues(groom, grower, threads, table.length, table.curvature, table.rootAngle);
  if (!grower)
  {
    table.rootAngle.assign(table.length.size(), std::numeric_limits<float>::quiet_NaN());
  }
  const glm::vec2 unknown(std::numeric_limits<float>::quiet_NaN());
  for (const StrandTile& tile : groom.tiles())
  {
    const bool uvs = tile.rootUvs.size() == tile.strandCount();
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      table.rootUv.push_back(uvs ? tile.rootUvs[s] : unknown);
      table.texel.push_back(tile.texels[s]);
    }
  }
  table.width.assign(table.length.size(), std::numeric_limits<float>::quiet_NaN());
  return table;
}

std::string strandTableToCsv(const StrandTable& table)
{
  std::string out = "id,length,root_angle_deg,curvature,root_u,root_v,texel,width\n";
  out.reserve(table.length.size() * 64 + out.size());
  const auto value = [](float v) { return std::isnan(v) ? std::string() : number(v); };
  for (std::size_t i = 0; i < table.length.size(); ++i)
  {
    const std::uint32_t texel = table.texel[i];
    out += std::to_string(i) + ',' + value(table.length[i]) + ',' + value(table.rootAngle[i]) +
      ',' + value(table.curvature[i]) + ',' + value(table.rootUv[i].x) + ',' +
      value(table.rootUv[i].y) + ',' +
      (texel == Groom::kSingleStrandTexel ? std::string() : std::to_string(texel)) + ',' +
      value(i < table.width.size() ? table.width[i] : std::numeric_limits<float>::quiet_NaN()) +
      '\n';
  }
  return out;
}

namespace
{
/// A float as the shortest decimal that reads back to it (not its double's 17 digits).
nlohmann::ordered_json shortest(float v)
{
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), v).ptr;
  // Not `return { … }`: a braced json of one value is an array.
  nlohmann::ordered_json value = std::strtod(std::string(buffer, end).c_str(), nullptr);
  return value;
}
} // namespace

std::string statisticsToJson(const GroomStatistics& s)
{
  using Json = nlohmann::ordered_json;

  const std::size_t mapStrands = s.strands - s.singleStrands;
  const DensityStatistics& d = s.density;
  // A value is null where it could not be measured (strands from a file know no surface).
  const auto orNull = [](bool known, auto value) { return known ? Json(value) : Json(nullptr); };
  const auto summary = [](const LengthSummary& v)
  {
    Json o = Json::object();
    const std::size_t n = std::accumulate(v.histogram.begin(), v.histogram.end(), std::size_t{ 0 });
    o["count"] = n;
    o["min"] = n ? shortest(v.min) : Json(nullptr);
    o["mean"] = n ? shortest(v.mean) : Json(nullptr);
    o["max"] = n ? shortest(v.max) : Json(nullptr);
    o["bin_width"] = n && !v.histogram.empty()
      ? shortest((v.max - v.min) / static_cast<float>(v.histogram.size()))
      : Json(nullptr);
    o["histogram"] = v.histogram;
    return o;
  };
  Json j = Json::object();
  j["strands"] = s.strands;
  j["nodes"] = s.nodes;
  j["single_strands"] = orNull(s.hasSurface, s.singleStrands);
  j["penetrating_nodes"] = orNull(s.hasPenetration, s.penetratingNodes);
  j["inside_surface_nodes"] = orNull(s.hasPenetration, s.insideSurfaceNodes);
  j["inside_volume_nodes"] = orNull(s.hasPenetration, s.insideVolumeNodes);
  j["length"] = summary(s.length);
  j["root_angle_deg"] = s.hasRootAngles ? summary(s.rootAngle) : Json(nullptr);
  j["curvature"] = summary(s.curvature);
  j["root_width"] = s.hasWidths ? summary(s.rootWidth) : Json(nullptr);
  j["tip_width"] = s.hasWidths ? summary(s.tipWidth) : Json(nullptr);
  j["curled_strands"] = s.curledStrands;
  j["curl_radius"] = s.curledStrands > 0 ? summary(s.curlRadius) : Json(nullptr);
  j["curl_pitch"] = s.curledStrands > 0 ? summary(s.curlPitch) : Json(nullptr);
  j["clumps"] = orNull(s.hasClumps, s.clumps);
  j["clump_members"] = s.hasClumps ? summary(s.clumpMembers) : Json(nullptr);
  j["clump_root_radius"] = s.hasClumps ? summary(s.clumpRootRadius) : Json(nullptr);
  j["clump_tip_radius"] = s.hasClumps ? summary(s.clumpTipRadius) : Json(nullptr);
  j["expected_strands"] = orNull(s.hasSurface, s.expectedStrands);
  j["achieved_over_expected"] = orNull(s.hasSurface && s.expectedStrands > 0,
    s.expectedStrands > 0 ? static_cast<double>(mapStrands) / s.expectedStrands : 0.0);
  j["surface_area"] = orNull(s.hasSurface, s.surfaceArea);
  j["strands_per_area"] = orNull(s.hasSurface && s.surfaceArea > 0,
    s.surfaceArea > 0 ? static_cast<double>(s.strands) / s.surfaceArea : 0.0);
  if (s.hasDensity)
  {
    j["density"] = { { "mode", d.perAreaMode ? "per_area" : "per_texel" },
      { "block_texels", d.blockTexels },
      { "blocks", d.blocks },
      { "requested_per_area", d.requestedPerArea },
      { "achieved_per_area", d.achievedPerArea },
      { "rmse_relative", d.rmseRelative } };
  }
  else
  {
    j["density"] = nullptr;
  }
  j["memory_bytes"] = s.memoryBytes;
  j["bytes_per_strand"] =
    s.strands ? static_cast<double>(s.memoryBytes) / static_cast<double>(s.strands) : 0.0;
  j["grow_ms"] = orNull(s.hasSurface, s.growMilliseconds);
  j["surface"] = s.surfaceJson.empty() ? Json(nullptr) : Json::parse(s.surfaceJson);
  return j.dump(2) + '\n';
}

std::string statisticsToCsv(const GroomStatistics& s)
{
  std::ostringstream out;
  out << "quantity,statistic,value\n";
  const auto row = [&out](const char* quantity, const char* statistic, const std::string& value)
  { out << quantity << ',' << statistic << ',' << value << '\n'; };
  row("strands", "count", std::to_string(s.strands));
  row("nodes", "count", std::to_string(s.nodes));
  if (s.hasSurface)
  {
    row("single_strands", "count", std::to_string(s.singleStrands));
  }
  if (s.hasPenetration)
  {
    row("penetrating_nodes", "count", std::to_string(s.penetratingNodes));
    row("inside_surface_nodes", "count", std::to_string(s.insideSurfaceNodes));
    row("inside_volume_nodes", "count", std::to_string(s.insideVolumeNodes));
  }
  const auto summary = [&](const char* quantity, const LengthSummary& v)
  {
    row(quantity, "min", number(v.min));
    row(quantity, "mean", number(v.mean));
    row(quantity, "max", number(v.max));
    if (!v.histogram.empty())
    {
      row(quantity, "bin_width", number((v.max - v.min) / static_cast<float>(v.histogram.size())));
    }
    for (std::size_t i = 0; i < v.histogram.size(); ++i)
    {
      const std::string bin = "bin_" + std::to_string(i);
      row(quantity, bin.c_str(), std::to_string(v.histogram[i]));
    }
  };
  summary("length", s.length);
  if (s.hasRootAngles)
  {
    summary("root_angle_deg", s.rootAngle);
  }
  summary("curvature", s.curvature);
  if (s.hasWidths)
  {
    summary("root_width", s.rootWidth);
    summary("tip_width", s.tipWidth);
  }
  row("curled_strands", "count", std::to_string(s.curledStrands));
  if (s.curledStrands > 0)
  {
    summary("curl_radius", s.curlRadius);
    summary("curl_pitch", s.curlPitch);
  }
  if (s.hasClumps)
  {
    row("clumps", "count", std::to_string(s.clumps));
    summary("clump_members", s.clumpMembers);
    summary("clump_root_radius", s.clumpRootRadius);
    summary("clump_tip_radius", s.clumpTipRadius);
  }
  if (s.hasSurface)
  {
    row("expected_strands", "count", number(s.expectedStrands));
    row("surface_area", "value", number(s.surfaceArea));
  }
  if (s.hasDensity)
  {
    row("density", "mode", s.density.perAreaMode ? "per_area" : "per_texel");
    row("density", "block_texels", std::to_string(s.density.blockTexels));
    row("density", "requested_per_area", number(s.density.requestedPerArea));
    row("density", "achieved_per_area", number(s.density.achievedPerArea));
    row("density", "rmse_relative", number(s.density.rmseRelative));
  }
  row("memory_bytes", "count", std::to_string(s.memoryBytes));
  if (s.hasSurface)
  {
    row("grow_ms", "value", number(s.growMilliseconds));
  }
  return out.str();
}
} // namespace hair
