#pragma once
/**
 * @file FaceGrid.h
 * @brief A uniform grid of a mesh's faces: faces near a point or a box, and the closest point of
 * the mesh to a point. Shared by the brush (faces under a stamp), the exact signed distance that
 * surface collision falls back on, and the statistics (the face under a single strand's root).
 */
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace hair
{
/// Where the closest point of a triangle lies: inside it, on an edge (i, i + 1) or at a corner.
enum class TriangleFeature : std::uint8_t
{
  Face,
  Edge01,
  Edge12,
  Edge20,
  Vertex0,
  Vertex1,
  Vertex2
};

/// The closest point of triangle (a, b, c) to @p p (Ericson, Real-Time Collision Detection 5.1.5).
glm::vec3 closestPointOnTriangle(const glm::vec3& p,
  const glm::vec3& a,
  const glm::vec3& b,
  const glm::vec3& c,
  TriangleFeature* feature = nullptr);

/// The closest point of a mesh to a query point.
struct ClosestFace
{
  std::uint32_t face = std::numeric_limits<std::uint32_t>::max(); ///< max(): none found
  glm::vec3 point{ 0.0f };
  float distanceSquared = std::numeric_limits<float>::max();
  TriangleFeature feature = TriangleFeature::Face;
  bool found() const { return face != std::numeric_limits<std::uint32_t>::max(); }
};

/**
 * @class FaceGrid
 * @brief Cells about two mean edges wide over the mesh's bounding box (at most about four cells
 * per face), each listing the faces whose bounding boxes meet it (compressed rows). Holds a copy
 * of the triangles' corners, so it does not refer to the mesh it was built from.
 */
class FaceGrid
{
public:
  FaceGrid() = default;
  explicit FaceGrid(const TriangleMesh& mesh);

  std::size_t faceCount() const { return corners_.size(); }
  const std::array<glm::vec3, 3>& corners(std::uint32_t face) const { return corners_[face]; }

  /// Faces whose bounding boxes meet the box [@p lo, @p hi], ascending, without duplicates.
  std::vector<std::uint32_t> facesInBox(const glm::vec3& lo, const glm::vec3& hi) const;

  /// Faces whose bounding boxes meet the column of cells over (@p x, @p y), all heights, each
  /// once (what a vertical ray through the point can hit), highest point first (descending z).
  /// Empty outside the grid.
  std::span<const std::uint32_t> column(float x, float y) const;

  /// The closest point of the mesh to @p p among faces within @p maxDistance (none beyond).
  ClosestFace closest(const glm::vec3& p,
    float maxDistance = std::numeric_limits<float>::infinity()) const;

  std::size_t memoryBytes() const;

private:
  std::size_t cellIndex(int x, int y, int z) const
  {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(cells_[1]) +
             static_cast<std::size_t>(y)) *
      static_cast<std::size_t>(cells_[0]) +
      static_cast<std::size_t>(x);
  }
  int cellOf(float coordinate, int axis) const;

  std::vector<std::array<glm::vec3, 3>> corners_;
  glm::vec3 origin_{ 0.0f };
  glm::vec3 upper_{ 0.0f };
  float cellSize_ = 1.0f;
  std::array<int, 3> cells_{ 1, 1, 1 };
  std::vector<std::uint32_t> cellStart_; ///< CSR offsets, (#cells + 1)
  std::vector<std::uint32_t> cellFaces_;
  std::vector<std::uint32_t> columnStart_; ///< CSR offsets per (x, y) column, (#columns + 1)
  std::vector<std::uint32_t> columnFaces_;
};
} // namespace hair
