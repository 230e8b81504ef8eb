#include "hair/surface/FaceGrid.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace hair
{
glm::vec3 closestPointOnTriangle(const glm::vec3& p,
  const glm::vec3& a,
  const glm::vec3& b,
  const glm::vec3& c,
  TriangleFeature* feature)
{
  const auto set = [feature](TriangleFeature f)
  {
    if (feature)
    {
      *feature = f;
    }
  };
  const glm::vec3 ab = b - a;
  const glm::vec3 ac = c - a;
  const glm::vec3 ap = p - a;
  const float d1 = glm::dot(ab, ap);
  const float d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f)
  {
    set(TriangleFeature::Vertex0);
    return a;
  }
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp);
  const float d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3)
  {
    set(TriangleFeature::Vertex1);
    return b;
  }
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f)
  {
    set(TriangleFeature::Edge01);
    return a + d1 / (d1 - d3) * ab;
  }
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp);
  const float d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6)
  {
    set(TriangleFeature::Vertex2);
    return c;
  }
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f)
  {
    set(TriangleFeature::Edge20);
    return a + d2 / (d2 - d6) * ac;
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
  {
    set(TriangleFeature::Edge12);
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const float denominator = va + vb + vc;
  if (!(denominator > 0.0f))
  {
    // A degenerate triangle: the nearest of its corners.
    const float da = glm::dot(ap, ap);
    const float db = glm::dot(bp, bp);
    const float dc = glm::dot(cp, cp);
    set(da <= db && da <= dc ? TriangleFeature::Vertex0
        : db <= dc           ? TriangleFeature::Vertex1
                             : TriangleFeature::Vertex2);
    return da <= db && da <= dc ? a : db <= dc ? b : c;
  }
  set(TriangleFeature::Face);
  const float v = vb / denominator;
  const float w = vc / denominator;
  return a + ab * v + ac * w;
}

FaceGrid::FaceGrid(const TriangleMesh& mesh)
{
  corners_.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces)
  {
    corners_.push_back({ mesh.positions[f[0]], mesh.positions[f[1]], mesh.positions[f[2]] });
  }
  if (corners_.empty())
  {
    cellStart_.assign(2, 0);
    columnStart_.assign(2, 0);
    return;
  }
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  double meanEdge = 0.0;
  for (const auto& t : corners_)
  {
    lo = glm::min(lo, glm::min(t[0], glm::min(t[1], t[2])));
    hi = glm::max(hi, glm::max(t[0], glm::max(t[1], t[2])));
    meanEdge += glm::length(t[1] - t[0]) + glm::length(t[2] - t[1]) + glm::length(t[0] - t[2]);
  }
  meanEdge /= 3.0 * static_cast<double>(corners_.size());
  const glm::vec3 extent = glm::max(hi - lo, glm::vec3(1e-6f));
  // Cells about two edges wide, and no more than ~ 4 cells per face in all.
  float cell = std::max(static_cast<float>(2.0 * meanEdge), 1e-6f);
  const double maxCells = 4.0 * static_cast<double>(corners_.size()) + 64.0;
  while (static_cast<double>(std::ceil(extent.x / cell)) * std::ceil(extent.y / cell) *
      std::ceil(extent.z / cell) >
    maxCells)
  {
    cell *= 1.5f;
  }
  cellSize_ = cell;
  origin_ = lo;
  upper_ = hi;
  for (int a = 0; a < 3; ++a)
  {
    cells_[static_cast<std::size_t>(a)] =
      std::max(1, static_cast<int>(std::ceil(extent[a] / cell)));
  }
  const std::size_t cellCount = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
  // Two passes (count, fill) over each face's box of cells: compressed rows, no per-cell vectors.
  std::vector<std::uint32_t> counts(cellCount + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    if (pass == 1)
    {
      cellStart_.assign(cellCount + 1, 0);
      for (std::size_t i = 0; i < cellCount; ++i)
      {
        cellStart_[i + 1] = cellStart_[i] + counts[i];
      }
      cellFaces_.resize(cellStart_.back());
      std::fill(counts.begin(), counts.end(), 0u);
    }
    for (std::uint32_t fi = 0; fi < corners_.size(); ++fi)
    {
      const auto& t = corners_[fi];
      const glm::vec3 flo = glm::min(t[0], glm::min(t[1], t[2]));
      const glm::vec3 fhi = glm::max(t[0], glm::max(t[1], t[2]));
      for (int z = cellOf(flo.z, 2); z <= cellOf(fhi.z, 2); ++z)
      {
        for (int y = cellOf(flo.y, 1); y <= cellOf(fhi.y, 1); ++y)
        {
          for (int x = cellOf(flo.x, 0); x <= cellOf(fhi.x, 0); ++x)
          {
            const std::size_t id = cellIndex(x, y, z);
            if (pass == 1)
            {
              cellFaces_[cellStart_[id] + counts[id]] = fi;
            }
            ++counts[id];
          }
        }
      }
    }
  }
  // The columns: each face in every (x, y) column its box meets.
  const std::size_t columns = static_cast<std::size_t>(cells_[0]) * cells_[1];
  std::vector<std::uint32_t> columnCounts(columns + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    if (pass == 1)
    {
      columnStart_.assign(columns + 1, 0);
      for (std::size_t i = 0; i < columns; ++i)
      {
        columnStart_[i + 1] = columnStart_[i] + columnCounts[i];
      }
      columnFaces_.resize(columnStart_.back());
      std::fill(columnCounts.begin(), columnCounts.end(), 0u);
    }
    for (std::uint32_t fi = 0; fi < corners_.size(); ++fi)
    {
      const auto& t = corners_[fi];
      const glm::vec3 flo = glm::min(t[0], glm::min(t[1], t[2]));
      const glm::vec3 fhi = glm::max(t[0], glm::max(t[1], t[2]));
      for (int y = cellOf(flo.y, 1); y <= cellOf(fhi.y, 1); ++y)
      {
        for (int x = cellOf(flo.x, 0); x <= cellOf(fhi.x, 0); ++x)
        {
          const std::size_t id = static_cast<std::size_t>(y) * cells_[0] + x;
          if (pass == 1)
          {
            columnFaces_[columnStart_[id] + columnCounts[id]] = fi;
          }
          ++columnCounts[id];
        }
      }
    }
  }
  // Highest first: a ray going up from a point stops looking at the first face below it.
  for (std::size_t i = 0; i < columns; ++i)
  {
    std::sort(columnFaces_.begin() + columnStart_[i],
      columnFaces_.begin() + columnStart_[i + 1],
      [this](std::uint32_t a, std::uint32_t b)
      {
        const float za = std::max({ corners_[a][0].z, corners_[a][1].z, corners_[a][2].z });
        const float zb = std::max({ corners_[b][0].z, corners_[b][1].z, corners_[b][2].z });
        return za > zb || (za == zb && a < b);
      });
  }
}

