#include "hair/growth/Cantilever.h"

#include "hair/growth/SurfaceProbe.h"
#include "hair/surface/CollisionSurface.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <vector>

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
  // clang-format off
  const float sinY =
    y * (1.0f + y2 * (-1.0f / 6 + y2 * (1.0f / 120 + y2 * (-1.0f / 5040 + y2 * (1.0f / 362880 +
    y2 * (-1.0f / 39916800.0f))))));
  const float cosY = 1.0f + y2 * (-0.5f + y2 * (1.0f / 24 + y2 * (-1.0f / 720 + y2 * (1.0f / 40320 +
    y2 * (-1.0f / 3628800 + y2 * (1.0f / 479001600.0f))))));
  // clang-format on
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
  /// level() spelt out, the same arithmetic, for the vectorised passes over lanes.
  float levelOf(float x, float y, float z) const
  {
    const float rx = x - centre.x;
    const float ry = y - centre.y;
    const float rz = z - centre.z;
    const float qx = toUnit[0][0] * rx + toUnit[1][0] * ry + toUnit[2][0] * rz;
    const float qy = toUnit[0][1] * rx + toUnit[1][1] * ry + toUnit[2][1] * rz;
    const float qz = toUnit[0][2] * rx + toUnit[1][2] * ry + toUnit[2][2] * rz;
    return qx * qx + qy * qy + qz * qz;
  }
};
} // namespace

std::size_t nodesInsideVolume(const BoundingVolume& volume,
  const glm::vec3* nodes,
  std::size_t count,
  float slack)
{
  std::size_t inside = 0;
  bool applies = count > 0 && volume.level(nodes[0]) >= kRootOnVolume;
  for (std::size_t i = 1; i < count; ++i)
  {
    const float level = volume.level(nodes[i]);
    inside += applies && level < 1.0f - slack ? 1 : 0;
    applies = applies || level >= 1.0f;
  }
  return inside;
}

namespace
{
/// What settleOnSurface is told where the caller has not walked the segment.
constexpr int kEntryUnknown = -2;

/// A first segment whose end is nearer the skin than this fraction of its length is walked for
/// crossing wherever it is (DistanceField::rootThinBound).
constexpr float kLowFirstSegment = 0.2f;

/// The pieces a segment of length @p step is tested in for crossing a thin part.
int crossingPieces(float step, float voxel)
{
  return std::min(16, static_cast<int>(std::ceil(step / (1.5f * voxel))));
}

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback)
{
  const float length = glm::length(v);
  return length > 1e-12f ? v / length : fallback;
}

/**
 * The rare path of surface collision, one node: @p q, a segment @p step from @p previous, ends
 * at least @p target from the surface, keeping the segment's length. The field settles a node
 * whose value is at least its error bound @p certain beyond zero; nearer, the exact surface does
 * (the first nodes of a strand that leaves the skin at a low angle). Turns a segment that would
 * cross a thin part along it first. @p valueAtQ is the field's value at q where the caller read
 * it, +∞ where the caller knows q is at least max(target, certain) away without reading it, NaN
 * where it knows neither. @p entryAtQ is firstInsideOnSegment of the segment to q where the caller
 * walked it, kEntryUnknown where it did not. Returns whether q moved.
 */
