/**
 * @file AtlasPacking.cpp
 * @brief Charts turned to their minimum-area rectangles, rasterised conservatively, placed
 * first-fit on a bit grid with their rasters dilated by the gutter; bisection on the scale.
 */
#include "mapping/AtlasPacking.h"

#include "hair/core/Error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>

namespace hair::atlas
{
namespace
{
/// Half-open run [begin, end) of texels in one row.
struct Span
{
  int begin;
  int end;
};

/// A chart rasterised at one scale and turn: its texels (C) and those within the gutter (D),
/// as runs per row, in a local grid whose origin goes to the placement's corner.
struct Raster
{
  int width = 0; ///< of the local grid (D's extent)
  int height = 0;
  std::vector<std::uint32_t> coveredStart; ///< per row + 1, into covered
  std::vector<Span> covered;
  std::vector<std::uint32_t> dilatedStart;
  std::vector<Span> dilated;
  std::size_t coveredTexels = 0;
};

/// A chart turned by quarter turns: (x, y) → (−y, x) per turn; never mirrored.
glm::dvec2 turn(const glm::dvec2& p, int quarterTurns)
{
  switch (quarterTurns & 3)
  {
    case 1:
      return { -p.y, p.x };
    case 2:
      return { -p.x, -p.y };
    case 3:
      return { p.y, -p.x };
    default:
      return p;
  }
}

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Convex hull, counter-clockwise (Andrew's monotone chain).
std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> points)
{
  std::sort(points.begin(),
    points.end(),
    [](const glm::dvec2& a, const glm::dvec2& b)
    { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3)
  {
    return points;
  }
  std::vector<glm::dvec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const glm::dvec2& p : points)
  {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0)
    {
      --k;
    }
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;)
  {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
    {
      --k;
    }
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

/// The chart rotated so that its minimum-area bounding rectangle is axis-aligned and wider than
/// tall (an edge of the convex hull lies on a side of that rectangle: rotating calipers).
std::vector<glm::dvec2> orient(const std::vector<glm::dvec2>& uv)
{
  const std::vector<glm::dvec2> hull = convexHull(uv);
  glm::dvec2 bestAxis(1.0, 0.0);
  double bestArea = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < hull.size(); ++i)
  {
    const glm::dvec2 edge = hull[(i + 1) % hull.size()] - hull[i];
    const double length = glm::length(edge);
    if (!(length > 0.0))
    {
      continue;
    }
    const glm::dvec2 axis = edge / length;
    const glm::dvec2 normal(-axis.y, axis.x);
    double lo0 = std::numeric_limits<double>::max();
    double hi0 = -lo0;
    double lo1 = lo0;
    double hi1 = -lo0;
    for (const glm::dvec2& p : hull)
    {
      lo0 = std::min(lo0, glm::dot(p, axis));
      hi0 = std::max(hi0, glm::dot(p, axis));
      lo1 = std::min(lo1, glm::dot(p, normal));
      hi1 = std::max(hi1, glm::dot(p, normal));
    }
    const double area = (hi0 - lo0) * (hi1 - lo1);
    if (area < bestArea * (1.0 - 1e-9))
    {
      bestArea = area;
      bestAxis = (hi0 - lo0 >= hi1 - lo1) ? axis : normal;
    }
  }
  const glm::dvec2 normal(-bestAxis.y, bestAxis.x);
  std::vector<glm::dvec2> out(uv.size());
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    out[i] = { glm::dot(uv[i], bestAxis), glm::dot(uv[i], normal) };
  }
  return out;
}

/// Runs of set bits of each row of a bit grid.
void extractSpans(const std::vector<std::uint64_t>& bits,
  int width,
  int height,
  std::vector<std::uint32_t>& start,
  std::vector<Span>& spans,
  std::size_t* count)
{
  const int words = (width + 63) / 64;
  start.assign(static_cast<std::size_t>(height) + 1, 0);
  spans.clear();
  std::size_t total = 0;
  for (int y = 0; y < height; ++y)
  {
    start[static_cast<std::size_t>(y)] = static_cast<std::uint32_t>(spans.size());
    const std::uint64_t* row = bits.data() + static_cast<std::size_t>(y) * words;
    int x = 0;
    while (x < width)
    {
      const auto bit = [&](int i) { return (row[i >> 6] >> (i & 63)) & 1u; };
      while (x < width && !bit(x))
      {
        ++x;
      }
      if (x >= width)
      {
        break;
      }
      const int begin = x;
      while (x < width && bit(x))
      {
        ++x;
      }
      spans.push_back({ begin, x });
      total += static_cast<std::size_t>(x - begin);
    }
  }
  start[static_cast<std::size_t>(height)] = static_cast<std::uint32_t>(spans.size());
  if (count != nullptr)
  {
    *count = total;
  }
}

/// Sets bits [x0, x1] (inclusive) of one row.
void setBits(std::uint64_t* row, int x0, int x1)
{
  for (int x = x0; x <= x1; ++x)
  {
    row[x >> 6] |= std::uint64_t{ 1 } << (x & 63);
  }
}

/// The chart's texels at @p scale after @p quarterTurns, and their dilation by @p gutter.
Raster rasterise(const std::vector<glm::dvec2>& uv,
  const std::vector<std::array<std::uint32_t, 3>>& faces,
  double scale,
  int quarterTurns,
  int gutter)
{
  std::vector<glm::dvec2> p(uv.size());
  glm::dvec2 lo(std::numeric_limits<double>::max());
  glm::dvec2 hi(-std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    p[i] = turn(uv[i], quarterTurns) * scale;
    lo = glm::min(lo, p[i]);
    hi = glm::max(hi, p[i]);
  }
  // The chart's lowest corner half a texel inside the gutter: no texel boundary at its extreme.
  const double margin = gutter + 0.5;
  for (glm::dvec2& q : p)
  {
    q = q - lo + glm::dvec2(margin);
  }
  Raster r;
  r.width = static_cast<int>(std::floor(hi.x - lo.x + margin)) + gutter + 1;
  r.height = static_cast<int>(std::floor(hi.y - lo.y + margin)) + gutter + 1;
  const int words = (r.width + 63) / 64;
  std::vector<std::uint64_t> bits(static_cast<std::size_t>(words) * r.height, 0);
  // Texels: a triangle this close to a texel touches it (well above the float rounding of the
  // final uvs, about 1e-7 of the grid).
  constexpr double kEps = 1e-4;
  for (const auto& f : faces)
  {
    const glm::dvec2 t[3] = { p[f[0]], p[f[1]], p[f[2]] };
    const double yMin = std::min({ t[0].y, t[1].y, t[2].y });
    const double yMax = std::max({ t[0].y, t[1].y, t[2].y });
    const int row0 = std::max(0, static_cast<int>(std::floor(yMin - kEps)));
    const int row1 = std::min(r.height - 1, static_cast<int>(std::floor(yMax + kEps)));
    for (int y = row0; y <= row1; ++y)
    {
      // The triangle's x-extent within the strip y ≤ v ≤ y + 1: corners inside it and the
      // crossings of its edges with the strip's two lines.
      const double s0 = y - kEps;
      const double s1 = y + 1 + kEps;
      double xMin = std::numeric_limits<double>::max();
      double xMax = -xMin;
      for (int i = 0; i < 3; ++i)
      {
        const glm::dvec2 a = t[i];
        const glm::dvec2 b = t[(i + 1) % 3];
        if (a.y >= s0 && a.y <= s1)
        {
          xMin = std::min(xMin, a.x);
          xMax = std::max(xMax, a.x);
        }
        for (const double bound : { s0, s1 })
        {
          if ((a.y - bound) * (b.y - bound) < 0.0)
          {
            const double x = a.x + (bound - a.y) / (b.y - a.y) * (b.x - a.x);
            xMin = std::min(xMin, x);
            xMax = std::max(xMax, x);
          }
        }
      }
      if (xMin > xMax)
      {
        continue;
      }
      const int x0 = std::max(0, static_cast<int>(std::floor(xMin - kEps)));
      const int x1 = std::min(r.width - 1, static_cast<int>(std::floor(xMax + kEps)));
      setBits(bits.data() + static_cast<std::size_t>(y) * words, x0, x1);
    }
  }
  extractSpans(bits, r.width, r.height, r.coveredStart, r.covered, &r.coveredTexels);
  // Dilation by the gutter: rows by runs (cheap: a chart has few runs per row), then columns.
  std::vector<std::uint64_t> wide(bits.size(), 0);
  for (int y = 0; y < r.height; ++y)
  {
    for (std::uint32_t s = r.coveredStart[static_cast<std::size_t>(y)];
         s < r.coveredStart[static_cast<std::size_t>(y) + 1];
         ++s)
    {
      setBits(wide.data() + static_cast<std::size_t>(y) * words,
        std::max(0, r.covered[s].begin - gutter),
        std::min(r.width - 1, r.covered[s].end - 1 + gutter));
    }
  }
  std::vector<std::uint64_t> dilated(bits.size(), 0);
  for (int y = 0; y < r.height; ++y)
  {
    std::uint64_t* out = dilated.data() + static_cast<std::size_t>(y) * words;
    for (int dy = -gutter; dy <= gutter; ++dy)
    {
      const int source = y + dy;
      if (source < 0 || source >= r.height)
      {
        continue;
      }
      const std::uint64_t* in = wide.data() + static_cast<std::size_t>(source) * words;
      for (int w = 0; w < words; ++w)
      {
        out[w] |= in[w];
      }
    }
  }
  extractSpans(dilated, r.width, r.height, r.dilatedStart, r.dilated, nullptr);
  return r;
}

/// The packing grid: one bit per texel, set where a placed chart touches it.
class Occupancy
{
public:
  explicit Occupancy(int resolution)
    : resolution_(resolution)
    , words_((resolution + 63) / 64)
    , bits_(static_cast<std::size_t>(words_) * resolution, 0)
  {
  }

