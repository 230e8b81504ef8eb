/**
 * @file Atlas.cpp
 * @brief Charts by top-down splitting, flattened with CGAL (flattenDisk), packed (AtlasPacking).
 *
 * Not a CGAL translation unit: the parameterizers are reached through AutoUv.h.
 */
#include "hair/mapping/Atlas.h"

#include "hair/core/Error.h"
#include "hair/core/Parallel.h"
#include "hair/mapping/AutoUv.h"
#include "mapping/AtlasPacking.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <tuple>
#include <utility>

namespace hair
{
namespace
{
/// Lloyd iterations of a split; the partition hardly moves after a few.
constexpr int kLloydIterations = 4;
/// Weight of the centroid against the normal in a split's metric: compact parts, not strips.
constexpr double kPositionWeight = 3.0;
/// Passes of neighbour averaging of the normals the splitting metric and the normal bound use.
constexpr int kNormalSmoothing = 2;
/// Passes of the majority filter that moves a face to another part when two of its three
/// neighbours are there (saw-tooth borders become straight).
constexpr int kBorderSmoothing = 4;
/// Closed components of at least this many faces start in kFirstPartition parts.
constexpr std::size_t kFirstPartitionFaces = 1000;
constexpr std::size_t kFirstPartition = 6;
/// ARAP iterations per chart (most of its time is CGAL's setup, not the iterations).
constexpr int kArapIterations = 10;

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

/// Per-face data of the surface and its face adjacency across manifold edges.
struct SurfaceData
{
  std::vector<glm::dvec3> normal;       ///< unit; zero for a degenerate face
  std::vector<glm::dvec3> smoothNormal; ///< averaged over a few rings of neighbours
  std::vector<glm::dvec3> centroid;
  std::vector<double> area;
  /// The face across edge c (corner c → corner c + 1), or -1 on a border or non-manifold edge.
  std::vector<std::array<std::int32_t, 3>> neighbour;
  /// The index of that edge in the neighbour.
  std::vector<std::array<std::uint8_t, 3>> neighbourEdge;
};

SurfaceData analyse(const TriangleMesh& mesh)
{
  const std::size_t nf = mesh.faces.size();
  SurfaceData s;
  s.normal.assign(nf, glm::dvec3(0.0));
  s.centroid.assign(nf, glm::dvec3(0.0));
  s.area.assign(nf, 0.0);
  s.neighbour.assign(nf, { -1, -1, -1 });
  s.neighbourEdge.assign(nf, { 0, 0, 0 });
  for (std::size_t f = 0; f < nf; ++f)
  {
    const glm::dvec3 a(mesh.positions[mesh.faces[f][0]]);
    const glm::dvec3 b(mesh.positions[mesh.faces[f][1]]);
    const glm::dvec3 c(mesh.positions[mesh.faces[f][2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double length = glm::length(n);
    s.area[f] = 0.5 * length;
    s.normal[f] = length > 0.0 ? n / length : glm::dvec3(0.0);
    s.centroid[f] = (a + b + c) / 3.0;
  }
  // Edges sorted by their vertex pair: a pair used by exactly two faces in opposite directions
  // joins them; anything else (a border, a non-manifold or misoriented edge) joins nothing.
  struct HalfEdge
  {
    std::uint64_t key;
    std::uint32_t face;
    std::uint8_t edge;
    bool forward;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    for (std::uint8_t c = 0; c < 3; ++c)
    {
      const std::uint32_t a = mesh.faces[f][c];
      const std::uint32_t b = mesh.faces[f][(c + 1) % 3];
      const std::uint64_t key = (std::uint64_t{ std::min(a, b) } << 32) | std::max(a, b);
      edges.push_back({ key, static_cast<std::uint32_t>(f), c, a < b });
    }
  }
  std::sort(edges.begin(),
    edges.end(),
    [](const HalfEdge& x, const HalfEdge& y)
    { return std::tie(x.key, x.face, x.edge) < std::tie(y.key, y.face, y.edge); });
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key)
    {
      ++j;
    }
    if (j - i == 2 && edges[i].forward != edges[i + 1].forward &&
      edges[i].face != edges[i + 1].face)
    {
      const HalfEdge& x = edges[i];
      const HalfEdge& y = edges[i + 1];
      s.neighbour[x.face][x.edge] = static_cast<std::int32_t>(y.face);
      s.neighbourEdge[x.face][x.edge] = y.edge;
      s.neighbour[y.face][y.edge] = static_cast<std::int32_t>(x.face);
      s.neighbourEdge[y.face][y.edge] = x.edge;
    }
    i = j;
  }
  // The metric's normals, smoothed over the face's neighbourhood: a scanned surface's face normals
  // are noisy, and regions grown on them get jagged borders that waste texels and seam length.
  s.smoothNormal = s.normal;
  for (int pass = 0; pass < kNormalSmoothing; ++pass)
  {
    std::vector<glm::dvec3> next(nf, glm::dvec3(0.0));
    for (std::size_t f = 0; f < nf; ++f)
    {
      glm::dvec3 sum = s.area[f] * s.smoothNormal[f];
      for (const std::int32_t g : s.neighbour[f])
      {
        if (g >= 0)
        {
          sum += s.area[static_cast<std::size_t>(g)] * s.smoothNormal[static_cast<std::size_t>(g)];
        }
      }
      const double length = glm::length(sum);
      next[f] = length > 0.0 ? sum / length : s.normal[f];
    }
    s.smoothNormal = std::move(next);
  }
  return s;
}

/// Connected components over the adjacency, each ascending, ordered by their lowest face.
std::vector<std::vector<std::uint32_t>> components(const SurfaceData& s)
{
  const std::size_t nf = s.area.size();
  std::vector<char> seen(nf, 0);
  std::vector<std::vector<std::uint32_t>> out;
  for (std::size_t f = 0; f < nf; ++f)
  {
    if (seen[f])
    {
      continue;
    }
    std::vector<std::uint32_t> faces;
    std::vector<std::uint32_t> stack{ static_cast<std::uint32_t>(f) };
    seen[f] = 1;
    while (!stack.empty())
    {
      const std::uint32_t g = stack.back();
      stack.pop_back();
      faces.push_back(g);
      for (const std::int32_t n : s.neighbour[g])
      {
        if (n >= 0 && !seen[static_cast<std::size_t>(n)])
        {
          seen[static_cast<std::size_t>(n)] = 1;
          stack.push_back(static_cast<std::uint32_t>(n));
        }
      }
    }
    std::sort(faces.begin(), faces.end());
    out.push_back(std::move(faces));
  }
  return out;
}

/// Marks which faces belong to the region being worked on: one per thread, cleared after use.
class RegionMarks
{
public:
  /// Local index of every face of @p faces; the marks hold until the object dies.
  RegionMarks(const std::vector<std::uint32_t>& faces, std::size_t faceCount)
    : faces_(faces)
  {
    std::vector<std::int32_t>& local = marks();
    if (local.size() < faceCount)
    {
      local.assign(faceCount, -1);
    }
    for (std::size_t i = 0; i < faces.size(); ++i)
    {
      local[faces[i]] = static_cast<std::int32_t>(i);
    }
  }
  RegionMarks(const RegionMarks&) = delete;
  RegionMarks& operator=(const RegionMarks&) = delete;
  ~RegionMarks()
  {
    std::vector<std::int32_t>& local = marks();
    for (const std::uint32_t f : faces_)
    {
      local[f] = -1;
    }
  }
  /// Local index of face @p f, or -1 when it is not in the region.
  std::int32_t operator()(std::int32_t f) const
  {
    return f < 0 ? -1 : marks()[static_cast<std::size_t>(f)];
  }

private:
  static std::vector<std::int32_t>& marks()
  {
    thread_local std::vector<std::int32_t> local;
    return local;
  }
  const std::vector<std::uint32_t>& faces_;
};

/// A region as a mesh of its own: corners joined across its interior edges, so a surface
/// vertex where the region pinches becomes one vertex per fan.
struct LocalChart
{
  std::vector<std::uint32_t> faces;                 ///< surface faces, ascending
  std::vector<std::array<std::uint32_t, 3>> corner; ///< local vertex of each face corner
  std::vector<std::uint32_t> source;                ///< surface vertex of each local vertex
  std::vector<char> onBorder;                       ///< per local vertex
  std::vector<glm::dvec2> uv;                       ///< per local vertex, once flattened
  bool disk = false;
};

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

LocalChart buildLocal(const TriangleMesh& mesh,
  const SurfaceData& s,
  std::vector<std::uint32_t> faces)
{
  LocalChart chart;
  chart.faces = std::move(faces);
  const RegionMarks local(chart.faces, mesh.faces.size());
  const std::size_t n = chart.faces.size();
  std::vector<std::uint32_t> parent(3 * n);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto unite = [&](std::uint32_t a, std::uint32_t b)
  {
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a != b)
    {
      parent[std::max(a, b)] = std::min(a, b);
    }
  };
  std::size_t borderEdges = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint32_t f = chart.faces[i];
    for (std::uint32_t c = 0; c < 3; ++c)
    {
      const std::int32_t g = local(s.neighbour[f][c]);
      if (g < 0)
      {
        ++borderEdges;
        continue;
      }
      const auto e = static_cast<std::uint32_t>(s.neighbourEdge[f][c]);
      const auto lg = static_cast<std::uint32_t>(g);
      // Edge c of f runs a → b; edge e of g runs b → a.
      unite(static_cast<std::uint32_t>(3 * i) + c, 3 * lg + (e + 1) % 3);
      unite(static_cast<std::uint32_t>(3 * i) + (c + 1) % 3, 3 * lg + e);
    }
  }
  std::vector<std::uint32_t> id(3 * n, std::numeric_limits<std::uint32_t>::max());
  chart.corner.assign(n, { 0, 0, 0 });
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::uint32_t c = 0; c < 3; ++c)
    {
      const std::uint32_t root = findRoot(parent, static_cast<std::uint32_t>(3 * i) + c);
      if (id[root] == std::numeric_limits<std::uint32_t>::max())
      {
        id[root] = static_cast<std::uint32_t>(chart.source.size());
        chart.source.push_back(mesh.faces[chart.faces[i]][c]);
      }
      chart.corner[i][c] = id[root];
    }
  }
  // A disk: Euler characteristic 1 and one border loop.
  const std::size_t nv = chart.source.size();
  chart.onBorder.assign(nv, 0);
  std::vector<std::uint32_t> next(nv, std::numeric_limits<std::uint32_t>::max());
  bool manifoldBorder = true;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint32_t f = chart.faces[i];
    for (std::uint32_t c = 0; c < 3; ++c)
    {
      if (local(s.neighbour[f][c]) >= 0)
      {
        continue;
      }
      const std::uint32_t a = chart.corner[i][c];
      const std::uint32_t b = chart.corner[i][(c + 1) % 3];
      chart.onBorder[a] = 1;
      chart.onBorder[b] = 1;
      if (next[a] != std::numeric_limits<std::uint32_t>::max())
      {
        manifoldBorder = false;
      }
      next[a] = b;
    }
  }
  std::size_t loops = 0;
  std::vector<char> visited(nv, 0);
  for (std::size_t v = 0; v < nv && manifoldBorder; ++v)
  {
    if (next[v] == std::numeric_limits<std::uint32_t>::max() || visited[v])
    {
      continue;
    }
    ++loops;
    auto w = static_cast<std::uint32_t>(v);
    while (!visited[w])
    {
      visited[w] = 1;
      w = next[w];
      if (w == std::numeric_limits<std::uint32_t>::max())
      {
        manifoldBorder = false;
        break;
      }
    }
  }
  const long edges = static_cast<long>((3 * n + borderEdges) / 2);
  const long euler = static_cast<long>(nv) - edges + static_cast<long>(n);
  chart.disk = manifoldBorder && loops == 1 && euler == 1 && (3 * n + borderEdges) % 2 == 0;
  return chart;
}

