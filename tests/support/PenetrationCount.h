#pragma once
/**
 * @file PenetrationCount.h
 * @brief What the collision tests measure a groom by: its model's size, and its nodes inside the
 * surface counted by the exact inside test (analysis/InsideTest), never by the collision field.
 */
#include "hair/analysis/InsideTest.h"
#include "hair/growth/Groom.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cstddef>

namespace follicle::test
{
/// The diagonal of @p mesh's bounding box.
inline float meshDiagonal(const hair::TriangleMesh& mesh)
{
  glm::vec3 lo(1e30f);
  glm::vec3 hi(-1e30f);
  for (const glm::vec3& p : mesh.positions)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

/// Nodes (roots excluded) of @p groom inside the surface, by the exact test @p inside.
inline std::size_t nodesInside(const hair::Groom& groom, const hair::InsideTest& inside)
{
  std::size_t count = 0;
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      for (std::size_t i = 1; i < n; ++i)
      {
        count += inside.inside(tile.nodes[s * n + i]) ? 1 : 0;
      }
    }
  }
  return count;
}
} // namespace follicle::test
