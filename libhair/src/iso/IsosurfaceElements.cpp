/**
 * @file IsosurfaceElements.cpp
 * @brief Isosurfaces of unstructured finite elements: marching tetrahedra, (collapsed)
 * trilinear hexahedra, and higher-order elements subdivided in their parameter cube until every
 * sub-cell's topology is decided (Bernstein bounds), with shared faces computed canonically.
 *
 * Work runs in fixed blocks of elements (so the result does not depend on the thread count):
 *  1. each higher-order element finds the subdivision depth it needs;
 *  2. every element face and edge takes the deepest depth of the elements around it;
 *  3. each block extracts its elements, vertices on element faces and edges keyed by the
 *     face or edge and the sub-segment they lie on;
 *  4. the blocks are merged in order, vertices with equal keys made one.
 */
#include "hair/iso/Isosurface.h"

#include "iso/ElementBasis.h"
#include "iso/IsosurfaceCell.h"
#include "iso/IsosurfaceEmit.h"

#include "hair/core/Error.h"
#include "hair/core/Parallel.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace hair
{
namespace
{
using detail::CellForm;
using detail::Face;
using detail::kCorner;
using detail::kEdgeCorners;
using detail::kFaceCorners;
using detail::kMaxCoefficients;
using detail::kMaxN;
using detail::Shape;

/// Sub-cell coordinates are integers on a lattice of kSpan steps per element axis.
constexpr int kLevels = 8;
constexpr int kSpan = 1 << kLevels;
constexpr std::size_t kBlock = 512;

/// A non-negative int index as a container index.
constexpr std::size_t toIndex(int i)
{
  return static_cast<std::size_t>(i);
}

// ---- Vertex keys, blocks and the merge ------------------------------------------------------

enum Kind : std::uint64_t
{
  kLinearEdge = 0, ///< a linear element's edge: a = (lo << 32) | hi
  kEdge = 1,       ///< a sub-segment of a higher-order element's edge: a = (lo << 32) | hi
  kFace = 2,       ///< a sub-segment inside an element face: a = the face's number
  kInterior = 3,   ///< inside one element: a = the element; never shared
};

struct VertexKey
{
  std::uint64_t a = 0;
  std::uint64_t b = 0;
  bool operator==(const VertexKey&) const = default;
};

struct KeyHash
{
  std::size_t operator()(const VertexKey& k) const noexcept
  {
    std::uint64_t h = k.a * 0x9E3779B97F4A7C15ull;
    h ^= k.b + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
    h *= 0xBF58476D1CE4E5B9ull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

VertexKey makeKey(Kind kind, std::uint64_t a, std::uint64_t code)
{
  return { a, (static_cast<std::uint64_t>(kind) << 62) | code };
}

struct LocalVertex
{
  glm::vec3 position{ 0.0f };
  glm::vec3 normal{ 0.0f };
  float carried = 0.0f;
  bool shared = false;
  VertexKey key;
  /// Higher-order elements: where the vertex lies on its entity: (t, ·, ·) on an edge in the
  /// edge's direction, (u, v, ·) on a face in its canonical frame, the cube parameter inside.
  glm::dvec3 where{ 0.0 };
};

/// A crossing vertex, its parameter in the element's cube, and where its unit sub-segment of
/// the finest lattice starts along the edge's axis.
struct Crossing
{
  std::uint32_t vertex = 0;
  glm::dvec3 cube{ 0.0 };
  int start = 0;
};

/// The output of one block of elements.
struct Piece
{
  std::vector<LocalVertex> vertices;
  std::vector<Face> faces;
  std::unordered_map<VertexKey, std::uint32_t, KeyHash> index;
  IsosurfaceReport report;

  /// The vertex of @p key, made by @p make() the first time.
  template<class Make>
  std::uint32_t keyed(const VertexKey& key, Make&& make)
  {
    const auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(vertices.size()));
    if (inserted)
    {
      LocalVertex v = make();
      v.key = key;
      v.shared = (key.b >> 62) != kInterior;
      vertices.push_back(v);
    }
    return it->second;
  }
  std::uint32_t add(const LocalVertex& v)
  {
    vertices.push_back(v);
    vertices.back().shared = false;
    return static_cast<std::uint32_t>(vertices.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c)
  {
    if (a != b && b != c && a != c)
    {
      faces.push_back({ a, b, c });
    }
  }
};

glm::vec3 unit(const glm::dvec3& v)
{
  return detail::unitOrZero(v);
}

// ---- Shared context ---------------------------------------------------------------------------

using FaceKey = std::array<std::uint32_t, 4>;

struct FaceKeyHash
{
  std::size_t operator()(const FaceKey& k) const noexcept
  {
    std::uint64_t h = 0x84222325CBF29CE4ull;
    for (const std::uint32_t v : k)
    {
      h = (h ^ v) * 0x100000001B3ull;
    }
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// A lattice point of an element's parameter cube, coordinates in [0, kSpan].
using Point = std::array<int, 3>;

std::uint32_t pack(const Point& p)
{
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 9) |
    (static_cast<std::uint32_t>(p[2]) << 18);
}

/// A sub-cell of the cube: its lowest corner and level (side kSpan >> level).
std::uint32_t nodeKey(const Point& origin, int level)
{
  return pack(origin) | (static_cast<std::uint32_t>(level) << 27);
}

/// A higher-order element's sub-cells: the leaves its surface may cross, and the cells divided.
struct Tree
{
  struct Leaf
  {
    Point origin{};
    int level = 0;
    bool decided = false;
    int axis = -1; ///< an axis along which the field is monotone in the leaf
  };
  std::vector<Leaf> leaves;
  std::unordered_map<std::uint32_t, std::uint32_t> leafIndex;
  std::unordered_set<std::uint32_t> divided;
  std::size_t undecided = 0;
  int deepest = 0;
};

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

/// An element face and the faces of the sub-cells its (up to two) elements have on it, as
/// squares (u, v, size) in the face's canonical frame.
struct FaceRecord
{
  std::uint32_t id = 0;
  std::size_t element[2] = { kNone, kNone };
  std::vector<std::array<int, 3>> squares[2];
};

using SharedFaces = std::unordered_map<FaceKey, FaceRecord, FaceKeyHash>;

struct Context
{
  const ElementMesh& mesh;
  float iso;
  const std::vector<float>* carry;
  int minDepth;
  int maxDepth;
  std::vector<int> orders; // per cell
  std::vector<Tree> trees; // per cell: higher-order elements' sub-cells
  SharedFaces faces;

  double value(std::uint32_t node) const
  {
    return static_cast<double>(mesh.values[node]) - static_cast<double>(iso);
  }
  double carried(std::uint32_t node) const
  {
    return carry != nullptr ? static_cast<double>((*carry)[node]) : 0.0;
  }
};

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
  const std::uint32_t lo = std::min(a, b);
  const std::uint32_t hi = std::max(a, b);
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

// ---- Linear tetrahedra --------------------------------------------------------------------

/// Even permutations putting each vertex first (the lone vertex of a 1–3 split) and each pair
/// first (a 2–2 split): they keep the tetrahedron's orientation.
constexpr int kLoneFirst[4][4] = { { 0, 1, 2, 3 }, { 1, 0, 3, 2 }, { 2, 0, 1, 3 }, { 3, 0, 2, 1 } };
constexpr int kPairFirst[6][4] = { { 0, 1, 2, 3 },
  { 0, 2, 3, 1 },
  { 0, 3, 1, 2 },
  { 1, 2, 0, 3 },
  { 1, 3, 2, 0 },
  { 2, 3, 0, 1 } };

/// The vertex where a linear edge (nodes a, b, values of opposite signs) crosses the level: by
/// linear interpolation from the lower node, so every element of the edge gets it bit for bit.
LocalVertex linearCrossing(const Context& ctx, std::uint32_t a, std::uint32_t b, double& t)
{
  const std::uint32_t lo = std::min(a, b);
  const std::uint32_t hi = std::max(a, b);
  const double dl = ctx.value(lo);
  const double dh = ctx.value(hi);
  t = dl / (dl - dh);
  LocalVertex v;
  v.position = glm::vec3(ctx.mesh.nodes[lo] + t * (ctx.mesh.nodes[hi] - ctx.mesh.nodes[lo]));
  v.carried = static_cast<float>(ctx.carried(lo) + t * (ctx.carried(hi) - ctx.carried(lo)));
  if (a != lo)
  {
    t = 1.0 - t; // the parameter from a
  }
  return v;
}

void extractTet(const Context& ctx, std::span<const std::uint32_t> cell, Piece& piece)
{
  std::uint32_t id[4];
  double d[4];
  int mask = 0;
  for (int i = 0; i < 4; ++i)
  {
    id[i] = cell[static_cast<std::size_t>(i)];
    d[i] = ctx.value(id[i]);
    mask |= d[i] >= 0.0 ? 1 << i : 0;
  }
  if (mask == 0 || mask == 15)
  {
    return;
  }
  ++piece.report.activeCells;
  ++piece.report.elements;
  const glm::dvec3* x[4];
  for (int i = 0; i < 4; ++i)
  {
    x[i] = &ctx.mesh.nodes[id[i]];
  }
  const glm::dmat3 edges(*x[1] - *x[0], *x[2] - *x[0], *x[3] - *x[0]);
  const bool flip = glm::determinant(edges) < 0.0;
  // ∇f: edgesᵀ g = (d1 − d0, d2 − d0, d3 − d0).
  const glm::dvec3 g =
    glm::inverse(glm::transpose(edges)) * glm::dvec3(d[1] - d[0], d[2] - d[0], d[3] - d[0]);
  const glm::vec3 normal = -unit(g);
  const auto crossing = [&](int a, int b)
  {
    return piece.keyed(makeKey(kLinearEdge, edgeKey(id[a], id[b]), 0),
      [&]
      {
        double t = 0.0;
        LocalVertex v = linearCrossing(ctx, id[a], id[b], t);
        v.normal = normal;
        return v;
      });
  };
  // Wound with the normal towards lower values for a positive tetrahedron, reversed if not.
  const auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
  {
    if (flip)
    {
      piece.triangle(c, b, a);
    }
    else
    {
      piece.triangle(a, b, c);
    }
  };
  const int inside = std::popcount(static_cast<unsigned>(mask));
  if (inside == 1 || inside == 3)
  {
    int lone = 0;
    for (int i = 0; i < 4; ++i)
    {
      if ((((mask >> i) & 1) != 0) == (inside == 1))
      {
        lone = i;
      }
    }
    const int* o = kLoneFirst[lone];
    const std::uint32_t a = crossing(o[0], o[1]);
    const std::uint32_t b = crossing(o[0], o[2]);
    const std::uint32_t c = crossing(o[0], o[3]);
    // (a, b, c) faces away from the lone vertex: towards lower values if it is the inside one.
    if (inside == 1)
    {
      emit(a, b, c);
    }
    else
    {
      emit(c, b, a);
    }
    return;
  }
  int pair = 0;
  for (int k = 0; k < 6; ++k)
  {
    if (((mask >> kPairFirst[k][0]) & 1) != 0 && ((mask >> kPairFirst[k][1]) & 1) != 0)
    {
      pair = k;
    }
  }
  const int* o = kPairFirst[pair]; // inside o[0], o[1]; outside o[2], o[3]
  const std::uint32_t ac = crossing(o[0], o[2]);
  const std::uint32_t ad = crossing(o[0], o[3]);
  const std::uint32_t bd = crossing(o[1], o[3]);
  const std::uint32_t bc = crossing(o[1], o[2]);
  // The quadrilateral (ac, ad, bd, bc), split along its shorter diagonal (both lie inside the
  // tetrahedron, so no neighbour draws either).
  const auto& v = piece.vertices;
  const float first = glm::distance(v[ac].position, v[bd].position);
  const float second = glm::distance(v[ad].position, v[bc].position);
  if (first <= second)
  {
    emit(ac, ad, bd);
    emit(ac, bd, bc);
  }
  else
  {
    emit(ac, ad, bc);
    emit(ad, bd, bc);
  }
}

// ---- Trilinear (collapsed) hexahedra ----------------------------------------------------------

void extractTrilinear(const Context& ctx,
  std::span<const std::uint32_t> cell,
  const CellForm& form,
  Piece& piece)
{
  std::uint32_t c[8];
  float d[8];
  int caseIndex = 0;
  for (int i = 0; i < 8; ++i)
  {
    c[i] = cell[static_cast<std::size_t>(form.corners[static_cast<std::size_t>(i)])];
    d[i] = ctx.mesh.values[c[i]] - ctx.iso;
    caseIndex |= d[i] >= 0.0f ? 1 << i : 0;
  }
  if (caseIndex == 0 || caseIndex == 255)
  {
    return;
  }
  ++piece.report.elements;
  glm::dvec3 x[8];
  double carried[8];
  for (int i = 0; i < 8; ++i)
  {
    x[i] = ctx.mesh.nodes[c[i]];
    carried[i] = ctx.carried(c[i]);
  }
  // Wedges and pyramids: the map is singular on the collapsed corners; normals are taken just
  // inside.
  const bool collapsed = form.corners[2] == form.corners[3] || form.corners[4] == form.corners[5];
  glm::dmat3 jacobian;
  detail::mapPoint(x, glm::dvec3(0.5), &jacobian);
  const bool flip = glm::determinant(jacobian) < 0.0;
  const auto normalAt = [&](glm::dvec3 p)
  {
    if (collapsed)
    {
      p = glm::dvec3(0.5) + (p - glm::dvec3(0.5)) * (1.0 - 1e-6);
    }
    return detail::elementNormal(x, d, p);
  };
  const auto carriedAt = [&](const glm::dvec3& p)
  {
    double v = 0.0;
    for (int i = 0; i < 8; ++i)
    {
      v += (kCorner[i][0] != 0 ? p.x : 1.0 - p.x) * (kCorner[i][1] != 0 ? p.y : 1.0 - p.y) *
        (kCorner[i][2] != 0 ? p.z : 1.0 - p.z) * carried[i];
    }
    return static_cast<float>(v);
  };
  std::uint32_t ev[12] = {};
  for (int e = 0; e < 12; ++e)
  {
    const int a = kEdgeCorners[e][0];
    const int b = kEdgeCorners[e][1];
    if ((d[a] >= 0.0f) == (d[b] >= 0.0f))
    {
      continue;
    }
    ev[e] = piece.keyed(makeKey(kLinearEdge, edgeKey(c[a], c[b]), 0),
      [&]
      {
        double t = 0.0;
        LocalVertex v = linearCrossing(ctx, c[a], c[b], t);
        const glm::dvec3 pa(kCorner[a][0], kCorner[a][1], kCorner[a][2]);
        const glm::dvec3 pb(kCorner[b][0], kCorner[b][1], kCorner[b][2]);
        v.normal = normalAt(pa + t * (pb - pa));
        return v;
      });
  }
  const auto newVertex = [&](const glm::dvec3& p)
  {
    LocalVertex v;
    v.position = glm::vec3(detail::mapPoint(x, p, nullptr));
    v.normal = normalAt(p);
    v.carried = carriedAt(p);
    return piece.add(v);
  };
  const std::size_t before = piece.faces.size();
  detail::emitCell(d, caseIndex, ev, flip, true, newVertex, piece.faces, piece.report);
  // Collapsed edges give two crossings one vertex: drop the triangles that degenerate.
  if (collapsed)
  {
    piece.faces.erase(std::remove_if(piece.faces.begin() + static_cast<std::ptrdiff_t>(before),
                        piece.faces.end(),
                        [](const Face& f) { return f[0] == f[1] || f[1] == f[2] || f[0] == f[2]; }),
      piece.faces.end());
  }
}

// ---- Higher-order elements ----------------------------------------------------------------

/// The other two axes of @p axis, in increasing order.
constexpr int kOther[3][2] = { { 1, 2 }, { 0, 2 }, { 0, 1 } };

/// Leaf face f of kFaceCorners as (axis, side).
constexpr int kLeafFaceAxis[6] = { 2, 2, 1, 1, 0, 0 };
constexpr int kLeafFaceSide[6] = { 0, 1, 0, 1, 0, 1 };

struct FaceBetween
{
  int face[12][12];
  FaceBetween()
  {
    for (auto& row : face)
    {
      for (int& f : row)
      {
        f = -1;
      }
    }
    for (int f = 0; f < 6; ++f)
    {
      int edges[4];
      for (int j = 0; j < 4; ++j)
      {
        const int a = kFaceCorners[f][j];
        const int b = kFaceCorners[f][(j + 1) % 4];
        for (int e = 0; e < 12; ++e)
        {
          if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) ||
            (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
          {
            edges[j] = e;
          }
        }
      }
      for (const int e1 : edges)
      {
        for (const int e2 : edges)
        {
          if (e1 != e2)
          {
            face[e1][e2] = f;
          }
        }
      }
    }
  }
};

const FaceBetween& faceBetween()
{
  static const FaceBetween table;
  return table;
}

/// Is the bilinear saddle of a face with corners d0..d3 (in order around it, d0 and d2 of one
/// sign, d1 and d3 of the other) inside? Symmetric in the corners, so both sides agree.
bool saddleInside(double d0, double d1, double d2, double d3)
{
  const bool firstInside = d0 >= 0.0;
  const double p02 = d0 * d2;
  const double p13 = d1 * d3;
  return firstInside ? p02 >= p13 : p13 >= p02;
}

/// Is @p v one-signed (all above @p eps, or all below −eps, zeros within eps allowed if some
/// value is clearly of that sign)?
struct Range
{
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v)
  {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  /// Ties count as inside: coefficients all ≥ 0 make f ≥ 0, wholly inside, even where the
  /// level set touches (a field whose level set lies in a face is no crossing of it).
  bool strictlyOneSigned(double eps) const { return lo >= 0.0 || hi < -eps; }
  bool monotone(double eps) const { return (lo >= -eps && hi > eps) || (hi <= eps && lo < -eps); }
};

/// Sign changes of the Bernstein coefficients c[0..p] (zeros within eps skipped): an upper
/// bound on the number of roots in [0, 1], of the same parity.
int signChanges(const double* c, int p, double eps)
{
  int changes = 0;
  int last = 0;
  for (int t = 0; t <= p; ++t)
  {
    const int sign = c[t] > eps ? 1 : c[t] < -eps ? -1 : 0;
    if (sign != 0)
    {
      changes += last != 0 && sign != last ? 1 : 0;
      last = sign;
    }
  }
  return changes;
}

/// Whether the Bernstein polynomial c[0..p] has at most one root in [0, 1]: Descartes' bound,
/// sharpened by halving the interval (de Casteljau) where it allows two or more, so that a
/// line passing close to the level set without reaching it is not mistaken for a double
/// crossing. Undecided after 30 halvings (roots closer than 1e-9): no.
bool atMostOneRoot(const double* c, int p, double eps, int budget = 30)
{
  int roots = 0;
  struct Span
  {
    double c[kMaxN];
    int depth;
  };
  Span stack[64];
  int top = 0;
  Span first{};
  std::copy(c, c + p + 1, first.c);
  first.depth = 0;
  stack[top++] = first;
  while (top > 0)
  {
    const Span span = stack[--top];
    const int changes = signChanges(span.c, p, eps);
    if (changes == 0)
    {
      continue;
    }
    if (changes == 1)
    {
      if (++roots > 1)
      {
        return false;
      }
      continue;
    }
    if (span.depth >= budget || top + 2 > 64)
    {
      return false;
    }
    // Halve: de Casteljau at 1/2.
    double w[kMaxN];
    std::copy(span.c, span.c + p + 1, w);
    Span lower{};
    Span upper{};
    lower.depth = upper.depth = span.depth + 1;
    lower.c[0] = w[0];
    upper.c[p] = w[p];
    for (int r = 1; r <= p; ++r)
    {
      for (int i = 0; i + r <= p; ++i)
      {
        w[i] = 0.5 * (w[i] + w[i + 1]);
      }
      lower.c[r] = w[0];
      upper.c[p - r] = w[p - r];
    }
    stack[top++] = upper;
    stack[top++] = lower;
  }
  return true;
}

struct Verdict
{
  bool inactive = false;
  bool decided = false;
  bool graph = false; ///< monotone along an axis, at most one crossing on every edge
  int axis = -1;      ///< an axis along which the field is monotone in the whole sub-cell
  /// Faces (bit 2 · axis + side) that the quick test could not clear: decided only if
  /// analyseFace finds no closed curve on them.
  int faces = 0;
};

/// The topology tests of a sub-cell from its Bernstein coefficients @p b (degree p).
Verdict judge(const double* b, int p, double eps)
{
  const int n = p + 1;
  const auto at = [n, b](int i, int j, int k) { return b[i + n * (j + n * k)]; };
  Verdict v;
  Range all;
  for (int q = 0; q < n * n * n; ++q)
  {
    all.add(b[q]);
  }
  if (all.strictlyOneSigned(eps))
  {
    v.inactive = true;
    v.decided = true;
    return v;
  }
  // Differences along each axis: the derivative's Bernstein coefficients (up to the factor p).
  const auto diff = [&](int axis, int i, int j, int k)
  {
    int o[3] = { i, j, k };
    const double lo = at(o[0], o[1], o[2]);
    ++o[axis];
    return at(o[0], o[1], o[2]) - lo;
  };
  bool mono[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    Range r;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
          const int idx[3] = { i, j, k };
          if (idx[axis] < p)
          {
            r.add(diff(axis, i, j, k));
          }
        }
    mono[axis] = r.monotone(eps);
    if (mono[axis] && v.axis < 0)
    {
      v.axis = axis;
    }
  }
  if (v.axis < 0)
  {
    return v; // not a graph over any coordinate plane
  }
  // Edges: at most one crossing each. The Bernstein coefficients along an edge change sign
  // at least as often as the polynomial does (Descartes' rule in Bernstein form).
  for (int axis = 0; axis < 3; ++axis)
  {
    if (mono[axis])
    {
      continue;
    }
    for (int s1 = 0; s1 <= p; s1 += p)
      for (int s2 = 0; s2 <= p; s2 += p)
      {
        double line[kMaxN];
        for (int t = 0; t <= p; ++t)
        {
          int idx[3];
          idx[axis] = t;
          idx[kOther[axis][0]] = s1;
          idx[kOther[axis][1]] = s2;
          line[t] = at(idx[0], idx[1], idx[2]);
        }
        if (!atMostOneRoot(line, p, eps))
        {
          return v;
        }
      }
  }
  v.graph = true;
  // Faces: one arc or none each.
  for (int axis = 0; axis < 3; ++axis)
  {
    const int a1 = kOther[axis][0];
    const int a2 = kOther[axis][1];
    if (mono[a1] || mono[a2])
    {
      continue;
    }
    for (int side = 0; side <= p; side += p)
    {
      Range values;
      Range d1;
      Range d2;
      for (int u = 0; u <= p; ++u)
        for (int w = 0; w <= p; ++w)
        {
          int idx[3];
          idx[axis] = side;
          idx[a1] = u;
          idx[a2] = w;
          values.add(at(idx[0], idx[1], idx[2]));
          if (u < p)
          {
            d1.add(diff(a1, idx[0], idx[1], idx[2]));
          }
          if (w < p)
          {
            d2.add(diff(a2, idx[0], idx[1], idx[2]));
          }
        }
      if (!values.strictlyOneSigned(eps) && !d1.monotone(eps) && !d2.monotone(eps))
      {
        v.faces |= 1 << (2 * axis + (side != 0 ? 1 : 0));
      }
    }
  }
  v.decided = v.faces == 0;
  return v;
}

/// What analyseFace found on a square face.
struct FaceAnalysis
{
  bool ok = false; ///< the curve was resolved: arcs between side crossings, no closed curve
  /// For each side (0: v = 0, 1: u = 1, 2: v = 1, 3: u = 0) with a crossing, the side the arc
  /// from it ends on, else −1.
  std::array<int, 4> partner{ -1, -1, -1, -1 };
};

/**
 * The level curve {fn = 0} of a polynomial of degree p in each of (u, v) ∈ [0, 1]², exactly:
 * the square is divided uniformly, 2^d sub-squares a side, d the smallest depth (up to 5) at
 * which each sub-square is of one sign, or monotone along u or v with at most one crossing on
 * each of its sides (Bernstein coefficients, from fn's values on each sub-square's lattice);
 * the arcs are then traced through the sub-squares. Not ok when a closed curve lies inside,
 * a side is crossed more than once, or the depth does not suffice.
 */
template<class Fn>
FaceAnalysis analyseFace(Fn&& fn, int p, double eps)
{
  FaceAnalysis out;
  const int n = p + 1;
  const std::vector<double>& minv = detail::bernsteinFromSamples(p);
  std::vector<double> samples;
  for (int depth = 0; depth <= 5; ++depth)
  {
    const int squares = 1 << depth;
    const int side = squares * p + 1;
    samples.resize(static_cast<std::size_t>(side) * side);
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i)
      {
        samples[toIndex(i + side * j)] = fn(i, j, side - 1);
      }
    bool simple = true;
    for (int sj = 0; sj < squares && simple; ++sj)
      for (int si = 0; si < squares && simple; ++si)
      {
        double lattice[kMaxN * kMaxN];
        for (int b = 0; b < n; ++b)
          for (int a = 0; a < n; ++a)
          {
            lattice[a + n * b] = samples[toIndex((si * p + a) + side * (sj * p + b))];
          }
        double c[kMaxN * kMaxN];
        for (int qb = 0; qb < n; ++qb)
          for (int qa = 0; qa < n; ++qa)
          {
            double sum = 0.0;
            for (int b = 0; b < n; ++b)
              for (int a = 0; a < n; ++a)
              {
                sum += minv[static_cast<std::size_t>(qa) * n + a] *
                  minv[static_cast<std::size_t>(qb) * n + b] * lattice[a + n * b];
              }
            c[qa + n * qb] = sum;
          }
        Range values;
        Range du;
        Range dv;
        for (int b = 0; b < n; ++b)
          for (int a = 0; a < n; ++a)
          {
            values.add(c[a + n * b]);
            if (a < p)
            {
              du.add(c[a + 1 + n * b] - c[a + n * b]);
            }
            if (b < p)
            {
              dv.add(c[a + n * (b + 1)] - c[a + n * b]);
            }
          }
        if (values.strictlyOneSigned(eps))
        {
          continue;
        }
        if (!du.monotone(eps) && !dv.monotone(eps))
        {
          simple = false;
          break;
        }
        // At most one crossing on each side (sign changes of its coefficients).
        for (int edge = 0; edge < 4 && simple; ++edge)
        {
          double line[kMaxN];
          for (int t = 0; t < n; ++t)
          {
            const int a = edge == 0 ? t : edge == 1 ? p : edge == 2 ? t : 0;
            const int b = edge == 0 ? 0 : edge == 1 ? t : edge == 2 ? p : t;
            line[t] = c[a + n * b];
          }
          simple = atMostOneRoot(line, p, eps);
        }
      }
    if (!simple)
    {
      continue;
    }
    // Marching squares: crossing segments are nodes; each sub-square with two crossings joins
    // them (a monotone sub-square cannot have four).
    const auto corner = [&](int i, int j)
    { return samples[toIndex(i * p + side * (j * p))] >= 0.0; };
    // Segment ids: horizontal (i, j) → i + squares·j; vertical → offset + j + squares·i.
    const int offset = squares * (squares + 1);
    const auto horizontal = [&](int i, int j) { return i + squares * j; };
    const auto vertical = [&](int i, int j) { return offset + j + squares * i; };
    const auto crosses = [&](int segment)
    {
      if (segment < offset)
      {
        const int i = segment % squares;
        const int j = segment / squares;
        return corner(i, j) != corner(i + 1, j);
      }
      const int j = (segment - offset) % squares;
      const int i = (segment - offset) / squares;
      return corner(i, j) != corner(i, j + 1);
    };
    // The two neighbours of every crossing node.
    std::vector<std::array<int, 2>> next(static_cast<std::size_t>(2 * offset), { -1, -1 });
    for (int sj = 0; sj < squares; ++sj)
      for (int si = 0; si < squares; ++si)
      {
        const int sides[4] = {
          horizontal(si, sj), vertical(si + 1, sj), horizontal(si, sj + 1), vertical(si, sj)
        };
        int found[4];
        int count = 0;
        for (const int segment : sides)
        {
          if (crosses(segment))
          {
            found[count++] = segment;
          }
        }
        if (count == 0)
        {
          continue;
        }
        if (count != 2)
        {
          return out;
        }
        for (int k = 0; k < 2; ++k)
        {
          auto& slot = next[static_cast<std::size_t>(found[k])];
          (slot[0] < 0 ? slot[0] : slot[1]) = found[1 - k];
        }
      }
    // Boundary nodes and their sides.
    const auto sideOf = [&](int segment)
    {
      if (segment < offset)
      {
        const int j = segment / squares;
        return j == 0 ? 0 : j == squares ? 2 : -1;
      }
      const int i = (segment - offset) / squares;
      return i == 0 ? 3 : i == squares ? 1 : -1;
    };
    std::vector<char> visited(static_cast<std::size_t>(2 * offset), 0);
    int perSide[4] = { 0, 0, 0, 0 };
    for (int segment = 0; segment < 2 * offset; ++segment)
    {
      const int s = sideOf(segment);
      if (s < 0 || !crosses(segment) || visited[static_cast<std::size_t>(segment)] != 0)
      {
        continue;
      }
      // Walk the arc to its other end.
      int previous = -1;
      int current = segment;
      visited[static_cast<std::size_t>(current)] = 1;
      for (;;)
      {
        const auto& nb = next[static_cast<std::size_t>(current)];
        const int step = nb[0] != previous ? nb[0] : nb[1];
        if (step < 0)
        {
          break;
        }
        previous = current;
        current = step;
        visited[static_cast<std::size_t>(current)] = 1;
        if (sideOf(current) >= 0)
        {
          break;
        }
      }
      const int e = sideOf(current);
      if (e < 0 || current == segment)
      {
        return out;
      }
      ++perSide[s];
      ++perSide[e];
      out.partner[static_cast<std::size_t>(s)] = e;
      out.partner[static_cast<std::size_t>(e)] = s;
    }
    for (int segment = 0; segment < 2 * offset; ++segment)
    {
      if (crosses(segment) && visited[static_cast<std::size_t>(segment)] == 0)
      {
        return out; // a closed curve
      }
    }
    for (const int count : perSide)
    {
      if (count > 1)
      {
        return out;
      }
    }
    out.ok = true;
    return out;
  }
  return out;
}

/// The eight children of a sub-cell (child bits x, y, z).
void children(const double* b, int p, std::array<double, kMaxCoefficients> out[8])
{
  std::array<double, kMaxCoefficients> x[2];
  std::array<double, kMaxCoefficients> y[4];
  detail::splitBernstein(b, p, 0, x[0].data(), x[1].data());
  for (int i = 0; i < 2; ++i)
  {
    detail::splitBernstein(x[i].data(), p, 1, y[i].data(), y[i + 2].data());
  }
  for (int q = 0; q < 4; ++q)
  {
    detail::splitBernstein(y[q].data(), p, 2, out[q].data(), out[q + 4].data());
  }
}

/// A 1D root of @p f on [a, b] where f(a) and f(b) have opposite signs (f ≥ 0 counts as
/// inside): safeguarded Newton–bisection, deterministic.
template<class F>
double bracketedRoot(F&& f, double a, double b, double fa, double fb)
{
  if (fa == 0.0)
  {
    return a;
  }
  if (fb == 0.0)
  {
    return b;
  }
  double lo = a;
  double hi = b;
  double flo = fa;
  double x = a + (b - a) * (fa / (fa - fb));
  for (int iteration = 0; iteration < 60; ++iteration)
  {
    if (!(x > lo && x < hi))
    {
      x = 0.5 * (lo + hi);
    }
    double slope = 0.0;
    const double fx = f(x, &slope);
    if (fx == 0.0)
    {
      return x;
    }
    if ((fx >= 0.0) == (flo >= 0.0))
    {
      lo = x;
      flo = fx;
    }
    else
    {
      hi = x;
    }
    if (hi - lo <= 1e-15 * std::max(1.0, std::abs(lo)))
    {
      return 0.5 * (lo + hi);
    }
    const double newton = slope != 0.0 ? x - fx / slope : 0.5 * (lo + hi);
    x = newton;
  }
  return 0.5 * (lo + hi);
}

/// A face or edge of the parameter cube and what it is in the mesh.
struct CubeEdge
{
  bool collapsed = false; ///< the whole edge is one node
  std::uint32_t node = 0; ///< collapsed: that node
  std::uint32_t lo = 0;   ///< the end nodes, lower index first
  std::uint32_t hi = 0;
  bool reversed = false;    ///< the cube parameter runs from hi to lo
  double field[kMaxN] = {}; ///< Bernstein coefficients, canonical direction (lo → hi)
  double geometry[3][kMaxN] = {};
  double carried[kMaxN] = {};
};

struct CubeFace
{
  enum Kind : std::uint8_t
  {
    Real,    ///< an element face
    ToEdge,  ///< collapsed onto an element edge (a tetrahedron's s = 1)
    ToPoint, ///< collapsed onto a node (a tetrahedron's t = 1)
  };
  Kind kind = Real;
  FaceKey key{};      ///< sorted corner nodes (a triangle's fourth is ~0)
  bool swap = false;  ///< canonical u runs along the cube face's second axis
  bool flipB = false; ///< the cube face's first axis runs against the canonical one
  bool flipC = false;
  std::uint32_t id = 0;   ///< the face's number (SharedFaces)
  int edge = -1;          ///< ToEdge: the cube edge it collapses onto
  std::uint32_t node = 0; ///< ToPoint: the node
  double field[kMaxN * kMaxN] = {};
  double geometry[3][kMaxN * kMaxN] = {};
  double carried[kMaxN * kMaxN] = {};

  /// Cube-face coordinates (b, c) → canonical (u, v), on a lattice of @p span.
  std::array<int, 2> toCanonical(int b, int c, int span) const
  {
    const int bb = flipB ? span - b : b;
    const int cc = flipC ? span - c : c;
    return swap ? std::array<int, 2>{ cc, bb } : std::array<int, 2>{ bb, cc };
  }
  std::array<int, 2> fromCanonical(int u, int v, int span) const
  {
    const int bb = swap ? v : u;
    const int cc = swap ? u : v;
    return { flipB ? span - bb : bb, flipC ? span - cc : cc };
  }
  std::array<double, 2> fromCanonical(double u, double v) const
  {
    const double bb = swap ? v : u;
    const double cc = swap ? u : v;
    return { flipB ? 1.0 - bb : bb, flipC ? 1.0 - cc : cc };
  }
};

/// Cube edge index: 4 · axis + side of the first other axis + 2 · side of the second.
int cubeEdgeIndex(int axis, int side1, int side2)
{
  return 4 * axis + side1 + 2 * side2;
}

void toBernstein2D(const double* lattice, int p, double* out)
{
  const std::vector<double>& minv = detail::bernsteinFromSamples(p);
  const int n = p + 1;
  for (int qj = 0; qj < n; ++qj)
    for (int qi = 0; qi < n; ++qi)
    {
      double s = 0.0;
      for (int lj = 0; lj < n; ++lj)
        for (int li = 0; li < n; ++li)
        {
          s += minv[static_cast<std::size_t>(qi) * n + li] *
            minv[static_cast<std::size_t>(qj) * n + lj] * lattice[li + n * lj];
        }
      out[qi + n * qj] = s;
    }
}

void toBernstein1D(const double* samples, int p, double* out)
{
  const std::vector<double>& minv = detail::bernsteinFromSamples(p);
  const int n = p + 1;
  for (int q = 0; q < n; ++q)
  {
    double s = 0.0;
    for (int l = 0; l < n; ++l)
    {
      s += minv[static_cast<std::size_t>(q) * n + l] * samples[l];
    }
    out[q] = s;
  }
}

/**
 * One higher-order element, as Bernstein polynomials on its parameter cube, with its faces and
 * edges in the frames both of their elements agree on.
 */
class HigherOrderElement
{
public:
  HigherOrderElement(const Context& ctx, std::size_t index, const CellForm& form)
    : ctx_(ctx)
    , index_(index)
    , form_(form)
    , p_(form.degree)
    , n_(form.degree + 1)
  {
    const std::span<const std::uint32_t> cell = ctx.mesh.cell(index);
    if (form.shape == Shape::Tensor)
    {
      setupTensor(cell);
    }
    else
    {
      setupSimplex(cell);
    }
    double scale = 0.0;
    for (int q = 0; q < n_ * n_ * n_; ++q)
    {
      scale = std::max(scale, std::abs(b_[static_cast<std::size_t>(q)]));
    }
    eps_ = 1e-12 * scale + std::numeric_limits<double>::min();
  }

  bool inactive() const
  {
    Range r;
    for (int q = 0; q < n_ * n_ * n_; ++q)
    {
      r.add(b_[static_cast<std::size_t>(q)]);
    }
    return r.strictlyOneSigned(eps_);
  }

  /// Divides the parameter cube adaptively: a cell the surface may cross becomes a leaf once
  /// its topology is decided (or at maxDepth), else it is divided in eight.
  void build(int minDepth, int maxDepth, Tree& tree)
  {
    struct Cell
    {
      Point origin;
      int level;
      std::array<double, kMaxCoefficients> b;
    };
    std::vector<Cell> stack(1, Cell{ { 0, 0, 0 }, 0, b_ });
    while (!stack.empty())
    {
      const Cell c = stack.back();
      stack.pop_back();
      const Verdict v = judge(c.b.data(), p_, eps_);
      if (v.inactive)
      {
        continue;
      }
      const int size = kSpan >> c.level;
      const bool ok = decided(c.origin, size, v);
      if ((ok && c.level >= minDepth) || c.level >= maxDepth)
      {
        tree.leafIndex.emplace(
          nodeKey(c.origin, c.level), static_cast<std::uint32_t>(tree.leaves.size()));
        tree.leaves.push_back({ c.origin, c.level, ok, v.axis });
        tree.undecided += ok ? 0 : 1;
        tree.deepest = std::max(tree.deepest, c.level);
        continue;
      }
      tree.divided.insert(nodeKey(c.origin, c.level));
      std::array<double, kMaxCoefficients> child[8];
      children(c.b.data(), p_, child);
      const int half = size / 2;
      // Pushed in reverse, so children are taken in order: leaves come in a fixed order.
      for (int q = 7; q >= 0; --q)
      {
        stack.push_back({ { c.origin[0] + (q & 1) * half,
                            c.origin[1] + ((q >> 1) & 1) * half,
                            c.origin[2] + ((q >> 2) & 1) * half },
          c.level + 1,
          child[q] });
      }
    }
  }

  /// Whether a sub-cell's topology is decided: judge's tests, and analyseFace on the faces
  /// their quick test left open.
  bool decided(const Point& origin, int size, const Verdict& v)
  {
    if (v.decided)
    {
      return true;
    }
    if (!v.graph)
    {
      return false;
    }
    for (int f = 0; f < 6; ++f)
    {
      if (((v.faces >> f) & 1) == 0)
      {
        continue;
      }
      const int axis = f / 2;
      const Point& o = origin;
      if (!analysePlane(
            axis, o[axis] + (f % 2) * size, o[kOther[axis][0]], o[kOther[axis][1]], size)
             .ok)
      {
        return false;
      }
    }
    return true;
  }

  /// What analyseFace found on a square of a plane of the cube, with the two corners its arcs
  /// cut off where it has four crossings.
  struct PlaneAnalysis
  {
    bool ok = false;
    bool paired = false; ///< four crossings, their pairing known
    Point cut[2]{};      ///< paired: the corners the two arcs cut off
  };

  /// analyseFace on the square [b0, b0 + size] × [c0, c0 + size] (the other two axes of
  /// @p axis, in increasing order) of the plane @p axis = @p coordinate, from canonical data:
  /// the element face's own polynomial in its canonical frame where the plane is one of the
  /// cube's faces, else the element's polynomial.
  PlaneAnalysis analysePlane(int axis, int coordinate, int b0, int c0, int size)
  {
    const int a1 = kOther[axis][0];
    const int a2 = kOther[axis][1];
    PlaneAnalysis out;
    Point corners[4];
    FaceAnalysis face;
    if (coordinate == 0 || coordinate == kSpan)
    {
      const CubeFace& f = faces_[toIndex(2 * axis + (coordinate != 0 ? 1 : 0))];
      if (f.kind != CubeFace::Real)
      {
        out.ok = true; // a segment or a point of the mesh: no curve of its own
        return out;
      }
      const auto c0c = f.toCanonical(b0, c0, kSpan);
      const auto c1c = f.toCanonical(b0 + size, c0 + size, kSpan);
      const int u0 = std::min(c0c[0], c1c[0]);
      const int v0 = std::min(c0c[1], c1c[1]);
      const int du[4] = { 0, 1, 1, 0 };
      const int dv[4] = { 0, 0, 1, 1 };
      for (int k = 0; k < 4; ++k)
      {
        const auto bc = f.fromCanonical(u0 + du[k] * size, v0 + dv[k] * size, kSpan);
        corners[k][static_cast<std::size_t>(axis)] = coordinate;
        corners[k][static_cast<std::size_t>(a1)] = bc[0];
        corners[k][static_cast<std::size_t>(a2)] = bc[1];
      }
      const auto fn = [&](int i, int j, int den)
      {
        const double u =
          static_cast<double>(u0 * den + i * size) / (static_cast<double>(den) * kSpan);
        const double v =
          static_cast<double>(v0 * den + j * size) / (static_cast<double>(den) * kSpan);
        return faceValue(f, u, v);
      };
      face = analyseFace(fn, p_, eps_);
    }
    else
    {
      const int du[4] = { 0, 1, 1, 0 };
      const int dv[4] = { 0, 0, 1, 1 };
      for (int k = 0; k < 4; ++k)
      {
        corners[k][static_cast<std::size_t>(axis)] = coordinate;
        corners[k][static_cast<std::size_t>(a1)] = b0 + du[k] * size;
        corners[k][static_cast<std::size_t>(a2)] = c0 + dv[k] * size;
      }
      const auto fn = [&](int i, int j, int den)
      {
        double x[3];
        x[axis] = static_cast<double>(coordinate) / kSpan;
        x[a1] = static_cast<double>(b0 * den + i * size) / (static_cast<double>(den) * kSpan);
        x[a2] = static_cast<double>(c0 * den + j * size) / (static_cast<double>(den) * kSpan);
        return detail::evalBernstein(b_.data(), p_, 3, x, nullptr);
      };
      face = analyseFace(fn, p_, eps_);
    }
    out.ok = face.ok;
    if (face.ok && face.partner[0] >= 0 && face.partner[1] >= 0 && face.partner[2] >= 0 &&
      face.partner[3] >= 0)
    {
      // Sides 0 and 1 paired: the arcs cut off corners 1 and 3; else corners 0 and 2.
      out.paired = true;
      const bool first = face.partner[0] == 1;
      out.cut[0] = corners[first ? 1 : 0];
      out.cut[1] = corners[first ? 3 : 2];
    }
    return out;
  }

  /// Records the element's sub-cell faces on each of its element faces.
  void share(const Tree& tree, SharedFaces& faces) const
  {
    for (int fi = 0; fi < 6; ++fi)
    {
      const CubeFace& f = faces_[static_cast<std::size_t>(fi)];
      if (f.kind != CubeFace::Real)
      {
        continue;
      }
      const auto [it, inserted] = faces.try_emplace(f.key);
      FaceRecord& record = it->second;
      if (inserted)
      {
        record.id = static_cast<std::uint32_t>(faces.size() - 1);
      }
      const int slot = record.element[0] == kNone || record.element[0] == index_ ? 0 : 1;
      record.element[slot] = index_;
      const int axis = fi / 2;
      const int side = fi % 2;
      const int a1 = kOther[axis][0];
      const int a2 = kOther[axis][1];
      for (const Tree::Leaf& leaf : tree.leaves)
      {
        const int size = kSpan >> leaf.level;
        const bool touches = side != 0 ? leaf.origin[static_cast<std::size_t>(axis)] + size == kSpan
                                       : leaf.origin[static_cast<std::size_t>(axis)] == 0;
        if (!touches)
        {
          continue;
        }
        const auto c0 = f.toCanonical(leaf.origin[static_cast<std::size_t>(a1)],
          leaf.origin[static_cast<std::size_t>(a2)],
          kSpan);
        const auto c1 = f.toCanonical(leaf.origin[static_cast<std::size_t>(a1)] + size,
          leaf.origin[static_cast<std::size_t>(a2)] + size,
          kSpan);
        record.squares[slot].push_back({ std::min(c0[0], c1[0]), std::min(c0[1], c1[1]), size });
      }
    }
  }

  void extract(const Tree& tree, Piece& piece)
  {
    for (CubeFace& f : faces_)
    {
      if (f.kind == CubeFace::Real)
      {
        f.id = ctx_.faces.at(f.key).id;
      }
    }
    // Orientation from the Jacobian inside the element (validateField refused elements whose
    // Jacobian changes sign).
    const double centre[3] = { 0.25, 0.25, 0.25 };
    flip_ = std::get<1>(jacobianAt(centre)) < 0.0;
    ++piece.report.elements;
    ++piece.report.higherOrderElements;
    piece.report.deepestLevel = std::max(piece.report.deepestLevel, tree.deepest);
    piece.report.undecidedCells += tree.undecided;
    for (const Tree::Leaf& leaf : tree.leaves)
    {
      extractLeaf(leaf, tree, piece);
    }
  }

private:
  // ---- Set-up -----------------------------------------------------------------------------

  void setupTensor(std::span<const std::uint32_t> cell)
  {
    const int cube = n_ * n_ * n_;
    const int count = form_.nodeCount;
    for (int q = 0; q < cube; ++q)
    {
      double f = 0.0;
      double c = 0.0;
      glm::dvec3 x(0.0);
      for (int m = 0; m < count; ++m)
      {
        const double w = form_.cubeBernstein[static_cast<std::size_t>(q) * count + m];
        const std::uint32_t node = cell[static_cast<std::size_t>(m)];
        f += w * ctx_.value(node);
        c += w * ctx_.carried(node);
        x += w * ctx_.mesh.nodes[node];
      }
      b_[static_cast<std::size_t>(q)] = f;
      carry_[static_cast<std::size_t>(q)] = c;
      for (int a = 0; a < 3; ++a)
      {
        g_[a][static_cast<std::size_t>(q)] = x[a];
      }
    }
    // The node at each lattice point (−1: a serendipity centre).
    const auto nodeAt = [&](int i, int j, int k) -> std::int64_t
    {
      const int m = form_.latticeNode[toIndex(i + n_ * (j + n_ * k))];
      return m < 0 ? -1 : static_cast<std::int64_t>(cell[static_cast<std::size_t>(m)]);
    };
    for (int corner = 0; corner < 8; ++corner)
    {
      cornerNode_[corner] = static_cast<std::uint32_t>(
        nodeAt((corner & 1) * p_, ((corner >> 1) & 1) * p_, ((corner >> 2) & 1) * p_));
    }
    // Edges.
    for (int axis = 0; axis < 3; ++axis)
      for (int s2 = 0; s2 < 2; ++s2)
        for (int s1 = 0; s1 < 2; ++s1)
        {
          CubeEdge& e = edges_[static_cast<std::size_t>(cubeEdgeIndex(axis, s1, s2))];
          std::uint32_t line[kMaxN];
          for (int t = 0; t <= p_; ++t)
          {
            int idx[3];
            idx[axis] = t;
            idx[kOther[axis][0]] = s1 * p_;
            idx[kOther[axis][1]] = s2 * p_;
            line[t] = static_cast<std::uint32_t>(nodeAt(idx[0], idx[1], idx[2]));
          }
          setEdge(e, line);
        }
    // Faces.
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
      {
        CubeFace& f = faces_[toIndex(2 * axis + side)];
        f.kind = CubeFace::Real;
        std::int64_t lattice[kMaxN][kMaxN]; // [b][c]
        for (int c = 0; c <= p_; ++c)
          for (int b = 0; b <= p_; ++b)
          {
            int idx[3];
            idx[axis] = side * p_;
            idx[kOther[axis][0]] = b;
            idx[kOther[axis][1]] = c;
            lattice[b][c] = nodeAt(idx[0], idx[1], idx[2]);
          }
        const std::uint32_t corner[2][2] = { { static_cast<std::uint32_t>(lattice[0][0]),
                                               static_cast<std::uint32_t>(lattice[0][p_]) },
          { static_cast<std::uint32_t>(lattice[p_][0]),
            static_cast<std::uint32_t>(lattice[p_][p_]) } };
        int ob = 0;
        int oc = 0;
        for (int b = 0; b < 2; ++b)
          for (int c = 0; c < 2; ++c)
            if (corner[b][c] < corner[ob][oc])
            {
              ob = b;
              oc = c;
            }
        f.flipB = ob == 1;
        f.flipC = oc == 1;
        f.swap = corner[1 - ob][oc] > corner[ob][1 - oc];
        f.key = { corner[0][0], corner[0][1], corner[1][0], corner[1][1] };
        std::sort(f.key.begin(), f.key.end());
        // Canonical lattice values.
        double values[3][kMaxN * kMaxN];
        double carried[kMaxN * kMaxN];
        double geometry[3][kMaxN * kMaxN];
        bool centreMissing = false;
        for (int v = 0; v <= p_; ++v)
          for (int u = 0; u <= p_; ++u)
          {
            const auto bc = f.fromCanonical(u, v, p_);
            const std::int64_t node = lattice[bc[0]][bc[1]];
            const int l = u + n_ * v;
            if (node < 0)
            {
              centreMissing = true;
              continue;
            }
            const auto id = static_cast<std::uint32_t>(node);
            values[0][l] = ctx_.value(id);
            carried[l] = ctx_.carried(id);
            for (int a = 0; a < 3; ++a)
            {
              geometry[a][l] = ctx_.mesh.nodes[id][a];
            }
          }
        (void)values;
        if (centreMissing)
        {
          // Serendipity: the face's centre from its 8 nodes, in the canonical order.
          const int corners[4] = { 0, 2, 8, 6 };
          const int mids[4] = { 1, 5, 7, 3 };
          const auto centre = [&](const double* lattice9)
          {
            const double c4[4] = {
              lattice9[corners[0]], lattice9[corners[1]], lattice9[corners[2]], lattice9[corners[3]]
            };
            const double m4[4] = {
              lattice9[mids[0]], lattice9[mids[1]], lattice9[mids[2]], lattice9[mids[3]]
            };
            return detail::serendipityFaceCentre(c4, m4);
          };
          values[0][4] = centre(values[0]);
          carried[4] = centre(carried);
          for (auto& g : geometry)
          {
            g[4] = centre(g);
          }
        }
        toBernstein2D(values[0], p_, f.field);
        toBernstein2D(carried, p_, f.carried);
        for (int a = 0; a < 3; ++a)
        {
          toBernstein2D(geometry[a], p_, f.geometry[a]);
        }
      }
  }

  void setEdge(CubeEdge& e, const std::uint32_t* line)
  {
    e.collapsed = line[0] == line[p_];
    if (e.collapsed)
    {
      e.node = line[0];
      return;
    }
    e.reversed = line[0] > line[p_];
    e.lo = std::min(line[0], line[p_]);
    e.hi = std::max(line[0], line[p_]);
    double values[kMaxN];
    double carried[kMaxN];
    double geometry[3][kMaxN];
    for (int t = 0; t <= p_; ++t)
    {
      const std::uint32_t node = line[e.reversed ? p_ - t : t];
      values[t] = ctx_.value(node);
      carried[t] = ctx_.carried(node);
      for (int a = 0; a < 3; ++a)
      {
        geometry[a][t] = ctx_.mesh.nodes[node][a];
      }
    }
    toBernstein1D(values, p_, e.field);
    toBernstein1D(carried, p_, e.carried);
    for (int a = 0; a < 3; ++a)
    {
      toBernstein1D(geometry[a], p_, e.geometry[a]);
    }
  }

  void setupSimplex(std::span<const std::uint32_t> cell)
  {
    // Sort the vertices by node index: P0 < P1 < P2 < P3.
    int order[4] = { 0, 1, 2, 3 };
    std::sort(order,
      order + 4,
      [&](int a, int b)
      { return cell[static_cast<std::size_t>(a)] < cell[static_cast<std::size_t>(b)]; });
    const int count = detail::simplexCount(p_);
    std::vector<std::uint32_t> canonical(static_cast<std::size_t>(count), 0);
    for (int m = 0; m < form_.nodeCount; ++m)
    {
      const auto& bary = form_.bary[static_cast<std::size_t>(m)];
      const int w1 = bary[static_cast<std::size_t>(order[1])];
      const int w2 = bary[static_cast<std::size_t>(order[2])];
      const int w3 = bary[static_cast<std::size_t>(order[3])];
      canonical[static_cast<std::size_t>(detail::simplexIndex(p_, w1, w2, w3))] =
        cell[static_cast<std::size_t>(m)];
    }
    const std::vector<double>& toCube = detail::simplexToCube(p_);
    const int cube = n_ * n_ * n_;
    for (int q = 0; q < cube; ++q)
    {
      double f = 0.0;
      double c = 0.0;
      glm::dvec3 x(0.0);
      for (int l = 0; l < count; ++l)
      {
        const double w = toCube[static_cast<std::size_t>(q) * count + l];
        const std::uint32_t node = canonical[static_cast<std::size_t>(l)];
        f += w * ctx_.value(node);
        c += w * ctx_.carried(node);
        x += w * ctx_.mesh.nodes[node];
      }
      b_[static_cast<std::size_t>(q)] = f;
      carry_[static_cast<std::size_t>(q)] = c;
      for (int a = 0; a < 3; ++a)
      {
        g_[a][static_cast<std::size_t>(q)] = x[a];
      }
    }
    const auto nodeOf = [&](const int w[4])
    { return canonical[static_cast<std::size_t>(detail::simplexIndex(p_, w[1], w[2], w[3]))]; };
    std::uint32_t vertex[4];
    for (int k = 0; k < 4; ++k)
    {
      int w[4] = { 0, 0, 0, 0 };
      w[k] = p_;
      vertex[k] = nodeOf(w);
    }
    // Cube corners (bits r, s, t): (0,0,0) P0, (1,0,0) P1, (·,1,0) P2, (·,·,1) P3.
    for (int corner = 0; corner < 8; ++corner)
    {
      const int r = corner & 1;
      const int s = (corner >> 1) & 1;
      const int t = (corner >> 2) & 1;
      cornerNode_[corner] = t != 0 ? vertex[3]
        : s != 0                   ? vertex[2]
        : r != 0                   ? vertex[1]
                                   : vertex[0];
    }
    const auto simplexEdge = [&](int e, int from, int to)
    {
      std::uint32_t line[kMaxN];
      for (int q = 0; q <= p_; ++q)
      {
        int w[4] = { 0, 0, 0, 0 };
        w[from] = p_ - q;
        w[to] = q;
        line[q] = nodeOf(w);
      }
      setEdge(edges_[static_cast<std::size_t>(e)], line);
    };
    const auto collapsedEdge = [&](int e, int k)
    {
      edges_[static_cast<std::size_t>(e)].collapsed = true;
      edges_[static_cast<std::size_t>(e)].node = vertex[k];
    };
    simplexEdge(0, 0, 1);
    collapsedEdge(1, 2);
    collapsedEdge(2, 3);
    collapsedEdge(3, 3);
    simplexEdge(4, 0, 2);
    simplexEdge(5, 1, 2);
    collapsedEdge(6, 3);
    collapsedEdge(7, 3);
    simplexEdge(8, 0, 3);
    simplexEdge(9, 1, 3);
    simplexEdge(10, 2, 3);
    simplexEdge(11, 2, 3);
    const auto simplexFace = [&](int f, int a, int b, int c)
    {
      CubeFace& face = faces_[static_cast<std::size_t>(f)];
      face.kind = CubeFace::Real;
      face.key = { vertex[a], vertex[b], vertex[c], std::numeric_limits<std::uint32_t>::max() };
      const int tri = detail::triangleCount(p_);
      double values[(kMaxN * (kMaxN + 1)) / 2];
      double carried[(kMaxN * (kMaxN + 1)) / 2];
      double geometry[3][(kMaxN * (kMaxN + 1)) / 2];
      for (int beta = 0; beta <= p_; ++beta)
        for (int alpha = 0; alpha + beta <= p_; ++alpha)
        {
          int w[4] = { 0, 0, 0, 0 };
          w[a] = p_ - alpha - beta;
          w[b] = alpha;
          w[c] = beta;
          const std::uint32_t node = nodeOf(w);
          const int l = detail::triangleIndex(p_, alpha, beta);
          values[l] = ctx_.value(node);
          carried[l] = ctx_.carried(node);
          for (int k = 0; k < 3; ++k)
          {
            geometry[k][l] = ctx_.mesh.nodes[node][k];
          }
        }
      const std::vector<double>& toSquare = detail::triangleToSquare(p_);
      for (int q = 0; q < n_ * n_; ++q)
      {
        double fv = 0.0;
        double cv = 0.0;
        double gv[3] = { 0.0, 0.0, 0.0 };
        for (int l = 0; l < tri; ++l)
        {
          const double w = toSquare[static_cast<std::size_t>(q) * tri + l];
          fv += w * values[l];
          cv += w * carried[l];
          for (int k = 0; k < 3; ++k)
          {
            gv[k] += w * geometry[k][l];
          }
        }
        face.field[q] = fv;
        face.carried[q] = cv;
        for (int k = 0; k < 3; ++k)
        {
          face.geometry[k][q] = gv[k];
        }
      }
    };
    simplexFace(0, 0, 2, 3);           // r = 0
    simplexFace(1, 1, 2, 3);           // r = 1
    simplexFace(2, 0, 1, 3);           // s = 0
    faces_[3].kind = CubeFace::ToEdge; // s = 1: the edge P2 P3, parameter t
    faces_[3].edge = 10;
    simplexFace(4, 0, 1, 2);            // t = 0
    faces_[5].kind = CubeFace::ToPoint; // t = 1: P3
    faces_[5].node = vertex[3];
  }

  // ---- Evaluation -------------------------------------------------------------------------

  /// Position and Jacobian determinant at cube parameter x (element data).
  std::pair<glm::dvec3, double> jacobianAt(const double* x) const
  {
    glm::dvec3 position;
    glm::dvec3 rows[3];
    for (int a = 0; a < 3; ++a)
    {
      double gradient[3];
      position[a] = detail::evalBernstein(g_[a].data(), p_, 3, x, gradient);
      rows[a] = glm::dvec3(gradient[0], gradient[1], gradient[2]);
    }
    return { position, glm::dot(rows[0], glm::cross(rows[1], rows[2])) };
  }

  /// Unit normal (towards lower values) at cube parameter p.
  glm::vec3 normalAt(glm::dvec3 p) const
  {
    for (int attempt = 0; attempt < 2; ++attempt)
    {
      const double x[3] = { p.x, p.y, p.z };
      double gf[3];
      detail::evalBernstein(b_.data(), p_, 3, x, gf);
      glm::dmat3 jt; // columns ∇x, ∇y, ∇z: Jᵀ
      for (int a = 0; a < 3; ++a)
      {
        double gradient[3];
        detail::evalBernstein(g_[a].data(), p_, 3, x, gradient);
        jt[a] = glm::dvec3(gradient[0], gradient[1], gradient[2]);
      }
      const double det = glm::determinant(jt);
      if (std::abs(det) >
        1e-14 * std::pow(glm::length(jt[0]) + glm::length(jt[1]) + glm::length(jt[2]), 3.0))
      {
        // ∇_p f = Jᵀ ∇_x f.
        return -unit(glm::inverse(jt) * glm::dvec3(gf[0], gf[1], gf[2]));
      }
      // A collapsed face of a tetrahedron's cube: just inside.
      p = p + 1e-6 * (glm::dvec3(0.25) - p);
    }
    return glm::vec3(0.0f);
  }

  double fieldAt(const glm::dvec3& p, glm::dvec3* gradient = nullptr) const
  {
    const double x[3] = { p.x, p.y, p.z };
    double g[3];
    const double v = detail::evalBernstein(b_.data(), p_, 3, x, gradient != nullptr ? g : nullptr);
    if (gradient != nullptr)
    {
      *gradient = glm::dvec3(g[0], g[1], g[2]);
    }
    return v;
  }

  LocalVertex interiorVertex(const glm::dvec3& p) const
  {
    const double x[3] = { p.x, p.y, p.z };
    LocalVertex v;
    glm::dvec3 position;
    for (int a = 0; a < 3; ++a)
    {
      position[a] = detail::evalBernstein(g_[a].data(), p_, 3, x, nullptr);
    }
    v.position = glm::vec3(position);
    v.normal = normalAt(p);
    v.carried = static_cast<float>(detail::evalBernstein(carry_.data(), p_, 3, x, nullptr));
    return v;
  }

  double edgeValue(const CubeEdge& e, double t) const
  {
    return detail::evalBernstein(e.field, p_, 1, &t, nullptr);
  }
  double faceValue(const CubeFace& f, double u, double v) const
  {
    const double x[2] = { u, v };
    return detail::evalBernstein(f.field, p_, 2, x, nullptr);
  }

  /// The value at lattice point P, from the lowest-dimensional part of the element holding it
  /// (node, edge, face, interior), so every element sharing that part gets the same number.
  double value(const Point& P)
  {
    const std::uint32_t key = pack(P);
    const auto it = values_.find(key);
    if (it != values_.end())
    {
      return it->second;
    }
    const double v = evaluate(P);
    values_.emplace(key, v);
    return v;
  }

  double evaluate(const Point& P) const
  {
    int flags = 0;
    int count = 0;
    for (int a = 0; a < 3; ++a)
    {
      if (P[a] == 0 || P[a] == kSpan)
      {
        flags |= 1 << a;
        ++count;
      }
    }
    if (count == 3)
    {
      const int corner = (P[0] != 0 ? 1 : 0) | (P[1] != 0 ? 2 : 0) | (P[2] != 0 ? 4 : 0);
      return ctx_.value(cornerNode_[corner]);
    }
    if (count == 2)
    {
      const int axis = (flags & 1) == 0 ? 0 : (flags & 2) == 0 ? 1 : 2;
      const CubeEdge& e = edges_[static_cast<std::size_t>(
        cubeEdgeIndex(axis, P[kOther[axis][0]] != 0 ? 1 : 0, P[kOther[axis][1]] != 0 ? 1 : 0))];
      if (e.collapsed)
      {
        return ctx_.value(e.node);
      }
      const int t = e.reversed ? kSpan - P[axis] : P[axis];
      return edgeValue(e, static_cast<double>(t) / kSpan);
    }
    if (count == 1)
    {
      const int axis = flags == 1 ? 0 : flags == 2 ? 1 : 2;
      const CubeFace& f = faces_[toIndex(2 * axis + (P[axis] != 0 ? 1 : 0))];
      if (f.kind == CubeFace::ToPoint)
      {
        return ctx_.value(f.node);
      }
      if (f.kind == CubeFace::ToEdge)
      {
        const CubeEdge& e = edges_[static_cast<std::size_t>(f.edge)];
        return edgeValue(e, static_cast<double>(P[2]) / kSpan);
      }
      const auto uv = f.toCanonical(P[kOther[axis][0]], P[kOther[axis][1]], kSpan);
      return faceValue(f, static_cast<double>(uv[0]) / kSpan, static_cast<double>(uv[1]) / kSpan);
    }
    const double x[3] = { static_cast<double>(P[0]) / kSpan,
      static_cast<double>(P[1]) / kSpan,
      static_cast<double>(P[2]) / kSpan };
    return detail::evalBernstein(b_.data(), p_, 3, x, nullptr);
  }

  static bool in(double v) { return v >= 0.0; }

  // ---- Crossings --------------------------------------------------------------------------

  /**
   * The vertex where the level crosses the sub-cell edge from P along @p axis (length
   * @p length; its ends of opposite signs). It is computed on the unit sub-segment of the
   * finest lattice that holds the crossing (found by bisection on the canonical values), and
   * keyed by it, so every sub-cell and element sharing the line finds the same vertex, whatever
   * its size.
   */
  Crossing crossing(const Point& P, int axis, int length, Piece& piece)
  {
    Point lo = P;
    Point hi = P;
    hi[static_cast<std::size_t>(axis)] += length;
    double vlo = value(lo);
    while (hi[static_cast<std::size_t>(axis)] - lo[static_cast<std::size_t>(axis)] > 1)
    {
      Point mid = lo;
      mid[static_cast<std::size_t>(axis)] =
        (lo[static_cast<std::size_t>(axis)] + hi[static_cast<std::size_t>(axis)]) / 2;
      const double vm = value(mid);
      if (in(vm) == in(vlo))
      {
        lo = mid;
        vlo = vm;
      }
      else
      {
        hi = mid;
      }
    }
    const int o1 = kOther[axis][0];
    const int o2 = kOther[axis][1];
    const bool b1 =
      P[static_cast<std::size_t>(o1)] == 0 || P[static_cast<std::size_t>(o1)] == kSpan;
    const bool b2 =
      P[static_cast<std::size_t>(o2)] == 0 || P[static_cast<std::size_t>(o2)] == kSpan;
    Crossing x;
    if (b1 && b2)
    {
      x = edgeCrossing(edges_[static_cast<std::size_t>(cubeEdgeIndex(axis,
                         P[static_cast<std::size_t>(o1)] != 0 ? 1 : 0,
                         P[static_cast<std::size_t>(o2)] != 0 ? 1 : 0))],
        lo,
        axis,
        piece);
    }
    else if (b1 || b2)
    {
      const int faceAxis = b1 ? o1 : o2;
      const CubeFace& f =
        faces_[toIndex(2 * faceAxis + (P[static_cast<std::size_t>(faceAxis)] != 0 ? 1 : 0))];
      x = f.kind == CubeFace::ToEdge
        ? edgeCrossing(edges_[static_cast<std::size_t>(f.edge)], lo, axis, piece)
        : faceCrossing(f, faceAxis, lo, axis, piece);
    }
    else
    {
      x = interiorCrossing(lo, axis, piece);
    }
    x.start = lo[static_cast<std::size_t>(axis)];
    return x;
  }

  /// The crossing on the unit sub-segment from @p lo along @p axis of an element edge.
  Crossing edgeCrossing(const CubeEdge& e, const Point& lo, int axis, Piece& piece)
  {
    const int c = lo[static_cast<std::size_t>(axis)];
    const int start = e.reversed ? kSpan - (c + 1) : c;
    const VertexKey key = makeKey(kEdge, edgeKey(e.lo, e.hi), static_cast<std::uint64_t>(start));
    const std::uint32_t vertex = piece.keyed(key,
      [&]
      {
        const double a = static_cast<double>(start) / kSpan;
        const double b = static_cast<double>(start + 1) / kSpan;
        const auto f = [&](double t, double* slope)
        { return detail::evalBernstein(e.field, p_, 1, &t, slope); };
        const double t = bracketedRoot(f, a, b, f(a, nullptr), f(b, nullptr));
        LocalVertex v;
        glm::dvec3 position;
        for (int k = 0; k < 3; ++k)
        {
          position[k] = detail::evalBernstein(e.geometry[k], p_, 1, &t, nullptr);
        }
        v.position = glm::vec3(position);
        v.carried = static_cast<float>(detail::evalBernstein(e.carried, p_, 1, &t, nullptr));
        v.where = glm::dvec3(t, 0.0, 0.0);
        v.normal = normalAt(edgeCube(lo, axis, e, t));
        return v;
      });
    return { vertex, edgeCube(lo, axis, e, piece.vertices[vertex].where.x), 0 };
  }

  /// The cube parameter of canonical position t on the cube edge (or collapsed face) through
  /// P along @p axis.
  static glm::dvec3 edgeCube(const Point& P, int axis, const CubeEdge& e, double t)
  {
    glm::dvec3 cube(static_cast<double>(P[0]) / kSpan,
      static_cast<double>(P[1]) / kSpan,
      static_cast<double>(P[2]) / kSpan);
    cube[axis] = e.reversed ? 1.0 - t : t;
    return cube;
  }

  /// The cube parameter of canonical (u, v) on cube face @p faceAxis at @p faceCoordinate.
  static glm::dvec3 faceCube(const CubeFace& f,
    int faceAxis,
    int faceCoordinate,
    const glm::dvec3& uv)
  {
    const auto bc = f.fromCanonical(uv.x, uv.y);
    glm::dvec3 cube(0.0);
    cube[faceAxis] = faceCoordinate != 0 ? 1.0 : 0.0;
    cube[kOther[faceAxis][0]] = bc[0];
    cube[kOther[faceAxis][1]] = bc[1];
    return cube;
  }

  /// The crossing on the unit sub-segment from @p lo along @p axis inside element face f.
  Crossing faceCrossing(const CubeFace& f, int faceAxis, const Point& lo, int axis, Piece& piece)
  {
    const int ob = kOther[faceAxis][0];
    const int oc = kOther[faceAxis][1];
    Point hi = lo;
    hi[static_cast<std::size_t>(axis)] += 1;
    const auto a =
      f.toCanonical(lo[static_cast<std::size_t>(ob)], lo[static_cast<std::size_t>(oc)], kSpan);
    const auto b =
      f.toCanonical(hi[static_cast<std::size_t>(ob)], hi[static_cast<std::size_t>(oc)], kSpan);
    const int along = a[0] != b[0] ? 0 : 1; // the canonical axis of the segment
    const int line = a[static_cast<std::size_t>(1 - along)];
    const int start =
      std::min(a[static_cast<std::size_t>(along)], b[static_cast<std::size_t>(along)]);
    const int faceCoordinate = lo[static_cast<std::size_t>(faceAxis)];
    const VertexKey key = makeKey(kFace,
      f.id,
      static_cast<std::uint64_t>(start) | (static_cast<std::uint64_t>(line) << 12) |
        (static_cast<std::uint64_t>(along) << 24));
    const std::uint32_t vertex = piece.keyed(key,
      [&]
      {
        const double fixed = static_cast<double>(line) / kSpan;
        const auto at = [&](double t)
        {
          std::array<double, 2> uv{};
          uv[static_cast<std::size_t>(along)] = t;
          uv[static_cast<std::size_t>(1 - along)] = fixed;
          return uv;
        };
        const auto fn = [&](double t, double* slope)
        {
          const auto uv = at(t);
          double g[2];
          const double v = detail::evalBernstein(f.field, p_, 2, uv.data(), g);
          if (slope != nullptr)
          {
            *slope = g[along];
          }
          return v;
        };
        const double s0 = static_cast<double>(start) / kSpan;
        const double s1 = static_cast<double>(start + 1) / kSpan;
        const double t = bracketedRoot(fn, s0, s1, fn(s0, nullptr), fn(s1, nullptr));
        const auto uv = at(t);
        LocalVertex v;
        glm::dvec3 position;
        for (int k = 0; k < 3; ++k)
        {
          position[k] = detail::evalBernstein(f.geometry[k], p_, 2, uv.data(), nullptr);
        }
        v.position = glm::vec3(position);
        v.carried = static_cast<float>(detail::evalBernstein(f.carried, p_, 2, uv.data(), nullptr));
        v.where = glm::dvec3(uv[0], uv[1], 0.0);
        v.normal = normalAt(faceCube(f, faceAxis, faceCoordinate, v.where));
        return v;
      });
    return { vertex, faceCube(f, faceAxis, faceCoordinate, piece.vertices[vertex].where), 0 };
  }

  /// The crossing on the unit sub-segment from @p lo along @p axis inside the element.
  Crossing interiorCrossing(const Point& lo, int axis, Piece& piece)
  {
    const VertexKey key = makeKey(kInterior,
      index_,
      static_cast<std::uint64_t>(pack(lo)) | (static_cast<std::uint64_t>(axis) << 27));
    const std::uint32_t vertex = piece.keyed(key,
      [&]
      {
        const glm::dvec3 base(static_cast<double>(lo[0]) / kSpan,
          static_cast<double>(lo[1]) / kSpan,
          static_cast<double>(lo[2]) / kSpan);
        const auto fn = [&](double t, double* slope)
        {
          glm::dvec3 q = base;
          q[axis] = t;
          glm::dvec3 g;
          const double v = fieldAt(q, &g);
          if (slope != nullptr)
          {
            *slope = g[axis];
          }
          return v;
        };
        Point hi = lo;
        hi[static_cast<std::size_t>(axis)] += 1;
        const double t = bracketedRoot(fn,
          base[axis],
          static_cast<double>(hi[static_cast<std::size_t>(axis)]) / kSpan,
          value(lo),
          value(hi));
        glm::dvec3 q = base;
        q[axis] = t;
        LocalVertex v = interiorVertex(q);
        v.where = q;
        return v;
      });
    return { vertex, piece.vertices[vertex].where, 0 };
  }

  // ---- Sub-cells --------------------------------------------------------------------------

  void extractLeaf(const Tree::Leaf& leaf, const Tree& tree, Piece& piece)
  {
    const int size = kSpan >> leaf.level;
    double d[8];
    int caseIndex = 0;
    Point corner[8];
    for (int c = 0; c < 8; ++c)
    {
      corner[c] = { leaf.origin[0] + kCorner[c][0] * size,
        leaf.origin[1] + kCorner[c][1] * size,
        leaf.origin[2] + kCorner[c][2] * size };
      d[c] = value(corner[c]);
      caseIndex |= in(d[c]) ? 1 << c : 0;
    }
    if (caseIndex == 0 || caseIndex == 255)
    {
      return;
    }
    ++piece.report.activeCells;
    Crossing ev[12];
    for (int e = 0; e < 12; ++e)
    {
      const int a = kEdgeCorners[e][0];
      const int b = kEdgeCorners[e][1];
      if (in(d[a]) == in(d[b]))
      {
        continue;
      }
      const int axis = kCorner[a][0] != kCorner[b][0] ? 0 : kCorner[a][1] != kCorner[b][1] ? 1 : 2;
      ev[e] = crossing(corner[a], axis, size, piece);
    }
    // Faces whose other side is divided more finely: the curve there is the finer side's, walked
    // from each crossing (walks[f][e]); it decides their pairing too.
    std::array<std::vector<std::array<int, 3>>, 6> finer;
    std::array<std::array<Walk, 12>, 6> walks;
    for (int f = 0; f < 6; ++f)
    {
      finer[static_cast<std::size_t>(f)] =
        finerSquares(leaf, tree, kLeafFaceAxis[f], kLeafFaceSide[f]);
    }
    const auto walkFrom = [&](int f, int e) -> const Walk&
    {
      Walk& w = walks[static_cast<std::size_t>(f)][static_cast<std::size_t>(e)];
      if (!w.done)
      {
        w = walk(leaf, finer[static_cast<std::size_t>(f)], f, ev[e], e, corner, piece);
        w.done = true;
      }
      return w;
    };
    // Bit f: ambiguous face f joins its inside corners: as the finer side's curve does, else
    // as the face's own polynomial does, the asymptotic decider only where neither resolves it.
    const std::uint8_t ambiguous = detail::ambiguousFaces(caseIndex);
    int joined = 0;
    for (int f = 0; f < 6; ++f)
    {
      if (((ambiguous >> f) & 1) == 0)
      {
        continue;
      }
      ++piece.report.ambiguousFaces;
      const int* c = kFaceCorners[f];
      bool join = saddleInside(d[c[0]], d[c[1]], d[c[2]], d[c[3]]);
      const int axis = kLeafFaceAxis[f];
      if (!finer[static_cast<std::size_t>(f)].empty())
      {
        // The walk from the crossing between corners 0 and 1 ends next to corner 1 (cutting
        // it off) or next to corner 0.
        const int e01 = faceEdge(f, 0);
        const Walk& w = walkFrom(f, e01);
        if (w.ok)
        {
          const bool cutsCorner1 = w.end == ev[faceEdge(f, 1)].vertex;
          join = !in(d[c[cutsCorner1 ? 1 : 0]]);
        }
      }
      else
      {
        const PlaneAnalysis face = analysePlane(axis,
          leaf.origin[static_cast<std::size_t>(axis)] + kLeafFaceSide[f] * size,
          leaf.origin[static_cast<std::size_t>(kOther[axis][0])],
          leaf.origin[static_cast<std::size_t>(kOther[axis][1])],
          size);
        if (face.paired)
        {
          join = !in(value(face.cut[0]));
        }
      }
      joined |= join ? 1 << f : 0;
    }
    const detail::CellLoops& loops = detail::cellLoops(caseIndex, joined);
    std::vector<std::uint32_t> loop;
    std::vector<glm::dvec3> params;
    std::vector<std::uint32_t> ring;
    std::vector<glm::dvec3> ringParams;
    for (int l = 0; l < loops.loopCount; ++l)
    {
      loop.clear();
      params.clear();
      const int begin = loops.begin[l];
      const int end = loops.begin[l + 1];
      for (int k = begin; k < end; ++k)
      {
        const int e = loops.edges[k];
        const int next = loops.edges[k + 1 < end ? k + 1 : begin];
        loop.push_back(ev[e].vertex);
        params.push_back(ev[e].cube);
        const int f = faceBetween().face[e][next];
        if (!finer[static_cast<std::size_t>(f)].empty())
        {
          const Walk& w = walkFrom(f, e);
          if (w.ok && w.end == ev[next].vertex)
          {
            loop.insert(loop.end(), w.chain.begin(), w.chain.end());
            params.insert(params.end(), w.params.begin(), w.params.end());
          }
          else
          {
            ++piece.report.brokenPatches;
          }
        }
      }
      // Collapsed parts of a tetrahedron's cube give one vertex twice in a row.
      ring.clear();
      ringParams.clear();
      for (std::size_t k = 0; k < loop.size(); ++k)
      {
        if (loop[k] != loop[(k + 1) % loop.size()])
        {
          ring.push_back(loop[k]);
          ringParams.push_back(params[k]);
        }
      }
      triangulate(leaf, ring, ringParams, piece);
    }
  }

  /// The faces (b, c, size), in the other two axes of @p axis, of the finer sub-cells across
  /// face (axis, side) of @p leaf, or none when that side is as coarse or coarser: the sub-cells
  /// of the neighbouring cell inside the element, or those the neighbouring element recorded on
  /// the element face.
  std::vector<std::array<int, 3>> finerSquares(const Tree::Leaf& leaf,
    const Tree& tree,
    int axis,
    int side) const
  {
    std::vector<std::array<int, 3>> squares;
    const int size = kSpan >> leaf.level;
    const auto ax = static_cast<std::size_t>(axis);
    const auto a1 = static_cast<std::size_t>(kOther[axis][0]);
    const auto a2 = static_cast<std::size_t>(kOther[axis][1]);
    const int plane = leaf.origin[ax] + side * size;
    const int b0 = leaf.origin[a1];
    const int c0 = leaf.origin[a2];
    if (plane == 0 || plane == kSpan)
    {
      const CubeFace& f = faces_[2 * ax + (plane != 0 ? 1 : 0)];
      if (f.kind != CubeFace::Real)
      {
        return squares;
      }
      const FaceRecord& record = ctx_.faces.at(f.key);
      const int other = record.element[0] == index_ ? 1 : 0;
      if (record.element[other] == kNone)
      {
        return squares; // the mesh's boundary
      }
      for (const auto& [u, v, q] : record.squares[other])
      {
        const auto p0 = f.fromCanonical(u, v, kSpan);
        const auto p1 = f.fromCanonical(u + q, v + q, kSpan);
        const int b = std::min(p0[0], p1[0]);
        const int c = std::min(p0[1], p1[1]);
        const bool overlaps = b < b0 + size && b + q > b0 && c < c0 + size && c + q > c0;
        if (!overlaps)
        {
          continue;
        }
        if (q >= size)
        {
          squares.clear();
          return squares; // the neighbour is as coarse here
        }
        squares.push_back({ b, c, q });
      }
      return squares;
    }
    Point neighbour = leaf.origin;
    neighbour[ax] += side != 0 ? size : -size;
    if (tree.divided.count(nodeKey(neighbour, leaf.level)) == 0)
    {
      return squares;
    }
    // The neighbour's leaves on the shared plane.
    std::vector<std::pair<Point, int>> stack(1, { neighbour, leaf.level });
    while (!stack.empty())
    {
      const auto [origin, level] = stack.back();
      stack.pop_back();
      const int half = (kSpan >> level) / 2;
      for (int q = 0; q < 8; ++q)
      {
        const Point child = { origin[0] + (q & 1) * half,
          origin[1] + ((q >> 1) & 1) * half,
          origin[2] + ((q >> 2) & 1) * half };
        const bool touches = side != 0 ? child[ax] == plane : child[ax] + half == plane;
        if (!touches)
        {
          continue;
        }
        const std::uint32_t key = nodeKey(child, level + 1);
        if (tree.divided.count(key) != 0)
        {
          stack.emplace_back(child, level + 1);
        }
        else if (tree.leafIndex.count(key) != 0)
        {
          squares.push_back({ child[a1], child[a2], half });
        }
      }
    }
    return squares;
  }

  /// The curve on a sub-cell face whose other side is divided more finely, from one crossing:
  /// the vertices it passes on that side's sub-cell edges and the crossing it ends at.
  struct Walk
  {
    bool done = false;
    bool ok = false;
    std::uint32_t end = 0;
    std::vector<std::uint32_t> chain;
    std::vector<glm::dvec3> params;
  };

  /// Edge k (between corners k and k + 1 of kFaceCorners[f]) of face f, as a kEdgeCorners index.
  static int faceEdge(int f, int k)
  {
    const int a = kFaceCorners[f][k];
    const int b = kFaceCorners[f][(k + 1) % 4];
    for (int e = 0; e < 12; ++e)
    {
      if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) ||
        (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
      {
        return e;
      }
    }
    return -1;
  }

  /**
   * Walks the curve across sub-cell face @p leafFace from crossing @p from (on edge
   * @p fromEdge) square by square through the finer side's sub-cell faces @p squares, taking
   * the vertices on their edges: both sides of the face then have the same edges.
   */
  Walk walk(const Tree::Leaf& leaf,
    const std::vector<std::array<int, 3>>& squares,
    int leafFace,
    const Crossing& from,
    int fromEdge,
    const Point corner[8],
    Piece& piece)
  {
    Walk out;
    const int axis = kLeafFaceAxis[leafFace];
    const int side = kLeafFaceSide[leafFace];
    ++piece.report.patchedFaces;
    const int size = kSpan >> leaf.level;
    const auto ax = static_cast<std::size_t>(axis);
    const auto a1 = static_cast<std::size_t>(kOther[axis][0]);
    const auto a2 = static_cast<std::size_t>(kOther[axis][1]);
    const int plane = leaf.origin[ax] + side * size;
    const int b0 = leaf.origin[a1];
    const int c0 = leaf.origin[a2];
    std::unordered_set<std::uint32_t> present;
    for (const auto& [b, c, q] : squares)
    {
      present.insert(pack({ b, c, q }));
    }
    // The square whose side `sideOnLine` (0 bottom, 1 right, 2 top, 3 left) lies on `line`
    // and holds the unit sub-segment starting at `at`.
    const auto findSquare = [&](int sideOnLine, int line, int at) -> std::array<int, 3>
    {
      for (int q = 1; q < size; q *= 2)
      {
        const int aligned = at - (at % q);
        std::array<int, 3> square{};
        switch (sideOnLine)
        {
          case 0:
            square = { aligned, line, q };
            break;
          case 1:
            square = { line - q, aligned, q };
            break;
          case 2:
            square = { aligned, line - q, q };
            break;
          default:
            square = { line, aligned, q };
            break;
        }
        if (present.count(pack(square)) != 0)
        {
          return square;
        }
      }
      return { -1, -1, -1 };
    };
    const auto point3 = [&](int b, int c)
    {
      Point p{};
      p[ax] = plane;
      p[a1] = b;
      p[a2] = c;
      return p;
    };
    // The side of the leaf's face the walk starts from.
    const Point& fa = corner[kEdgeCorners[fromEdge][0]];
    const bool horizontal = fa[a2] == corner[kEdgeCorners[fromEdge][1]][a2];
    int entry = horizontal ? (fa[a2] == c0 ? 0 : 2) : (fa[a1] == b0 ? 3 : 1);
    const int startLine = entry == 0 ? c0 : entry == 2 ? c0 + size : entry == 3 ? b0 : b0 + size;
    std::array<int, 3> square = findSquare(entry, startLine, from.start);
    for (std::size_t step = 0; step <= squares.size() && square[2] > 0; ++step)
    {
      const int b = square[0];
      const int c = square[1];
      const int q = square[2];
      const Point Q[4] = { point3(b, c), point3(b + q, c), point3(b + q, c + q), point3(b, c + q) };
      double v[4];
      for (int k = 0; k < 4; ++k)
      {
        v[k] = value(Q[k]);
      }
      int exits[4];
      int count = 0;
      for (int k = 0; k < 4; ++k)
      {
        if (k != entry && in(v[k]) != in(v[(k + 1) % 4]))
        {
          exits[count++] = k;
        }
      }
      int exit = -1;
      if (count == 1)
      {
        exit = exits[0];
      }
      else if (count == 3)
      {
        // Four crossings: the arc from the entry cuts off the corner after it or the one
        // before it, as the square's own polynomial (or, unresolved, the asymptotic decider)
        // pairs them: the finer side decided its sub-cell face the same way.
        const Point& after = Q[(entry + 1) % 4];
        bool cutAfter = in(v[(entry + 1) % 4]) != saddleInside(v[0], v[1], v[2], v[3]);
        const PlaneAnalysis face = analysePlane(axis, plane, b, c, q);
        if (face.paired)
        {
          cutAfter = after == face.cut[0] || after == face.cut[1];
        }
        exit = cutAfter ? (entry + 1) % 4 : (entry + 3) % 4;
      }
      if (exit < 0)
      {
        return out;
      }
      // The exit side as a segment from its lower end.
      const Point& start = exit == 0 ? Q[0] : exit == 1 ? Q[1] : exit == 2 ? Q[3] : Q[0];
      const int segmentAxis = exit == 0 || exit == 2 ? kOther[axis][0] : kOther[axis][1];
      const Crossing x = crossing(start, segmentAxis, q, piece);
      const bool onBoundary = (exit == 0 && c == c0) || (exit == 1 && b + q == b0 + size) ||
        (exit == 2 && c + q == c0 + size) || (exit == 3 && b == b0);
      if (onBoundary)
      {
        out.ok = true;
        out.end = x.vertex;
        return out;
      }
      out.chain.push_back(x.vertex);
      out.params.push_back(x.cube);
      const int line = exit == 0 ? c : exit == 1 ? b + q : exit == 2 ? c + q : b;
      entry = (exit + 2) % 4;
      square = findSquare(entry, line, x.start);
    }
    return out;
  }

  /// A disc bounded by @p ring: one triangle, or a fan from a centre placed on the level set.
  void triangulate(const Tree::Leaf& leaf,
    const std::vector<std::uint32_t>& ring,
    const std::vector<glm::dvec3>& params,
    Piece& piece)
  {
    const std::size_t count = ring.size();
    if (count < 3)
    {
      return;
    }
    const auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
    {
      // Loops wind with the inside on their left: reversed, the front faces lower values.
      if (flip_)
      {
        piece.triangle(a, b, c);
      }
      else
      {
        piece.triangle(c, b, a);
      }
    };
    if (count == 3)
    {
      emit(ring[0], ring[1], ring[2]);
      return;
    }
    const int size = kSpan >> leaf.level;
    const glm::dvec3 lo(static_cast<double>(leaf.origin[0]) / kSpan,
      static_cast<double>(leaf.origin[1]) / kSpan,
      static_cast<double>(leaf.origin[2]) / kSpan);
    const glm::dvec3 hi = lo + glm::dvec3(static_cast<double>(size) / kSpan);
    const glm::dvec3 centre = projectCentre(params, lo, hi, leaf.axis);
    const std::uint32_t c = piece.add(interiorVertex(centre));
    for (std::size_t k = 0; k < count; ++k)
    {
      emit(ring[k], ring[(k + 1) % count], c);
    }
  }

  /// A point on the level set inside the box [lo, hi], near the mean of @p params (the loop's
  /// vertices): where the box's monotone axis is known, on a line along it where the field
  /// changes sign across the box (the surface is a graph over the other two axes there), tried
  /// through the mean, then through points between the mean and each vertex; else Newton steps.
  glm::dvec3 projectCentre(const std::vector<glm::dvec3>& params,
    const glm::dvec3& lo,
    const glm::dvec3& hi,
    int axis) const
  {
    glm::dvec3 mean(0.0);
    for (const glm::dvec3& p : params)
    {
      mean += p;
    }
    mean = glm::clamp(mean / static_cast<double>(params.size()), lo, hi);
    const auto search = [&](int line, glm::dvec3& found)
    {
      const auto along = [&](glm::dvec3 start, glm::dvec3& out)
      {
        const int lineAxis = line;
        glm::dvec3 a = start;
        glm::dvec3 b = start;
        a[lineAxis] = lo[lineAxis];
        b[lineAxis] = hi[lineAxis];
        const double fa = fieldAt(a);
        const double fb = fieldAt(b);
        if (in(fa) == in(fb))
        {
          return false;
        }
        const auto fn = [&](double t, double* slope)
        {
          glm::dvec3 q = start;
          q[lineAxis] = t;
          glm::dvec3 g;
          const double v = fieldAt(q, &g);
          if (slope != nullptr)
          {
            *slope = g[lineAxis];
          }
          return v;
        };
        start[lineAxis] = bracketedRoot(fn, lo[lineAxis], hi[lineAxis], fa, fb);
        out = start;
        return true;
      };
      if (along(mean, found))
      {
        return true;
      }
      for (const double w : { 0.5, 0.8, 0.95 })
      {
        for (const glm::dvec3& p : params)
        {
          if (along(glm::clamp((1.0 - w) * mean + w * p, lo, hi), found))
          {
            return true;
          }
        }
      }
      return false;
    };
    // The monotone axis first (its root is the surface's only point on the line), then the
    // others (a root there is on the surface too).
    glm::dvec3 found;
    if (axis >= 0 && search(axis, found))
    {
      return found;
    }
    for (int other = 0; other < 3; ++other)
    {
      if (other != axis && search(other, found))
      {
        return found;
      }
    }
    glm::dvec3 p = mean;
    for (int iteration = 0; iteration < 12; ++iteration)
    {
      glm::dvec3 g;
      const double f = fieldAt(p, &g);
      const double g2 = glm::dot(g, g);
      if (!(g2 > 0.0) || std::abs(f) <= eps_)
      {
        break;
      }
      p = glm::clamp(p - (f / g2) * g, lo, hi);
    }
    return p;
  }

  const Context& ctx_;
  std::size_t index_;
  const CellForm& form_;
  int p_;
  int n_;
  double eps_ = 0.0;
  bool flip_ = false;
  std::array<double, kMaxCoefficients> b_{};
  std::array<double, kMaxCoefficients> carry_{};
  std::array<std::array<double, kMaxCoefficients>, 3> g_{};
  std::uint32_t cornerNode_[8] = {};
  std::array<CubeEdge, 12> edges_{};
  std::array<CubeFace, 6> faces_{};
  std::unordered_map<std::uint32_t, double> values_;
};
} // namespace

TriangleMesh extractIsosurface(const ElementMesh& mesh,
  float iso,
  const IsosurfaceOptions& options,
  IsosurfaceReport* report)
{
  validateField(mesh, "element mesh");
  if (options.carry != nullptr && options.carry->size() != mesh.nodes.size())
  {
    throw Error("element mesh: the carried field has " + std::to_string(options.carry->size()) +
      " values for " + std::to_string(mesh.nodes.size()) + " nodes");
  }
  TriangleMesh out;
  IsosurfaceReport total;
  if (!std::isfinite(iso) || !detail::spansIso(mesh.values, iso))
  {
    if (report != nullptr)
    {
      *report = total;
    }
    return out;
  }
  const int maxDepth = std::clamp(options.maxDepth, 0, kLevels);
  Context ctx{
    mesh, iso, options.carry, std::clamp(options.minDepth, 0, maxDepth), maxDepth, {}, {}, {}
  };
  const std::size_t cells = mesh.cellCount();
  ctx.orders.resize(cells);
  bool higherOrder = false;
  for (std::size_t c = 0; c < cells; ++c)
  {
    ctx.orders[c] = cellOrder(mesh.types[c], mesh.cell(c).size());
    const Shape shape = detail::cellForm(mesh.types[c], ctx.orders[c]).shape;
    higherOrder = higherOrder || shape == Shape::Tensor || shape == Shape::Simplex;
  }
  const auto isHigherOrder = [&](std::size_t c)
  {
    const Shape shape = detail::cellForm(mesh.types[c], ctx.orders[c]).shape;
    return shape == Shape::Tensor || shape == Shape::Simplex;
  };
  const std::size_t blocks = (cells + kBlock - 1) / kBlock;
  // 1–2: the sub-cells of higher-order elements, then what they leave on each element face.
  if (higherOrder)
  {
    ctx.trees.resize(cells);
    parallelFor(blocks,
      options.threads,
      [&](std::size_t block)
      {
        const std::size_t end = std::min(cells, (block + 1) * kBlock);
        for (std::size_t c = block * kBlock; c < end; ++c)
        {
          if (!isHigherOrder(c))
          {
            continue;
          }
          HigherOrderElement element(ctx, c, detail::cellForm(mesh.types[c], ctx.orders[c]));
          if (!element.inactive())
          {
            element.build(ctx.minDepth, ctx.maxDepth, ctx.trees[c]);
          }
        }
      });
    for (std::size_t c = 0; c < cells; ++c)
    {
      if (!ctx.trees[c].leaves.empty())
      {
        const HigherOrderElement element(ctx, c, detail::cellForm(mesh.types[c], ctx.orders[c]));
        element.share(ctx.trees[c], ctx.faces);
      }
    }
  }
  // 3: extraction, block by block.
  std::vector<Piece> pieces(blocks);
  parallelFor(blocks,
    options.threads,
    [&](std::size_t block)
    {
      Piece& piece = pieces[block];
      const std::size_t end = std::min(cells, (block + 1) * kBlock);
      for (std::size_t c = block * kBlock; c < end; ++c)
      {
        const CellForm& form = detail::cellForm(mesh.types[c], ctx.orders[c]);
        const std::span<const std::uint32_t> cell = mesh.cell(c);
        switch (form.shape)
        {
          case Shape::LinearTet:
            extractTet(ctx, cell, piece);
            break;
          case Shape::Trilinear:
            extractTrilinear(ctx, cell, form, piece);
            break;
          default:
            if (!ctx.trees[c].leaves.empty())
            {
              HigherOrderElement element(ctx, c, form);
              element.extract(ctx.trees[c], piece);
            }
            break;
        }
      }
      piece.index.clear();
    });
  // 4: merge in block order.
  std::unordered_map<VertexKey, std::uint32_t, KeyHash> global;
  std::size_t vertexCount = 0;
  std::size_t faceCount = 0;
  for (const Piece& piece : pieces)
  {
    vertexCount += piece.vertices.size();
    faceCount += piece.faces.size();
  }
  global.reserve(vertexCount);
  out.positions.reserve(vertexCount);
  out.normals.reserve(vertexCount);
  out.faces.reserve(faceCount);
  std::vector<std::uint32_t> remap;
  for (const Piece& piece : pieces)
  {
    remap.resize(piece.vertices.size());
    for (std::size_t v = 0; v < piece.vertices.size(); ++v)
    {
      const LocalVertex& lv = piece.vertices[v];
      const auto id = static_cast<std::uint32_t>(out.positions.size());
      if (lv.shared)
      {
        const auto [it, inserted] = global.try_emplace(lv.key, id);
        if (!inserted)
        {
          remap[v] = it->second;
          continue;
        }
      }
      remap[v] = id;
      out.positions.push_back(lv.position);
      out.normals.push_back(lv.normal);
      if (options.carry != nullptr)
      {
        total.carried.push_back(lv.carried);
      }
    }
    for (const Face& f : piece.faces)
    {
      const Face g{ remap[f[0]], remap[f[1]], remap[f[2]] };
      if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2])
      {
        out.faces.push_back(g);
      }
    }
    detail::addReport(total, piece.report);
    total.elements += piece.report.elements;
    total.higherOrderElements += piece.report.higherOrderElements;
    total.undecidedCells += piece.report.undecidedCells;
    total.deepestLevel = std::max(total.deepestLevel, piece.report.deepestLevel);
    total.patchedFaces += piece.report.patchedFaces;
    total.brokenPatches += piece.report.brokenPatches;
  }
  if (report != nullptr)
  {
    *report = std::move(total);
  }
  return out;
}
} // namespace hair