bool settleOnSurface(const SurfaceCollider& c,
  const glm::vec3& previous,
  float step,
  float target,
  float certain,
  bool checkCrossing,
  float valueAtQ,
  int entryAtQ,
  glm::vec3& q,
  CollisionCounts& counts)
{
  const DistanceFieldView& f = c.field;
  const auto phi = [&f](const glm::vec3& x) { return sampleDistanceField(f, x.x, x.y, x.z); };
  const glm::vec3 original = q;
  // The way out at the previous node, on first use: most nodes settle without it.
  bool awayKnown = false;
  glm::vec3 awayValue(0.0f);
  const auto away = [&]() -> const glm::vec3&
  {
    if (!awayKnown)
    {
      awayValue = unitOr(distanceFieldGradient(f, previous), glm::vec3(0.0f, 0.0f, 1.0f));
      awayKnown = true;
    }
    return awayValue;
  };
  const auto unitOrAway = [&](const glm::vec3& v)
  {
    const float length = glm::length(v);
    return length > 1e-12f ? v / length : away();
  };
  if (checkCrossing)
  {
    const int pieces = crossingPieces(step, f.voxel);
    int entry = entryAtQ != kEntryUnknown ? entryAtQ : firstInsideOnSegment(f, previous, q, pieces);
    for (int round = 0; entry > 0 && round < 4; ++round)
    {
      // Turned into the tangent plane where it would enter the part, then further away from
      // the surface at the node before: it drapes over the part instead of passing through.
      const glm::vec3 before =
        previous + (static_cast<float>(entry - 1) / static_cast<float>(pieces)) * (q - previous);
      const glm::vec3 n = unitOrAway(distanceFieldGradient(f, before));
      glm::vec3 d = q - previous;
      const float into = glm::dot(d, n);
      if (into < 0.0f)
      {
        d -= into * n;
      }
      d = unitOrAway(d) + static_cast<float>(round) * 0.5f * away();
      q = previous + step * unitOrAway(d);
      entry = firstInsideOnSegment(f, previous, q, pieces);
      ++counts.draped;
    }
    if (entry > 0)
    {
      q = previous + step * away();
    }
  }
  const float sure = std::max(target, certain);
  bool settled = false;
  // The caller's sample at q, while q is where the caller sampled it.
  const bool valueKnown = !std::isnan(valueAtQ) && q == original;
  for (int round = 0; round < 5 && !settled; ++round)
  {
    const float value = round == 0 && valueKnown ? valueAtQ : phi(q);
    if (value >= sure)
    {
      settled = true;
      break;
    }
    glm::vec3 out(0.0f);
    const glm::vec3 g = distanceFieldGradient(f, q);
    const float slope = glm::length(g);
    if (value >= target && slope > 0.0f && lipschitzBoundDistanceField(f, q, g / slope) >= target)
    {
      settled = true;
      break;
    }
    if (value >= target || !(slope > 0.25f && value > -0.999f * f.bandInside))
    {
      // Too near for the field to tell, or deep inside where it is flat: the exact surface.
      const SignedDistanceSample s = c.exact->exact(q, std::abs(value) + certain);
      ++counts.exact;
      if (s.distance >= target)
      {
        settled = true;
        break;
      }
      out = s.closest + (target + 0.01f * f.voxel) * s.normal;
    }
    else
    {
      // Newton along the gradient, a little past the target so rounding does not leave it short.
      out = q + ((target - value) / slope + 0.01f * f.voxel) * (g / slope);
    }
    q = previous + step * unitOrAway(out - previous);
  }
  if (!settled)
  {
    const glm::vec3 straight = previous + step * away();
    if (phi(straight) >= phi(q))
    {
      q = straight;
    }
    if (phi(q) < certain)
    {
      const SignedDistanceSample s = c.exact->exact(q);
      ++counts.exact;
      if (s.distance < 0.0f)
      {
        q = s.closest + std::max(target, 0.01f * f.voxel) * s.normal; // out, at a cost
        ++counts.lengthBroken;
      }
    }
  }
  const bool moved = q != original;
  counts.pushed += moved ? 1 : 0;
  return moved;
}
} // namespace

