#include "hair/Cantilever.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace hair
{
namespace
{
/// sin and cos of x in [0, π] by Taylor series about π/2 (error < 1e-7): growth calls this
/// twice per node, where libm's sinf/cosf would cost more than the rest of the node.
inline void sinCos0ToPi(float x, float& s, float& c)
{
  const float y = x - 1.57079632679f; // y in [-π/2, π/2]; sin x = cos y, cos x = -sin y
  const float y2 = y * y;
  const float sinY =
    y * (1.0f + y2 * (-1.0f / 6 + y2 * (1.0f / 120 + y2 * (-1.0f / 5040 + y2 * (1.0f / 362880 +
    y2 * (-1.0f / 39916800))))));
  const float cosY = 1.0f + y2 * (-0.5f + y2 * (1.0f / 24 + y2 * (-1.0f / 720 + y2 * (1.0f / 40320 +
    y2 * (-1.0f / 3628800 + y2 * (1.0f / 479001600))))));
  s = cosY;
  c = -sinY;
}

/// Rotates unit @p d towards unit gravity @p g by angle k·sinφ (φ = angle(d, g)), not past g.
inline glm::vec3 bendTowards(const glm::vec3& d, const glm::vec3& g, float k)
{
  const float cosPhi = std::clamp(glm::dot(d, g), -1.0f, 1.0f);
  const float sinPhi = std::sqrt(std::max(0.0f, 1.0f - cosPhi * cosPhi));
  if (sinPhi < 1e-7f)
  {
    return d; // along or against gravity: no moment
  }
  const float angle = std::min(k * sinPhi, 3.14159265f);
  float s = 0.0f;
  float c = 0.0f;
  sinCos0ToPi(angle, s, c);
  if (c <= cosPhi)
  {
    return g; // the bend would overshoot gravity: the strand hangs straight down
  }
  // e = unit vector ⟂ d in the plane of d and g, pointing towards g.
  const glm::vec3 e = (g - cosPhi * d) * (1.0f / sinPhi);
  return glm::normalize(c * d + s * e);
}

/// ∫ₐᵇ (L − s)² / 2 ds, the moment integral over [a, b] per unit w sinφ.
inline float momentIntegral(float length, float a, float b)
{
  const float ra = length - a;
  const float rb = length - b;
  return (ra * ra * ra - rb * rb * rb) * (1.0f / 6.0f);
}

struct Collider
{
  glm::mat3 toUnit; // maps p - centre into the frame where the volume is the unit sphere
  glm::vec3 centre;
  const BoundingVolume* volume;

  float level(const glm::vec3& p) const
  {
    const glm::vec3 q = toUnit * (p - centre);
    return glm::dot(q, q);
  }
};
} // namespace

float collisionLevel(const BoundingVolume& volume, const glm::vec3& root)
{
  return std::min(1.0f, volume.level(root));
}

void growCantileverStrands(
  std::span<const StrandSeed> seeds, const CantileverParameters& parameters, glm::vec3* nodes)
{
  const int segments = std::max(1, parameters.segments);
  const float k = parameters.gravity / parameters.stiffness;
  const glm::vec3 g = glm::length(parameters.gravityDirection) > 0.0f
    ? glm::normalize(parameters.gravityDirection)
    : glm::vec3(0.0f);
  const bool bends = k > 0.0f && glm::length(g) > 0.0f;

  Collider collider{};
  if (parameters.volume != nullptr)
  {
    const BoundingVolume& v = *parameters.volume;
    const glm::mat3 inverseRadii(1.0f / v.radii.x, 0, 0, 0, 1.0f / v.radii.y, 0, 0, 0, 1.0f / v.radii.z);
    collider = { inverseRadii * glm::transpose(v.axes), v.centre, &v };
  }

  for (std::size_t strand = 0; strand < seeds.size(); ++strand)
  {
    const StrandSeed& seed = seeds[strand];
    glm::vec3* out = nodes + strand * static_cast<std::size_t>(segments + 1);
    const float length = seed.length;
    const float step = length / static_cast<float>(segments);
    const float target = collider.volume ? std::min(1.0f, collider.level(seed.root)) : 0.0f;

    glm::vec3 p = seed.root;
    glm::vec3 d = seed.direction;
    out[0] = p;
    for (int i = 0; i < segments; ++i)
    {
      const float a = static_cast<float>(i) * step;
      const float mid = a + 0.5f * step;
      glm::vec3 along = d;
      if (bends)
      {
        // Half a segment of bend gives the segment's own direction (midpoint rule), the
        // second half, from the midpoint's angle, the direction at the next node.
        along = bendTowards(d, g, k * momentIntegral(length, a, mid));
        d = bendTowards(along, g, k * momentIntegral(length, mid, a + step));
      }
      glm::vec3 next = p + step * along;
      if (collider.volume && collider.level(next) < target)
      {
        // Pushed out along the volume's normal, then back to the segment's length; a few
        // rounds settle it, and a final push guarantees no node stays inside.
        for (int round = 0; round < 3 && collider.level(next) < target; ++round)
        {
          next = collider.volume->pushOut(next, target * 1.00001f);
          next = p + step * glm::normalize(next - p);
        }
        if (collider.level(next) < target)
        {
          next = collider.volume->pushOut(next, target * 1.00001f);
        }
        d = glm::normalize(next - p);
      }
      out[i + 1] = next;
      p = next;
    }
  }
}
} // namespace hair
