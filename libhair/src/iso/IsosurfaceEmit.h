#pragma once
/**
 * @file IsosurfaceEmit.h
 * @brief What the extractions share (private to libhair): the trilinear interpolant of a cell,
 * its crossings and centres, the triangles of one cell from its loops (discs and tubes), and a
 * trilinear element's geometry map and normals.
 */
#include "hair/iso/Isosurface.h"

#include "iso/IsosurfaceCell.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hair::detail
{
using Face = std::array<std::uint32_t, 3>;

/// Value and parameter-space gradient of the trilinear interpolant of @p d at @p p.
inline float trilinear(const float d[8], const glm::dvec3& p, glm::dvec3* gradient)
{
  double value = 0.0;
  glm::dvec3 g(0.0);
  for (int c = 0; c < 8; ++c)
  {
    const double wr = kCorner[c][0] != 0 ? p.x : 1.0 - p.x;
    const double ws = kCorner[c][1] != 0 ? p.y : 1.0 - p.y;
    const double wt = kCorner[c][2] != 0 ? p.z : 1.0 - p.z;
    const double sr = kCorner[c][0] != 0 ? 1.0 : -1.0;
    const double ss = kCorner[c][1] != 0 ? 1.0 : -1.0;
    const double st = kCorner[c][2] != 0 ? 1.0 : -1.0;
    value += d[c] * wr * ws * wt;
    g += static_cast<double>(d[c]) * glm::dvec3(sr * ws * wt, wr * ss * wt, wr * ws * st);
  }
  if (gradient != nullptr)
  {
    *gradient = g;
  }
  return static_cast<float>(value);
}

/// Parameter of the crossing on cell edge e (from its first corner).
inline glm::dvec3 crossingParameter(const float d[8], int e)
{
  const int a = kEdgeCorners[e][0];
  const int b = kEdgeCorners[e][1];
  const double t = static_cast<double>(d[a]) / (static_cast<double>(d[a]) - d[b]);
  return glm::dvec3(kCorner[a][0], kCorner[a][1], kCorner[a][2]) +
    t *
    glm::dvec3(
      kCorner[b][0] - kCorner[a][0], kCorner[b][1] - kCorner[a][1], kCorner[b][2] - kCorner[a][2]);
}

/// A few Newton steps from @p p towards the isosurface, inside the cell.
inline glm::dvec3 projectToSurface(const float d[8], glm::dvec3 p)
{
  for (int iteration = 0; iteration < 4; ++iteration)
  {
    glm::dvec3 g;
    const double f = trilinear(d, p, &g);
    const double g2 = glm::dot(g, g);
    if (!(g2 > 1e-30))
    {
      break;
    }
    p = glm::clamp(p - (f / g2) * g, glm::dvec3(1e-3), glm::dvec3(1.0 - 1e-3));
  }
  return p;
}

/**
 * Triangles of one cell. edgeVertex[e] holds the vertex of every crossing edge; newVertex(p)
 * makes a vertex at parameter p (a loop centre or a tube's ring). Triangles are wound with the
 * lower values in front unless @p flip. With @p centres, every loop of more than three crossings
 * is fanned from its centre (curved elements: the centre follows the element's geometry).
 */
template<class NewVertex>
void emitCell(const float d[8],
  int caseIndex,
  const std::uint32_t edgeVertex[12],
  bool flip,
  bool centres,
  NewVertex&& newVertex,
  std::vector<Face>& faces,
  IsosurfaceReport& report)
{
  const int bits = detail::decideFaces(d, caseIndex);
  const CellLoops& loops = detail::cellLoops(caseIndex, bits);
  ++report.activeCells;
  report.ambiguousFaces +=
    static_cast<std::size_t>(std::popcount(detail::ambiguousFaces(caseIndex)));
  // Loop order winds towards the inside; emit the reverse so the front faces the lower values.
  const auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    faces.push_back(flip ? Face{ a, b, c } : Face{ c, b, a });
  };
  const auto loopVertex = [&](int l, int k)
  {
    const int n = loops.begin[l + 1] - loops.begin[l];
    return edgeVertex[loops.edges[loops.begin[l] + ((k % n) + n) % n]];
  };
  const auto loopCentre = [&](int l)
  {
    glm::dvec3 sum(0.0);
    for (int k = loops.begin[l]; k < loops.begin[l + 1]; ++k)
    {
      sum += crossingParameter(d, loops.edges[k]);
    }
    return sum / static_cast<double>(loops.begin[l + 1] - loops.begin[l]);
  };
  const auto disc = [&](int l)
  {
    const int n = loops.begin[l + 1] - loops.begin[l];
    if (loops.apex[l] >= 0 && !(centres && n > 3))
    {
      const int a = loops.apex[l];
      for (int k = 1; k + 1 < n; ++k)
      {
        emit(loopVertex(l, a), loopVertex(l, a + k), loopVertex(l, a + k + 1));
      }
      return;
    }
    const std::uint32_t centre = newVertex(projectToSurface(d, loopCentre(l)));
    for (int k = 0; k < n; ++k)
    {
      emit(loopVertex(l, k), loopVertex(l, k + 1), centre);
    }
  };
  if (loops.loopCount == 1)
  {
    disc(0);
    return;
  }
  std::array<std::uint8_t, 4> piece{};
  const int pieces = detail::groupLoops(d, caseIndex, bits, loops, piece);
  for (int p = 0; p < pieces; ++p)
  {
    int members[4];
    int count = 0;
    for (int l = 0; l < loops.loopCount; ++l)
    {
      if (piece[static_cast<std::size_t>(l)] == p)
      {
        members[count++] = l;
      }
    }
    if (count != 2)
    {
      // One loop: a disc. Three or more cannot happen for a trilinear function (a piece joins
      // at most two loops); should it, discs keep the surface closed and manifold.
      for (int k = 0; k < count; ++k)
      {
        disc(members[k]);
      }
      continue;
    }
    // A tube between loops A and B: a ring W parallel to B, half way to A's centre, a zipper
    // from A to W and a strip from W to B. Every diagonal ends on a new ring vertex, so no
    // other cell can draw the same edge.
    ++report.tunnels;
    const int la = members[0];
    const int lb = members[1];
    const int na = loops.begin[la + 1] - loops.begin[la];
    const int nb = loops.begin[lb + 1] - loops.begin[lb];
    const glm::dvec3 centreA = loopCentre(la);
    std::uint32_t ring[12];
    glm::dvec3 ringParameter[12];
    for (int k = 0; k < nb; ++k)
    {
      const glm::dvec3 pb = crossingParameter(d, loops.edges[loops.begin[lb] + k]);
      ringParameter[k] = projectToSurface(d, 0.5 * (pb + centreA));
      ring[k] = newVertex(ringParameter[k]);
    }
    for (int k = 0; k < nb; ++k)
    {
      emit(loopVertex(lb, k), loopVertex(lb, k + 1), ring[k]);
      emit(loopVertex(lb, k + 1), ring[(k + 1) % nb], ring[k]);
    }
    // Zipper: A forwards, W backwards, from the ring vertex nearest A's first crossing.
    glm::dvec3 pa[12];
    for (int k = 0; k < na; ++k)
    {
      pa[k] = crossingParameter(d, loops.edges[loops.begin[la] + k]);
    }
    int j = 0;
    for (int k = 1; k < nb; ++k)
    {
      if (glm::distance(ringParameter[k], pa[0]) < glm::distance(ringParameter[j], pa[0]))
      {
        j = k;
      }
    }
    int i = 0;
    int advancedA = 0;
    int advancedW = 0;
    while (advancedA < na || advancedW < nb)
    {
      const int jPrev = (j + nb - 1) % nb;
      // Advance in proportion (never all of one loop first: the closing diagonal would repeat).
      const bool advanceA =
        advancedW == nb || (advancedA < na && (advancedA + 1) * nb <= (advancedW + 1) * na);
      if (advanceA)
      {
        emit(loopVertex(la, i), loopVertex(la, i + 1), ring[j]);
        i = (i + 1) % na;
        ++advancedA;
      }
      else
      {
        emit(ring[jPrev], ring[j], loopVertex(la, i));
        j = jPrev;
        ++advancedW;
      }
    }
  }
}

