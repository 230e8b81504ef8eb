/**
 * @file BoundingVolume.cpp
 * @brief The ellipsoidal collision volume: level set, normal, push-out and CGAL fit.
 *
 * One of the two CGAL translation units (with MeshPreparation.cpp): CGAL compiles slowly.
 */
#include "hair/surface/BoundingVolume.h"

#include "hair/core/Error.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

// The warning guards must stay around the CGAL headers (clang-format 14 would sort them in).
// clang-format off
#include "core/CgalHeadersBegin.h"
#include <CGAL/Approximate_min_ellipsoid_d.h>
#include <CGAL/Approximate_min_ellipsoid_d_traits_3.h>
#include <CGAL/Cartesian.h>
#include <CGAL/MP_Float.h>
#include "core/CgalHeadersEnd.h"
// clang-format on

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace hair
{
namespace
{
/// p in the ellipsoid's normalised frame, where the volume is the unit ball: D⁻¹ Rᵀ (p − c).
glm::dvec3 toUnitFrame(const BoundingVolume& v, const glm::dvec3& p)
{
  const glm::dmat3 r(v.axes);
  return (glm::transpose(r) * (p - glm::dvec3(v.centre))) / glm::dvec3(v.radii);
}

glm::dvec3 gradientDirection(const BoundingVolume& v, const glm::vec3& p)
{
  // level = |D⁻¹ Rᵀ (p − c)|², so ∇level = 2 R D⁻¹ q with q = D⁻¹ Rᵀ (p − c).
  const glm::dvec3 q = toUnitFrame(v, glm::dvec3(p));
  const glm::dvec3 g = glm::dmat3(v.axes) * (q / glm::dvec3(v.radii));
  const double length = glm::length(g);
  if (length > 0.0)
  {
    return g / length;
  }
  // At the centre every direction is a normal; the shortest axis is the shortest way out.
  int shortest = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (v.radii[i] < v.radii[shortest])
    {
      shortest = i;
    }
  }
  return glm::normalize(glm::dvec3(v.axes[shortest]));
}
} // namespace

BoundingVolume BoundingVolume::sphere(const glm::vec3& centre, float radius)
{
  BoundingVolume v;
  v.centre = centre;
  v.axes = glm::mat3(1.0f);
  v.radii = glm::vec3(radius);
  return v;
}

float BoundingVolume::level(const glm::vec3& p) const
{
  const glm::dvec3 q = toUnitFrame(*this, glm::dvec3(p));
  return static_cast<float>(glm::dot(q, q));
}

glm::vec3 BoundingVolume::normal(const glm::vec3& p) const
{
  return { gradientDirection(*this, p) };
}

glm::vec3 BoundingVolume::pushOut(const glm::vec3& p, float targetLevel) const
{
  const glm::dvec3 q0 = toUnitFrame(*this, glm::dvec3(p));
  const double c = glm::dot(q0, q0) - static_cast<double>(targetLevel);
  if (c >= 0.0)
  {
    return p;
  }
  // Along p + t n the normalised point is q0 + t m, m = D⁻¹ Rᵀ n: solve |q0 + t m|² = target,
  // i.e. a t² + 2 b t + c = 0 with c < 0, whose positive root we take.
  const glm::dvec3 n = gradientDirection(*this, p);
  const glm::dvec3 m = (glm::transpose(glm::dmat3(axes)) * n) / glm::dvec3(radii);
  const double a = glm::dot(m, m);
  const double b = glm::dot(q0, m); // ≥ 0: n is the gradient direction
  // −c / (b + √(b² − ac)) is the positive root without the cancellation of (−b + √…) / a.
  const double t = -c / (b + std::sqrt(b * b - a * c));
  return { glm::dvec3(p) + t * n };
}

BoundingVolume fitBoundingEllipsoid(std::span<const glm::vec3> points, float scale)
{
  if (points.size() < 4)
  {
    throw Error(
      "bounding ellipsoid: needs at least 4 points, got " + std::to_string(points.size()));
  }
  if (!(scale > 0.0f) || !std::isfinite(scale))
  {
    throw Error("bounding ellipsoid: scale must be positive, got " + std::to_string(scale));
  }

  // Flatness check before CGAL, whose result is undefined on a degenerate set: the covariance
  // of a flat set is singular. Compare its determinant with that of an isotropic set of the
  // same spread, so the test does not depend on the units.
  glm::dvec3 mean(0.0);
  for (const glm::vec3& p : points)
  {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      throw Error("bounding ellipsoid: non-finite point");
    }
    mean += glm::dvec3(p);
  }
  mean /= static_cast<double>(points.size());
  glm::dmat3 covariance(0.0);
  for (const glm::vec3& p : points)
  {
    const glm::dvec3 d = glm::dvec3(p) - mean;
    covariance += glm::outerProduct(d, d);
  }
  const double trace = covariance[0][0] + covariance[1][1] + covariance[2][2];
  const double isotropic = std::pow(trace / 3.0, 3.0);
  if (!(trace > 0.0) || glm::determinant(covariance) <= 1e-12 * isotropic)
  {
    throw Error("bounding ellipsoid: the " + std::to_string(points.size()) +
      " points are degenerate (coplanar, collinear or coincident)");
  }

  using Kernel = CGAL::Cartesian<double>;
  using Traits = CGAL::Approximate_min_ellipsoid_d_traits_3<Kernel, CGAL::MP_Float>;
  using Ellipsoid = CGAL::Approximate_min_ellipsoid_d<Traits>;
  std::vector<Traits::Point> cgalPoints;
  cgalPoints.reserve(points.size());
  for (const glm::vec3& p : points)
  {
    cgalPoints.emplace_back(p.x, p.y, p.z);
  }
  const double eps = 0.01;
  Traits traits;
  Ellipsoid ame(eps, cgalPoints.begin(), cgalPoints.end(), traits);
  if (!ame.is_full_dimensional())
  {
    throw Error("bounding ellipsoid: the points are degenerate (CGAL found them flat)");
  }

  BoundingVolume volume;
  auto centre = ame.center_cartesian_begin();
  volume.centre = glm::vec3(
    static_cast<float>(centre[0]), static_cast<float>(centre[1]), static_cast<float>(centre[2]));
  const auto lengths = ame.axes_lengths_begin();
  for (int i = 0; i < 3; ++i)
  {
    const auto d = ame.axis_direction_cartesian_begin(i);
    volume.axes[i] = glm::normalize(
      glm::vec3(static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2])));
    // CGAL 5.5.1 bug: direction i belongs to length 2 − i, not i (lengths sort descending,
    // directions ascending). The BoundingVolume tests check this against the points.
    volume.radii[i] = static_cast<float>(lengths[2 - i]);
  }
  // Keep the frame right-handed, so that axes is a rotation.
  if (glm::determinant(volume.axes) < 0.0f)
  {
    volume.axes[2] = -volume.axes[2];
  }
  // CGAL's ellipsoid contains the points exactly; our float copy of it may miss the extreme
  // ones by rounding. Grow it just enough, so "inside the fit" holds for every point.
  float worst = 0.0f;
  for (const glm::vec3& p : points)
  {
    worst = std::max(worst, volume.level(p));
  }
  if (worst > 1.0f)
  {
    volume.radii *= std::sqrt(worst) * (1.0f + 1e-6f);
  }
  volume.radii *= scale;
  return volume;
}
} // namespace hair