/**
 * Splits a connected region into @p parts connected parts, as variational shape approximation
 * grows its regions: proxies (a normal and a centroid) seeded at faces far apart in the metric
 * |n − N|² + w |x − X|² / R² (R the region's radius), then Lloyd iterations of a flood from the
 * seeds (each face joins the proxy that reaches it first in the order of cost) and a refit of
 * the proxies; last, saw teeth are filed off the borders. Works on copies of the region's data,
 * contiguous, with neighbours as local indices.
 */
std::vector<std::vector<std::uint32_t>> partitionRegion(const TriangleMesh& mesh,
  const SurfaceData& s,
  const std::vector<std::uint32_t>& faces,
  std::size_t parts)
{
  const std::size_t n = faces.size();
  parts = std::min(parts, n);
  std::vector<std::array<std::int32_t, 3>> neighbour(n, { -1, -1, -1 });
  std::vector<glm::dvec3> normal(n, glm::dvec3(0.0));
  std::vector<glm::dvec3> centroid(n, glm::dvec3(0.0));
  std::vector<double> area(n, 0.0);
  glm::dvec3 normalSum(0.0);
  glm::dvec3 centroidSum(0.0);
  double areaSum = 0.0;
  {
    const RegionMarks local(faces, mesh.faces.size());
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::uint32_t f = faces[i];
      for (int c = 0; c < 3; ++c)
      {
        neighbour[i][c] = local(s.neighbour[f][c]);
      }
      normal[i] = s.smoothNormal[f];
      centroid[i] = s.centroid[f];
      area[i] = s.area[f];
      normalSum += area[i] * normal[i];
      centroidSum += area[i] * centroid[i];
      areaSum += area[i];
    }
  }
  const glm::dvec3 centre = areaSum > 0.0 ? centroidSum / areaSum : centroid[0];
  double spread = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const glm::dvec3 d = centroid[i] - centre;
    spread = std::max(spread, glm::dot(d, d));
  }
  const double inverseScale2 = spread > 0.0 ? 1.0 / spread : 0.0;
  const auto cost = [&](std::size_t i, const glm::dvec3& pn, const glm::dvec3& pc)
  {
    const glm::dvec3 dn = normal[i] - pn;
    const glm::dvec3 dx = centroid[i] - pc;
    return glm::dot(dn, dn) + kPositionWeight * glm::dot(dx, dx) * inverseScale2;
  };

  // Seeds: the face farthest from the region's mean, then each next the face farthest from the
  // seeds so far (farthest-point sampling in the metric).
  const double meanLength = glm::length(normalSum);
  const glm::dvec3 meanNormal = meanLength > 0.0 ? normalSum / meanLength : glm::dvec3(0.0);
  std::vector<std::uint32_t> seed;
  std::vector<double> nearest(n, std::numeric_limits<double>::max());
  {
    std::uint32_t best = 0;
    double bestCost = -1.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double c = cost(i, meanNormal, centre);
      if (c > bestCost)
      {
        bestCost = c;
        best = static_cast<std::uint32_t>(i);
      }
    }
    seed.push_back(best);
  }
  while (seed.size() < parts)
  {
    const std::uint32_t last = seed.back();
    std::uint32_t best = 0;
    double bestCost = -1.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      nearest[i] = std::min(nearest[i], cost(i, normal[last], centroid[last]));
      if (nearest[i] > bestCost)
      {
        bestCost = nearest[i];
        best = static_cast<std::uint32_t>(i);
      }
    }
    if (!(bestCost > 0.0))
    {
      // Every face coincides with a seed in the metric: take the lowest faces not yet seeds.
      for (std::uint32_t i = 0; i < n && seed.size() < parts; ++i)
      {
        if (std::find(seed.begin(), seed.end(), i) == seed.end())
        {
          seed.push_back(i);
        }
      }
      break;
    }
    seed.push_back(best);
  }
  std::vector<glm::dvec3> proxyNormal(parts);
  std::vector<glm::dvec3> proxyCentroid(parts);
  for (std::size_t p = 0; p < parts; ++p)
  {
    proxyNormal[p] = normal[seed[p]];
    proxyCentroid[p] = centroid[seed[p]];
  }

  struct Entry
  {
    double cost;
    std::uint32_t face;
    std::uint32_t proxy;
    bool operator>(const Entry& o) const
    {
      return std::tie(cost, face, proxy) > std::tie(o.cost, o.face, o.proxy);
    }
  };
  std::vector<std::uint32_t> label(n, 0);
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<Entry> heap;
  for (int iteration = 0; iteration <= kLloydIterations; ++iteration)
  {
    std::fill(label.begin(), label.end(), kNone);
    heap.clear();
    const auto push = [&](std::uint32_t i, std::uint32_t p)
    {
      for (const std::int32_t g : neighbour[i])
      {
        if (g >= 0 && label[static_cast<std::size_t>(g)] == kNone)
        {
          heap.push_back({ cost(static_cast<std::size_t>(g), proxyNormal[p], proxyCentroid[p]),
            static_cast<std::uint32_t>(g),
            p });
          std::push_heap(heap.begin(), heap.end(), std::greater<>());
        }
      }
    };
    for (std::uint32_t p = 0; p < parts; ++p)
    {
      label[seed[p]] = p;
    }
    for (std::uint32_t p = 0; p < parts; ++p)
    {
      push(seed[p], p);
    }
    while (!heap.empty())
    {
      std::pop_heap(heap.begin(), heap.end(), std::greater<>());
      const Entry e = heap.back();
      heap.pop_back();
      if (label[e.face] != kNone)
      {
        continue;
      }
      label[e.face] = e.proxy;
      push(e.face, e.proxy);
    }
    if (iteration == kLloydIterations)
    {
      break;
    }
    // Refit: each proxy to its part; its new seed the part's face closest to it.
    std::vector<glm::dvec3> nSum(parts, glm::dvec3(0.0));
    std::vector<glm::dvec3> cSum(parts, glm::dvec3(0.0));
    std::vector<double> aSum(parts, 0.0);
    for (std::size_t i = 0; i < n; ++i)
    {
      nSum[label[i]] += area[i] * normal[i];
      cSum[label[i]] += area[i] * centroid[i];
      aSum[label[i]] += area[i];
    }
    for (std::size_t p = 0; p < parts; ++p)
    {
      const double length = glm::length(nSum[p]);
      if (length > 0.0)
      {
        proxyNormal[p] = nSum[p] / length;
      }
      if (aSum[p] > 0.0)
      {
        proxyCentroid[p] = cSum[p] / aSum[p];
      }
    }
    std::vector<double> bestCost(parts, std::numeric_limits<double>::max());
    for (std::size_t i = 0; i < n; ++i)
    {
      const double c = cost(i, proxyNormal[label[i]], proxyCentroid[label[i]]);
      if (c < bestCost[label[i]])
      {
        bestCost[label[i]] = c;
        seed[label[i]] = static_cast<std::uint32_t>(i);
      }
    }
  }
  // Saw teeth off: a face with two neighbours in another part moves there. It had at most one
  // neighbour in its own part, so that part stays connected (and keeps its seed).
  std::vector<char> isSeed(n, 0);
  for (const std::uint32_t i : seed)
  {
    isSeed[i] = 1;
  }
  for (int pass = 0; pass < kBorderSmoothing; ++pass)
  {
    bool moved = false;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (isSeed[i])
      {
        continue;
      }
      const auto& nb = neighbour[i];
      for (int a = 0; a < 3; ++a)
      {
        const std::int32_t g = nb[a];
        const std::int32_t h = nb[(a + 1) % 3];
        if (g >= 0 && h >= 0 && label[static_cast<std::size_t>(g)] != label[i] &&
          label[static_cast<std::size_t>(g)] == label[static_cast<std::size_t>(h)])
        {
          label[i] = label[static_cast<std::size_t>(g)];
          moved = true;
          break;
        }
      }
    }
    if (!moved)
    {
      break;
    }
  }
  std::vector<std::vector<std::uint32_t>> out(parts);
  for (std::size_t i = 0; i < n; ++i)
  {
    out[label[i]].push_back(faces[i]);
  }
  return out;
}