std::span<const std::uint32_t> FaceGrid::column(float x, float y) const
{
  if (corners_.empty() || x < origin_.x || y < origin_.y || x > upper_.x || y > upper_.y)
  {
    return {};
  }
  const std::size_t id =
    static_cast<std::size_t>(cellOf(y, 1)) * static_cast<std::size_t>(cells_[0]) +
    static_cast<std::size_t>(cellOf(x, 0));
  return { columnFaces_.data() + columnStart_[id], columnStart_[id + 1] - columnStart_[id] };
}

int FaceGrid::cellOf(float coordinate, int axis) const
{
  const float c = std::floor((coordinate - origin_[axis]) / cellSize_);
  const int last = cells_[static_cast<std::size_t>(axis)] - 1;
  // Compared as floats first: a far-away point must not overflow the int conversion.
  return c <= 0.0f ? 0 : c >= static_cast<float>(last) ? last : static_cast<int>(c);
}

std::vector<std::uint32_t> FaceGrid::facesInBox(const glm::vec3& lo, const glm::vec3& hi) const
{
  std::vector<std::uint32_t> result;
  if (corners_.empty() || glm::any(glm::greaterThan(lo, upper_)) ||
    glm::any(glm::lessThan(hi, origin_)))
  {
    return result;
  }
  for (int z = cellOf(lo.z, 2); z <= cellOf(hi.z, 2); ++z)
  {
    for (int y = cellOf(lo.y, 1); y <= cellOf(hi.y, 1); ++y)
    {
      for (int x = cellOf(lo.x, 0); x <= cellOf(hi.x, 0); ++x)
      {
        const std::size_t id = cellIndex(x, y, z);
        for (std::uint32_t k = cellStart_[id]; k < cellStart_[id + 1]; ++k)
        {
          const std::uint32_t fi = cellFaces_[k];
          const auto& t = corners_[fi];
          const glm::vec3 flo = glm::min(t[0], glm::min(t[1], t[2]));
          const glm::vec3 fhi = glm::max(t[0], glm::max(t[1], t[2]));
          if (glm::all(glm::lessThanEqual(flo, hi)) && glm::all(glm::lessThanEqual(lo, fhi)))
          {
            result.push_back(fi);
          }
        }
      }
    }
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

ClosestFace FaceGrid::closest(const glm::vec3& p, float maxDistance) const
{
  ClosestFace best;
  if (corners_.empty() || !(maxDistance >= 0.0f))
  {
    return best;
  }
  const float limitSquared =
    std::isfinite(maxDistance) ? maxDistance * maxDistance : std::numeric_limits<float>::max();
  best.distanceSquared = limitSquared;
  const auto test = [&](std::uint32_t fi)
  {
    const auto& t = corners_[fi];
    // The box's distance bounds the triangle's from below: most faces stop here.
    const glm::vec3 flo = glm::min(t[0], glm::min(t[1], t[2]));
    const glm::vec3 fhi = glm::max(t[0], glm::max(t[1], t[2]));
    const glm::vec3 outside = glm::max(glm::max(flo - p, p - fhi), glm::vec3(0.0f));
    if (glm::dot(outside, outside) >= best.distanceSquared)
    {
      return;
    }
    TriangleFeature feature = TriangleFeature::Face;
    const glm::vec3 q = closestPointOnTriangle(p, t[0], t[1], t[2], &feature);
    const glm::vec3 d = q - p;
    const float distanceSquared = glm::dot(d, d);
    if (distanceSquared < best.distanceSquared ||
      (distanceSquared == best.distanceSquared && fi < best.face))
    {
      best.face = fi;
      best.point = q;
      best.distanceSquared = distanceSquared;
      best.feature = feature;
    }
  };
  if (maxDistance < 0.5f * cellSize_)
  {
    // A short reach: every face within it is listed in the (at most 8) cells its box meets.
    const glm::vec3 lo = p - glm::vec3(maxDistance);
    const glm::vec3 hi = p + glm::vec3(maxDistance);
    if (glm::any(glm::greaterThan(lo, upper_)) || glm::any(glm::lessThan(hi, origin_)))
    {
      best.distanceSquared = std::numeric_limits<float>::max();
      return best;
    }
    for (int z = cellOf(lo.z, 2); z <= cellOf(hi.z, 2); ++z)
    {
      for (int y = cellOf(lo.y, 1); y <= cellOf(hi.y, 1); ++y)
      {
        for (int x = cellOf(lo.x, 0); x <= cellOf(hi.x, 0); ++x)
        {
          const std::size_t id = cellIndex(x, y, z);
          for (std::uint32_t k = cellStart_[id]; k < cellStart_[id + 1]; ++k)
          {
            test(cellFaces_[k]);
          }
        }
      }
    }
    if (!best.found())
    {
      best.distanceSquared = std::numeric_limits<float>::max();
    }
    return best;
  }
  const std::array<int, 3> c{ cellOf(p.x, 0), cellOf(p.y, 1), cellOf(p.z, 2) };
  const int maxRing = std::max({ cells_[0], cells_[1], cells_[2] });
  for (int ring = 0; ring <= maxRing; ++ring)
  {
    std::array<int, 3> from{};
    std::array<int, 3> to{};
    for (std::size_t a = 0; a < 3; ++a)
    {
      from[a] = std::max(0, c[a] - ring);
      to[a] = std::min(cells_[a] - 1, c[a] + ring);
    }
    for (int z = from[2]; z <= to[2]; ++z)
    {
      for (int y = from[1]; y <= to[1]; ++y)
      {
        for (int x = from[0]; x <= to[0]; ++x)
        {
          // Only the shell of this ring: the inside was searched by the smaller rings.
          if (std::abs(x - c[0]) != ring && std::abs(y - c[1]) != ring &&
            std::abs(z - c[2]) != ring)
          {
            continue;
          }
          const std::size_t id = cellIndex(x, y, z);
          for (std::uint32_t k = cellStart_[id]; k < cellStart_[id + 1]; ++k)
          {
            test(cellFaces_[k]);
          }
        }
      }
    }
    // Everything not searched yet lies outside the box of cells within this ring of p's cell.
    float gap = std::numeric_limits<float>::max();
    bool all = true;
    for (std::size_t a = 0; a < 3; ++a)
    {
      const auto axis = static_cast<glm::length_t>(a);
      if (from[a] > 0)
      {
        gap = std::min(gap, p[axis] - (origin_[axis] + static_cast<float>(from[a]) * cellSize_));
        all = false;
      }
      if (to[a] < cells_[a] - 1)
      {
        gap = std::min(gap, origin_[axis] + static_cast<float>(to[a] + 1) * cellSize_ - p[axis]);
        all = false;
      }
    }
    if (all || (gap > 0.0f && gap * gap >= best.distanceSquared))
    {
      break;
    }
  }
  if (!best.found())
  {
    best.distanceSquared = std::numeric_limits<float>::max();
  }
  return best;
}

std::size_t FaceGrid::memoryBytes() const
{
  return corners_.capacity() * sizeof(corners_[0]) +
    (cellStart_.capacity() + cellFaces_.capacity() + columnStart_.capacity() +
      columnFaces_.capacity()) *
    sizeof(std::uint32_t);
}
} // namespace hair
