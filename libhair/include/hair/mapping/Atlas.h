#pragma once
/**
 * @file Atlas.h
 * @brief Automatic texture coordinates a groom can grow on: the surface cut into charts, each
 * flattened with a free border, all at the same texels per unit area, packed into the unit
 * square with a gutter between them.
 *
 * One seam (AutoUv.h) flattens a closed mesh into one chart whose protrusions shrink enormously
 * (the bunny's ears get a sixth of their share of texels): per-texel hair is bare there and a
 * brush paints a smear. Charts bounded in stretch keep every part of the surface at nearly the
 * same texel size; the price is seams, and growth on an atlas has neither a gap nor double
 * density along them, because every surface point maps to exactly one texture point and no
 * texel is touched by two charts (the gutter).
 *
 * Charting is top-down: each connected component starts as one region (a large closed one as six,
 * which it needs anyway); a region that is not a topological disk, whose normals deviate more
 * than AtlasParameters::maxNormalAngle from their mean, or whose flattening folds, overlaps itself
 * or has an L2 stretch above AtlasParameters::maxStretch is split in two (Lloyd iterations of two
 * proxies, a normal and a centroid, over its faces, as variational shape approximation grows its
 * regions; then saw teeth are filed off the border) until every region passes. The regions of a
 * level are flattened in parallel (CGAL LSCM or ARAP with a free border, flattenDisk in AutoUv.h).
 * Each chart is scaled to its surface area, turned to its minimum-area bounding rectangle,
 * rasterised conservatively on the packing grid and placed first-fit (four quarter turns tried)
 * with its raster dilated by the gutter; a bisection finds the largest common scale at which every
 * chart fits.
 */
#include "hair/style/Style.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hair
{
/// What computeAtlas did and how long each part took (wall clock).
struct AtlasReport
{
  std::size_t charts = 0;
  std::size_t flattened = 0; ///< regions flattened (accepted or not)
  std::size_t splits = 0;    ///< regions split in two
  /// Splits by reason: [1] not a disk, [2] normal cone, [3] solver failed, [4] folded,
  /// [5] overlapping itself, [6] stretch above the bound ([0] unused).
  std::array<std::size_t, 7> splitsBy{};
  std::size_t seamEdges = 0; ///< surface edges between two charts
  double chartingMs = 0.0;   ///< splitting regions and checking them (flattening excluded)
  double flatteningMs = 0.0; ///< CGAL's parameterizers, summed over the threads' wall clock
  double packingMs = 0.0;    ///< orienting, rasterising and placing the charts
  double totalMs = 0.0;
  double texelsPerArea = 0.0; ///< packing-grid texels per unit surface area
  double packedShare = 0.0;   ///< share of the grid's texels some chart touches
};

/**
 * The atlas of @p surface (any triangle mesh: closed, with borders, several components).
 * Output: an Atlas whose mesh has the surface's faces in the same order on vertices split along
 * chart borders, the surface's positions and normals (area-weighted vertex normals when it has
 * none, the same on both sides of a seam) and uvs in [0, 1]². Deterministic: the same mesh and
 * parameters give the same atlas on any number of @p threads (0 = all cores).
 * Throws hair::Error for a mesh without faces, invalid parameters, or a surface so large that its
 * charts cannot be packed at the grid's resolution.
 */
Atlas computeAtlas(const TriangleMesh& surface,
  const AtlasParameters& parameters,
  AtlasReport* report = nullptr,
  int threads = 0);

/// Throws hair::Error naming @p source for parameters outside their limits (maxStretch ≥ 1,
/// 0 < maxNormalAngle ≤ 180, 1 ≤ gutter ≤ 64, 16 ≤ resolution ≤ 16384, gutter below a quarter
/// of the resolution).
void validateAtlasParameters(const AtlasParameters& parameters, const std::string& source);

/**
 * True when @p atlas was made for @p surface: the same number of faces, each corner of each face
 * at its surface corner's position (within 1e-5 of the surface's size), uvs finite.
 */
bool atlasFits(const Atlas& atlas, const TriangleMesh& surface);

/**
 * The mesh hair grows on: @p atlas's faces and uvs with @p surface's own positions and normals
 * (area-weighted vertex normals when the surface has none). Throws hair::Error when the atlas does
 * not fit the surface.
 */
TriangleMesh atlasGrowthMesh(const Atlas& atlas, const TriangleMesh& surface);

/// The chart of every face of an atlas mesh (its connected components over shared vertices,
/// numbered by their lowest face). Shape #F.
std::vector<std::uint32_t> atlasChartOfFace(const TriangleMesh& atlasMesh);

/// The chart borders in texture space: one segment (two uvs) per edge used by a single face of
/// the atlas mesh. What the map previews draw.
std::vector<std::array<glm::vec2, 2>> atlasBorderSegments(const TriangleMesh& atlasMesh);

/// "arap" or "lscm"; nothing for anything else.
std::optional<AtlasFlattening> parseAtlasFlattening(const std::string& name);
/// "arap" or "lscm".
const char* atlasFlatteningName(AtlasFlattening flattening);
} // namespace hair