/// Why a region is not (yet) a chart.
enum class Verdict
{
  Accepted,
  NotDisk,
  Cone,
  Solver,
  Folded,
  Overlapping,
  Stretched
};

/// The exact isometric layout of a single triangle, counter-clockwise.
std::vector<glm::dvec2> layOutTriangle(const TriangleMesh& mesh, std::uint32_t f)
{
  const glm::dvec3 a(mesh.positions[mesh.faces[f][0]]);
  const glm::dvec3 b(mesh.positions[mesh.faces[f][1]]);
  const glm::dvec3 c(mesh.positions[mesh.faces[f][2]]);
  const glm::dvec3 e1 = b - a;
  const glm::dvec3 e2 = c - a;
  const double l1 = glm::length(e1);
  if (!(l1 > 0.0))
  {
    const double l2 = glm::length(e2);
    return { glm::dvec2(0.0), glm::dvec2(0.0), glm::dvec2(l2, 0.0) };
  }
  const double along = glm::dot(e2, e1) / l1;
  const double across = glm::length(glm::cross(e1, e2)) / l1;
  return { glm::dvec2(0.0), glm::dvec2(l1, 0.0), glm::dvec2(along, across) };
}

double signedArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c)
{
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

/// True when two border segments cross properly (not merely touching at an end).
bool segmentsCross(const glm::dvec2& a,
  const glm::dvec2& b,
  const glm::dvec2& c,
  const glm::dvec2& d)
{
  const double d1 = signedArea(c, d, a);
  const double d2 = signedArea(c, d, b);
  const double d3 = signedArea(a, b, c);
  const double d4 = signedArea(a, b, d);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
    ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

/// True when a flattened chart without folds still covers some point twice: its border crosses
/// itself, or an interior vertex is wound around more than once.
bool overlapsItself(const LocalChart& chart)
{
  const std::size_t nv = chart.uv.size();
  std::vector<double> angle(nv, 0.0);
  for (const auto& t : chart.corner)
  {
    for (int c = 0; c < 3; ++c)
    {
      const glm::dvec2 p = chart.uv[t[c]];
      const glm::dvec2 u = chart.uv[t[(c + 1) % 3]] - p;
      const glm::dvec2 w = chart.uv[t[(c + 2) % 3]] - p;
      angle[t[c]] += std::atan2(std::abs(u.x * w.y - u.y * w.x), glm::dot(u, w));
    }
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (!chart.onBorder[v] && angle[v] > glm::two_pi<double>() + 1e-3)
    {
      return true;
    }
  }
  // Border segments in a uniform grid of cells about as large as a segment.
  std::vector<std::array<std::uint32_t, 2>> segments;
  std::vector<char> isBorderEdge;
  {
    // A border edge is used by one face only: count undirected local edges.
    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> edges; // lo, hi, a
    for (const auto& t : chart.corner)
    {
      for (int c = 0; c < 3; ++c)
      {
        const std::uint32_t a = t[c];
        const std::uint32_t b = t[(c + 1) % 3];
        edges.emplace_back(std::min(a, b), std::max(a, b), a);
      }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size();)
    {
      std::size_t j = i;
      while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
        std::get<1>(edges[j]) == std::get<1>(edges[i]))
      {
        ++j;
      }
      if (j - i == 1)
      {
        segments.push_back({ std::get<0>(edges[i]), std::get<1>(edges[i]) });
      }
      i = j;
    }
  }
  if (segments.size() < 4)
  {
    return false;
  }
  glm::dvec2 lo(std::numeric_limits<double>::max());
  glm::dvec2 hi(-std::numeric_limits<double>::max());
  double lengthSum = 0.0;
  for (const auto& sgm : segments)
  {
    lo = glm::min(lo, glm::min(chart.uv[sgm[0]], chart.uv[sgm[1]]));
    hi = glm::max(hi, glm::max(chart.uv[sgm[0]], chart.uv[sgm[1]]));
    lengthSum += glm::length(chart.uv[sgm[1]] - chart.uv[sgm[0]]);
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  const double cell = std::max(lengthSum / static_cast<double>(segments.size()), extent / 512.0);
  if (!(cell > 0.0))
  {
    return false;
  }
  const int columns = std::max(1, static_cast<int>((hi.x - lo.x) / cell) + 1);
  const int rows = std::max(1, static_cast<int>((hi.y - lo.y) / cell) + 1);
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(columns) * rows);
  for (std::uint32_t i = 0; i < segments.size(); ++i)
  {
    const glm::dvec2 a = chart.uv[segments[i][0]];
    const glm::dvec2 b = chart.uv[segments[i][1]];
    const glm::ivec2 c0 = glm::clamp(
      glm::ivec2((glm::min(a, b) - lo) / cell), glm::ivec2(0), glm::ivec2(columns - 1, rows - 1));
    const glm::ivec2 c1 = glm::clamp(
      glm::ivec2((glm::max(a, b) - lo) / cell), glm::ivec2(0), glm::ivec2(columns - 1, rows - 1));
    for (int y = c0.y; y <= c1.y; ++y)
    {
      for (int x = c0.x; x <= c1.x; ++x)
      {
        grid[static_cast<std::size_t>(y) * columns + x].push_back(i);
      }
    }
  }
  for (const auto& cellSegments : grid)
  {
    for (std::size_t i = 0; i < cellSegments.size(); ++i)
    {
      for (std::size_t j = i + 1; j < cellSegments.size(); ++j)
      {
        const auto& p = segments[cellSegments[i]];
        const auto& q = segments[cellSegments[j]];
        if (p[0] == q[0] || p[0] == q[1] || p[1] == q[0] || p[1] == q[1])
        {
          continue;
        }
        if (segmentsCross(chart.uv[p[0]], chart.uv[p[1]], chart.uv[q[0]], chart.uv[q[1]]))
        {
          return true;
        }
      }
    }
  }
  return false;
}

/// Orients a flattened chart counter-clockwise, scales it to its surface area and judges it.
Verdict judge(const TriangleMesh& mesh,
  const SurfaceData& s,
  LocalChart& chart,
  const AtlasParameters& parameters)
{
  double signedSum = 0.0;
  std::vector<double> uvArea(chart.faces.size());
  for (std::size_t i = 0; i < chart.faces.size(); ++i)
  {
    const auto& t = chart.corner[i];
    uvArea[i] = signedArea(chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]);
    signedSum += uvArea[i];
  }
  if (signedSum < 0.0)
  {
    for (glm::dvec2& p : chart.uv)
    {
      p.x = -p.x;
    }
    for (double& a : uvArea)
    {
      a = -a;
    }
    signedSum = -signedSum;
  }
  double surface = 0.0;
  for (std::size_t i = 0; i < chart.faces.size(); ++i)
  {
    surface += s.area[chart.faces[i]];
    if (s.area[chart.faces[i]] > 0.0 && !(uvArea[i] > 0.0))
    {
      return Verdict::Folded;
    }
  }
  if (!(signedSum > 0.0) || !(surface > 0.0))
  {
    return chart.faces.size() == 1 ? Verdict::Accepted : Verdict::Folded;
  }
  const double scale = std::sqrt(surface / signedSum);
  for (glm::dvec2& p : chart.uv)
  {
    p *= scale;
  }
  if (chart.faces.size() == 1)
  {
    return Verdict::Accepted;
  }
  // Sander's L2 stretch of texture → surface, area-weighted over the chart.
  double stretch2 = 0.0;
  for (std::size_t i = 0; i < chart.faces.size(); ++i)
  {
    const std::uint32_t f = chart.faces[i];
    if (!(s.area[f] > 0.0))
    {
      continue;
    }
    const auto& t = chart.corner[i];
    const glm::dvec2 p0 = chart.uv[t[0]];
    const glm::dvec2 p1 = chart.uv[t[1]];
    const glm::dvec2 p2 = chart.uv[t[2]];
    const glm::dvec3 q0(mesh.positions[mesh.faces[f][0]]);
    const glm::dvec3 q1(mesh.positions[mesh.faces[f][1]]);
    const glm::dvec3 q2(mesh.positions[mesh.faces[f][2]]);
    const double twice = 2.0 * uvArea[i] * scale * scale;
    const glm::dvec3 ss = (q0 * (p1.y - p2.y) + q1 * (p2.y - p0.y) + q2 * (p0.y - p1.y)) / twice;
    const glm::dvec3 st = (q0 * (p2.x - p1.x) + q1 * (p0.x - p2.x) + q2 * (p1.x - p0.x)) / twice;
    stretch2 += s.area[f] * 0.5 * (glm::dot(ss, ss) + glm::dot(st, st));
  }
  const double stretch = std::sqrt(stretch2 / surface);
  if (!(stretch <= parameters.maxStretch))
  {
    return Verdict::Stretched;
  }
  if (overlapsItself(chart))
  {
    return Verdict::Overlapping;
  }
  return Verdict::Accepted;
}

