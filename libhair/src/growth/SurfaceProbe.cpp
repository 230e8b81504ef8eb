#include "hair/growth/SurfaceProbe.h"

#include "SurfaceProbeAvx512.h"
#include "hair/core/Error.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <immintrin.h>

#include <cstdint>

#include <limits>

namespace hair
{
namespace
{
inline float maxOf(float a, float b)
{
  return a > b ? a : b; // _mm256_max_ps's rule, so both paths agree
}

/// Lane by lane: the reference the AVX2 path reproduces bit for bit.
bool probeScalar(const DistanceFieldView& f, const SurfaceProbeLanes& in)
{
  bool anyRare = false;
  for (int l = 0; l < kSurfaceLanes; ++l)
  {
    // The group's ring bounds the distance a few voxels out; the block bound beyond the last
    // ring (or everywhere, for a field without rings).
    const int code = f.rings != nullptr
      ? f.rings[ringIndexDistanceField(f, in.x[l], in.y[l], in.z[l])]
      : kBandGroupCode;
    const int ring = ringOfCode(code);
    float far =
      offGridBoundDistanceField(f, ringBoundDistanceField(f, ring), in.x[l], in.y[l], in.z[l]);
    if (f.rings == nullptr || ring == kRingCap)
    {
      far = maxOf(far, farBoundDistanceField(f, in.x[l], in.y[l], in.z[l]));
    }
    float clear = far;
    if (in.mayCrossAny && f.thin != nullptr)
    {
      clear = maxOf(far, thinBoundDistanceField(f, in.x[l], in.y[l], in.z[l]));
    }
    // Most nodes are well away from the skin: the bounds settle them, and the fine field (tens of
    // MiB, a cache miss per read) is read only for the others.
    const float sure = maxOf(in.target[l], in.fieldError);
    const bool distant = far >= sure + in.fieldError;
    // A group of the band whose every grid point is beyond that samples beyond it too (where no
    // segment may cross: the crossing test wants the sample's bound).
    const float lowest = groupFloorDistanceField(f, code);
    const bool floored =
      !distant && !in.mayCrossAny && ring == 0 && lowest >= sure + kProbeFloorMargin * f.voxel;
    bool near = false;
    in.phi[l] = std::numeric_limits<float>::quiet_NaN();
    in.lower[l] = floored ? maxOf(lowest - in.fieldError, far) : far;
    if (!distant && !floored)
    {
      const float phi = sampleDistanceField(f, in.x[l], in.y[l], in.z[l]);
      in.phi[l] = phi;
      in.lower[l] = maxOf(phi - in.fieldError, far);
      clear = maxOf(phi - in.fieldError, clear);
      // Settled by the field when at least its target and its error bound away, or by grid
      // points along the way out when near only by that bound.
      near = phi < in.target[l] || phi < in.fieldError;
      if (near && phi >= in.target[l])
      {
        const glm::vec3 q(in.x[l], in.y[l], in.z[l]);
        const glm::vec3 g = distanceFieldGradient(f, q);
        const float slope = glm::length(g);
        near = !(slope > 0.0f && lipschitzBoundDistanceField(f, q, g / slope) >= in.target[l]);
      }
    }
    // The segment cannot cross a thin part when balls free of one around its ends cover it (a
    // thicker part it cannot cross without a node landing inside).
    const bool cross =
      in.mayCrossAny && in.step[l] > in.crossingMinimum && in.clearBefore[l] + clear < in.step[l];
    in.clear[l] = clear;
    in.cross[l] = cross ? 1.0f : 0.0f;
    in.near[l] = near ? 1.0f : 0.0f;
    in.rare[l] = near || cross ? 1.0f : 0.0f;
    anyRare = anyRare || near || cross;
  }
  return anyRare;
}

struct Axis8
{
  __m256 origin, scale, top, hi;
};

/// offGridBoundDistanceField of 8 lanes (the same operations).
__attribute__((target("avx2"))) inline __m256 offGrid8(const __m256 p[3],
  const Axis8 axes[3],
  __m256 bound)
{
  __m256 outside = _mm256_setzero_ps();
  for (int a = 0; a < 3; ++a)
  {
    const __m256 below = _mm256_max_ps(_mm256_sub_ps(axes[a].origin, p[a]), _mm256_setzero_ps());
    const __m256 above = _mm256_max_ps(_mm256_sub_ps(p[a], axes[a].hi), _mm256_setzero_ps());
    const __m256 beyond = _mm256_add_ps(below, above);
    outside = a == 0 ? _mm256_mul_ps(beyond, beyond)
                     : _mm256_add_ps(outside, _mm256_mul_ps(beyond, beyond));
  }
  const __m256 grown =
    _mm256_mul_ps(_mm256_sqrt_ps(_mm256_add_ps(outside, _mm256_mul_ps(bound, bound))),
      _mm256_set1_ps(1.0f - 1e-6f));
  const __m256 isOutside = _mm256_cmp_ps(outside, _mm256_setzero_ps(), _CMP_GT_OQ);
  return _mm256_blendv_ps(bound, grown, isOutside);
}

/// blockBoundDistanceField of 8 lanes (the same operations).
__attribute__((target("avx2"))) inline __m256 blockBound8(const DistanceFieldView& f,
  const float* table,
  const __m256 p[3],
  const Axis8 axes[3],
  const int blocks[3])
{
  __m256i cell[3];
  for (int a = 0; a < 3; ++a)
  {
    __m256 g = _mm256_mul_ps(_mm256_sub_ps(p[a], axes[a].origin), _mm256_set1_ps(f.inverseBlock));
    const __m256 top = _mm256_set1_ps(static_cast<float>(blocks[a] - 1));
    g = _mm256_min_ps(_mm256_max_ps(g, _mm256_setzero_ps()), top);
    cell[a] = _mm256_cvttps_epi32(g);
  }
  const __m256i index = _mm256_add_epi32(
    _mm256_mullo_epi32(
      _mm256_add_epi32(_mm256_mullo_epi32(cell[2], _mm256_set1_epi32(f.fy)), cell[1]),
      _mm256_set1_epi32(f.fx)),
    cell[0]);
  return offGrid8(p, axes, _mm256_i32gather_ps(table, index, 4));
}

/// a + t (b - a), the trilinear step of sampleDistanceField.
__attribute__((target("avx2"))) inline __m256 lerp8(__m256 a, __m256 b, __m256 t)
{
  return _mm256_add_ps(a, _mm256_mul_ps(t, _mm256_sub_ps(b, a)));
}

/// values[base + offset] of the lanes in @p mask (others 0).
__attribute__((target("avx2"))) inline __m256 gather8(const float* values,
  __m256i base,
  int offset,
  __m256 mask)
{
  return _mm256_mask_i32gather_ps(
    _mm256_setzero_ps(), values, _mm256_add_epi32(base, _mm256_set1_epi32(offset)), mask, 4);
}

/// The cells of 8 points (sampleDistanceField's): their lowest corners and the weights in them.
struct Cells8
{
  __m256i base; // the lowest corner's index in the values
  __m256i k[3]; // its grid coordinates
  __m256 w[3];
};

__attribute__((target("avx2"))) inline Cells8 cells8(const DistanceFieldView& f,
  const __m256 p[3],
  const Axis8 axes[3],
  const int dims[3])
{
  Cells8 c;
  for (int a = 0; a < 3; ++a)
  {
    __m256 g = _mm256_mul_ps(_mm256_sub_ps(p[a], axes[a].origin), axes[a].scale);
    g = _mm256_min_ps(_mm256_max_ps(g, _mm256_setzero_ps()), axes[a].top);
    c.k[a] = _mm256_min_epi32(_mm256_cvttps_epi32(g), _mm256_set1_epi32(dims[a] - 2));
    c.w[a] = _mm256_sub_ps(g, _mm256_cvtepi32_ps(c.k[a]));
  }
  c.base = _mm256_add_epi32(
    _mm256_mullo_epi32(
      _mm256_add_epi32(_mm256_mullo_epi32(c.k[2], _mm256_set1_epi32(f.ny)), c.k[1]),
      _mm256_set1_epi32(f.nx)),
    c.k[0]);
  return c;
}

/// The lanes of @p active whose cell @p mask (DistanceFieldView::bandCells, ::insideCells) holds:
/// cellMasked, eight at a time (the 32-bit half of the block's word that holds the cell's bit).
__attribute__((target("avx2"))) inline __m256 masked8(const DistanceFieldView& f,
  const std::uint64_t* mask,
  const Cells8& c,
  __m256 active)
{
  if (mask == nullptr)
  {
    return active; // a view without masks: every cell may hold anything
  }
  const __m256i three = _mm256_set1_epi32(3);
  const __m256i word = _mm256_add_epi32(
    _mm256_mullo_epi32(
      _mm256_add_epi32(_mm256_mullo_epi32(_mm256_srli_epi32(c.k[2], 2), _mm256_set1_epi32(f.fy)),
        _mm256_srli_epi32(c.k[1], 2)),
      _mm256_set1_epi32(f.fx)),
    _mm256_srli_epi32(c.k[0], 2));
  const __m256i bit =
    _mm256_add_epi32(_mm256_add_epi32(_mm256_slli_epi32(_mm256_and_si256(c.k[2], three), 4),
                       _mm256_slli_epi32(_mm256_and_si256(c.k[1], three), 2)),
      _mm256_and_si256(c.k[0], three));
  const __m256i half = _mm256_add_epi32(_mm256_slli_epi32(word, 1), _mm256_srli_epi32(bit, 5));
  const __m256i bits = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(),
    reinterpret_cast<const int*>(mask),
    half,
    _mm256_castps_si256(active),
    4);
  const __m256i one = _mm256_set1_epi32(1);
  const __m256i set =
    _mm256_and_si256(_mm256_srlv_epi32(bits, _mm256_and_si256(bit, _mm256_set1_epi32(31))), one);
  return _mm256_and_ps(active, _mm256_castsi256_ps(_mm256_cmpeq_epi32(set, one)));
}

/// The eight corners of cells @p c for the lanes in @p mask (others 0): corner[x + 2y + 4z].
struct Corners8
{
  __m256 corner[8];
};

__attribute__((target("avx2"))) inline Corners8 corners8(const DistanceFieldView& f,
  const Cells8& c,
  __m256 mask)
{
  const int sy = f.nx;
  const int sz = f.nx * f.ny;
  Corners8 k;
  for (int i = 0; i < 8; ++i)
  {
    k.corner[i] = gather8(f.values, c.base, (i & 1) + ((i >> 1) & 1) * sy + (i >> 2) * sz, mask);
  }
  return k;
}

/// sampleDistanceField from the corners, the same operations.
__attribute__((target("avx2"))) inline __m256 interpolate8(const Corners8& k, const Cells8& c)
{
  const __m256* v = k.corner;
  const __m256* w = c.w;
  const __m256 c00 = lerp8(v[0], v[1], w[0]);
  const __m256 c10 = lerp8(v[2], v[3], w[0]);
  const __m256 c01 = lerp8(v[4], v[5], w[0]);
  const __m256 c11 = lerp8(v[6], v[7], w[0]);
  const __m256 c0 = lerp8(c00, c10, w[1]);
  const __m256 c1 = lerp8(c01, c11, w[1]);
  return lerp8(c0, c1, w[2]);
}

/// sampleDistanceField in cells @p c of the lanes in @p mask (others 0).
__attribute__((target("avx2"))) inline __m256 sample8(const DistanceFieldView& f,
  const Cells8& c,
  __m256 mask)
{
  return interpolate8(corners8(f, c, mask), c);
}

/// distanceFieldGradient from the corners, the same operations.
__attribute__((target("avx2"))) inline void gradient8(const DistanceFieldView& f,
  const Corners8& k,
  const Cells8& c,
  __m256 g[3])
{
  // corner[x + 2y + 4z]; no lambdas here (they would not inherit the AVX2 target).
  const __m256* v = k.corner;
  const __m256* w = c.w;
  const __m256 dx = lerp8(lerp8(_mm256_sub_ps(v[1], v[0]), _mm256_sub_ps(v[3], v[2]), w[1]),
    lerp8(_mm256_sub_ps(v[5], v[4]), _mm256_sub_ps(v[7], v[6]), w[1]),
    w[2]);
  const __m256 dy = lerp8(lerp8(_mm256_sub_ps(v[2], v[0]), _mm256_sub_ps(v[3], v[1]), w[0]),
    lerp8(_mm256_sub_ps(v[6], v[4]), _mm256_sub_ps(v[7], v[5]), w[0]),
    w[2]);
  const __m256 dz = lerp8(lerp8(_mm256_sub_ps(v[4], v[0]), _mm256_sub_ps(v[5], v[1]), w[0]),
    lerp8(_mm256_sub_ps(v[6], v[2]), _mm256_sub_ps(v[7], v[3]), w[0]),
    w[1]);
  const __m256 scale = _mm256_set1_ps(f.inverseVoxel);
  g[0] = _mm256_mul_ps(dx, scale);
  g[1] = _mm256_mul_ps(dy, scale);
  g[2] = _mm256_mul_ps(dz, scale);
}

/// √((x² + y²) + z²): glm::length's operations.
__attribute__((target("avx2"))) inline __m256 length8(__m256 x, __m256 y, __m256 z)
{
  return _mm256_sqrt_ps(
    _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(x, x), _mm256_mul_ps(y, y)), _mm256_mul_ps(z, z)));
}

