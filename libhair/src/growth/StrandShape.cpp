#include "hair/growth/StrandShape.h"

#include "hair/core/Rng.h"
#include "hair/growth/SurfaceProbe.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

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
 * @p p, or a point near it, at least @p target from the surface (certainly outside, by the
 * field and its error bound): pushed along the field's gradient; where that does not settle it,
 * half or a quarter of its offset from @p centre, else @p centre itself, the cantilever's node,
 * which collision settled. @p value: the field's sample at @p p, or NaN.
 */
glm::vec3 settleOutside(const SurfaceCollider& c,
  glm::vec3 p,
  const glm::vec3& centre,
  float target,
  float value)
{
  const DistanceFieldView& f = c.field;
  const float certain = fieldErrorBound(f.voxel);
  const float sure = std::max(target, certain);
  if (std::isnan(value))
  {
    value = sampleDistanceField(f, p.x, p.y, p.z);
  }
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
  // Deep inside, where the field is no guide: less of the offset (the exact surface would only
  // confirm that the node is inside, at tens of microseconds a node).
  for (const float share : { 0.5f, 0.25f })
  {
    const glm::vec3 q = centre + share * (p - centre);
    if (sampleDistanceField(f, q.x, q.y, q.z) >= sure)
    {
      return q;
    }
  }
  return centre;
}
} // namespace

