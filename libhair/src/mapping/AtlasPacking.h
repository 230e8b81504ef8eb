#pragma once
/**
 * @file AtlasPacking.h
 * @brief Packing an atlas's flattened charts into the unit square (private to mapping/).
 */
#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace hair::atlas
{
/// One flattened chart: uvs at the surface's own scale (texture area = surface area), faces over
/// them, wound counter-clockwise.
struct PackChart
{
  std::vector<glm::dvec2> uv;
  std::vector<std::array<std::uint32_t, 3>> faces;
};

/// Where the charts went.
struct Packing
{
  /// Per chart, per vertex: the packed uv in [0, 1]².
  std::vector<std::vector<glm::dvec2>> uv;
  double texelsPerUnitLength = 0.0; ///< the common scale, in grid texels
  double packedShare = 0.0;         ///< share of the grid's texels the charts touch
};

/**
 * Packs @p charts on a @p resolution² grid so that no texel is touched by two charts and at least
 * @p gutter texels lie between any two (Chebyshev distance), every chart at the same, largest
 * scale found (within 0.3 %). Charts keep their winding: they are turned, never mirrored.
 * Deterministic. Throws hair::Error when nothing fits (more charts than the grid has texels).
 */
Packing packCharts(const std::vector<PackChart>& charts, int resolution, int gutter);
} // namespace hair::atlas