/// roundGridCoordinate of 8 lanes: -1 where |x| ≥ 10⁹.
__attribute__((target("avx2"))) inline __m256i round8(__m256 x)
{
  const __m256 whole = _mm256_round_ps(x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
  const __m256 fraction = _mm256_sub_ps(x, whole);
  const __m256i up = _mm256_castps_si256(_mm256_cmp_ps(fraction, _mm256_set1_ps(0.5f), _CMP_GE_OQ));
  const __m256i down =
    _mm256_castps_si256(_mm256_cmp_ps(fraction, _mm256_set1_ps(-0.5f), _CMP_LE_OQ));
  // up and down are -1 where set: whole - up + down.
  const __m256i rounded = _mm256_add_epi32(_mm256_sub_epi32(_mm256_cvttps_epi32(whole), up), down);
  const __m256 absolute = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), x);
  const __m256i inRange =
    _mm256_castps_si256(_mm256_cmp_ps(absolute, _mm256_set1_ps(1e9f), _CMP_LT_OQ));
  return _mm256_blendv_epi8(_mm256_set1_epi32(-1), rounded, inRange);
}

/// lipschitzBoundDistanceField of the lanes in @p active at @p q along unit @p n (others: the
/// lowest float), the same operations.
__attribute__((target("avx2"))) inline __m256 lipschitz8(const DistanceFieldView& f,
  const __m256 q[3],
  const __m256 n[3],
  __m256 active)
{
  const float origin[3] = { f.origin.x, f.origin.y, f.origin.z };
  const int dims[3] = { f.nx, f.ny, f.nz };
  __m256 best = _mm256_set1_ps(-std::numeric_limits<float>::max());
  for (const float reach : { 0.75f, 1.25f })
  {
    const __m256 along = _mm256_set1_ps(reach * f.voxel);
    __m256i grid[3];
    __m256 valid = active;
    for (int a = 0; a < 3; ++a)
    {
      const __m256 g = _mm256_mul_ps(
        _mm256_sub_ps(_mm256_add_ps(q[a], _mm256_mul_ps(along, n[a])), _mm256_set1_ps(origin[a])),
        _mm256_set1_ps(f.inverseVoxel));
      grid[a] = round8(g);
      const __m256i inside =
        _mm256_andnot_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), grid[a]),
          _mm256_cmpgt_epi32(_mm256_set1_epi32(dims[a]), grid[a]));
      valid = _mm256_and_ps(valid, _mm256_castsi256_ps(inside));
    }
    if (_mm256_movemask_ps(valid) == 0)
    {
      continue;
    }
    const __m256i index = _mm256_add_epi32(
      _mm256_mullo_epi32(
        _mm256_add_epi32(_mm256_mullo_epi32(grid[2], _mm256_set1_epi32(f.ny)), grid[1]),
        _mm256_set1_epi32(f.nx)),
      grid[0]);
    const __m256 value = _mm256_mask_i32gather_ps(_mm256_setzero_ps(), f.values, index, valid, 4);
    __m256 offset[3];
    for (int a = 0; a < 3; ++a)
    {
      const __m256 c = _mm256_add_ps(_mm256_set1_ps(origin[a]),
        _mm256_mul_ps(_mm256_set1_ps(f.voxel), _mm256_cvtepi32_ps(grid[a])));
      offset[a] = _mm256_sub_ps(q[a], c);
    }
    const __m256 candidate = _mm256_sub_ps(
      _mm256_sub_ps(value,
        _mm256_mul_ps(length8(offset[0], offset[1], offset[2]), _mm256_set1_ps(1.0f + 1e-5f))),
      _mm256_set1_ps(1e-6f * f.voxel));
    const __m256 better = _mm256_and_ps(valid, _mm256_cmp_ps(best, candidate, _CMP_LT_OQ));
    best = _mm256_blendv_ps(best, candidate, better);
  }
  return best;
}

