#include "hair/mapping/Distortion.h"

#include "hair/core/Error.h"
#include "hair/core/Parallel.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

namespace hair
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

double signedArea(const std::array<glm::vec2, 3>& t)
{
  const glm::dvec2 a(t[0]);
  const glm::dvec2 b(t[1]);
  const glm::dvec2 c(t[2]);
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

DistortionSummary summarise(const std::vector<float>& values,
  const std::vector<double>& weights,
  bool absolute)
{
  std::vector<std::pair<float, double>> v;
  v.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    if (std::isfinite(values[i]))
    {
      v.emplace_back(absolute ? std::abs(values[i]) : values[i], weights[i]);
    }
  }
  DistortionSummary s;
  if (v.empty())
  {
    s.mean = s.p95 = s.max = s.min = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double total = 0.0;
  double weighted = 0.0;
  s.min = std::numeric_limits<double>::max();
  s.max = -s.min;
  for (const auto& [x, w] : v)
  {
    total += w;
    weighted += x * w;
    s.min = std::min<double>(s.min, x);
    s.max = std::max<double>(s.max, x);
  }
  s.mean = total > 0.0 ? weighted / total : std::numeric_limits<double>::quiet_NaN();
  // Weighted 95th percentile by repeated selection (linear on average; no full sort): the
  // smallest value whose cumulative weight reaches 95 % of the total.
  double target = 0.95 * total;
  auto first = v.begin();
  auto last = v.end();
  while (last - first > 1)
  {
    const auto middle = first + (last - first) / 2;
    std::nth_element(first, middle, last);
    double lower = 0.0;
    for (auto it = first; it != middle; ++it)
    {
      lower += it->second;
    }
    if (lower >= target)
    {
      last = middle;
    }
    else
    {
      target -= lower;
      first = middle;
    }
  }
  s.p95 = first->first;
  return s;
}

/// True when the interiors of triangles @p a and @p b overlap by more than @p eps (separating
/// axes: the edge normals of both).
bool trianglesOverlap(const std::array<glm::dvec2, 3>& a,
  const std::array<glm::dvec2, 3>& b,
  double eps)
{
  const auto separated = [&](const std::array<glm::dvec2, 3>& t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const glm::dvec2 e = t[(i + 1) % 3] - t[i];
      const glm::dvec2 n(-e.y, e.x);
      const double len = glm::length(n);
      if (len <= 0.0)
      {
        continue;
      }
      double aMin = std::numeric_limits<double>::max();
      double aMax = -aMin;
      double bMin = aMin;
      double bMax = -aMin;
      for (int k = 0; k < 3; ++k)
      {
        const double pa = glm::dot(a[k], n) / len;
        const double pb = glm::dot(b[k], n) / len;
        aMin = std::min(aMin, pa);
        aMax = std::max(aMax, pa);
        bMin = std::min(bMin, pb);
        bMax = std::max(bMax, pb);
      }
      if (aMax <= bMin + eps || bMax <= aMin + eps)
      {
        return true;
      }
    }
    return false;
  };
  return !separated(a) && !separated(b);
}

