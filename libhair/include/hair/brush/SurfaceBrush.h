#pragma once
/**
 * @file SurfaceBrush.h
 * @brief Which texels of a map a brush covers when it touches the surface at a point.
 *
 * A brush is a ball of a world-space radius around the point where the ray through the cursor
 * hits the surface. Its footprint is every texel of the map whose position on the surface lies
 * in the ball, weighted by a falloff: distances are measured on the model, not in texture space,
 * so a distorted mapping does not change the brush's size on the surface.
 */
#include "hair/growth/HairGrower.h"
#include "hair/mapping/Mapping.h"
#include "hair/surface/FaceGrid.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace hair
{
/// One texel under a brush: index y * width + x into the map, its weight in (0, 1], and the
/// unit geometric normal of the face it lies on (what the smooth and puff brushes take the
/// tangent plane from; zero where unknown).
struct TexelWeight
{
  std::uint32_t texel = 0;
  float weight = 0.0f;
  glm::vec3 normal{ 0.0f };
};

/// The texels a stamp covers, ascending by index, and at most two rects bounding them (the
/// footprint of a wrapping map may straddle its u seam).
struct BrushFootprint
{
  std::vector<TexelWeight> texels;
  std::vector<TexelRect> rects;
  bool empty() const { return texels.empty(); }
};

/**
 * Weight of a texel at @p t = distance / radius in [0, 1): 1 inside the hard core, then a
 * smooth step down to 0 at the rim. @p falloff 0 is a hard-edged brush, 1 falls off from the
 * centre.
 */
float brushFalloff(float t, float falloff);

/// Bounding rects (at most two, split at the middle column) of texel indices of a map
/// @p width texels wide.
std::vector<TexelRect> rectsOfTexels(const std::vector<std::uint32_t>& texels, int width);

/**
 * @class SurfaceBrush
 * @brief Per-face texture triangles of a mesh and a grid of its faces (FaceGrid) for radius
 * queries.
 *
 * Built once per surface and mapping (what HairGrower grows on: its displayMesh() and
 * mapping()); then footprint() is a few hundred microseconds for a brush a few texels wide.
 */
class SurfaceBrush
{
public:
  /// @p faceUVs: one unwrapped texture triangle per face (computeFaceTexCoords), shape #F.
  SurfaceBrush(const TriangleMesh& mesh, std::vector<FaceTexCoords> faceUVs, bool wrapsU);
  /// The brush for what @p grower grows on, with its mapping.
  explicit SurfaceBrush(const HairGrower& grower);

  /**
   * Texels of a @p width × @p height map within @p radius (object space) of @p centre, each
   * weighted by brushFalloff(distance / radius, falloff). A texel is placed on the surface at
   * its centre's position in the first face whose texture triangle holds it (or lies within
   * 0.75 texel of it, so that faces smaller than a texel still take their texels); where
   * several faces hold a texel, the largest weight wins.
   */
  BrushFootprint footprint(int width,
    int height,
    const glm::vec3& centre,
    float radius,
    float falloff) const;

  /// Faces whose bounding boxes meet the ball (ascending, no duplicates).
  std::vector<std::uint32_t> facesNear(const glm::vec3& centre, float radius) const;

  const TriangleMesh& mesh() const { return mesh_; }

private:
  TriangleMesh mesh_;
  std::vector<FaceTexCoords> faceUVs_;
  bool wrapsU_ = false;
  FaceGrid grid_; ///< the faces under a stamp
};
} // namespace hair