__attribute__((target("avx2"))) inline void makeAxes(const DistanceFieldView& f, Axis8 axes[3])
{
  const float origin[3] = { f.origin.x, f.origin.y, f.origin.z };
  const int dims[3] = { f.nx, f.ny, f.nz };
  for (int a = 0; a < 3; ++a)
  {
    axes[a].origin = _mm256_set1_ps(origin[a]);
    axes[a].scale = _mm256_set1_ps(f.inverseVoxel);
    axes[a].top = _mm256_set1_ps(static_cast<float>(dims[a] - 1));
    axes[a].hi = _mm256_set1_ps(origin[a] + f.voxel * static_cast<float>(dims[a] - 1));
  }
}

__attribute__((target("avx2"))) bool probeAvx2(const DistanceFieldView& f,
  const SurfaceProbeLanes& in)
{
  const __m256 p[3] = { _mm256_loadu_ps(in.x), _mm256_loadu_ps(in.y), _mm256_loadu_ps(in.z) };
  const int dims[3] = { f.nx, f.ny, f.nz };
  const int blocks[3] = { f.fx, f.fy, f.fz };
  Axis8 axes[3];
  makeAxes(f, axes);
  const __m256 error = _mm256_set1_ps(in.fieldError);
  const __m256 target = _mm256_loadu_ps(in.target);
  // Most of a probe's time is the latency of its gathers: one, the groups' codes, settles most
  // lanes; the cells' band bits and the corners are read only for the others.
  const Cells8 cells = cells8(f, p, axes, dims);
  const __m256 all = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
  // One byte per group of cells: its ring bounds the distance a few voxels out, where the block
  // bound is still 0 (the block bound is read only beyond the last ring); in the band, its floor.
  __m256 bandGroup = all;
  __m256 useBlock = all;
  __m256 far = _mm256_setzero_ps();
  __m256i code = _mm256_set1_epi32(kBandGroupCode);
  if (f.rings != nullptr)
  {
    static_assert(kRingGroup == 2, "groups of 2³ cells: a shift by one");
    const __m256i group = _mm256_add_epi32(
      _mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(_mm256_srli_epi32(cells.k[2], 1),
                                            _mm256_set1_epi32(f.ry)),
                           _mm256_srli_epi32(cells.k[1], 1)),
        _mm256_set1_epi32(f.rx)),
      _mm256_srli_epi32(cells.k[0], 1));
    code = _mm256_and_si256(_mm256_i32gather_epi32(reinterpret_cast<const int*>(f.rings), group, 1),
      _mm256_set1_epi32(0xFF));
    bandGroup =
      _mm256_castsi256_ps(_mm256_cmpgt_epi32(code, _mm256_set1_epi32(kBandGroupCode - 1)));
    const __m256i ring = _mm256_andnot_si256(_mm256_castps_si256(bandGroup), code);
    useBlock = _mm256_castsi256_ps(_mm256_cmpeq_epi32(ring, _mm256_set1_epi32(kRingCap)));
    const __m256 out = _mm256_mul_ps(
      _mm256_add_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_sub_epi32(ring, _mm256_set1_epi32(1))),
                      _mm256_set1_ps(f.ringStep)),
        _mm256_set1_ps(f.ringBase)),
      _mm256_set1_ps(1.0f - 1e-6f));
    far = _mm256_andnot_ps(bandGroup, out);
  }
  far = offGrid8(p, axes, far);
  if (_mm256_movemask_ps(useBlock) != 0)
  {
    far =
      _mm256_blendv_ps(far, _mm256_max_ps(far, blockBound8(f, f.far, p, axes, blocks)), useBlock);
  }
  __m256 clear = far;
  if (in.mayCrossAny && f.thin != nullptr)
  {
    clear = _mm256_max_ps(far, blockBound8(f, f.thin, p, axes, blocks));
  }
  const __m256 sure = _mm256_max_ps(target, error);
  const __m256 distant = _mm256_cmp_ps(far, _mm256_add_ps(sure, error), _CMP_GE_OQ);
  const __m256 lowest = _mm256_add_ps(
    _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_sub_epi32(code, _mm256_set1_epi32(kBandGroupCode))),
      _mm256_set1_ps(f.groupStep)),
    _mm256_set1_ps(f.groupFloor));
  __m256 floored = _mm256_setzero_ps();
  if (!in.mayCrossAny)
  {
    floored = _mm256_andnot_ps(distant,
      _mm256_and_ps(bandGroup,
        _mm256_cmp_ps(
          lowest, _mm256_add_ps(sure, _mm256_set1_ps(kProbeFloorMargin * f.voxel)), _CMP_GE_OQ)));
  }
  const __m256 sampled = _mm256_xor_ps(_mm256_or_ps(distant, floored), all);
  // Where the group's floor settles a lane, its lower bound is the floor's.
  const __m256 settledLower =
    _mm256_blendv_ps(far, _mm256_max_ps(_mm256_sub_ps(lowest, error), far), floored);
  // The cells' own band bits, for the band's groups' sampled lanes.
  __m256 bandBits = _mm256_and_ps(bandGroup, sampled);
  if (_mm256_movemask_ps(bandBits) != 0)
  {
    bandBits = masked8(f, f.bandCells, cells, bandBits);
  }
  __m256 near = _mm256_setzero_ps();
  const __m256 unknown = _mm256_set1_ps(std::numeric_limits<float>::quiet_NaN());
  _mm256_storeu_ps(in.phi, unknown);
  _mm256_storeu_ps(in.lower, settledLower);
  if (_mm256_movemask_ps(sampled) != 0)
  {
    // Cells all of whose corners lie at the band's outer edge sample to exactly that value: the
    // fine field (tens of MiB, a cache miss per read) is read only in the band.
    const __m256 inBand = _mm256_and_ps(bandBits, sampled);
    __m256 phi = _mm256_set1_ps(f.bandOutside);
    __m256 certified = _mm256_setzero_ps();
    if (_mm256_movemask_ps(inBand) != 0)
    {
      const Corners8 corners = corners8(f, cells, inBand);
      phi = _mm256_blendv_ps(phi, interpolate8(corners, cells), inBand);
      // Near only by the field's error bound: grid points along the way out may still show the
      // node clear of its target (what the rare path would find first, for most such nodes).
      const __m256 unsure = _mm256_and_ps(inBand,
        _mm256_and_ps(
          _mm256_cmp_ps(phi, target, _CMP_GE_OQ), _mm256_cmp_ps(phi, error, _CMP_LT_OQ)));
      if (_mm256_movemask_ps(unsure) != 0)
      {
        __m256 g[3];
        gradient8(f, corners, cells, g);
        const __m256 slope = length8(g[0], g[1], g[2]);
        const __m256 sloped =
          _mm256_and_ps(unsure, _mm256_cmp_ps(slope, _mm256_setzero_ps(), _CMP_GT_OQ));
        const __m256 n[3] = {
          _mm256_div_ps(g[0], slope), _mm256_div_ps(g[1], slope), _mm256_div_ps(g[2], slope)
        };
        const __m256 bound = lipschitz8(f, p, n, sloped);
        certified = _mm256_and_ps(sloped, _mm256_cmp_ps(bound, target, _CMP_GE_OQ));
      }
    }
    _mm256_storeu_ps(in.phi, _mm256_blendv_ps(unknown, phi, sampled));
    _mm256_storeu_ps(in.lower,
      _mm256_blendv_ps(settledLower, _mm256_max_ps(_mm256_sub_ps(phi, error), far), sampled));
    clear = _mm256_blendv_ps(clear, _mm256_max_ps(_mm256_sub_ps(phi, error), clear), sampled);
    near = _mm256_andnot_ps(certified,
      _mm256_and_ps(sampled,
        _mm256_or_ps(
          _mm256_cmp_ps(phi, target, _CMP_LT_OQ), _mm256_cmp_ps(phi, error, _CMP_LT_OQ))));
  }
  __m256 cross = _mm256_setzero_ps();
  if (in.mayCrossAny)
  {
    const __m256 step = _mm256_loadu_ps(in.step);
    const __m256 longEnough = _mm256_cmp_ps(step, _mm256_set1_ps(in.crossingMinimum), _CMP_GT_OQ);
    const __m256 uncovered =
      _mm256_cmp_ps(_mm256_add_ps(_mm256_loadu_ps(in.clearBefore), clear), step, _CMP_LT_OQ);
    cross = _mm256_and_ps(longEnough, uncovered);
  }
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 rare = _mm256_or_ps(near, cross);
  _mm256_storeu_ps(in.clear, clear);
  _mm256_storeu_ps(in.cross, _mm256_and_ps(cross, one));
  _mm256_storeu_ps(in.near, _mm256_and_ps(near, one));
  _mm256_storeu_ps(in.rare, _mm256_and_ps(rare, one));
  return _mm256_movemask_ps(rare) != 0;
}