/// Marks kFaceOverlapping on faces whose texture triangles overlap, with a uniform grid over
/// texture space (wrapped into [0, 1) along the wrapping directions).
void detectOverlaps(const std::vector<FaceTexCoords>& tex,
  const DistortionOptions& options,
  DistortionReport& r)
{
  const std::size_t n = tex.size();
  std::vector<std::size_t> live;
  live.reserve(n);
  glm::dvec2 lo(std::numeric_limits<double>::max());
  glm::dvec2 hi(-std::numeric_limits<double>::max());
  // Each face shifted by whole periods so its first corner lies in [0, 1) where it wraps.
  std::vector<std::array<glm::dvec2, 3>> tri(n);
  for (std::size_t f = 0; f < n; ++f)
  {
    if (r.flags[f] & kFaceDegenerate)
    {
      continue;
    }
    glm::dvec2 shift(0.0);
    if (options.wrapU)
    {
      shift.x = -std::floor(static_cast<double>(tex[f].uv[0].x));
    }
    if (options.wrapV)
    {
      shift.y = -std::floor(static_cast<double>(tex[f].uv[0].y));
    }
    for (int c = 0; c < 3; ++c)
    {
      tri[f][c] = glm::dvec2(tex[f].uv[c]) + shift;
      lo = glm::min(lo, tri[f][c]);
      hi = glm::max(hi, tri[f][c]);
    }
    live.push_back(f);
  }
  if (live.size() < 2)
  {
    return;
  }
  // The grid spans one period along a wrapping direction (cells taken modulo), else the extent.
  glm::dvec2 origin = lo;
  glm::dvec2 extent = hi - lo;
  if (options.wrapU)
  {
    origin.x = 0.0;
    extent.x = 1.0;
  }
  if (options.wrapV)
  {
    origin.y = 0.0;
    extent.y = 1.0;
  }
  extent = glm::max(extent, glm::dvec2(1e-12));
  const int cells =
    std::clamp(static_cast<int>(std::sqrt(static_cast<double>(live.size()))), 1, 2048);
  const glm::dvec2 cellSize = extent / static_cast<double>(cells);
  const double meanArea = r.textureArea / static_cast<double>(live.size());
  const double eps = 1e-3 * std::sqrt(std::max(meanArea, 1e-30));

  const auto cellRange = [&](std::size_t f, glm::ivec2& c0, glm::ivec2& c1)
  {
    glm::dvec2 a = tri[f][0];
    glm::dvec2 b = tri[f][0];
    for (int c = 1; c < 3; ++c)
    {
      a = glm::min(a, tri[f][c]);
      b = glm::max(b, tri[f][c]);
    }
    c0 = glm::ivec2(glm::floor((a - origin) / cellSize));
    c1 = glm::ivec2(glm::floor((b - origin) / cellSize));
    // A face wider than a period along a wrapping direction still covers each cell once.
    if (options.wrapU && c1.x - c0.x >= cells)
    {
      c1.x = c0.x + cells - 1;
    }
    if (options.wrapV && c1.y - c0.y >= cells)
    {
      c1.y = c0.y + cells - 1;
    }
    if (!options.wrapU)
    {
      c0.x = std::clamp(c0.x, 0, cells - 1);
      c1.x = std::clamp(c1.x, 0, cells - 1);
    }
    if (!options.wrapV)
    {
      c0.y = std::clamp(c0.y, 0, cells - 1);
      c1.y = std::clamp(c1.y, 0, cells - 1);
    }
  };
  const auto wrapCell = [cells](int c, bool wraps)
  {
    if (wraps)
    {
      const int m = c % cells;
      return m < 0 ? m + cells : m;
    }
    return std::clamp(c, 0, cells - 1);
  };

  // Counting sort of (cell, face) entries.
  std::vector<std::uint32_t> start(static_cast<std::size_t>(cells) * cells + 1, 0);
  const auto forEachCell = [&](std::size_t f, auto&& visit)
  {
    glm::ivec2 c0;
    glm::ivec2 c1;
    cellRange(f, c0, c1);
    for (int y = c0.y; y <= c1.y; ++y)
    {
      for (int x = c0.x; x <= c1.x; ++x)
      {
        visit(static_cast<std::size_t>(wrapCell(y, options.wrapV)) * cells +
          static_cast<std::size_t>(wrapCell(x, options.wrapU)));
      }
    }
  };
  for (const std::size_t f : live)
  {
    forEachCell(f, [&](std::size_t cell) { ++start[cell + 1]; });
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> entries(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const std::size_t f : live)
  {
    forEachCell(
      f, [&](std::size_t cell) { entries[fill[cell]++] = static_cast<std::uint32_t>(f); });
  }

  std::vector<std::array<glm::dvec2, 2>> box(n);
  for (const std::size_t f : live)
  {
    box[f] = { glm::min(glm::min(tri[f][0], tri[f][1]), tri[f][2]),
      glm::max(glm::max(tri[f][0], tri[f][1]), tri[f][2]) };
  }
  // Faces whose box leaves [0, 1) along a wrapping direction also meet shifted copies.
  std::vector<char> crosses(n, 0);
  for (const std::size_t f : live)
  {
    crosses[f] = ((options.wrapU && (box[f][0].x < 0.0 || box[f][1].x >= 1.0)) ||
                   (options.wrapV && (box[f][0].y < 0.0 || box[f][1].y >= 1.0)))
      ? 1
      : 0;
  }
  const auto overlapWrapped = [&](std::size_t a, std::size_t b)
  {
    const int su = options.wrapU ? 1 : 0;
    const int sv = options.wrapV ? 1 : 0;
    for (int dy = -sv; dy <= sv; ++dy)
    {
      for (int dx = -su; dx <= su; ++dx)
      {
        const glm::dvec2 shift(dx, dy);
        const glm::dvec2 lo2 = box[b][0] + shift;
        const glm::dvec2 hi2 = box[b][1] + shift;
        if (lo2.x >= box[a][1].x - eps || lo2.y >= box[a][1].y - eps ||
          hi2.x <= box[a][0].x + eps || hi2.y <= box[a][0].y + eps)
        {
          continue; // bounding boxes apart: the cheap test first
        }
        std::array<glm::dvec2, 3> shifted = tri[b];
        for (glm::dvec2& p : shifted)
        {
          p += shift;
        }
        if (trianglesOverlap(tri[a], shifted, eps))
        {
          return true;
        }
      }
    }
    return false;
  };
  // Cells in chunks on all threads; each chunk lists the faces it found overlapping.
  const std::size_t cellCount = start.size() - 1;
  const std::size_t chunks = std::min<std::size_t>(cellCount, 16);
  std::vector<std::vector<std::uint32_t>> found(chunks);
  parallelFor(chunks,
    options.threads,
    [&](std::size_t chunk)
    {
      std::vector<char> known(n, 0); // faces this chunk has found overlapping
      for (std::size_t cell = chunk * cellCount / chunks; cell < (chunk + 1) * cellCount / chunks;
           ++cell)
      {
        for (std::uint32_t i = start[cell]; i < start[cell + 1]; ++i)
        {
          const std::uint32_t a = entries[i];
          for (std::uint32_t j = i + 1; j < start[cell + 1]; ++j)
          {
            const std::uint32_t b = entries[j];
            if (known[a] && known[b])
            {
              continue; // both already found: a pair seen in another cell, or another pair
            }
            bool overlapping = false;
            if (!crosses[a] && !crosses[b])
            {
              // Neither leaves the period: no shifted copies, and each pair is tested only in
              // the cell holding the low corner of the two boxes' intersection.
              const glm::dvec2 lo2 = glm::max(box[a][0], box[b][0]);
              const glm::dvec2 hi2 = glm::min(box[a][1], box[b][1]);
              if (lo2.x >= hi2.x - eps || lo2.y >= hi2.y - eps)
              {
                continue;
              }
              const glm::ivec2 c = glm::clamp(glm::ivec2(glm::floor((lo2 - origin) / cellSize)),
                glm::ivec2(0),
                glm::ivec2(cells - 1));
              if (static_cast<std::size_t>(c.y) * cells + static_cast<std::size_t>(c.x) != cell)
              {
                continue;
              }
              overlapping = trianglesOverlap(tri[a], tri[b], eps);
            }
            else
            {
              overlapping = overlapWrapped(a, b);
            }
            if (overlapping)
            {
              for (const std::uint32_t f : { a, b })
              {
                if (!known[f])
                {
                  known[f] = 1;
                  found[chunk].push_back(f);
                }
              }
            }
          }
        }
      }
    });
  for (const auto& list : found)
  {
    for (const std::uint32_t f : list)
    {
      r.flags[f] |= kFaceOverlapping;
    }
  }
}

/// Share of the res × res texel centres that some face covers (modulo 1 where it wraps).
double texelCoverage(const std::vector<FaceTexCoords>& tex,
  const DistortionReport& r,
  const DistortionOptions& options)
{
  const int res = std::max(1, options.coverageResolution);
  std::vector<char> covered(static_cast<std::size_t>(res) * res, 0);
  for (std::size_t f = 0; f < tex.size(); ++f)
  {
    if (r.flags[f] & kFaceDegenerate)
    {
      continue;
    }
    std::array<glm::dvec2, 3> t;
    glm::dvec2 a(std::numeric_limits<double>::max());
    glm::dvec2 b(-std::numeric_limits<double>::max());
    for (int c = 0; c < 3; ++c)
    {
      t[c] = glm::dvec2(tex[f].uv[c]) * static_cast<double>(res);
      a = glm::min(a, t[c]);
      b = glm::max(b, t[c]);
    }
    const double limit = 4.0 * res;
    if (b.x - a.x > limit || b.y - a.y > limit || std::abs(a.x) > 1e6 || std::abs(a.y) > 1e6)
    {
      continue; // absurdly large or far in texture space: not worth rasterising
    }
    const double d = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
    const int x0 = static_cast<int>(std::ceil(a.x - 0.5));
    const int x1 = static_cast<int>(std::floor(b.x - 0.5));
    const int y0 = static_cast<int>(std::ceil(a.y - 0.5));
    const int y1 = static_cast<int>(std::floor(b.y - 0.5));
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        const glm::dvec2 q(x + 0.5, y + 0.5);
        const double b1 =
          ((q.x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (q.y - t[0].y)) / d;
        const double b2 =
          ((t[1].x - t[0].x) * (q.y - t[0].y) - (q.x - t[0].x) * (t[1].y - t[0].y)) / d;
        if (b1 < 0.0 || b2 < 0.0 || b1 + b2 > 1.0)
        {
          continue;
        }
        int wx = x;
        int wy = y;
        if (options.wrapU)
        {
          wx = ((wx % res) + res) % res;
        }
        if (options.wrapV)
        {
          wy = ((wy % res) + res) % res;
        }
        if (wx >= 0 && wx < res && wy >= 0 && wy < res)
        {
          covered[static_cast<std::size_t>(wy) * res + static_cast<std::size_t>(wx)] = 1;
        }
      }
    }
  }
  const auto count = std::count(covered.begin(), covered.end(), 1);
  return static_cast<double>(count) / static_cast<double>(covered.size());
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

DistortionReport computeDistortion(const TriangleMesh& mesh,
  const std::vector<FaceTexCoords>& tex,
  const DistortionOptions& options)
{
  const std::size_t n = mesh.faces.size();
  if (tex.size() != n)
  {
    throw Error("distortion: " + std::to_string(tex.size()) + " texture triangles for " +
      std::to_string(n) + " faces");
  }
  for (const FaceTexCoords& t : tex)
  {
    for (const glm::vec2& uv : t.uv)
    {
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y))
      {
        throw Error("distortion: the mapping gives a texture coordinate that is not finite");
      }
    }
  }
  DistortionReport r;
  r.faces = n;
  r.areaLog2.assign(n, kNaN);
  r.stretchL2.assign(n, kNaN);
  r.stretchLinf.assign(n, kNaN);
  r.angle.assign(n, kNaN);
  r.flags.assign(n, 0);

  std::vector<double> surface(n);
  std::vector<double> texture(n);
  double signedTotal = 0.0;
  for (std::size_t f = 0; f < n; ++f)
  {
    const auto& face = mesh.faces[f];
    const glm::dvec3 p0(mesh.positions[face[0]]);
    surface[f] = 0.5 *
      glm::length(glm::cross(
        glm::dvec3(mesh.positions[face[1]]) - p0, glm::dvec3(mesh.positions[face[2]]) - p0));
    texture[f] = signedArea(tex[f].uv);
    r.surfaceArea += surface[f];
    r.textureArea += std::abs(texture[f]);
    signedTotal += texture[f];
  }
  const double orientation = signedTotal < 0.0 ? -1.0 : 1.0;
  // Texture space scaled so that its total area equals the surface's.
  const double scale = r.textureArea > 0.0 ? std::sqrt(r.surfaceArea / r.textureArea) : 0.0;
  const double tiny =
    1e-14 * std::max(r.surfaceArea, 1e-300) / static_cast<double>(std::max<std::size_t>(n, 1));
  double l2Sum = 0.0;
  double areaSum = 0.0;
  double factorMin = std::numeric_limits<double>::max();
  double factorMax = 0.0;
  for (std::size_t f = 0; f < n; ++f)
  {
    const double a = texture[f] * scale * scale; // signed, in surface units
    if (surface[f] <= tiny || std::abs(a) <= tiny)
    {
      r.flags[f] |= kFaceDegenerate;
      ++r.degenerateFaces;
      continue;
    }
    if (a * orientation < 0.0)
    {
      r.flags[f] |= kFaceFlipped;
      ++r.flippedFaces;
    }
    const auto& face = mesh.faces[f];
    std::array<glm::dvec3, 3> q;
    std::array<glm::dvec2, 3> st;
    for (int c = 0; c < 3; ++c)
    {
      q[c] = glm::dvec3(mesh.positions[face[c]]);
      st[c] = glm::dvec2(tex[f].uv[c]) * scale;
    }
    // Sander et al. 2001: partial derivatives of texture → surface.
    const double twice = 2.0 * a;
    const glm::dvec3 ss =
      (q[0] * (st[1].y - st[2].y) + q[1] * (st[2].y - st[0].y) + q[2] * (st[0].y - st[1].y)) /
      twice;
    const glm::dvec3 tt =
      (q[0] * (st[2].x - st[1].x) + q[1] * (st[0].x - st[2].x) + q[2] * (st[1].x - st[0].x)) /
      twice;
    const double ea = glm::dot(ss, ss);
    const double eb = glm::dot(ss, tt);
    const double ec = glm::dot(tt, tt);
    const double root = std::sqrt((ea - ec) * (ea - ec) + 4.0 * eb * eb);
    const double big = std::sqrt(0.5 * ((ea + ec) + root));
    const double small = std::sqrt(std::max(0.0, 0.5 * ((ea + ec) - root)));
    const double l2 = std::sqrt(0.5 * (ea + ec));
    const double factor = std::abs(a) / surface[f];
    r.areaLog2[f] = static_cast<float>(std::log2(factor));
    r.stretchL2[f] = static_cast<float>(l2);
    r.stretchLinf[f] = static_cast<float>(big);
    r.angle[f] =
      small > 0.0 ? static_cast<float>(big / small) : std::numeric_limits<float>::infinity();
    l2Sum += l2 * l2 * surface[f];
    areaSum += surface[f];
    factorMin = std::min(factorMin, factor);
    factorMax = std::max(factorMax, factor);
  }
  r.areaLog2Abs = summarise(r.areaLog2, surface, true);
  r.stretchL2Summary = summarise(r.stretchL2, surface, false);
  r.stretchLinfSummary = summarise(r.stretchLinf, surface, false);
  r.angleSummary = summarise(r.angle, surface, false);
  r.stretchL2Norm =
    areaSum > 0.0 ? std::sqrt(l2Sum / areaSum) : std::numeric_limits<double>::quiet_NaN();
  r.areaRatioMaxOverMin =
    factorMax > 0.0 ? factorMax / factorMin : std::numeric_limits<double>::quiet_NaN();
  if (options.detectOverlaps)
  {
    detectOverlaps(tex, options, r);
    r.overlappingFaces = static_cast<std::size_t>(std::count_if(r.flags.begin(),
      r.flags.end(),
      [](std::uint8_t flags) { return (flags & kFaceOverlapping) != 0; }));
  }
  r.texelCoverage = texelCoverage(tex, r, options);
  return r;
}