  /// The highest set texel of row @p y in [x0, x1), or -1.
  int highestSet(int y, int x0, int x1) const
  {
    const std::uint64_t* row = bits_.data() + static_cast<std::size_t>(y) * words_;
    for (int w = (x1 - 1) >> 6; w >= (x0 >> 6); --w)
    {
      std::uint64_t word = row[w];
      const int base = w << 6;
      if (x1 - base < 64)
      {
        word &= (std::uint64_t{ 1 } << (x1 - base)) - 1;
      }
      if (x0 > base)
      {
        word &= ~((std::uint64_t{ 1 } << (x0 - base)) - 1);
      }
      if (word != 0)
      {
        return base + 63 - std::countl_zero(word);
      }
    }
    return -1;
  }

  /// kFits when @p r fits with its corner at (ox, oy), else the next ox worth trying on this
  /// row (corners may lie left of the grid, so any int can be one).
  static constexpr int kFits = std::numeric_limits<int>::min();
  int conflict(const Raster& r, int ox, int oy) const
  {
    for (int j = 0; j < r.height; ++j)
    {
      const int y = oy + j;
      if (y < 0 || y >= resolution_)
      {
        continue;
      }
      for (std::uint32_t s = r.dilatedStart[static_cast<std::size_t>(j)];
           s < r.dilatedStart[static_cast<std::size_t>(j) + 1];
           ++s)
      {
        const int x0 = std::max(0, ox + r.dilated[s].begin);
        const int x1 = std::min(resolution_, ox + r.dilated[s].end);
        if (x0 >= x1)
        {
          continue;
        }
        const int hit = highestSet(y, x0, x1);
        if (hit >= 0)
        {
          // Every ox up to here keeps this run over the set texel.
          return hit - r.dilated[s].begin + 1;
        }
      }
    }
    return kFits;
  }