int firstInsideScalar(const DistanceFieldView& f,
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces)
{
  for (int k = 1; k < pieces; ++k)
  {
    const glm::vec3 x =
      previous + (static_cast<float>(k) / static_cast<float>(pieces)) * (q - previous);
    if (sampleDistanceField(f, x.x, x.y, x.z) < 0.0f)
    {
      return k;
    }
  }
  return -1;
}

/// firstInsideScalar, eight samples at a time (the same points, the same sums), reading the fine
/// field only near the surface.
__attribute__((target("avx2"))) int firstInsideAvx2(const DistanceFieldView& f,
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces)
{
  Axis8 axes[3];
  makeAxes(f, axes);
  const int dims[3] = { f.nx, f.ny, f.nz };
  const glm::vec3 d = q - previous;
  const float from[3] = { previous.x, previous.y, previous.z };
  const float along[3] = { d.x, d.y, d.z };
  const __m256 count = _mm256_set1_ps(static_cast<float>(pieces));
  for (int first = 1; first < pieces; first += kSurfaceLanes)
  {
    const __m256i k =
      _mm256_add_epi32(_mm256_set1_epi32(first), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    const __m256 valid = _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(pieces), k));
    const __m256 t = _mm256_div_ps(_mm256_cvtepi32_ps(k), count);
    __m256 x[3];
    for (int a = 0; a < 3; ++a)
    {
      x[a] = _mm256_add_ps(_mm256_set1_ps(from[a]), _mm256_mul_ps(t, _mm256_set1_ps(along[a])));
    }
    // A sample can be negative only in a cell with a negative corner: where the cell mask (a
    // bit a cell, in cache) says none, the fine field is not read.
    const Cells8 cells = cells8(f, x, axes, dims);
    const __m256 near = masked8(f, f.insideCells, cells, valid);
    if (_mm256_movemask_ps(near) == 0)
    {
      continue;
    }
    const __m256 phi = sample8(f, cells, near);
    const int inside =
      _mm256_movemask_ps(_mm256_and_ps(near, _mm256_cmp_ps(phi, _mm256_setzero_ps(), _CMP_LT_OQ)));
    if (inside != 0)
    {
      return first + __builtin_ctz(static_cast<unsigned>(inside));
    }
  }
  return -1;
}