namespace
{
/// Strands curled side by side: the frame's transport is a chain along each strand, so kLanes
/// strands in structure-of-arrays form let the compiler vectorise across them and the CPU
/// overlap their chains. Every lane runs the same arithmetic, so a strand's nodes do not depend
/// on its lane or on the strands beside it.
constexpr int kLanes = 8;

/// The state of kLanes strands being curled, one array per quantity (structure of arrays).
struct CurlLanes
{
  alignas(32) float previousX[kLanes];
  alignas(32) float previousY[kLanes];
  alignas(32) float previousZ[kLanes];
  alignas(32) float tangentX[kLanes];
  alignas(32) float tangentY[kLanes];
  alignas(32) float tangentZ[kLanes];
  alignas(32) float uX[kLanes];
  alignas(32) float uY[kLanes];
  alignas(32) float uZ[kLanes];
  alignas(32) float centreX[kLanes];
  alignas(32) float centreY[kLanes];
  alignas(32) float centreZ[kLanes];
  alignas(32) float aheadX[kLanes];
  alignas(32) float aheadY[kLanes];
  alignas(32) float aheadZ[kLanes];
  alignas(32) float curledX[kLanes];
  alignas(32) float curledY[kLanes];
  alignas(32) float curledZ[kLanes];
  alignas(32) float radius[kLanes];
  alignas(32) float frizz[kLanes];
  alignas(32) float step[kLanes];
  alignas(32) float inverseRamp[kLanes];
  alignas(32) float cosTurn[kLanes];
  alignas(32) float sinTurn[kLanes];
  alignas(32) float cosTheta[kLanes];
  alignas(32) float sinTheta[kLanes];
  alignas(32) float a[kLanes];
  alignas(32) float b[kLanes];
  alignas(32) float floor[kLanes]; ///< the volume's level no node may go below
  // Surface collision: each node's clearance, whether it is near, the field's sample there.
  alignas(32) float target[kLanes];
  alignas(32) float rare[kLanes];
  alignas(32) float phi[kLanes];
  // A lower bound of each lane's last node's distance (the probe's, carried by 1-Lipschitz
  // steps), and that node.
  alignas(32) float lower[kLanes];
  alignas(32) float lastX[kLanes];
  alignas(32) float lastY[kLanes];
  alignas(32) float lastZ[kLanes];
};

/// Node k (@p kf) of every lane: the frame carried from the node before by double reflection
/// (Wang et al. 2008: first in the plane ⟂ the segment, then in the plane ⟂ the new tangent
/// minus the reflected old one), θ turned on, the curled node in `curled`. Branch-free, so that
/// it vectorises.
void advanceLanes(CurlLanes& s, float kf)
{
  for (int l = 0; l < kLanes; ++l)
  {
    // The tangent at node k: the chord across it (the last segment at the tip).
    const float px = s.previousX[l];
    const float py = s.previousY[l];
    const float pz = s.previousZ[l];
    const float cx = s.centreX[l];
    const float cy = s.centreY[l];
    const float cz = s.centreZ[l];
    const float dx = s.aheadX[l] - px;
    const float dy = s.aheadY[l] - py;
    const float dz = s.aheadZ[l] - pz;
    const float dd = dx * dx + dy * dy + dz * dz;
    const float inverse = 1.0f / std::sqrt(dd > 1e-24f ? dd : 1e-24f); // no branch
    const bool keep = !(dd > 1e-24f);
    const float tx = keep ? s.tangentX[l] : dx * inverse;
    const float ty = keep ? s.tangentY[l] : dy * inverse;
    const float tz = keep ? s.tangentZ[l] : dz * inverse;
    const float sx = cx - px;
    const float sy = cy - py;
    const float sz = cz - pz;
    const float c1 = sx * sx + sy * sy + sz * sz;
    const float f1 = c1 > 0.0f ? 2.0f / (c1 > 0.0f ? c1 : 1.0f) : 0.0f;
    const float ux = s.uX[l];
    const float uy = s.uY[l];
    const float uz = s.uZ[l];
    const float su = f1 * (sx * ux + sy * uy + sz * uz);
    const float st = f1 * (sx * s.tangentX[l] + sy * s.tangentY[l] + sz * s.tangentZ[l]);
    const float lx = ux - su * sx;
    const float ly = uy - su * sy;
    const float lz = uz - su * sz;
    const float vx2 = tx - (s.tangentX[l] - st * sx);
    const float vy2 = ty - (s.tangentY[l] - st * sy);
    const float vz2 = tz - (s.tangentZ[l] - st * sz);
    const float c2 = vx2 * vx2 + vy2 * vy2 + vz2 * vz2;
    const float f2 = c2 > 0.0f ? 2.0f / (c2 > 0.0f ? c2 : 1.0f) : 0.0f;
    const float sv = f2 * (vx2 * lx + vy2 * ly + vz2 * lz);
    const float nx = lx - sv * vx2;
    const float ny = ly - sv * vy2;
    const float nz = lz - sv * vz2;
    s.uX[l] = nx;
    s.uY[l] = ny;
    s.uZ[l] = nz;
    s.tangentX[l] = tx;
    s.tangentY[l] = ty;
    s.tangentZ[l] = tz;
    // v = t × u.
    const float wx = ty * nz - tz * ny;
    const float wy = tz * nx - tx * nz;
    const float wz = tx * ny - ty * nx;
    const float c = s.cosTheta[l] * s.cosTurn[l] - s.sinTheta[l] * s.sinTurn[l];
    const float sn = s.sinTheta[l] * s.cosTurn[l] + s.cosTheta[l] * s.sinTurn[l];
    s.cosTheta[l] = c;
    s.sinTheta[l] = sn;
    const float ramp = kf * s.step[l] * s.inverseRamp[l];
    const float w = ramp < 1.0f ? ramp : 1.0f;
    const float cu = w * (s.radius[l] * c + s.frizz[l] * s.a[l]);
    const float cv = w * (s.radius[l] * sn + s.frizz[l] * s.b[l]);
    s.curledX[l] = cx + cu * nx + cv * wx;
    s.curledY[l] = cy + cu * ny + cv * wy;
    s.curledZ[l] = cz + cu * nz + cv * wz;
    s.previousX[l] = cx;
    s.previousY[l] = cy;
    s.previousZ[l] = cz;
  }
}

/**
 * Which lanes' curled nodes are near the surface of field @p f: nearer than their target, or
 * than the field's error bound @p fieldError where grid points along the gradient cannot show
 * them clear. The kernel's own surface probe (growth/SurfaceProbe: block bound, cell masks, AVX2
 * gathers) decides; no segment is tested for crossing (a curled node sits within its radius of
 * the centre line, which was). The sample is kept in `phi` (NaN where not read). Returns whether
 * any lane is near.
 */
bool probeLanes(const DistanceFieldView& f, float fieldError, CurlLanes& s)
{
  static_assert(kLanes == kSurfaceLanes, "one probe a group of curled lanes");
  alignas(32) float clearBefore[kLanes] = {};
  alignas(32) float clear[kLanes];
  alignas(32) float cross[kLanes];
  alignas(32) float near[kLanes];
  SurfaceProbeLanes probe;
  probe.x = s.curledX;
  probe.y = s.curledY;
  probe.z = s.curledZ;
  probe.target = s.target;
  probe.step = s.step;
  probe.clearBefore = clearBefore;
  probe.fieldError = fieldError;
  probe.mayCrossAny = false;
  probe.clear = clear;
  probe.rare = s.rare;
  probe.cross = cross;
  probe.near = near;
  probe.lower = s.lower;
  probe.phi = s.phi;
  return probeSurfaceLanes(f, probe);
}

/// A volume's level in float, for the quick test of nodes well outside it.
struct FastLevel
{
  glm::vec3 centre{ 0.0f };
  glm::vec3 row[3]{};

