/**
 * @file IsosurfaceCell.cpp
 * @brief Loop tables and the topology decisions of one trilinear cell.
 */
#include "iso/IsosurfaceCell.h"

#include <algorithm>
#include <vector>

namespace hair::detail
{
namespace
{
int edgeBetween(int a, int b)
{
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

struct Tables
{
  int faceEdges[6][4] = {};
  bool shareFace[12][12] = {};
  std::uint8_t ambiguous[256] = {};
  std::vector<CellLoops> loops; // 256 × 64

  Tables()
  {
    for (int f = 0; f < 6; ++f)
    {
      for (int j = 0; j < 4; ++j)
      {
        faceEdges[f][j] = edgeBetween(kFaceCorners[f][j], kFaceCorners[f][(j + 1) % 4]);
      }
      for (int a = 0; a < 4; ++a)
      {
        for (int b = 0; b < 4; ++b)
        {
          shareFace[faceEdges[f][a]][faceEdges[f][b]] = true;
        }
      }
    }
    for (int c = 0; c < 256; ++c)
    {
      for (int f = 0; f < 6; ++f)
      {
        const auto s = [&](int j) { return (c >> kFaceCorners[f][j]) & 1; };
        if (s(0) == s(2) && s(1) == s(3) && s(0) != s(1))
        {
          ambiguous[c] = static_cast<std::uint8_t>(ambiguous[c] | (1 << f));
        }
      }
    }
    loops.resize(std::size_t{ 256 } * 64);
    for (int c = 0; c < 256; ++c)
    {
      for (int bits = 0; bits < 64; ++bits)
      {
        if ((bits & ~ambiguous[c]) != 0)
        {
          continue; // filled from the canonical entry below
        }
        loops[static_cast<std::size_t>(c) * 64 + static_cast<std::size_t>(bits)] = build(c, bits);
      }
      for (int bits = 0; bits < 64; ++bits)
      {
        loops[static_cast<std::size_t>(c) * 64 + static_cast<std::size_t>(bits)] =
          loops[static_cast<std::size_t>(c) * 64 + static_cast<std::size_t>(bits & ambiguous[c])];
      }
    }
  }

  CellLoops build(int c, int bits) const
  {
    int next[12];
    std::fill(std::begin(next), std::end(next), -1);
    for (int f = 0; f < 6; ++f)
    {
      int s[4];
      for (int j = 0; j < 4; ++j)
      {
        s[j] = (c >> kFaceCorners[f][j]) & 1;
      }
      int crossings = 0;
      for (int j = 0; j < 4; ++j)
      {
        crossings += s[j] != s[(j + 1) % 4] ? 1 : 0;
      }
      for (int j = 0; j < 4; ++j)
      {
        // A crossing leaving the inside (counter-clockwise) starts a segment; it ends at a
        // crossing entering it: the unique one, or on a saddle face the neighbour that the
        // decider picks (inside joined: the next edge, cutting off the outside corner).
        if (!(s[j] == 1 && s[(j + 1) % 4] == 0))
        {
          continue;
        }
        int to = -1;
        if (crossings == 2)
        {
          for (int k = 1; k < 4; ++k)
          {
            const int m = (j + k) % 4;
            if (s[m] == 0 && s[(m + 1) % 4] == 1)
            {
              to = m;
            }
          }
        }
        else
        {
          to = ((bits >> f) & 1) != 0 ? (j + 1) % 4 : (j + 3) % 4;
        }
        next[faceEdges[f][j]] = faceEdges[f][to];
      }
    }
    CellLoops out;
    bool used[12] = {};
    int count = 0;
    for (int e = 0; e < 12; ++e)
    {
      if (next[e] < 0 || used[e])
      {
        continue;
      }
      out.begin[out.loopCount] = static_cast<std::uint8_t>(count);
      for (int x = e; !used[x]; x = next[x])
      {
        used[x] = true;
        out.edges[count++] = static_cast<std::uint8_t>(x);
      }
      ++out.loopCount;
    }
    out.begin[out.loopCount] = static_cast<std::uint8_t>(count);
    for (int l = 0; l < out.loopCount; ++l)
    {
      const int b = out.begin[l];
      const int n = out.begin[l + 1] - b;
      out.apex[l] = -1;
      if (n > 6)
      {
        continue;
      }
      // A fan from a crossing adds diagonals; none may join two crossings of one face (the
      // neighbour across that face could draw the same edge).
      for (int a = 0; a < n && out.apex[l] < 0; ++a)
      {
        bool ok = true;
        for (int k = 2; k <= n - 2 && ok; ++k)
        {
          ok = !shareFace[out.edges[b + a]][out.edges[b + (a + k) % n]];
        }
        if (ok)
        {
          out.apex[l] = static_cast<std::int8_t>(a);
        }
      }
    }
    return out;
  }
};

const Tables& tables()
{
  static const Tables instance;
  return instance;
}

struct UnionFind
{
  std::uint8_t parent[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
  int find(int x)
  {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  }
  void join(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
    {
      parent[std::max(a, b)] = static_cast<std::uint8_t>(std::min(a, b));
    }
  }
};

/// The t where p + t·m ≥ 0 (sign +1) or ≤ 0 (sign −1), intersected into [lo, hi].
void clip(double p, double m, int sign, double& lo, double& hi)
{
  p *= sign;
  m *= sign;
  if (m == 0.0)
  {
    if (p < 0.0)
    {
      lo = 1.0;
      hi = 0.0;
    }
    return;
  }
  const double r = -p / m;
  if (m > 0.0)
  {
    lo = std::max(lo, r);
  }
  else
  {
    hi = std::min(hi, r);
  }
}

/**
 * Are slice corners @p a and @p a+2 (a diagonal of the slice t = const) joined inside the cell
 * through slices where they are both of @p sign and the other two are not, by the slice's
 * saddle? q(t) = d_a d_{a+2} − d_{a+1} d_{a+3} ≥ 0 joins the inside diagonal, > 0 the outside.
 */
bool joinedThroughSlices(const float d[8], int a, int sign)
{
  double p[4];
  double m[4];
  for (int i = 0; i < 4; ++i)
  {
    p[i] = d[i];
    m[i] = static_cast<double>(d[i + 4]) - static_cast<double>(d[i]);
  }
  const int b = (a + 1) % 4;
  const int c = (a + 2) % 4;
  const int e = (a + 3) % 4;
  double lo = 0.0;
  double hi = 1.0;
  clip(p[a], m[a], sign, lo, hi);
  clip(p[c], m[c], sign, lo, hi);
  clip(p[b], m[b], -sign, lo, hi);
  clip(p[e], m[e], -sign, lo, hi);
  if (lo > hi)
  {
    return false;
  }
  const double qa = m[a] * m[c] - m[b] * m[e];
  const double qb = p[a] * m[c] + p[c] * m[a] - p[b] * m[e] - p[e] * m[b];
  const double qc = p[a] * p[c] - p[b] * p[e];
  const auto q = [&](double t) { return (qa * t + qb) * t + qc; };
  double best = std::max(q(lo), q(hi));
  if (qa < 0.0)
  {
    const double t = -qb / (2.0 * qa);
    if (t > lo && t < hi)
    {
      best = std::max(best, q(t));
    }
  }
  return sign > 0 ? best >= 0.0 : best > 0.0;
}
} // namespace

std::uint8_t ambiguousFaces(int caseIndex)
{
  return tables().ambiguous[caseIndex];
}

const CellLoops& cellLoops(int caseIndex, int insideJoined)
{
  return tables()
    .loops[static_cast<std::size_t>(caseIndex) * 64 + static_cast<std::size_t>(insideJoined & 63)];
}

int decideFaces(const float d[8], int caseIndex)
{
  int bits = 0;
  const int ambiguous = tables().ambiguous[caseIndex];
  for (int f = 0; f < 6; ++f)
  {
    if (((ambiguous >> f) & 1) == 0)
    {
      continue;
    }
    const int* c = kFaceCorners[f];
    // Inside pair (i0, i2) and outside pair: the saddle is inside iff d_i0·d_i2 ≥ d_o1·d_o3.
    const bool firstInside = ((caseIndex >> c[0]) & 1) != 0;
    const double d02 = static_cast<double>(d[c[0]]) * static_cast<double>(d[c[2]]);
    const double d13 = static_cast<double>(d[c[1]]) * static_cast<double>(d[c[3]]);
    const bool joined = firstInside ? d02 >= d13 : d13 >= d02;
    bits |= joined ? 1 << f : 0;
  }
  return bits;
}

int groupLoops(const float d[8],
  int caseIndex,
  int insideJoined,
  const CellLoops& loops,
  std::array<std::uint8_t, 4>& piece)
{
  if (loops.loopCount == 1)
  {
    piece[0] = 0;
    return 1;
  }
  const auto inside = [&](int corner) { return ((caseIndex >> corner) & 1) != 0; };
  UnionFind regions;
  // On the boundary: cube edges of one sign, and saddle faces' joined diagonals.
  for (const auto& edge : kEdgeCorners)
  {
    if (inside(edge[0]) == inside(edge[1]))
    {
      regions.join(edge[0], edge[1]);
    }
  }
  const int ambiguous = tables().ambiguous[caseIndex];
  for (int f = 0; f < 6; ++f)
  {
    if (((ambiguous >> f) & 1) == 0)
    {
      continue;
    }
    const int* c = kFaceCorners[f];
    const bool joinInside = ((insideJoined >> f) & 1) != 0;
    const bool firstInside = inside(c[0]);
    if (joinInside == firstInside)
    {
      regions.join(c[0], c[2]);
    }
    else
    {
      regions.join(c[1], c[3]);
    }
  }
  // Through the interior: every component of a slice t = const holds a slice corner (the
  // interpolant is harmonic), so diagonal vertical edges are joined exactly when some slice
  // joins them by its saddle.
  for (int a = 0; a < 2; ++a)
  {
    for (int sign = -1; sign <= 1; sign += 2)
    {
      if (!joinedThroughSlices(d, a, sign))
      {
        continue;
      }
      const auto cornerOf = [&](int vertical)
      {
        const bool want = sign > 0;
        return inside(vertical) == want ? vertical : vertical + 4;
      };
      regions.join(cornerOf(a), cornerOf(a + 2));
    }
  }
  int keys[4][2];
  int count = 0;
  for (int l = 0; l < loops.loopCount; ++l)
  {
    const int e = loops.edges[loops.begin[l]];
    const int c0 = kEdgeCorners[e][0];
    const int c1 = kEdgeCorners[e][1];
    const int in = regions.find(inside(c0) ? c0 : c1);
    const int out = regions.find(inside(c0) ? c1 : c0);
    int found = -1;
    for (int k = 0; k < count && found < 0; ++k)
    {
      if (keys[k][0] == in && keys[k][1] == out)
      {
        found = k;
      }
    }
    if (found < 0)
    {
      keys[count][0] = in;
      keys[count][1] = out;
      found = count++;
    }
    piece[static_cast<std::size_t>(l)] = static_cast<std::uint8_t>(found);
  }
  return count;
}
} // namespace hair::detail