  void place(const Raster& r, int ox, int oy)
  {
    for (int j = 0; j < r.height; ++j)
    {
      for (std::uint32_t s = r.coveredStart[static_cast<std::size_t>(j)];
           s < r.coveredStart[static_cast<std::size_t>(j) + 1];
           ++s)
      {
        setBits(bits_.data() + static_cast<std::size_t>(oy + j) * words_,
          ox + r.covered[s].begin,
          ox + r.covered[s].end - 1);
      }
    }
  }

private:
  int resolution_;
  int words_;
  std::vector<std::uint64_t> bits_;
};

struct Placed
{
  int quarterTurns = 0;
  int ox = 0;
  int oy = 0;
};

/// Places every chart (in @p order) at @p scale; false when one does not fit.
bool tryPack(const std::vector<std::vector<glm::dvec2>>& oriented,
  const std::vector<PackChart>& charts,
  const std::vector<std::size_t>& order,
  double scale,
  int resolution,
  int gutter,
  std::vector<Placed>& placed,
  std::size_t& texels)
{
  Occupancy grid(resolution);
  placed.assign(charts.size(), {});
  texels = 0;
  for (const std::size_t c : order)
  {
    bool found = false;
    Placed best;
    int bestTop = std::numeric_limits<int>::max();
    int bestX = std::numeric_limits<int>::max();
    std::size_t bestTexels = 0;
    Raster bestRaster;
    for (int quarterTurns = 0; quarterTurns < 4; ++quarterTurns)
    {
      Raster r = rasterise(oriented[c], charts[c].faces, scale, quarterTurns, gutter);
      // The covered texels must lie on the grid; the gutter may hang over its edges.
      const int xFirst = -gutter;
      const int xLast = resolution - r.width + gutter;
      const int yFirst = -gutter;
      const int yLast = resolution - r.height + gutter;
      for (int oy = yFirst; oy <= yLast && oy + r.height < bestTop; ++oy)
      {
        int ox = xFirst;
        bool here = false;
        while (ox <= xLast)
        {
          const int next = grid.conflict(r, ox, oy);
          if (next == Occupancy::kFits)
          {
            here = true;
            break;
          }
          ox = std::max(ox + 1, next);
        }
        if (here)
        {
          const int top = oy + r.height;
          if (top < bestTop || (top == bestTop && ox < bestX))
          {
            found = true;
            bestTop = top;
            bestX = ox;
            best = { quarterTurns, ox, oy };
            bestTexels = r.coveredTexels;
            bestRaster = std::move(r);
          }
          break;
        }
      }
    }
    if (!found)
    {
      return false;
    }
    grid.place(bestRaster, best.ox, best.oy);
    placed[c] = best;
    texels += bestTexels;
  }
  return true;
}
} // namespace

