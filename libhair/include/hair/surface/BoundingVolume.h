#pragma once
/**
 * @file BoundingVolume.h
 * @brief The parametric collision volume of the paper: an ellipsoid (a sphere is a special case).
 */
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace hair
{
/**
 * @class BoundingVolume
 * @brief Ellipsoid {p : |R^T (p - centre) / radii|^2 < 1}, R's columns the unit axes.
 *
 * `level(p)` is that squared norm: < 1 inside, 1 on the surface. Strands collide with the level
 * set through their root when the root lies inside (a mesh is only approximated by the
 * volume), so a node never sinks deeper into the volume than the pore it grows from.
 */
struct BoundingVolume
{
  glm::vec3 centre{ 0.0f };
  glm::mat3 axes{ 1.0f };
  glm::vec3 radii{ 1.0f };

  static BoundingVolume sphere(const glm::vec3& centre, float radius);

  /// Squared normalised distance: < 1 inside.
  float level(const glm::vec3& p) const;
  /// Outward unit normal of the level set through @p p.
  glm::vec3 normal(const glm::vec3& p) const;
  /// Moves @p p along the level set's normal until level(p) == @p targetLevel (no-op outside).
  glm::vec3 pushOut(const glm::vec3& p, float targetLevel) const;
};

/**
 * Fits an ellipsoid to @p points with CGAL's approximate minimum enclosing ellipsoid, then
 * scales its radii by @p scale (below 1 to sit inside a mesh rather than around it).
 * Throws hair::Error for fewer than 4 points or a degenerate (flat) point set.
 */
BoundingVolume fitBoundingEllipsoid(std::span<const glm::vec3> points, float scale = 1.0f);
} // namespace hair
