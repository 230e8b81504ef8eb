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
/// overlap their chains, and the surface probe takes them as a pair of its groups (one AVX-512
/// pass where the CPU has it). Every lane runs the same arithmetic, so a strand's nodes do not
/// depend on its lane or on the strands beside it.
constexpr int kLanes = 2 * kSurfaceLanes;
constexpr int kHalves = kLanes / kSurfaceLanes;

constexpr int halfOf(int lane)
{
  return lane / kSurfaceLanes;
}

/// The state of kLanes strands being curled, one array per quantity (structure of arrays).
struct CurlLanes
{
  alignas(64) float previousX[kLanes];
  alignas(64) float previousY[kLanes];
  alignas(64) float previousZ[kLanes];
  alignas(64) float tangentX[kLanes];
  alignas(64) float tangentY[kLanes];
  alignas(64) float tangentZ[kLanes];
  alignas(64) float uX[kLanes];
  alignas(64) float uY[kLanes];
  alignas(64) float uZ[kLanes];
  alignas(64) float curledX[kLanes];
  alignas(64) float curledY[kLanes];
  alignas(64) float curledZ[kLanes];
  alignas(64) float radius[kLanes];
  alignas(64) float frizz[kLanes];
  alignas(64) float step[kLanes];
  alignas(64) float inverseRamp[kLanes];
  alignas(64) float cosTurn[kLanes];
  alignas(64) float sinTurn[kLanes];
  alignas(64) float cosTheta[kLanes];
  alignas(64) float sinTheta[kLanes];
  alignas(64) float floor[kLanes]; ///< the volume's level no node may go below
  // Surface collision: each node's clearance, whether it is near, the field's sample there.
  alignas(64) float target[kLanes];
  alignas(64) float rare[kLanes];
  alignas(64) float phi[kLanes];
  // A lower bound of each lane's last node's distance (the probe's, carried by 1-Lipschitz
  // steps), and that node.
  alignas(64) float lower[kLanes];
  alignas(64) float lastX[kLanes];
  alignas(64) float lastY[kLanes];
  alignas(64) float lastZ[kLanes];
  // Each lane's random stream (KeyedRandom's key and counter, side by side).
  alignas(64) std::uint64_t key[kLanes];
  alignas(64) std::uint64_t counter[kLanes];
};

/// The frizz draws (a, b) of node k of every lane: KeyedRandom::symmetric twice per lane, in
/// the streams' order, computed side by side.
inline __attribute__((always_inline)) void drawFrizz(CurlLanes& s, float* a, float* b)
{
  constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ull;
  for (int l = 0; l < kLanes; ++l)
  {
    const std::uint64_t first = s.counter[l];
    const std::uint64_t bitsA = mix64(s.key[l] + first * kGolden);
    const std::uint64_t bitsB = mix64(s.key[l] + (first + 1) * kGolden);
    s.counter[l] = first + 2;
    // The top 24 bits, exactly a float whichever way they are converted.
    const auto topA = static_cast<float>(static_cast<std::int32_t>(bitsA >> 40));
    const auto topB = static_cast<float>(static_cast<std::int32_t>(bitsB >> 40));
    a[l] = 2.0f * (topA * 0x1.0p-24f) - 1.0f;
    b[l] = 2.0f * (topB * 0x1.0p-24f) - 1.0f;
  }
}

