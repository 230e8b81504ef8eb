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

/// ∫ₐᵇ (1 − s)² / 2 ds over a unit strand: the moment integral per unit w sinφ. For a strand of
/// length L the integral over [aL, bL] is L³ times this, so one value serves every strand.
inline float unitMomentIntegral(double a, double b)
{
  const double ra = 1.0 - a;
  const double rb = 1.0 - b;
  return static_cast<float>((ra * ra * ra - rb * rb * rb) / 6.0);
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

namespace
{
/// Strands grown side by side: the recurrence is sequential along a strand, so one strand at a
/// time is bound by the latency of its chain; kLanes independent strands in structure-of-arrays
/// form let the compiler vectorise across them and the CPU overlap their chains.
constexpr int kLanes = 8;

struct Lanes
{
  alignas(32) float x[kLanes], y[kLanes], z[kLanes];
};

// Branch-free min/max (std::clamp and std::min take references and block vectorisation).
inline float minf(float a, float b)
{
  return a < b ? a : b;
}
inline float maxf(float a, float b)
{
  return a > b ? a : b;
}

/// Rotates each lane's unit direction towards unit gravity @p g by angle k·sinφ (φ = the angle
/// between them), not past g: branch-free, selects instead of early returns.
inline void bendLanes(const Lanes& d, const glm::vec3& g, const float* k, Lanes& out)
{
  for (int l = 0; l < kLanes; ++l)
  {
    const float cosPhi = minf(1.0f, maxf(-1.0f, d.x[l] * g.x + d.y[l] * g.y + d.z[l] * g.z));
    const float sinPhi = std::sqrt(maxf(0.0f, 1.0f - cosPhi * cosPhi));
    // 1 where there is a moment (not along gravity) and where the bend stops short of gravity.
    const float moment = sinPhi >= 1e-7f ? 1.0f : 0.0f;
    const float angle = minf(k[l] * sinPhi, 3.14159265f);
    float s = 0.0f;
    float c = 0.0f;
    sinCos0ToPi(angle, s, c);
    const float shortOfGravity = c > cosPhi ? 1.0f : 0.0f;
    const float inverseSin = 1.0f / maxf(sinPhi, 1e-7f);
    const float bx = c * d.x[l] + s * (g.x - cosPhi * d.x[l]) * inverseSin;
    const float by = c * d.y[l] + s * (g.y - cosPhi * d.y[l]) * inverseSin;
    const float bz = c * d.z[l] + s * (g.z - cosPhi * d.z[l]) * inverseSin;
    // Blend: bent, or straight to gravity on overshoot, or unchanged without a moment.
    const float wBent = moment * shortOfGravity;
    const float wGravity = moment * (1.0f - shortOfGravity);
    const float wSame = 1.0f - moment;
    const float rx = wBent * bx + wGravity * g.x + wSame * d.x[l];
    const float ry = wBent * by + wGravity * g.y + wSame * d.y[l];
    const float rz = wBent * bz + wGravity * g.z + wSame * d.z[l];
    const float inverseLength = 1.0f / std::sqrt(rx * rx + ry * ry + rz * rz);
    out.x[l] = rx * inverseLength;
    out.y[l] = ry * inverseLength;
    out.z[l] = rz * inverseLength;
  }
}
} // namespace

// One clone per instruction set, picked at load time: 8 lanes fill one AVX register. Neither
// clone contracts to FMA (ISO C++ mode), so both give the same bits.
__attribute__((target_clones("avx2", "default"))) void growCantileverStrands(
  std::span<const StrandSeed> seeds, const CantileverParameters& parameters, glm::vec3* nodes)
{
  const int segments = std::max(1, parameters.segments);
  const std::size_t nodesPerStrand = static_cast<std::size_t>(segments) + 1;
  const float bendScale = parameters.stiffness > 0.0f ? parameters.gravity / parameters.stiffness : 0.0f;
  const glm::vec3 g = glm::length(parameters.gravityDirection) > 0.0f
    ? glm::normalize(parameters.gravityDirection)
    : glm::vec3(0.0f);
  const bool bends = bendScale > 0.0f && glm::length(g) > 0.0f;

  Collider collider{};
  if (parameters.volume != nullptr)
  {
    const BoundingVolume& v = *parameters.volume;
    const glm::mat3 inverseRadii(1.0f / v.radii.x, 0, 0, 0, 1.0f / v.radii.y, 0, 0, 0, 1.0f / v.radii.z);
    collider = { inverseRadii * glm::transpose(v.axes), v.centre, &v };
  }

  for (std::size_t first = 0; first < seeds.size(); first += kLanes)
  {
    const int used = static_cast<int>(std::min<std::size_t>(kLanes, seeds.size() - first));
    Lanes p{};
    Lanes d{};
    Lanes along{};
    alignas(32) float bendCube[kLanes]; // w / EI × L³
    alignas(32) float step[kLanes];
    alignas(32) float target[kLanes];
    alignas(32) float kHalf[kLanes];
    alignas(32) float kFull[kLanes];
    for (int l = 0; l < kLanes; ++l)
    {
      // Unused lanes repeat the last strand and are never written out.
      const StrandSeed& seed = seeds[first + static_cast<std::size_t>(std::min(l, used - 1))];
      p.x[l] = seed.root.x;
      p.y[l] = seed.root.y;
      p.z[l] = seed.root.z;
      d.x[l] = seed.direction.x;
      d.y[l] = seed.direction.y;
      d.z[l] = seed.direction.z;
      bendCube[l] = bendScale * seed.length * seed.length * seed.length;
      step[l] = seed.length / static_cast<float>(segments);
      target[l] = collider.volume ? std::min(1.0f, collider.level(seed.root)) : 0.0f;
    }
    for (int l = 0; l < used; ++l)
    {
      nodes[(first + static_cast<std::size_t>(l)) * nodesPerStrand] = seeds[first + static_cast<std::size_t>(l)].root;
    }

    for (int i = 0; i < segments; ++i)
    {
      if (bends)
      {
        // Half a segment of bend gives the segment's own direction (midpoint rule); the second
        // half, from the midpoint's angle, the direction at the next node.
        const double n = static_cast<double>(segments);
        const float firstHalf = unitMomentIntegral(i / n, (i + 0.5) / n);
        const float secondHalf = unitMomentIntegral((i + 0.5) / n, (i + 1) / n);
        for (int l = 0; l < kLanes; ++l)
        {
          kHalf[l] = bendCube[l] * firstHalf;
          kFull[l] = bendCube[l] * secondHalf;
        }
        bendLanes(d, g, kHalf, along);
        bendLanes(along, g, kFull, d);
      }
      else
      {
        along = d;
      }
      for (int l = 0; l < kLanes; ++l)
      {
        p.x[l] += step[l] * along.x[l];
        p.y[l] += step[l] * along.y[l];
        p.z[l] += step[l] * along.z[l];
      }
      if (collider.volume)
      {
        // Levels of all lanes in one vectorisable pass; the push-out below is the rare path.
        alignas(32) float inside[kLanes];
        const glm::mat3& m = collider.toUnit;
        for (int l = 0; l < kLanes; ++l)
        {
          const float rx = p.x[l] - collider.centre.x;
          const float ry = p.y[l] - collider.centre.y;
          const float rz = p.z[l] - collider.centre.z;
          const float qx = m[0][0] * rx + m[1][0] * ry + m[2][0] * rz;
          const float qy = m[0][1] * rx + m[1][1] * ry + m[2][1] * rz;
          const float qz = m[0][2] * rx + m[1][2] * ry + m[2][2] * rz;
          inside[l] = qx * qx + qy * qy + qz * qz < target[l] ? 1.0f : 0.0f;
        }
        float anyInside = 0.0f;
        for (int l = 0; l < kLanes; ++l)
        {
          anyInside += inside[l];
        }
        for (int l = 0; anyInside > 0.0f && l < used; ++l)
        {
          if (inside[l] == 0.0f)
          {
            continue;
          }
          const glm::vec3 next(p.x[l], p.y[l], p.z[l]);
          if (collider.level(next) >= target[l])
          {
            continue;
          }
          // Pushed out along the volume's normal, then back to the segment's length; a few
          // rounds settle it, and a final push guarantees no node stays inside.
          const glm::vec3 previous = nodes[(first + static_cast<std::size_t>(l)) * nodesPerStrand + static_cast<std::size_t>(i)];
          glm::vec3 q = next;
          for (int round = 0; round < 3 && collider.level(q) < target[l]; ++round)
          {
            q = collider.volume->pushOut(q, target[l] * 1.00001f);
            q = previous + step[l] * glm::normalize(q - previous);
          }
          if (collider.level(q) < target[l])
          {
            q = collider.volume->pushOut(q, target[l] * 1.00001f);
          }
          const glm::vec3 direction = glm::normalize(q - previous);
          p.x[l] = q.x;
          p.y[l] = q.y;
          p.z[l] = q.z;
          d.x[l] = direction.x;
          d.y[l] = direction.y;
          d.z[l] = direction.z;
        }
      }
      for (int l = 0; l < used; ++l)
      {
        nodes[(first + static_cast<std::size_t>(l)) * nodesPerStrand + static_cast<std::size_t>(i) + 1] =
          glm::vec3(p.x[l], p.y[l], p.z[l]);
      }
    }
  }
}
} // namespace hair