namespace
{
/// Strands grown side by side: the recurrence is sequential along a strand, so one strand at a
/// time is bound by the latency of its chain; kLanes independent strands in structure-of-arrays
/// form let the compiler vectorise across them and the CPU overlap their chains.
constexpr int kLanes = 2 * kSurfaceLanes;
/// The lanes are probed in halves of kSurfaceLanes, one after the other with nothing between
/// them: the second half's gathers wait while the first's are outstanding, not after.
constexpr int kHalves = kLanes / kSurfaceLanes;

constexpr int halfOf(int lane)
{
  return lane / kSurfaceLanes;
}

struct Lanes
{
  alignas(32) float x[kLanes], y[kLanes], z[kLanes];
};

// Branch-free min and max (std::min takes references and blocks vectorisation).
inline float minf(float a, float b)
{
  return a < b ? a : b;
}

inline float maxf(float a, float b)
{
  return a > b ? a : b;
}

/**
 * Bending only turns a strand towards gravity, so between collisions it stays in the plane of
 * its direction and gravity g: its direction is c·g + s·e, with e the unit vector of that plane
 * perpendicular to g, c = cos φ, s = sin φ ≥ 0 and φ the angle to gravity. A bend by angle a is
 * then a 2D rotation of (c, s), without the square roots and divisions of rotating a 3D vector.
 */
struct PlanarDirection
{
  float c, s;  // cos and sin of the angle to gravity
  glm::vec3 e; // unit, ⟂ g; zero when the direction is along ±g
};

/// (c, s, e) of unit direction @p d against unit gravity @p g (g = 0: no bending, e = d).
inline PlanarDirection decompose(const glm::vec3& d, const glm::vec3& g, bool bends)
{
  if (!bends)
  {
    return { 0.0f, 1.0f, d };
  }
  const float c = std::min(1.0f, std::max(-1.0f, glm::dot(d, g)));
  const glm::vec3 r = d - c * g;
  const float s = glm::length(r);
  if (s < 1e-7f)
  {
    return { c < 0.0f ? -1.0f : 1.0f, 0.0f, glm::vec3(0.0f) }; // no moment along ±g
  }
  return { c, s, r / s };
}

/// Turns each lane's (c, s) towards gravity by angle k·s (k·sinφ), not past it: φ' = φ - a,
/// and φ' = 0 where a would overshoot. Branch-free, selects instead of early returns.
inline void bendLanes(const float* c, const float* s, const float* k, float* cOut, float* sOut)
{
  for (int l = 0; l < kLanes; ++l)
  {
    const float angle = minf(k[l] * s[l], 3.14159265f);
    float sinA = 0.0f;
    float cosA = 0.0f;
    sinCos0ToPi(angle, sinA, cosA);
    const float bentC = c[l] * cosA + s[l] * sinA; // cos(φ - a)
    const float bentS = s[l] * cosA - c[l] * sinA; // sin(φ - a): < 0 past gravity
    const bool overshoot = bentS < 0.0f;
    cOut[l] = overshoot ? 1.0f : bentC;
    sOut[l] = overshoot ? 0.0f : bentS;
  }
}
/**
 * The continuous model over segment @p i of @p segments, lane by lane: the beam equation of a
 * strand of unit arc length u, dφ/du = −(w/EI) L³ (1 − u)² / 2 · sin φ (φ the angle to gravity,
 * @p bendCube = (w/EI) L³: the moment of the hair beyond u, as the discrete model's half-segment
 * integrals), and the position dp/du = L (cos φ g + sin φ e), integrated together by RK4 in
 * kContinuousSubsteps steps. Updates each lane's (c, s) = (cos φ, sin φ) and node @p p.
 */
void integrateSegment(int i,
  int segments,
  const float* bendCube,
  const float* step,
  const glm::vec3& g,
  const Lanes& e,
  float* c,
  float* s,
  Lanes& p)
{
  const double h = 1.0 / (static_cast<double>(segments) * kContinuousSubsteps);
  for (int l = 0; l < kLanes; ++l)
  {
    const double k = bendCube[l];
    const double length = static_cast<double>(step[l]) * segments;
    const glm::dvec3 towards(g);
    const glm::dvec3 plane(e.x[l], e.y[l], e.z[l]);
    const auto turn = [k](double u, double phi)
    { return -k * 0.5 * (1.0 - u) * (1.0 - u) * std::sin(phi); };
    const auto along = [&](double phi) { return std::cos(phi) * towards + std::sin(phi) * plane; };
    double phi = std::atan2(static_cast<double>(s[l]), static_cast<double>(c[l]));
    glm::dvec3 at(p.x[l], p.y[l], p.z[l]);
    for (int sub = 0; sub < kContinuousSubsteps; ++sub)
    {
      const double u = (static_cast<double>(i) * kContinuousSubsteps + sub) * h;
      const double k1 = turn(u, phi);
      const double phi2 = phi + 0.5 * h * k1;
      const double k2 = turn(u + 0.5 * h, phi2);
      const double phi3 = phi + 0.5 * h * k2;
      const double k3 = turn(u + 0.5 * h, phi3);
      const double phi4 = phi + h * k3;
      const double k4 = turn(u + h, phi4);
      at += (length * h / 6.0) * (along(phi) + 2.0 * along(phi2) + 2.0 * along(phi3) + along(phi4));
      // Never past gravity: the moment vanishes there (the discrete model stops at it too).
      phi = std::clamp(phi + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4), 0.0, 3.14159265358979);
    }
    p.x[l] = static_cast<float>(at.x);
    p.y[l] = static_cast<float>(at.y);
    p.z[l] = static_cast<float>(at.z);
    c[l] = static_cast<float>(std::cos(phi));
    s[l] = static_cast<float>(std::sin(phi));
  }
}
} // namespace