  explicit FastLevel(const BoundingVolume& v)
    : centre(v.centre)
  {
    for (int a = 0; a < 3; ++a)
    {
      row[a] = v.axes[a] / v.radii[a]; // q_a = axis_a · (p − c) / radius_a
    }
  }
  /// operator() of kLanes points at once (the same arithmetic, lane by lane: it vectorises).
  void levels(const float* px, const float* py, const float* pz, float* out) const
  {
    for (int l = 0; l < kLanes; ++l)
    {
      const float dx = px[l] - centre.x;
      const float dy = py[l] - centre.y;
      const float dz = pz[l] - centre.z;
      const float x = row[0].x * dx + row[0].y * dy + row[0].z * dz;
      const float y = row[1].x * dx + row[1].y * dy + row[1].z * dz;
      const float z = row[2].x * dx + row[2].y * dy + row[2].z * dz;
      out[l] = x * x + y * y + z * z;
    }
  }
  float operator()(const glm::vec3& p) const
  {
    const glm::vec3 d = p - centre;
    const float x = glm::dot(row[0], d);
    const float y = glm::dot(row[1], d);
    const float z = glm::dot(row[2], d);
    return x * x + y * y + z * z;
  }
};

/// @p q kept at level @p floor of @p volume or above (outside it, or no deeper than the root of a
/// strand rooted inside that has not left it yet: the cantilever's own rule).
glm::vec3 keepOutOfVolume(const BoundingVolume& volume,
  const FastLevel& fast,
  const glm::vec3& q,
  float floor)
{
  if (fast(q) >= floor + 1e-3f)
  {
    return q; // well above the floor, whatever float rounding did
  }
  return volume.level(q) < floor ? volume.pushOut(q, floor) : q;
}

/// Whether @p p is outside @p volume (level 1 or above).
bool outsideVolume(const BoundingVolume& volume, const FastLevel& fast, const glm::vec3& p)
{
  const float level = fast(p);
  if (level >= 1.001f || level < 0.999f)
  {
    return level >= 1.0f; // clear of float rounding either way
  }
  return volume.level(p) >= 1.0f;
}
} // namespace