DistortionReport computeDistortion(const TriangleMesh& mesh,
  const ResolvedMapping& mapping,
  DistortionOptions options)
{
  options.wrapU = options.wrapU || mapping.wrapsU();
  return computeDistortion(mesh, computeFaceTexCoords(mesh, mapping), options);
}

std::string distortionToJson(const DistortionReport& r,
  const std::string& surface,
  const std::string& mapping,
  const ParametricSurface* parametric)
{
  using Json = nlohmann::ordered_json;
  // A value that is not finite (a ratio with a zero area) is null: JSON has no NaN or infinity.
  const auto value = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  const auto summary = [&value](const DistortionSummary& d)
  {
    return Json{ { "mean", value(d.mean) },
      { "p95", value(d.p95) },
      { "max", value(d.max) },
      { "min", value(d.min) } };
  };
  Json j = Json::object();
  j["surface"] = surface;
  if (parametric != nullptr)
  {
    const std::optional<double> analytic = parametric->analyticAreaRatio();
    j["surface_parameters"] = Json::parse(parametricSurfaceJson(*parametric));
    j["analytic_area_ratio_max_over_min"] = analytic ? value(*analytic) : Json(nullptr);
  }
  j["mapping"] = mapping;
  j["faces"] = r.faces;
  j["surface_area"] = value(r.surfaceArea);
  j["texture_area"] = value(r.textureArea);
  j["area_log2_abs"] = summary(r.areaLog2Abs);
  j["area_ratio_max_over_min"] = value(r.areaRatioMaxOverMin);
  j["stretch_l2"] = summary(r.stretchL2Summary);
  j["stretch_l2_norm"] = value(r.stretchL2Norm);
  j["stretch_linf"] = summary(r.stretchLinfSummary);
  j["angle"] = summary(r.angleSummary);
  j["texel_coverage"] = value(r.texelCoverage);
  j["degenerate_faces"] = r.degenerateFaces;
  j["flipped_faces"] = r.flippedFaces;
  j["overlapping_faces"] = r.overlappingFaces;
  // A file name that is not UTF-8 is written with replacement characters, never refused.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

std::string distortionFacesToCsv(const DistortionReport& r)
{
  std::ostringstream out;
  out << "face,area_log2,stretch_l2,stretch_linf,angle,flipped,overlapping\n";
  const auto value = [](float v) { return std::isnan(v) ? std::string("nan") : number(v); };
  for (std::size_t f = 0; f < r.faces; ++f)
  {
    out << f << ',' << value(r.areaLog2[f]) << ',' << value(r.stretchL2[f]) << ','
        << value(r.stretchLinf[f]) << ',' << value(r.angle[f]) << ','
        << ((r.flags[f] & kFaceFlipped) ? 1 : 0) << ',' << ((r.flags[f] & kFaceOverlapping) ? 1 : 0)
        << '\n';
  }
  return out.str();
}
} // namespace hair