using ProbeFunction = bool (*)(const DistanceFieldView&, const SurfaceProbeLanes&);
using FirstInsideFunction = int (*)(const DistanceFieldView&,
  const glm::vec3&,
  const glm::vec3&,
  int);

bool hasAvx2()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
}
} // namespace

int firstInsideOnSegment(const DistanceFieldView& f,
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces)
{
  static const FirstInsideFunction first = hasAvx512() ? firstInsideAvx512
    : hasAvx2()                                        ? firstInsideAvx2
                                                       : firstInsideScalar;
  return first(f, previous, q, pieces);
}

void firstInsideOnSegments(const DistanceFieldView& f,
  std::span<const SegmentWalk> walks,
  std::span<int> entries)
{
  if (entries.size() < walks.size())
  {
    throw Error("firstInsideOnSegments: fewer entries than walks");
  }
  static const bool wide = hasAvx512();
  if (wide)
  {
    firstInsideManyAvx512(f, walks.data(), static_cast<int>(walks.size()), entries.data());
    return;
  }
  for (std::size_t w = 0; w < walks.size(); ++w)
  {
    entries[w] = firstInsideOnSegment(f, walks[w].previous, walks[w].q, walks[w].pieces);
  }
}

void blockBounds(const DistanceFieldView& f,
  const float* table,
  const float* x,
  const float* y,
  const float* z,
  float* bounds)
{
  static const bool wide = hasAvx512();
  if (wide)
  {
    blockBoundsAvx512(f, table, x, y, z, bounds);
    return;
  }
  for (int l = 0; l < kBlockBoundLanes; ++l)
  {
    bounds[l] = blockBoundDistanceField(f, table, x[l], y[l], z[l]);
  }
}