inline glm::vec3 unitOrZero(const glm::dvec3& v)
{
  const double length = glm::length(v);
  return length > 0.0 ? glm::vec3(v / length) : glm::vec3(0.0f);
}

inline void addReport(IsosurfaceReport& total, const IsosurfaceReport& part)
{
  total.activeCells += part.activeCells;
  total.ambiguousFaces += part.ambiguousFaces;
  total.tunnels += part.tunnels;
}

inline bool spansIso(const std::vector<float>& values, float iso)
{
  bool below = false;
  bool above = false;
  for (std::size_t i = 0; i < values.size() && !(below && above); ++i)
  {
    below = below || values[i] < iso;
    above = above || values[i] >= iso;
  }
  return below && above;
}

// ---- Hexahedra -----------------------------------------------------------------------------

inline glm::dvec3 mapPoint(const glm::dvec3 x[8], const glm::dvec3& p, glm::dmat3* jacobian)
{
  glm::dvec3 world(0.0);
  glm::dvec3 dr(0.0);
  glm::dvec3 ds(0.0);
  glm::dvec3 dt(0.0);
  for (int c = 0; c < 8; ++c)
  {
    const double wr = kCorner[c][0] != 0 ? p.x : 1.0 - p.x;
    const double ws = kCorner[c][1] != 0 ? p.y : 1.0 - p.y;
    const double wt = kCorner[c][2] != 0 ? p.z : 1.0 - p.z;
    world += wr * ws * wt * x[c];
    dr += (kCorner[c][0] != 0 ? 1.0 : -1.0) * ws * wt * x[c];
    ds += (kCorner[c][1] != 0 ? 1.0 : -1.0) * wr * wt * x[c];
    dt += (kCorner[c][2] != 0 ? 1.0 : -1.0) * wr * ws * x[c];
  }
  if (jacobian != nullptr)
  {
    *jacobian = glm::dmat3(dr, ds, dt); // columns: d world / d parameter
  }
  return world;
}

/// World-space normal (towards lower values) at parameter p of an element.
inline glm::vec3 elementNormal(const glm::dvec3 x[8], const float d[8], const glm::dvec3& p)
{
  glm::dmat3 jacobian;
  mapPoint(x, p, &jacobian);
  glm::dvec3 g;
  trilinear(d, p, &g);
  const double det = glm::determinant(jacobian);
  if (!(std::abs(det) > 0.0))
  {
    return glm::vec3(0.0f);
  }
  // ∇_x f = J^{-T} ∇_p f.
  return -unitOrZero(glm::transpose(glm::inverse(jacobian)) * g);
}
} // namespace hair::detail