AutoUvMethod methodOf(AtlasFlattening flattening)
{
  return flattening == AtlasFlattening::Lscm ? AutoUvMethod::Lscm : AutoUvMethod::Arap;
}

/// A region being worked on in one level of the splitting.
struct Work
{
  LocalChart chart;
  Verdict verdict = Verdict::Accepted;
  bool needsFlattening = false;
  std::vector<std::vector<std::uint32_t>> halves;
};
} // namespace

std::optional<AtlasFlattening> parseAtlasFlattening(const std::string& name)
{
  if (name == "arap")
  {
    return AtlasFlattening::Arap;
  }
  if (name == "lscm")
  {
    return AtlasFlattening::Lscm;
  }
  return std::nullopt;
}

const char* atlasFlatteningName(AtlasFlattening flattening)
{
  return flattening == AtlasFlattening::Lscm ? "lscm" : "arap";
}

void validateAtlasParameters(const AtlasParameters& p, const std::string& source)
{
  const std::string where = source.empty() ? std::string("atlas: ") : source + ": atlas: ";
  if (!(p.maxStretch >= 1.0f) || !std::isfinite(p.maxStretch))
  {
    throw Error(where + "max_stretch must be at least 1 (1 is an isometry), not " +
      std::to_string(p.maxStretch));
  }
  if (!(p.maxNormalAngle > 0.0f && p.maxNormalAngle <= 180.0f))
  {
    throw Error(where + "max_normal_angle must be in (0, 180] degrees, not " +
      std::to_string(p.maxNormalAngle));
  }
  if (p.resolution < 16 || p.resolution > 16384)
  {
    throw Error(
      where + "resolution " + std::to_string(p.resolution) + " is outside [16, 16384] texels");
  }
  if (p.gutter < 1 || p.gutter > 64 || 4 * p.gutter >= p.resolution)
  {
    throw Error(where + "gutter " + std::to_string(p.gutter) +
      " must be between 1 and 64 texels and below a quarter of the resolution");
  }
}