int firstInsideOnSegmentReference(const DistanceFieldView& f,
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces)
{
  return firstInsideScalar(f, previous, q, pieces);
}

bool probeSurfaceLanes(const DistanceFieldView& f, const SurfaceProbeLanes& lanes)
{
  static const ProbeFunction probe = hasAvx2() ? probeAvx2 : probeScalar;
  return probe(f, lanes);
}

bool probeSurfaceLanesReference(const DistanceFieldView& f, const SurfaceProbeLanes& lanes)
{
  return probeScalar(f, lanes);
}

bool surfaceLanePairsInOnePass()
{
  static const bool wide = hasAvx512();
  return wide;
}

bool probeSurfaceLanePair(const DistanceFieldView& f,
  const SurfaceProbeLanes& first,
  const SurfaceProbeLanes& second)
{
  const bool wide = surfaceLanePairsInOnePass();
  const auto follows = [](const float* a, const float* b) { return b == a + kSurfaceLanes; };
  const bool contiguous = follows(first.x, second.x) && follows(first.y, second.y) &&
    follows(first.z, second.z) && follows(first.target, second.target) &&
    follows(first.step, second.step) && follows(first.clearBefore, second.clearBefore) &&
    follows(first.clear, second.clear) && follows(first.rare, second.rare) &&
    follows(first.cross, second.cross) && follows(first.near, second.near) &&
    follows(first.lower, second.lower) && follows(first.phi, second.phi) &&
    first.fieldError == second.fieldError && first.crossingMinimum == second.crossingMinimum;
  if (wide && contiguous)
  {
    const unsigned half = (1u << kSurfaceLanes) - 1u;
    return probeAvx512(f,
      first,
      (first.mayCrossAny ? half : 0u) | (second.mayCrossAny ? half << kSurfaceLanes : 0u));
  }
  const bool a = probeSurfaceLanes(f, first);
  const bool b = probeSurfaceLanes(f, second);
  return a || b;
}
} // namespace hair
