#pragma once
/**
 * @file PenetrationCount.h
 * @brief What the collision tests grow and measure: long uniform fur, the model's size, and the
 * nodes inside the surface counted by the exact inside test (analysis/InsideTest), never by the
 * collision field.
 */
#include "hair/analysis/InsideTest.h"
#include "hair/growth/Groom.h"
#include "hair/style/Style.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cstddef>

namespace follicle::test
{
/// Uniform fur of @p length everywhere, spherical mapping, gravity on, no bounding volume: the
/// groom issue 12 found going through its models (0.3 % to 39 % of the nodes inside).
inline hair::Style longFur(float length, float maxDensity, bool collision, int segments = 15)
{
  hair::Style style = hair::makeEmptyStyle(128);
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      style.placement.image.at(x, y, 0) = 1.0f;
      style.placement.image.at(x, y, 1) = 1.0f;
    }
  }
  style.mapping.kind = hair::MappingKind::Spherical;
  style.growth.maxLength = length;
  style.growth.maxDensity = maxDensity;
  style.growth.segments = segments;
  style.growth.gravity = 1.0f;
  style.growth.stiffness = 1.0f;
  style.volume.kind = hair::VolumeKind::None;
  style.collision.enabled = collision;
  return style;
}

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