Atlas computeAtlas(const TriangleMesh& surface,
  const AtlasParameters& parameters,
  AtlasReport* report,
  int threads)
{
  const auto start = std::chrono::steady_clock::now();
  validateMesh(surface, "atlas");
  validateAtlasParameters(parameters, "");
  if (surface.faces.empty())
  {
    throw Error("atlas: the mesh has no faces");
  }
  AtlasReport r;
  const SurfaceData s = analyse(surface);
  const AutoUvMethod method = methodOf(parameters.flattening);

  std::vector<LocalChart> charts;
  std::vector<std::vector<std::uint32_t>> regions;
  {
    const auto start0 = std::chrono::steady_clock::now();
    // A closed component is never one chart, and a sphere needs six under the normal bound (a
    // cube's faces): large ones start in six parts at once rather than in three levels of halves.
    for (std::vector<std::uint32_t>& component : components(s))
    {
      const bool closed = std::all_of(component.begin(),
        component.end(),
        [&](std::uint32_t f)
        { return s.neighbour[f][0] >= 0 && s.neighbour[f][1] >= 0 && s.neighbour[f][2] >= 0; });
      if (closed && component.size() >= kFirstPartitionFaces)
      {
        ++r.splits;
        ++r.splitsBy[static_cast<std::size_t>(Verdict::NotDisk)];
        for (std::vector<std::uint32_t>& part :
          partitionRegion(surface, s, component, kFirstPartition))
        {
          regions.push_back(std::move(part));
        }
      }
      else
      {
        regions.push_back(std::move(component));
      }
    }
    r.chartingMs += millisecondsSince(start0);
  }
  while (!regions.empty())
  {
    std::vector<Work> work(regions.size());
    // Topology and normal cone.
    auto phase = std::chrono::steady_clock::now();
    parallelFor(regions.size(),
      threads,
      [&](std::size_t i)
      {
        Work& w = work[i];
        w.chart = buildLocal(surface, s, std::move(regions[i]));
        const std::vector<std::uint32_t>& faces = w.chart.faces;
        const double cone = std::cos(glm::radians(static_cast<double>(parameters.maxNormalAngle)));
        if (faces.size() == 1)
        {
          w.chart.uv = layOutTriangle(surface, faces[0]);
          return;
        }
        if (!w.chart.disk)
        {
          w.verdict = Verdict::NotDisk;
          return;
        }
        glm::dvec3 normalSum(0.0);
        for (const std::uint32_t f : faces)
        {
          normalSum += s.area[f] * s.smoothNormal[f];
        }
        const double length = glm::length(normalSum);
        const glm::dvec3 mean = length > 0.0 ? normalSum / length : glm::dvec3(0.0);
        for (const std::uint32_t f : faces)
        {
          if (s.area[f] > 0.0 && glm::dot(s.smoothNormal[f], mean) < cone)
          {
            w.verdict = Verdict::Cone;
            return;
          }
        }
        w.needsFlattening = true;
      });
    r.chartingMs += millisecondsSince(phase);

    // Flattening (CGAL).
    phase = std::chrono::steady_clock::now();
    parallelFor(regions.size(),
      threads,
      [&](std::size_t i)
      {
        Work& w = work[i];
        if (!w.needsFlattening)
        {
          return;
        }
        TriangleMesh local;
        local.positions.assign(w.chart.source.size(), glm::vec3(0.0f));
        for (std::size_t v = 0; v < w.chart.source.size(); ++v)
        {
          local.positions[v] = surface.positions[w.chart.source[v]];
        }
        local.faces = w.chart.corner;
        try
        {
          try
          {
            w.chart.uv = flattenDisk(local, method, kArapIterations);
          }
          catch (const Error&)
          {
            if (method != AutoUvMethod::Arap)
            {
              throw;
            }
            // ARAP's solver fails on a few charts LSCM flattens: judge LSCM's layout instead.
            w.chart.uv = flattenDisk(local, AutoUvMethod::Lscm);
          }
        }
        catch (const Error&)
        {
          w.verdict = Verdict::Solver;
        }
      });
    r.flatteningMs += millisecondsSince(phase);

    // Judging, and splitting what failed.
    phase = std::chrono::steady_clock::now();
    parallelFor(regions.size(),
      threads,
      [&](std::size_t i)
      {
        Work& w = work[i];
        if (w.verdict == Verdict::Accepted)
        {
          w.verdict = judge(surface, s, w.chart, parameters);
        }
        if (w.verdict != Verdict::Accepted)
        {
          w.halves = partitionRegion(surface, s, w.chart.faces, 2);
        }
      });
    r.chartingMs += millisecondsSince(phase);

    std::vector<std::vector<std::uint32_t>> next;
    for (Work& w : work)
    {
      r.flattened += w.needsFlattening ? 1 : 0;
      if (w.verdict == Verdict::Accepted)
      {
        charts.push_back(std::move(w.chart));
      }
      else
      {
        ++r.splits;
        ++r.splitsBy[static_cast<std::size_t>(w.verdict)];
        for (std::vector<std::uint32_t>& part : w.halves)
        {
          next.push_back(std::move(part));
        }
      }
    }
    regions = std::move(next);
  }

  // Packing.
  const auto packStart = std::chrono::steady_clock::now();
  std::vector<atlas::PackChart> pack(charts.size());
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    pack[c].uv = charts[c].uv;
    pack[c].faces = charts[c].corner;
  }
  const atlas::Packing packing = atlas::packCharts(pack, parameters.resolution, parameters.gutter);
  r.packingMs = millisecondsSince(packStart);

  // The mesh: one vertex per chart vertex, faces in the surface's order.
  Atlas out;
  out.parameters = parameters;
  out.charts = static_cast<std::uint32_t>(charts.size());
  const std::vector<glm::vec3> normals =
    surface.hasNormals() ? surface.normals : computeVertexNormals(surface);
  TriangleMesh& mesh = out.mesh;
  mesh.faces.assign(surface.faces.size(), { 0, 0, 0 });
  std::vector<std::uint32_t> chartOf(surface.faces.size(), 0);
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (std::size_t v = 0; v < charts[c].source.size(); ++v)
    {
      mesh.positions.push_back(surface.positions[charts[c].source[v]]);
      mesh.normals.push_back(normals[charts[c].source[v]]);
      mesh.uvs.emplace_back(packing.uv[c][v]);
    }
    for (std::size_t i = 0; i < charts[c].faces.size(); ++i)
    {
      const std::uint32_t f = charts[c].faces[i];
      chartOf[f] = static_cast<std::uint32_t>(c);
      for (int k = 0; k < 3; ++k)
      {
        mesh.faces[f][k] = base + charts[c].corner[i][k];
      }
    }
  }
  for (std::size_t f = 0; f < surface.faces.size(); ++f)
  {
    for (const std::int32_t g : s.neighbour[f])
    {
      if (g > static_cast<std::int32_t>(f) && chartOf[static_cast<std::size_t>(g)] != chartOf[f])
      {
        ++r.seamEdges;
      }
    }
  }
  r.charts = charts.size();
  r.texelsPerArea = packing.texelsPerUnitLength * packing.texelsPerUnitLength;
  r.packedShare = packing.packedShare;
  r.totalMs = millisecondsSince(start);
  if (report != nullptr)
  {
    *report = r;
  }
  return out;
}

