#pragma once
/**
 * @file SignedDistance.h
 * @brief The exact signed distance to a growth surface, negative inside.
 *
 * A growth mesh may be open (a head open at the neck, a mask, a tube): its inside is then the
 * inside of the mesh closed by caps over its open borders, a fan of triangles from each border
 * loop's centroid. For a loop that is nearly planar (a neck) the capped mesh's inside is where
 * the open mesh's generalised winding number exceeds ½, which is how the statistics measure it
 * (analysis/InsideTest). Parametric surfaces give their own exact distance
 * (ParametricSurface::signedDistance).
 */
#include "hair/surface/FaceGrid.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace hair
{
/// The signed distance at a point and where it was measured.
struct SignedDistanceSample
{
  float distance = 0.0f;                ///< signed: negative inside
  glm::vec3 closest{ 0.0f };            ///< nearest point of the surface
  glm::vec3 normal{ 0.0f, 0.0f, 1.0f }; ///< unit, outward: the way out from the query point
};

/// A mesh closed by caps: the mesh's own faces first (in their order), then the caps' faces.
struct CappedMesh
{
  /// Positions: the mesh's, then one centroid per capped loop; faces refer to one vertex per
  /// position (coincident vertices, as along a UV seam, are welded).
  TriangleMesh mesh;
  std::size_t ownFaces = 0; ///< faces [0, ownFaces) are the input's; the rest are caps
  std::size_t loops = 0;    ///< open border loops capped
};

/**
 * Closes every open border loop of @p mesh (edges used by one face, once coincident vertices are
 * welded) with a fan of triangles from the loop's centroid, wound like the mesh (each border
 * edge then has a face on both sides). Vertices where several loops meet are walked loop by loop.
 */
CappedMesh capOpenBorders(const TriangleMesh& mesh);

/**
 * @class MeshSignedDistance
 * @brief Exact signed distance to a closed, consistently outward mesh: the closest point through
 * a FaceGrid, the sign from the angle-weighted pseudo-normal of the closest feature (Bærentzen &
 * Aanæs 2005), which is exact for a closed manifold mesh.
 */
class MeshSignedDistance
{
public:
  MeshSignedDistance() = default;
  /// @p closed: a mesh without borders (capOpenBorders), faces wound outward.
  explicit MeshSignedDistance(const TriangleMesh& closed);

  /// Signed distance at @p p, its closest point and the way out. @p within: a distance the
  /// surface is known to be nearer than (searching less of the grid); beyond it, a full search.
  SignedDistanceSample sample(const glm::vec3& p,
    float within = std::numeric_limits<float>::infinity()) const;

  const FaceGrid& grid() const { return grid_; }
  std::size_t memoryBytes() const;

private:
  FaceGrid grid_;
  std::vector<std::array<std::uint32_t, 3>> faces_;
  std::vector<glm::vec3> faceNormals_;
  std::vector<std::array<glm::vec3, 3>> edgeNormals_; ///< per face: edges 01, 12, 20
  std::vector<glm::vec3> vertexNormals_;
};
} // namespace hair