void shapeStrands(std::span<const StrandSeed> seeds,
  std::span<const CurlSeed> curls,
  const CurlParameters& parameters,
  glm::vec3* nodes,
  const ClumpInput& clumps)
{
  const auto n = static_cast<std::size_t>(parameters.segments) + 1;
  const auto segments = static_cast<float>(parameters.segments);
  const SurfaceCollider* surface =
    parameters.surface != nullptr && parameters.surface->field.valid() ? parameters.surface
                                                                       : nullptr;
  if (n < 2)
  {
    return;
  }
  const float fieldError = surface != nullptr ? fieldErrorBound(surface->field.voxel) : 0.0f;
  std::optional<FastLevel> fast;
  if (parameters.volume != nullptr)
  {
    fast.emplace(*parameters.volume);
  }
  std::size_t next = 0;
  const bool curled = !curls.empty();
  const bool clumped = !clumps.clumps.empty() && clumps.centres != nullptr;
  const std::size_t count = seeds.size();
  const CurlSeed straight{};
  const auto curlOf = [&](std::size_t i) -> const CurlSeed&
  { return curled ? curls[i] : straight; };
  const auto strengthOf = [&](std::size_t i) { return clumped ? clumps.clumps[i].strength : 0.0f; };
  // The group's centre lines and shaped nodes in structure of arrays, (n × kLanes) each.
  thread_local std::vector<float> buffer;
  buffer.resize(6 * n * kLanes);
  float* lineX = buffer.data();
  float* lineY = lineX + n * kLanes;
  float* lineZ = lineY + n * kLanes;
  float* shapedX = lineZ + n * kLanes;
  float* shapedY = shapedX + n * kLanes;
  float* shapedZ = shapedY + n * kLanes;
  while (next < count)
  {
    // The next kLanes strands that curl; unused lanes repeat the last one and are not stored.
    std::array<std::size_t, kLanes> strand{};
    int used = 0;
    for (; next < count && used < kLanes; ++next)
    {
      const CurlSeed& curl = curlOf(next);
      if ((curl.radius > 0.0f || curl.frizz > 0.0f || strengthOf(next) > 0.0f) &&
        seeds[next].length > 0.0f)
      {
        strand[static_cast<std::size_t>(used++)] = next;
      }
    }
    if (used == 0)
    {
      break;
    }
    for (int l = used; l < kLanes; ++l)
    {
      strand[static_cast<std::size_t>(l)] = strand[static_cast<std::size_t>(used - 1)];
    }

    // The group's centre lines in structure of arrays, node k of lane l at k × kLanes + l: each
    // strand's cantilever nodes drawn towards its clump's centre strand by share k × pull.
    for (int l = 0; l < kLanes; ++l)
    {
      const std::size_t i = strand[static_cast<std::size_t>(l)];
      const glm::vec3* x = nodes + i * n;
      const float strength = strengthOf(i);
      const glm::vec3* c = strength > 0.0f ? clumps.centres + clumps.clumps[i].centre * n : nullptr;
      const float pull = strength / segments;
      for (std::size_t k = 0; k < n; ++k)
      {
        const glm::vec3 p =
          c != nullptr ? x[k] + (static_cast<float>(k) * pull) * (c[k] - x[k]) : x[k];
        lineX[k * kLanes + static_cast<std::size_t>(l)] = p.x;
        lineY[k * kLanes + static_cast<std::size_t>(l)] = p.y;
        lineZ[k * kLanes + static_cast<std::size_t>(l)] = p.z;
      }
    }

    CurlLanes lanes{};
    std::array<KeyedRandom, kLanes> rng{ KeyedRandom(0),
      KeyedRandom(0),
      KeyedRandom(0),
      KeyedRandom(0),
      KeyedRandom(0),
      KeyedRandom(0),
      KeyedRandom(0),
      KeyedRandom(0) };
    for (int l = 0; l < kLanes; ++l)
    {
      const std::size_t i = strand[static_cast<std::size_t>(l)];
      const CurlSeed& curl = curlOf(i);
      const float length = seeds[i].length;
      const glm::vec3* x = nodes + i * n;
      lanes.radius[l] = curl.radius;
      lanes.frizz[l] = curl.frizz * kInverseSqrt2;
      lanes.step[l] = length / segments;
      lanes.inverseRamp[l] = 1.0f / std::min(length, std::max(curl.radius, 2.0f * lanes.step[l]));
      rng[static_cast<std::size_t>(l)] = KeyedRandom(curl.key);
      const float phase = kTwoPi * rng[static_cast<std::size_t>(l)].uniform();
      // θ advances by the same angle every segment: a rotation, not a sine per node.
      const float turn = kTwoPi * curl.frequency * lanes.step[l];
      lanes.cosTurn[l] = std::cos(turn);
      lanes.sinTurn[l] = std::sin(turn);
      lanes.cosTheta[l] = std::cos(phase);
      lanes.sinTheta[l] = std::sin(phase);
      const glm::vec3 first(lineX[kLanes + static_cast<std::size_t>(l)],
        lineY[kLanes + static_cast<std::size_t>(l)],
        lineZ[kLanes + static_cast<std::size_t>(l)]);
      const glm::vec3 t = unitOr(first - x[0], seeds[i].direction);
      const glm::vec3 perpendicular = anyPerpendicular(t);
      lanes.tangentX[l] = t.x;
      lanes.tangentY[l] = t.y;
      lanes.tangentZ[l] = t.z;
      lanes.uX[l] = perpendicular.x;
      lanes.uY[l] = perpendicular.y;
      lanes.uZ[l] = perpendicular.z;
      lanes.previousX[l] = x[0].x;
      lanes.previousY[l] = x[0].y;
      lanes.previousZ[l] = x[0].z;
      lanes.floor[l] =
        parameters.volume != nullptr ? std::min(1.0f, parameters.volume->level(x[0])) : 0.0f;
      // The root is on the surface: no lower bound of the first node's distance yet.
      lanes.lower[l] = 0.0f;
      lanes.lastX[l] = x[0].x;
      lanes.lastY[l] = x[0].y;
      lanes.lastZ[l] = x[0].z;
    }
    const std::size_t bytes = sizeof(float) * kLanes;
    for (std::size_t k = 1; k < n; ++k)
    {
      const std::size_t ahead = (k + 1 < n ? k + 1 : k) * kLanes;
      std::memcpy(lanes.centreX, lineX + k * kLanes, bytes);
      std::memcpy(lanes.centreY, lineY + k * kLanes, bytes);
      std::memcpy(lanes.centreZ, lineZ + k * kLanes, bytes);
      std::memcpy(lanes.aheadX, lineX + ahead, bytes);
      std::memcpy(lanes.aheadY, lineY + ahead, bytes);
      std::memcpy(lanes.aheadZ, lineZ + ahead, bytes);
      for (int l = 0; l < kLanes; ++l)
      {
        KeyedRandom& r = rng[static_cast<std::size_t>(l)];
        lanes.a[l] = r.symmetric(); // two statements: the draws have a fixed order
        lanes.b[l] = r.symmetric();
      }
      const auto kf = static_cast<float>(k);
      advanceLanes(lanes, kf);
      if (parameters.volume != nullptr)
      {
        // Every lane's level at once; only a lane near its floor is looked at one by one.
        alignas(32) float level[kLanes];
        fast->levels(lanes.curledX, lanes.curledY, lanes.curledZ, level);
        for (int l = 0; l < kLanes; ++l)
        {
          if (level[l] >= lanes.floor[l] + 1e-3f)
          {
            continue; // well above the floor, whatever float rounding did
          }
          const glm::vec3 q(lanes.curledX[l], lanes.curledY[l], lanes.curledZ[l]);
          if (parameters.volume->level(q) < lanes.floor[l])
          {
            const glm::vec3 out = parameters.volume->pushOut(q, lanes.floor[l]);
            lanes.curledX[l] = out.x;
            lanes.curledY[l] = out.y;
            lanes.curledZ[l] = out.z;
          }
        }
      }
      bool anyNear = false;
      if (surface != nullptr)
      {
        for (int l = 0; l < kLanes; ++l)
        {
          lanes.target[l] = std::min(surface->offset, kf * lanes.step[l] * surface->rampSlope);
        }
        // The distance is 1-Lipschitz: the bound at the node before, less how far the curled
        // node moved from it (a little more for rounding), settles every lane or the probe runs
        // (the cantilever's own skip).
        int away = 1;
        alignas(32) float moved[kLanes];
        for (int l = 0; l < kLanes; ++l)
        {
          const float dx = lanes.curledX[l] - lanes.lastX[l];
          const float dy = lanes.curledY[l] - lanes.lastY[l];
          const float dz = lanes.curledZ[l] - lanes.lastZ[l];
          moved[l] = std::sqrt(dx * dx + dy * dy + dz * dz) * (1.0f + 1e-5f);
          const float carried = lanes.lower[l] - moved[l];
          away &= carried >= std::max(lanes.target[l], fieldError) + fieldError ? 1 : 0;
        }
        if (away != 0)
        {
          for (int l = 0; l < kLanes; ++l)
          {
            lanes.lower[l] -= moved[l];
          }
        }
        else
        {
          // Every lane at once, with the cantilever's probe; only a node nearer the surface
          // than its target, or than the field can tell, is settled one by one.
          anyNear = probeLanes(surface->field, fieldError, lanes);
        }
      }
      for (int l = 0; l < used; ++l)
      {
        const std::size_t i = strand[static_cast<std::size_t>(l)];
        glm::vec3 q(lanes.curledX[l], lanes.curledY[l], lanes.curledZ[l]);
        // The cantilever's node, which collision settled: what an unsettled offset falls back to.
        const glm::vec3 settled = nodes[i * n + k];
        if (anyNear && lanes.rare[l] != 0.0f)
        {
          q = settleOutside(*surface, q, settled, lanes.target[l], lanes.phi[l]);
          lanes.lower[l] = 0.0f; // moved: the next node is probed
          if (parameters.volume != nullptr)
          {
            // Settled back towards the centre line, it may have sunk below the volume's floor
            // again: out along the volume's normal, where that keeps it clear of the surface.
            const glm::vec3 out = keepOutOfVolume(*parameters.volume, *fast, q, lanes.floor[l]);
            if (out != q &&
              sampleDistanceField(surface->field, out.x, out.y, out.z) >=
                std::max(lanes.target[l], fieldError))
            {
              q = out;
            }
          }
        }
        // Once the strand (or its centre line) has left the volume, no node enters it.
        if (parameters.volume != nullptr && lanes.floor[l] < 1.0f &&
          (outsideVolume(*parameters.volume, *fast, q) ||
            outsideVolume(*parameters.volume, *fast, settled)))
        {
          lanes.floor[l] = 1.0f;
        }
        lanes.lastX[l] = q.x;
        lanes.lastY[l] = q.y;
        lanes.lastZ[l] = q.z;
        shapedX[k * kLanes + static_cast<std::size_t>(l)] = q.x;
        shapedY[k * kLanes + static_cast<std::size_t>(l)] = q.y;
        shapedZ[k * kLanes + static_cast<std::size_t>(l)] = q.z;
      }
      for (int l = used; l < kLanes; ++l)
      {
        // A padding lane repeats the last strand: it follows the same nodes and bound.
        lanes.lower[l] = lanes.lower[used - 1];
        lanes.lastX[l] = lanes.lastX[used - 1];
        lanes.lastY[l] = lanes.lastY[used - 1];
        lanes.lastZ[l] = lanes.lastZ[used - 1];
      }
    }
    for (int l = 0; l < used; ++l)
    {
      glm::vec3* x = nodes + strand[static_cast<std::size_t>(l)] * n;
      for (std::size_t k = 1; k < n; ++k)
      {
        const std::size_t at = k * kLanes + static_cast<std::size_t>(l);
        x[k] = glm::vec3(shapedX[at], shapedY[at], shapedZ[at]);
      }
    }
  }
}
} // namespace hair