/// Node k (@p kf) of every lane, on centre line node @p centre (x, y, z arrays of kLanes) with
/// @p ahead the next one: the frame carried from the node before by double reflection (Wang et
/// al. 2008: first in the plane ⟂ the segment, then in the plane ⟂ the new tangent minus the
/// reflected old one), θ turned on, the curled node in `curled`, frizz (@p a, @p b) added.
/// Branch-free, so that it vectorises.
inline __attribute__((always_inline)) void advanceLanes(CurlLanes& s,
  float kf,
  const float* centreX,
  const float* centreY,
  const float* centreZ,
  const float* aheadX,
  const float* aheadY,
  const float* aheadZ,
  const float* a,
  const float* b)
{
  for (int l = 0; l < kLanes; ++l)
  {
    // The tangent at node k: the chord across it (the last segment at the tip).
    const float px = s.previousX[l];
    const float py = s.previousY[l];
    const float pz = s.previousZ[l];
    const float cx = centreX[l];
    const float cy = centreY[l];
    const float cz = centreZ[l];
    const float dx = aheadX[l] - px;
    const float dy = aheadY[l] - py;
    const float dz = aheadZ[l] - pz;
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
    const float cu = w * (s.radius[l] * c + s.frizz[l] * a[l]);
    const float cv = w * (s.radius[l] * sn + s.frizz[l] * b[l]);
    s.curledX[l] = cx + cu * nx + cv * wx;
    s.curledY[l] = cy + cu * ny + cv * wy;
    s.curledZ[l] = cz + cu * nz + cv * wz;
    s.previousX[l] = cx;
    s.previousY[l] = cy;
    s.previousZ[l] = cz;
  }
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

// One clone per instruction set, picked at load time: a strand group fills one AVX-512 register
// (with its 64-bit multiplies for the frizz streams) or two AVX ones. None contracts to FMA (this
// file is built with -ffp-contract=off: x86-64-v4 has FMA), so all give the same bits.
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void shapeStrands(
  std::span<const StrandSeed> seeds,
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
  const bool pairInOnePass = surfaceLanePairsInOnePass();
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
  // The group's cantilever nodes, centre lines and shaped nodes in structure of arrays,
  // (n × kLanes) each.
  thread_local std::vector<float> buffer;
  buffer.resize(9 * n * kLanes);
  float* lineX = buffer.data();
  float* lineY = lineX + n * kLanes;
  float* lineZ = lineY + n * kLanes;
  float* shapedX = lineZ + n * kLanes;
  float* shapedY = shapedX + n * kLanes;
  float* shapedZ = shapedY + n * kLanes;
  float* grownX = shapedZ + n * kLanes;
  float* grownY = grownX + n * kLanes;
  float* grownZ = grownY + n * kLanes;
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
        grownX[k * kLanes + static_cast<std::size_t>(l)] = x[k].x;
        grownY[k * kLanes + static_cast<std::size_t>(l)] = x[k].y;
        grownZ[k * kLanes + static_cast<std::size_t>(l)] = x[k].z;
      }
    }

    CurlLanes lanes{};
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
      KeyedRandom rng(curl.key);
      const float phase = kTwoPi * rng.uniform();
      lanes.key[l] = curl.key;
      lanes.counter[l] = 1; // the phase took the stream's first value; the frizz draws follow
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
    // Lanes whose strand may still be inside the volume (rooted in it, not yet left it); none
    // without a volume.
    bool anyBelowFloor = false;
    for (const float laneFloor : lanes.floor)
    {
      anyBelowFloor = anyBelowFloor || (parameters.volume != nullptr && laneFloor < 1.0f);
    }
    // The probe's groups: a pair of halves of the lanes. No segment is tested for crossing (a
    // curled node sits within its radius of the centre line, which was).
    alignas(64) float clearBefore[kLanes] = {};
    alignas(64) float clear[kLanes];
    alignas(64) float cross[kLanes];
    alignas(64) float near[kLanes];
    SurfaceProbeLanes probe[kHalves];
    for (int h = 0; h < kHalves; ++h)
    {
      const int o = h * kSurfaceLanes;
      SurfaceProbeLanes& half = probe[h];
      half.x = lanes.curledX + o;
      half.y = lanes.curledY + o;
      half.z = lanes.curledZ + o;
      half.target = lanes.target + o;
      half.step = lanes.step + o;
      half.clearBefore = clearBefore + o;
      half.fieldError = fieldError;
      half.mayCrossAny = false;
      half.clear = clear + o;
      half.rare = lanes.rare + o;
      half.cross = cross + o;
      half.near = near + o;
      half.lower = lanes.lower + o;
      half.phi = lanes.phi + o;
    }
    for (std::size_t k = 1; k < n; ++k)
    {
      const std::size_t at = k * kLanes;
      const std::size_t ahead = (k + 1 < n ? k + 1 : k) * kLanes;
      alignas(64) float a[kLanes];
      alignas(64) float b[kLanes];
      drawFrizz(lanes, a, b);
      const auto kf = static_cast<float>(k);
      advanceLanes(lanes,
        kf,
        lineX + at,
        lineY + at,
        lineZ + at,
        lineX + ahead,
        lineY + ahead,
        lineZ + ahead,
        a,
        b);
      if (parameters.volume != nullptr)
      {
        // Every lane's level at once; only a lane near its floor is looked at one by one.
        alignas(64) float level[kLanes];
        fast->levels(lanes.curledX, lanes.curledY, lanes.curledZ, level);
        int anyLow = 0;
        for (int l = 0; l < kLanes; ++l)
        {
          anyLow |= level[l] >= lanes.floor[l] + 1e-3f ? 0 : 1;
        }
        for (int l = 0; anyLow != 0 && l < kLanes; ++l)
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
      // Which halves were probed (their lanes may need settling) and whether any lane is near.
      int probed[kHalves] = {};
      bool anyRare = false;
      if (surface != nullptr)
      {
        for (int l = 0; l < kLanes; ++l)
        {
          lanes.target[l] = std::min(surface->offset, kf * lanes.step[l] * surface->rampSlope);
        }
        // The distance is 1-Lipschitz: the bound at the node before, less how far the curled
        // node moved from it (a little more for rounding), settles a half or the probe runs
        // (the cantilever's own skip).
        alignas(64) float carried[kLanes];
        alignas(64) std::int32_t clearOfIt[kLanes];
        for (int l = 0; l < kLanes; ++l)
        {
          const float dx = lanes.curledX[l] - lanes.lastX[l];
          const float dy = lanes.curledY[l] - lanes.lastY[l];
          const float dz = lanes.curledZ[l] - lanes.lastZ[l];
          const float moved = std::sqrt(dx * dx + dy * dy + dz * dz) * (1.0f + 1e-5f);
          carried[l] = lanes.lower[l] - moved;
          clearOfIt[l] = carried[l] >= std::max(lanes.target[l], fieldError) + fieldError ? 1 : 0;
        }
        // Reduced after the vector pass: a running flag in memory would serialise it.
        int away[kHalves];
        for (int h = 0; h < kHalves; ++h)
        {
          int all = 1;
          for (int l = h * kSurfaceLanes; l < (h + 1) * kSurfaceLanes; ++l)
          {
            all &= clearOfIt[l];
          }
          away[h] = all;
        }
        for (int l = 0; l < kLanes; ++l)
        {
          lanes.lower[l] = away[halfOf(l)] != 0 ? carried[l] : lanes.lower[l];
        }
        // Where a pair costs one pass, a half that could skip is probed with the other (its
        // bound is then the probe's, and it is not settled: it was shown clear).
        static_assert(kHalves == 2, "a strand group is a pair of probe groups");
        if ((away[0] == 0 && away[1] == 0) || (pairInOnePass && away[0] + away[1] == 1))
        {
          anyRare = probeSurfaceLanePair(surface->field, probe[0], probe[1]);
        }
        else if (away[0] + away[1] == 1)
        {
          anyRare = probeSurfaceLanes(surface->field, probe[away[0] == 0 ? 0 : 1]);
        }
        probed[0] = 1 - away[0];
        probed[1] = 1 - away[1];
      }
      for (int l = 0; anyRare && l < used; ++l)
      {
        if (probed[halfOf(l)] == 0 || lanes.rare[l] == 0.0f)
        {
          continue;
        }
        glm::vec3 q(lanes.curledX[l], lanes.curledY[l], lanes.curledZ[l]);
        // The cantilever's node, which collision settled: what an unsettled offset falls back to.
        const std::size_t to = at + static_cast<std::size_t>(l);
        const glm::vec3 settled(grownX[to], grownY[to], grownZ[to]);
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
        lanes.curledX[l] = q.x;
        lanes.curledY[l] = q.y;
        lanes.curledZ[l] = q.z;
      }
      for (int l = used; l < kLanes; ++l)
      {
        // A padding lane repeats the last strand: it follows the same nodes and bound.
        lanes.curledX[l] = lanes.curledX[used - 1];
        lanes.curledY[l] = lanes.curledY[used - 1];
        lanes.curledZ[l] = lanes.curledZ[used - 1];
        lanes.lower[l] = lanes.lower[used - 1];
        lanes.floor[l] = lanes.floor[used - 1];
      }
      if (anyBelowFloor)
      {
        // Once the strand (or its centre line) has left the volume, no node enters it: every
        // lane's two levels at once, the exact level only where float rounding could decide.
        alignas(64) float levelShaped[kLanes];
        alignas(64) float levelGrown[kLanes];
        alignas(64) std::int32_t decided[kLanes];
        fast->levels(lanes.curledX, lanes.curledY, lanes.curledZ, levelShaped);
        fast->levels(grownX + at, grownY + at, grownZ + at, levelGrown);
        int anyUndecided = 0;
        for (int l = 0; l < kLanes; ++l)
        {
          const bool open = lanes.floor[l] < 1.0f;
          const bool out = levelShaped[l] >= 1.001f || levelGrown[l] >= 1.001f;
          const bool in = levelShaped[l] < 0.999f && levelGrown[l] < 0.999f;
          lanes.floor[l] = open && out ? 1.0f : lanes.floor[l];
          decided[l] = !open || out || in ? 1 : 0;
          anyUndecided |= 1 - decided[l];
        }
        for (int l = 0; anyUndecided != 0 && l < kLanes; ++l)
        {
          const std::size_t to = at + static_cast<std::size_t>(l);
          if (decided[l] == 0 &&
            (outsideVolume(*parameters.volume,
               *fast,
               glm::vec3(lanes.curledX[l], lanes.curledY[l], lanes.curledZ[l])) ||
              outsideVolume(
                *parameters.volume, *fast, glm::vec3(grownX[to], grownY[to], grownZ[to]))))
          {
            lanes.floor[l] = 1.0f;
          }
        }
        anyBelowFloor = false;
        for (const float laneFloor : lanes.floor)
        {
          anyBelowFloor = anyBelowFloor || laneFloor < 1.0f;
        }
      }
      for (int l = 0; l < kLanes; ++l)
      {
        lanes.lastX[l] = lanes.curledX[l];
        lanes.lastY[l] = lanes.curledY[l];
        lanes.lastZ[l] = lanes.curledZ[l];
        shapedX[at + static_cast<std::size_t>(l)] = lanes.curledX[l];
        shapedY[at + static_cast<std::size_t>(l)] = lanes.curledY[l];
        shapedZ[at + static_cast<std::size_t>(l)] = lanes.curledZ[l];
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