void growCantileverStrands(std::span<const StrandSeed> seeds,
  const CantileverParameters& parameters,
  glm::vec3* nodes)
{
  growCantileverStrands(seeds, parameters, nodes, nullptr);
}

// One clone per instruction set, picked at load time: 8 lanes fill one AVX register. Neither
// clone contracts to FMA (ISO C++ mode), so both give the same bits.
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void growCantileverStrands(
  std::span<const StrandSeed> seeds,
  const CantileverParameters& parameters,
  glm::vec3* nodes,
  CollisionCounts* countsOut)
{
  const int segments = std::max(1, parameters.segments);
  const std::size_t nodesPerStrand = static_cast<std::size_t>(segments) + 1;
  const float bendScale =
    parameters.stiffness > 0.0f ? parameters.gravity / parameters.stiffness : 0.0f;
  const glm::vec3 g = glm::length(parameters.gravityDirection) > 0.0f
    ? glm::normalize(parameters.gravityDirection)
    : glm::vec3(0.0f);
  const bool bends =
    (bendScale > 0.0f || (parameters.perStrandStiffness && parameters.gravity > 0.0f)) &&
    glm::length(g) > 0.0f;
  CollisionCounts counts;

  Collider collider{};
  if (parameters.volume != nullptr)
  {
    const BoundingVolume& v = *parameters.volume;
    const glm::mat3 inverseRadii(
      1.0f / v.radii.x, 0, 0, 0, 1.0f / v.radii.y, 0, 0, 0, 1.0f / v.radii.z);
    collider = { inverseRadii * glm::transpose(v.axes), v.centre, &v };
  }
  const SurfaceCollider* surface =
    parameters.surface != nullptr && parameters.surface->field.valid() ? parameters.surface
                                                                       : nullptr;
  const DistanceFieldView field = surface ? surface->field : DistanceFieldView{};
  // A segment can cross the surface only if the field's values at its ends add up to less than
  // its length (the distance is 1-Lipschitz); only segments longer than 1.5 voxels can hide a
  // part the field resolves between their ends.
  const float fieldError = fieldErrorBound(field.voxel);
  const bool pairInOnePass = surfaceLanePairsInOnePass();
  const float crossingMinimum = 1.5f * field.voxel;

  // The moment integrals of each half segment are the same for every strand.
  std::vector<float> halfMoments(2 * static_cast<std::size_t>(segments));
  const auto n = static_cast<double>(segments);
  for (int i = 0; i < segments; ++i)
  {
    halfMoments[2 * static_cast<std::size_t>(i)] = unitMomentIntegral(i / n, (i + 0.5) / n);
    halfMoments[2 * static_cast<std::size_t>(i) + 1] =
      unitMomentIntegral((i + 0.5) / n, (i + 1) / n);
  }

  for (std::size_t first = 0; first < seeds.size(); first += kLanes)
  {
    const int used = static_cast<int>(std::min<std::size_t>(kLanes, seeds.size() - first));
    Lanes p{};
    Lanes e{};                   // each lane's bending plane (PlanarDirection::e)
    alignas(32) float c[kLanes]; // cos and sin of each lane's angle to gravity at its node
    alignas(32) float s[kLanes];
    alignas(32) float cHalf[kLanes]; // ... at the segment's midpoint: its direction
    alignas(32) float sHalf[kLanes];
    alignas(32) float bendCube[kLanes]; // w / EI × L³
    alignas(32) float step[kLanes];
    alignas(32) float armed[kLanes]; // 1: the volume applies to the lane (its strand left it)
    alignas(32) float kHalf[kLanes];
    alignas(32) float kFull[kLanes];
    alignas(32) float clearBefore[kLanes]; // a lower bound of each lane's previous node's distance
    const auto setDirection = [&](int l, const glm::vec3& d)
    {
      const PlanarDirection planar = decompose(d, g, bends);
      c[l] = planar.c;
      s[l] = planar.s;
      e.x[l] = planar.e.x;
      e.y[l] = planar.e.y;
      e.z[l] = planar.e.z;
    };
    for (int l = 0; l < kLanes; ++l)
    {
      // Unused lanes repeat the last strand and are never written out.
      const StrandSeed& seed = seeds[first + static_cast<std::size_t>(std::min(l, used - 1))];
      p.x[l] = seed.root.x;
      p.y[l] = seed.root.y;
      p.z[l] = seed.root.z;
      setDirection(l, seed.direction);
      // EI 0 leaves a strand unbent, as the style's own stiffness 0 does.
      const float scale = seed.stiffness < 0.0f ? bendScale
        : seed.stiffness > 0.0f                 ? parameters.gravity / seed.stiffness
                                                : 0.0f;
      bendCube[l] = scale * seed.length * seed.length * seed.length;
      step[l] = seed.length / static_cast<float>(segments);
      armed[l] = collider.volume && collider.level(seed.root) >= kRootOnVolume ? 1.0f : 0.0f;
    }
    // Roots lie on the surface, but maybe far from any thin part it has (an ear): only those
    // can be crossed with both ends of a segment outside. Thin for a root (rootThinBound): its
    // own skin is not a thin part, and a first segment low over it is walked below.
    static_assert(kBlockBoundLanes == kLanes, "a strand group's roots in one pass");
    if (surface && field.rootThin != nullptr)
    {
      blockBounds(field, field.rootThin, p.x, p.y, p.z, clearBefore);
    }
    else
    {
      std::fill(clearBefore, clearBefore + kLanes, 0.0f);
    }
    const unsigned usedLanes = used == kLanes ? ~0u : (1u << used) - 1u;
    // Only segments longer than crossingMinimum can hide a thin part: without one in the group,
    // the probe skips the thin-part bound.
    bool mayCross[kHalves] = {};
    for (int l = 0; l < kLanes; ++l)
    {
      mayCross[halfOf(l)] = mayCross[halfOf(l)] || step[l] > crossingMinimum;
    }
    // The probe's inputs and outputs, the same arrays for every node of the group.
    alignas(32) float clear[kLanes];
    alignas(32) float target[kLanes];
    alignas(32) float rare[kLanes];
    alignas(32) float cross[kLanes];
    alignas(32) float near[kLanes];
    alignas(32) float phi[kLanes];
    // A lower bound of each lane's node's distance to the surface: the root is on it. A node at
    // least its segment's length beyond its target (and the field's error) from the surface can
    // neither be near it nor cross it, so a group whose lanes all are skips the probe.
    alignas(32) float lower[kLanes] = {};
    // Where segments may cross, the probe needs the exact clear of the node before, which a
    // skipped probe did not give: the node's position and target, to probe it again.
    alignas(32) float before[4][kLanes];
    alignas(32) float scratch[6][kLanes] = {};
    bool clearOwed[kHalves] = {};
    SegmentWalk walk[kLanes];
    int entries[kLanes];
    int entryOfLane[kLanes];
    // The one-pass pair probe's cross and near as bits, where it ran.
    unsigned pairCross = 0;
    unsigned pairNear = 0;
    bool pairBits = false;
    SurfaceProbeLanes probe[kHalves];
    SurfaceProbeLanes again[kHalves];
    for (int h = 0; h < kHalves; ++h)
    {
      const int o = h * kSurfaceLanes;
      SurfaceProbeLanes& half = probe[h];
      half.x = p.x + o;
      half.y = p.y + o;
      half.z = p.z + o;
      half.target = target + o;
      half.step = step + o;
      half.clearBefore = clearBefore + o;
      half.fieldError = fieldError;
      half.crossingMinimum = crossingMinimum;
      half.mayCrossAny = mayCross[h];
      half.clear = clear + o;
      half.rare = rare + o;
      half.cross = cross + o;
      half.near = near + o;
      half.lower = lower + o;
      half.phi = phi + o;
      if (h == 0)
      {
        half.crossBits = &pairCross;
        half.nearBits = &pairNear;
        half.bitsWritten = &pairBits;
      }
      SurfaceProbeLanes& owed = again[h];
      owed = half;
      owed.x = before[0] + o;
      owed.y = before[1] + o;
      owed.z = before[2] + o;
      owed.target = before[3] + o;
      owed.clear = clearBefore + o;
      owed.rare = scratch[0] + o;
      owed.cross = scratch[1] + o;
      owed.near = scratch[2] + o;
      owed.lower = scratch[3] + o;
      owed.phi = scratch[4] + o;
      owed.clearBefore = scratch[5] + o;
      owed.crossBits = nullptr;
      owed.nearBits = nullptr;
      owed.bitsWritten = nullptr;
    }
    for (int l = 0; l < used; ++l)
    {
      nodes[(first + static_cast<std::size_t>(l)) * nodesPerStrand] =
        seeds[first + static_cast<std::size_t>(l)].root;
    }

    for (int i = 0; i < segments; ++i)
    {
      if (bends && parameters.continuous)
      {
        integrateSegment(i, segments, bendCube, step, g, e, c, s, p);
      }
      else if (bends)
      {
        // Half a segment of bend gives the segment's own direction (midpoint rule); the second
        // half, from the midpoint's angle, the direction at the next node.
        const float firstHalf = halfMoments[2 * static_cast<std::size_t>(i)];
        const float secondHalf = halfMoments[2 * static_cast<std::size_t>(i) + 1];
        for (int l = 0; l < kLanes; ++l)
        {
          kHalf[l] = bendCube[l] * firstHalf;
          kFull[l] = bendCube[l] * secondHalf;
        }
        bendLanes(c, s, kHalf, cHalf, sHalf);
        bendLanes(cHalf, sHalf, kFull, c, s);
      }
      else
      {
        for (int l = 0; l < kLanes; ++l)
        {
          cHalf[l] = c[l];
          sHalf[l] = s[l];
        }
      }
      for (int l = 0; !(bends && parameters.continuous) && l < kLanes; ++l)
      {
        p.x[l] += step[l] * (cHalf[l] * g.x + sHalf[l] * e.x[l]);
        p.y[l] += step[l] * (cHalf[l] * g.y + sHalf[l] * e.y[l]);
        p.z[l] += step[l] * (cHalf[l] * g.z + sHalf[l] * e.z[l]);
      }
      const auto previousNode = static_cast<std::size_t>(i);
      bool volumeMoved[kHalves] = {};
      if (collider.volume)
      {
        // Levels of all lanes in one vectorisable pass; the push-out below is the rare path.
        // An integer "any" (a float sum would be a chain the compiler may not reorder).
        alignas(32) int inside[kLanes];
        for (int l = 0; l < kLanes; ++l)
        {
          const float level = collider.levelOf(p.x[l], p.y[l], p.z[l]);
          inside[l] = armed[l] > 0.0f && level < 1.0f ? 1 : 0;
        }
        int anyInside = 0;
        for (const int laneInside : inside)
        {
          anyInside |= laneInside;
        }
        for (int l = 0; anyInside != 0 && l < used; ++l)
        {
          if (inside[l] == 0)
          {
            continue;
          }
          const glm::vec3 next(p.x[l], p.y[l], p.z[l]);
          if (collider.level(next) >= 1.0f)
          {
            continue;
          }
          // Pushed out along the volume's normal, then back to the segment's length; a few
          // rounds settle it, and a final push guarantees no node stays inside.
          const glm::vec3 previous =
            nodes[(first + static_cast<std::size_t>(l)) * nodesPerStrand + previousNode];
          glm::vec3 q = next;
          for (int round = 0; round < 3 && collider.level(q) < 1.0f; ++round)
          {
            q = collider.volume->pushOut(q, 1.00001f);
            q = previous + step[l] * glm::normalize(q - previous);
          }
          if (collider.level(q) < 1.0f)
          {
            q = collider.volume->pushOut(q, 1.00001f);
          }
          p.x[l] = q.x;
          p.y[l] = q.y;
          p.z[l] = q.z;
          setDirection(l, glm::normalize(q - previous)); // a new bending plane from here on
          volumeMoved[halfOf(l)] = true;
        }
      }
      if (surface)
      {
        // Every lane at once (AVX2 gathers); a lane nearer the surface than its target, or whose
        // segment could cross it, takes the rare path.
        const auto k = static_cast<float>(i + 1);
        const float offset = surface->offset;
        const float rampSlope = surface->rampSlope;
        // The distance is 1-Lipschitz and the node moved one segment (a little more for
        // rounding): the bound carried over settles every lane or the probe runs. Half by half,
        // so that each "all" is one vectorised reduction, the targets used where they are made.
        int away[kHalves];
        for (int h = 0; h < kHalves; ++h)
        {
          int all = volumeMoved[h] ? 0 : 1;
          for (int l = h * kSurfaceLanes; l < (h + 1) * kSurfaceLanes; ++l)
          {
            const float laneTarget = minf(offset, k * step[l] * rampSlope);
            target[l] = laneTarget;
            const float carried = lower[l] - step[l] * (1.0f + 1e-5f);
            all &= carried >= maxf(laneTarget, fieldError) + fieldError ? 1 : 0;
          }
          away[h] = all;
        }
        for (int l = 0; l < kLanes; ++l)
        {
          if (away[halfOf(l)] == 0)
          {
            continue;
          }
          // Written out below, as a probed node is: nothing else changes.
          lower[l] -= step[l] * (1.0f + 1e-5f);
          before[0][l] = p.x[l];
          before[1][l] = p.y[l];
          before[2][l] = p.z[l];
          before[3][l] = target[l];
        }
        // Where a pair costs one pass, a half that could skip is probed with the other: its clear
        // is then fresh (the one its own probe would give), and owes nothing.
        static_assert(kHalves == 2, "a strand group is a pair of probe groups");
        const bool pair =
          (away[0] == 0 && away[1] == 0) || (pairInOnePass && away[0] + away[1] == 1);
        for (int h = 0; h < kHalves; ++h)
        {
          if (away[h] == 0 && clearOwed[h])
          {
            probeSurfaceLanes(field, again[h]); // the skipped node's clear, as its probe gave it
          }
          clearOwed[h] = away[h] != 0 && mayCross[h] && !pair;
        }
        bool anyRare = false;
        pairBits = false;
        if (pair)
        {
          anyRare = probeSurfaceLanePair(field, probe[0], probe[1]);
        }
        else
        {
          for (int h = 0; h < kHalves; ++h)
          {
            anyRare = (away[h] == 0 && probeSurfaceLanes(field, probe[h])) || anyRare;
          }
        }
        // The rare lanes as bits: those whose segment may cross are walked together (their
        // reads overlap), then only the lanes near the surface or found crossing are settled.
        // Over all lanes, a count the compiler turns into compares, then only the used ones.
        unsigned crossLanes = 0;
        unsigned nearLanes = 0;
        if (anyRare && pairBits)
        {
          unsigned awayLanes = 0;
          for (int h = 0; h < kHalves; ++h)
          {
            awayLanes |= away[h] != 0 ? ((1u << kSurfaceLanes) - 1u) << (h * kSurfaceLanes) : 0u;
          }
          crossLanes = pairCross & ~awayLanes & usedLanes;
          nearLanes = pairNear & ~awayLanes & usedLanes;
        }
        else if (anyRare)
        {
          for (int l = 0; l < kLanes; ++l)
          {
            const unsigned bit = (away[halfOf(l)] == 0 && rare[l] != 0.0f ? 1u : 0u) << l;
            crossLanes |= cross[l] > 0.0f ? bit : 0u;
            nearLanes |= near[l] != 0.0f ? bit : 0u;
          }
          crossLanes &= usedLanes;
          nearLanes &= usedLanes;
        }
        // A first segment that ends low over the skin (by its end's lower bound of the distance,
        // whatever the thin parts) may pass under it near the root, in a crease or within the
        // field's error: it is walked.
        if (i == 0)
        {
          unsigned lowLanes = 0;
          for (int l = 0; l < kLanes; ++l)
          {
            const bool low = mayCross[halfOf(l)] && away[halfOf(l)] == 0 &&
              step[l] > crossingMinimum && lower[l] < kLowFirstSegment * step[l];
            lowLanes |= low ? 1u << l : 0u;
          }
          crossLanes |= lowLanes & usedLanes;
        }
        int walks = 0;
        for (unsigned bits = crossLanes; bits != 0; bits &= bits - 1)
        {
          const int l = std::countr_zero(bits);
          walk[walks++] = {
            nodes[(first + static_cast<std::size_t>(l)) * nodesPerStrand + previousNode],
            glm::vec3(p.x[l], p.y[l], p.z[l]),
            crossingPieces(step[l], field.voxel)
          };
        }
        if (walks > 0)
        {
          firstInsideOnSegments(field,
            std::span<const SegmentWalk>(walk, static_cast<std::size_t>(walks)),
            std::span<int>(entries, static_cast<std::size_t>(walks)));
        }
        unsigned settleLanes = nearLanes;
        int nextWalk = 0;
        for (unsigned bits = crossLanes; bits != 0; bits &= bits - 1)
        {
          const int l = std::countr_zero(bits);
          entryOfLane[l] = entries[nextWalk++];
          // Most lanes here are only near a thin part and clear of their target: when their
          // segment crosses nothing, the rare path would leave them as they are.
          settleLanes |= entryOfLane[l] > 0 ? 1u << l : 0u;
        }
        for (unsigned bits = settleLanes; bits != 0; bits &= bits - 1)
        {
          const int l = std::countr_zero(bits);
          const glm::vec3 previous =
            nodes[(first + static_cast<std::size_t>(l)) * nodesPerStrand + previousNode];
          glm::vec3 q(p.x[l], p.y[l], p.z[l]);
          const bool segmentMayCross = (crossLanes >> l & 1u) != 0;
          const int entry = segmentMayCross ? entryOfLane[l] : kEntryUnknown;
          // Not near: the probe knows the node is clear of its target, sampled or not.
          const float valueAtQ =
            near[l] == 0.0f && std::isnan(phi[l]) ? std::numeric_limits<float>::infinity() : phi[l];
          bool moved = settleOnSurface(*surface,
            previous,
            step[l],
            target[l],
            fieldError,
            segmentMayCross,
            valueAtQ,
            entry,
            q,
            counts);
          // The surface pushed it into the volume: out of that, and off the surface again,
          // until both hold (where the volume meets the skin, both push outwards).
          for (int round = 0; moved && round < 4 && armed[l] > 0.0f && collider.level(q) < 1.0f;
               ++round)
          {
            for (int volumeRound = 0; volumeRound < 3 && collider.level(q) < 1.0f; ++volumeRound)
            {
              q = collider.volume->pushOut(q, 1.00001f);
              q = previous + step[l] * glm::normalize(q - previous);
            }
            settleOnSurface(*surface,
              previous,
              step[l],
              target[l],
              fieldError,
              true,
              std::numeric_limits<float>::quiet_NaN(),
              kEntryUnknown,
              q,
              counts);
          }
          if (moved)
          {
            p.x[l] = q.x;
            p.y[l] = q.y;
            p.z[l] = q.z;
            setDirection(l, unitOr(q - previous, glm::vec3(0.0f, 0.0f, 1.0f)));
            lower[l] = 0.0f;         // unknown after the move: the next node is probed
            if (mayCross[halfOf(l)]) // clear serves only the next segment's crossing test
            {
              clear[l] = std::max({ sampleDistanceField(field, q.x, q.y, q.z) - fieldError,
                farBoundDistanceField(field, q.x, q.y, q.z),
                thinBoundDistanceField(field, q.x, q.y, q.z) });
            }
          }
        }
        for (int l = 0; l < kLanes; ++l)
        {
          clearBefore[l] = away[halfOf(l)] == 0 || pair ? clear[l] : clearBefore[l];
        }
      }
      if (collider.volume)
      {
        // Where the node ended (after both collisions): once out, the volume applies.
        for (int l = 0; l < kLanes; ++l)
        {
          armed[l] =
            armed[l] > 0.0f || collider.levelOf(p.x[l], p.y[l], p.z[l]) >= 1.0f ? 1.0f : 0.0f;
        }
      }
      for (int l = 0; l < used; ++l)
      {
        nodes[(first + static_cast<std::size_t>(l)) * nodesPerStrand + static_cast<std::size_t>(i) +
          1] = glm::vec3(p.x[l], p.y[l], p.z[l]);
      }
    }
  }
  if (countsOut)
  {
    countsOut->pushed += counts.pushed;
    countsOut->draped += counts.draped;
    countsOut->exact += counts.exact;
    countsOut->lengthBroken += counts.lengthBroken;
  }
}
} // namespace hair