Packing packCharts(const std::vector<PackChart>& charts, int resolution, int gutter)
{
  Packing out;
  if (charts.empty())
  {
    return out;
  }
  std::vector<std::vector<glm::dvec2>> oriented(charts.size());
  std::vector<double> area(charts.size(), 0.0);
  double total = 0.0;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    oriented[c] = orient(charts[c].uv);
    for (const auto& f : charts[c].faces)
    {
      area[c] += 0.5 * std::abs(cross(charts[c].uv[f[0]], charts[c].uv[f[1]], charts[c].uv[f[2]]));
    }
    total += area[c];
  }
  // Largest first (ties by index): small charts fill the gaps the large ones leave.
  std::vector<std::size_t> order(charts.size());
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(
    order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });

  // At scale s the charts cover s² × total texels: none can be packed above the scale that
  // fills the grid. Start below it and shrink until a packing succeeds, then bisect.
  const double full = total > 0.0 ? resolution / std::sqrt(total) : 1.0;
  std::vector<Placed> placed;
  std::vector<Placed> bestPlaced;
  std::size_t texels = 0;
  std::size_t bestTexels = 0;
  double high = full;
  double low = 0.0;
  double scale = full * 0.85;
  for (int attempt = 0; attempt < 60; ++attempt)
  {
    if (tryPack(oriented, charts, order, scale, resolution, gutter, placed, texels))
    {
      low = scale;
      bestPlaced = placed;
      bestTexels = texels;
      break;
    }
    high = scale;
    scale *= 0.9;
  }
  if (!(low > 0.0))
  {
    throw Error("atlas: " + std::to_string(charts.size()) + " charts do not fit a " +
      std::to_string(resolution) + " × " + std::to_string(resolution) +
      " grid at any scale; raise the atlas resolution or the stretch bound");
  }
  while (high / low > 1.003)
  {
    const double mid = std::sqrt(low * high);
    if (tryPack(oriented, charts, order, mid, resolution, gutter, placed, texels))
    {
      low = mid;
      bestPlaced = std::move(placed);
      bestTexels = texels;
    }
    else
    {
      high = mid;
    }
  }

  out.texelsPerUnitLength = low;
  out.packedShare =
    static_cast<double>(bestTexels) / (static_cast<double>(resolution) * resolution);
  out.uv.resize(charts.size());
  const double margin = gutter + 0.5;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    const Placed& p = bestPlaced[c];
    glm::dvec2 lo(std::numeric_limits<double>::max());
    std::vector<glm::dvec2>& uv = out.uv[c];
    uv.resize(oriented[c].size());
    for (std::size_t i = 0; i < uv.size(); ++i)
    {
      uv[i] = turn(oriented[c][i], p.quarterTurns) * low;
      lo = glm::min(lo, uv[i]);
    }
    const glm::dvec2 shift = glm::dvec2(margin) - lo + glm::dvec2(p.ox, p.oy);
    for (glm::dvec2& q : uv)
    {
      q = (q + shift) / static_cast<double>(resolution);
    }
  }
  return out;
}
} // namespace hair::atlas