bool atlasFits(const Atlas& atlas, const TriangleMesh& surface)
{
  const TriangleMesh& a = atlas.mesh;
  if (a.faces.size() != surface.faces.size() || !a.hasUVs() || surface.faces.empty())
  {
    return false;
  }
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : surface.positions)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const float tolerance = 1e-5f * glm::length(hi - lo);
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> source(a.positions.size(), kNone);
  for (std::size_t f = 0; f < a.faces.size(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::uint32_t v = a.faces[f][c];
      const std::uint32_t w = surface.faces[f][c];
      if (v >= a.positions.size() || w >= surface.positions.size())
      {
        return false;
      }
      if (source[v] != kNone && source[v] != w)
      {
        return false; // one atlas vertex on two surface vertices
      }
      source[v] = w;
      if (glm::length(a.positions[v] - surface.positions[w]) > tolerance ||
        !std::isfinite(a.uvs[v].x) || !std::isfinite(a.uvs[v].y))
      {
        return false;
      }
    }
  }
  return true;
}

TriangleMesh atlasGrowthMesh(const Atlas& atlas, const TriangleMesh& surface)
{
  if (!atlasFits(atlas, surface))
  {
    throw Error("atlas: made for another surface (" + std::to_string(atlas.mesh.faces.size()) +
      " faces; this one has " + std::to_string(surface.faces.size()) + ")");
  }
  const std::vector<glm::vec3> normals =
    surface.hasNormals() ? surface.normals : computeVertexNormals(surface);
  TriangleMesh out;
  out.faces = atlas.mesh.faces;
  out.uvs = atlas.mesh.uvs;
  out.positions = atlas.mesh.positions;
  out.normals.assign(out.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
  for (std::size_t f = 0; f < out.faces.size(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      out.positions[out.faces[f][c]] = surface.positions[surface.faces[f][c]];
      out.normals[out.faces[f][c]] = normals[surface.faces[f][c]];
    }
  }
  return out;
}

std::vector<std::uint32_t> atlasChartOfFace(const TriangleMesh& atlasMesh)
{
  std::vector<std::uint32_t> parent(atlasMesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& f : atlasMesh.faces)
  {
    for (int c = 1; c < 3; ++c)
    {
      const std::uint32_t a = findRoot(parent, f[0]);
      const std::uint32_t b = findRoot(parent, f[c]);
      if (a != b)
      {
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::vector<std::uint32_t> label(
    atlasMesh.positions.size(), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint32_t> out(atlasMesh.faces.size());
  std::uint32_t charts = 0;
  for (std::size_t f = 0; f < atlasMesh.faces.size(); ++f)
  {
    const std::uint32_t root = findRoot(parent, atlasMesh.faces[f][0]);
    if (label[root] == std::numeric_limits<std::uint32_t>::max())
    {
      label[root] = charts++;
    }
    out[f] = label[root];
  }
  return out;
}

std::vector<std::array<glm::vec2, 2>> atlasBorderSegments(const TriangleMesh& atlasMesh)
{
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * atlasMesh.faces.size());
  for (const auto& f : atlasMesh.faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::uint32_t a = f[c];
      const std::uint32_t b = f[(c + 1) % 3];
      keys.push_back((std::uint64_t{ std::min(a, b) } << 32) | std::max(a, b));
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::array<glm::vec2, 2>> out;
  for (std::size_t i = 0; i < keys.size();)
  {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i])
    {
      ++j;
    }
    if (j - i == 1 && atlasMesh.hasUVs())
    {
      const auto a = static_cast<std::uint32_t>(keys[i] >> 32);
      const auto b = static_cast<std::uint32_t>(keys[i] & 0xffffffffu);
      out.push_back({ atlasMesh.uvs[a], atlasMesh.uvs[b] });
    }
    i = j;
  }
  return out;
}
} // namespace hair
