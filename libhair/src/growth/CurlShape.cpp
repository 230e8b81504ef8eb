#include "hair/growth/CurlShape.h"

#include "hair/core/Rng.h"
#include "hair/surface/CollisionSurface.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace hair
{
namespace
{
constexpr float kTwoPi = 6.28318530717958647692f;
constexpr float kInverseSqrt2 = 0.70710678118654752440f;

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback)
{
  const float length = glm::length(v);
  return length > 1e-12f ? v / length : fallback;
}

/// A unit vector perpendicular to unit @p t, the same one for the same @p t.
glm::vec3 anyPerpendicular(const glm::vec3& t)
{
  const glm::vec3 a =
    std::abs(t.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  return glm::normalize(glm::cross(t, a));
}

/**
 * Carries frame vector @p u (⟂ unit tangent @p t0) to the next node, whose unit tangent is
 * @p t1, the centre line having moved by @p step: Wang et al. 2008's double reflection, a
 * rotation-minimising frame that never flips.
 */
glm::vec3 transport(const glm::vec3& u,
  const glm::vec3& t0,
  const glm::vec3& t1,
  const glm::vec3& step)
{
  glm::vec3 uL = u;
  glm::vec3 tL = t0;
  const float c1 = glm::dot(step, step);
  if (c1 > 0.0f)
  {
    uL = u - (2.0f / c1) * glm::dot(step, u) * step;
    tL = t0 - (2.0f / c1) * glm::dot(step, t0) * step;
  }
  const glm::vec3 v2 = t1 - tL;
  const float c2 = glm::dot(v2, v2);
  glm::vec3 out = c2 > 0.0f ? uL - (2.0f / c2) * glm::dot(v2, uL) * v2 : uL;
  out -= glm::dot(out, t1) * t1; // rounding must not tilt the frame off the tangent's plane
  return unitOr(out, anyPerpendicular(t1));
}

/**
 * @p p, or a point near it, at least @p target from the surface (certainly outside): pushed
 * along the field's gradient, confirmed by the exact surface where the field cannot tell; when
 * neither settles it, @p centre, the centre line's node, which collision settled.
 */
glm::vec3 settleOutside(const SurfaceCollider& c,
  glm::vec3 p,
  const glm::vec3& centre,
  float target)
{
  const DistanceFieldView& f = c.field;
  const float certain = fieldErrorBound(f.voxel);
  const float sure = std::max(target, certain);
  float value = sampleDistanceField(f, p.x, p.y, p.z);
  for (int round = 0; round < 3 && value < sure; ++round)
  {
    const glm::vec3 g = distanceFieldGradient(f, p);
    const float slope = glm::length(g);
    if (!(slope > 0.25f && value > -0.999f * f.bandInside))
    {
      break; // deep inside, where the field is flat: no guide
    }
    p += ((sure - value) / slope + 0.01f * f.voxel) * (g / slope);
    value = sampleDistanceField(f, p.x, p.y, p.z);
  }
  if (value >= sure)
  {
    return p;
  }
  if (c.exact != nullptr && c.exact->exact(p, std::abs(value) + certain).distance >= target)
  {
    return p;
  }
  return centre;
}
} // namespace

void curlStrands(std::span<const StrandSeed> seeds,
  std::span<const CurlSeed> curls,
  const CurlParameters& parameters,
  glm::vec3* nodes)
{
  const auto n = static_cast<std::size_t>(parameters.segments) + 1;
  const auto segments = static_cast<float>(parameters.segments);
  const SurfaceCollider* surface =
    parameters.surface != nullptr && parameters.surface->field.valid() ? parameters.surface
                                                                       : nullptr;
  for (std::size_t i = 0; i < seeds.size() && i < curls.size(); ++i)
  {
    const CurlSeed& curl = curls[i];
    const float length = seeds[i].length;
    if ((!(curl.radius > 0.0f) && !(curl.frizz > 0.0f)) || !(length > 0.0f) || n < 2)
    {
      continue;
    }
    glm::vec3* x = nodes + i * n;
    const float step = length / segments;
    const float ramp = std::min(length, std::max(curl.radius, 2.0f * step));
    KeyedRandom rng(curl.key);
    const float phase = kTwoPi * rng.uniform();
    // θ advances by the same angle every segment: a rotation, not a sine per node.
    const float turn = kTwoPi * curl.frequency * step;
    const float cosTurn = std::cos(turn);
    const float sinTurn = std::sin(turn);
    float cosTheta = std::cos(phase);
    float sinTheta = std::sin(phase);
    const float frizz = curl.frizz * kInverseSqrt2;

    glm::vec3 tangent = unitOr(x[1] - x[0], seeds[i].direction);
    glm::vec3 u = anyPerpendicular(tangent);
    glm::vec3 previous = x[0]; // the centre line's node before
    for (std::size_t k = 1; k < n; ++k)
    {
      const glm::vec3 centre = x[k];
      const glm::vec3 t = unitOr(k + 1 < n ? x[k + 1] - previous : centre - previous, tangent);
      u = transport(u, tangent, t, centre - previous);
      tangent = t;
      const glm::vec3 v = glm::cross(t, u);
      const float c = cosTheta * cosTurn - sinTheta * sinTurn;
      sinTheta = sinTheta * cosTurn + cosTheta * sinTurn;
      cosTheta = c;
      const float s = static_cast<float>(k) * step;
      const float w = std::min(1.0f, s / ramp);
      const float a = rng.symmetric(); // two statements: the draws have a fixed order
      const float b = rng.symmetric();
      glm::vec3 q =
        centre + (w * curl.radius) * (cosTheta * u + sinTheta * v) + (w * frizz) * (a * u + b * v);
      if (parameters.volume != nullptr)
      {
        // No deeper into the volume than the centre line's node (nor into it, once out).
        const float floor = std::min(1.0f, parameters.volume->level(centre));
        if (parameters.volume->level(q) < floor)
        {
          q = parameters.volume->pushOut(q, floor);
        }
      }
      if (surface != nullptr)
      {
        const float target = std::min(surface->offset, s * surface->rampSlope);
        q = settleOutside(*surface, q, centre, target);
      }
      x[k] = q;
      previous = centre;
    }
  }
}
} // namespace hair
