#pragma once
/**
 * @file InsideTest.h
 * @brief Whether a point lies inside the growth surface, exactly and independently of the
 * distance field collision uses: what the statistics' penetration counts stand on.
 *
 * A mesh's inside is where its generalised winding number (Jacobson et al. 2013) exceeds ½, so an
 * open mesh (a head open at the neck, a mask) has one too. It is computed as the winding number
 * of the mesh closed by caps (SignedDistance.h), an integer found by casting a vertical ray and
 * counting the faces it crosses with CGAL's exact predicates (CGAL's Side_of_triangle_mesh where
 * the ray grazes an edge), minus the caps' own winding number, the sum of their solid angles.
 * The caps cancel out: the result is the open mesh's winding number, whatever the caps. A
 * parametric surface answers by its own equation.
 */
#include "hair/surface/FaceGrid.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace hair
{
class ParametricSurface;

/**
 * @class InsideTest
 * @brief Exact inside test of a mesh (by its generalised winding number) or a parametric surface.
 * Thread-safe: inside() and windingNumber() may run on several threads at once.
 */
class InsideTest
{
public:
  explicit InsideTest(const TriangleMesh& mesh);
  /// @p surface must outlive the test.
  explicit InsideTest(const ParametricSurface& surface);
  ~InsideTest();
  InsideTest(const InsideTest&) = delete;
  InsideTest& operator=(const InsideTest&) = delete;

  /// True when @p p lies inside (winding number above ½; points on the surface are outside).
  bool inside(const glm::vec3& p) const;
  /// The generalised winding number at @p p (a mesh; a parametric surface gives 0 or 1).
  double windingNumber(const glm::vec3& p) const;

private:
  struct Exact; // CGAL's mesh for the rays that graze an edge, built when first needed
  int closedWinding(const glm::vec3& p) const;
  double capWinding(const glm::vec3& p) const;

  const ParametricSurface* parametric_ = nullptr;
  std::vector<std::array<glm::dvec3, 3>> triangles_; ///< the closed mesh's faces, in double
  struct Box
  {
    glm::vec3 lo, hi;
  };
  std::vector<Box> boxes_;   ///< each face's bounding box
  std::size_t ownFaces_ = 0; ///< faces before this index are the mesh's
  FaceGrid grid_;            ///< over the closed mesh
  glm::vec3 lo_{ 0.0f };
  glm::vec3 hi_{ 0.0f };
  /// One cap: its faces [first, end), and a slab holding them (a point outside it sees the whole
  /// cap on one side: less than half the sphere of directions, winding number below ½).
  struct Cap
  {
    std::size_t first = 0;
    std::size_t end = 0;
    glm::dvec3 centre{ 0.0 };
    glm::dvec3 normal{ 0.0 };
    double halfThickness = 0.0;
    double area = 0.0;
  };
  std::vector<Cap> caps_;
  TriangleMesh closed_;
  mutable std::unique_ptr<Exact> exact_;
};
} // namespace hair
